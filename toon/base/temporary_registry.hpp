#pragma once
// The temporaries of writes in progress, kept where a signal handler can find them without
// allocating or locking: an interrupt or a fatal signal empties it (removeTemporaryFilesNow) before
// the process ends, so no partial file is left behind whenever it stops.
//
// Stale temporaries, those of a process that was killed outright (SIGKILL, a power cut) and could
// not clean up, carry that process's id in their name; the next write beside them removes them
// once that process no longer exists (removeStaleTemporaries).
#include <string>

namespace celray {

// Registers a path for as long as the object lives: a file to unlink, an (emptied) folder to
// remove, or a scratch folder to remove with the files in it (the program's own, such as the
// bench's meshes, so the immediate exit of an interrupt leaves none of it). With every slot taken
// or an over-long path, the path is simply not registered.
class RegisteredTemporary {
public:
    enum class Kind { File, Folder, ScratchFolder };
    explicit RegisteredTemporary(const std::string& path, Kind kind = Kind::File);
    ~RegisteredTemporary();
    RegisteredTemporary(const RegisteredTemporary&) = delete;
    RegisteredTemporary& operator=(const RegisteredTemporary&) = delete;

private:
    int slot_ = -1;
};

// Removes the temporaries of every write in progress: files first, then scratch folders with the
// files (and empty folders) in them, then folders. Async-signal-safe.
void removeTemporaryFilesNow();

// The marker every temporary's name carries, followed by the writer's process id.
constexpr const char* kTemporaryMarker = ".celray-tmp-";

// Removes the entries of `folder` named `prefix` + <process id> + `suffix` whose process no longer
// exists (a folder with all it holds). Entries of live processes, or unreadable ones, stay.
void removeStaleTemporaries(const std::string& folder, const std::string& prefix, const std::string& suffix);

}  // namespace celray
