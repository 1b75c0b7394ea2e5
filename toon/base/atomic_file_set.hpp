#pragma once
// A set of files that belong together (a comparison's images and the report that shows them),
// replaced as a set: every file is written into a temporary folder inside the target folder, and
// only once all of them are complete are they renamed over the old ones, one rename each. A write
// that fails part way (a full disk) or an interrupt before the renames leaves the old set whole.
//
// Each rename is atomic, and the renames follow each other without other work, so only a process
// killed outright in those microseconds could leave a mixed set; the interrupt handler's grace
// period lets them finish.
#include <memory>
#include <string>
#include <vector>

#include "toon/base/temporary_registry.hpp"

namespace celray {

class AtomicFileSet {
public:
    // `folder` must exist. Removes stale temporary folders of killed processes there, then creates
    // this process's ("<folder>/.celray-tmp-<pid>").
    AtomicFileSet(const std::string& folder, const std::vector<std::string>& names);
    // Without commit(), removes the temporary folder and what it holds; the old set stays.
    ~AtomicFileSet();
    AtomicFileSet(const AtomicFileSet&) = delete;
    AtomicFileSet& operator=(const AtomicFileSet&) = delete;

    // Where to write `name` (one of the names given) until commit().
    std::string pending(const std::string& name) const;
    // Where `name` will be: the path to name in a message.
    std::string target(const std::string& name) const;
    // A message about a pending file, naming its target instead.
    std::string namingTargets(const std::string& message) const;
    // Moves every file into the folder. Throws Error("<file>: ...") if one is missing or a rename fails.
    void commit();

private:
    std::string folder_;
    std::string temporary_;
    std::vector<std::string> names_;
    std::vector<std::unique_ptr<RegisteredTemporary>> registered_;
};

}  // namespace celray
