#pragma once
// Every output celray writes is written completely or not at all: the bytes go to a temporary file
// beside the target, which is renamed over the target only once it is finished. A failed write
// leaves the previous file untouched and no partial file behind.
//
// The temporaries of writes in progress are kept in one registry that an interrupt handler can
// empty without allocating or locking (toon/base/temporary_registry.hpp), so Ctrl-C at any moment
// also leaves nothing behind; and a write removes the stale temporaries of killed processes beside
// its target.
#include <cstddef>
#include <functional>
#include <string>

#include "toon/base/temporary_registry.hpp"

namespace celray {

// The temporary for a target: ".<stem>.celray-tmp-<pid><ext>" in the target's folder. It keeps the
// extension, so a library that picks a format by extension picks the target's.
std::string temporaryPathFor(const std::string& target);

// Removes the target's stale temporaries, calls writeTo(temporary), then renames the temporary
// over `target`. If writeTo throws, or the rename fails, the temporary is removed and the target
// untouched; the exception carries on (the rename failure as Error("<target>: ...")).
void writeAtomically(const std::string& target, const std::function<void(const std::string& temporary)>& writeTo);

// Writes `size` bytes to `file` (created or truncated), each write checked, synced before close;
// throws Error("<target>: ...") with the reason. The inner step of an atomic write (`file` being
// the temporary writeAtomically hands over).
void writeWholeFile(const std::string& target, const std::string& file, const void* data, std::size_t size);

// Atomic write of a whole text (or binary) file; a failure names its reason (strerror).
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace celray
