#pragma once
// Every output celray writes is written completely or not at all: the bytes go to a temporary file
// beside the target, which is renamed over the target only once it is finished. A failed write
// leaves the previous file untouched and no partial file behind.
//
// The temporaries of writes in progress are kept in one registry that an interrupt handler can
// empty without allocating or locking (removeTemporaryFilesNow), so Ctrl-C at any moment also leaves
// nothing behind.
#include <functional>
#include <string>

namespace celray {

// The temporary for a target: ".<stem>.celray-tmp-<pid><ext>" in the target's folder. It keeps the
// extension, so a library that picks a format by extension picks the target's.
std::string temporaryPathFor(const std::string& target);

// Calls writeTo(temporary), then renames the temporary over `target`. If writeTo throws, or the
// rename fails, the temporary is removed and the target untouched; the exception carries on (the
// rename failure as Error("<target>: ...")).
void writeAtomically(const std::string& target, const std::function<void(const std::string& temporary)>& writeTo);

// Atomic write of a whole text (or binary) file.
void writeTextFile(const std::string& path, const std::string& text);

// Removes the temporaries of every write in progress. Async-signal-safe.
void removeTemporaryFilesNow();

}  // namespace celray
