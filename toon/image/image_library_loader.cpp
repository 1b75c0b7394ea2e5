// Finds and opens libcelray_oiio.so on first use (toon/image/image_library.hpp says why it is a module).
#include "toon/image/image_library.hpp"

#include <atomic>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

#include <dlfcn.h>
#include <link.h>
#include <limits.h>
#include <unistd.h>

#include <celray/error.hpp>

namespace celray {

namespace {

const char* const kModuleName = CELRAY_IMAGE_MODULE_NAME;

std::string folderOf(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

std::string realPath(const std::string& path) {
    char resolved[PATH_MAX];
    return ::realpath(path.c_str(), resolved) ? std::string(resolved) : path;
}

// The file that holds this code: libcelray.so, a host's own shared object, or the program itself
// (which dladdr names by argv[0], not always a path: /proc/self/exe instead).
std::string objectHoldingThisCode() {
    Dl_info info{};
    struct link_map* map = nullptr;
    static const int anchor = 0;
    if (dladdr1(&anchor, &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP) == 0) return {};
    if (map && map->l_name && map->l_name[0] != '\0') return realPath(map->l_name);
    return realPath("/proc/self/exe");
}

// Where the module may be, in the order tried (image_library.hpp).
std::vector<std::string> moduleCandidates() {
    if (const char* chosen = std::getenv("CELRAY_IMAGE_MODULE"); chosen && *chosen) return {chosen};
    std::vector<std::string> candidates;
    const std::string holder = objectHoldingThisCode();
    if (!holder.empty()) {
        const std::string folder = folderOf(holder);
        candidates.push_back(folder + "/" + kModuleName);
        candidates.push_back(realPath(folder + "/" CELRAY_IMAGE_MODULE_FROM_PROGRAM) + "/" + kModuleName);  // bin/../lib
    }
    candidates.push_back(CELRAY_IMAGE_MODULE_BUILD_PATH);
    return candidates;
}

struct LoadedModule {
    const ImageLibrary* library = nullptr;
    std::string path;     // where it was loaded from
    std::string failure;  // why it was not, once tried
};

LoadedModule loadModule() {
    LoadedModule module;
    const std::vector<std::string> candidates = moduleCandidates();
    std::string tried;
    for (const std::string& candidate : candidates) {
        if (::access(candidate.c_str(), F_OK) != 0) {
            tried += (tried.empty() ? "" : ", ") + candidate;
            continue;
        }
        // RTLD_LOCAL: OpenImageIO's dependencies stay out of the global symbol scope.
        void* handle = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* reason = ::dlerror();
            module.failure = "the image module " + candidate + " cannot be loaded (" + (reason ? reason : "no reason given") + ")";
            return module;
        }
        using Factory = const ImageLibrary* (*)();
        const auto factory = reinterpret_cast<Factory>(::dlsym(handle, kImageLibraryFactory));
        if (!factory) {
            module.failure = "the image module " + candidate + " is not this celray's (it has no " + kImageLibraryFactory + ")";
            return module;
        }
        module.library = factory();
        module.path = candidate;
        return module;
    }
    const char* chosen = std::getenv("CELRAY_IMAGE_MODULE");
    module.failure = std::string("the image module ") + kModuleName + " is missing (" +
                     (chosen && *chosen ? "CELRAY_IMAGE_MODULE names " + tried + ", which does not exist)"
                                        : "looked for " + tried + "; set CELRAY_IMAGE_MODULE to its path)");
    return module;
}

// Loaded once; a failure is remembered, so each later request fails with the same reason at once.
std::atomic<const LoadedModule*> published{nullptr};

const LoadedModule& module() {
    static std::once_flag once;
    static LoadedModule loaded;
    std::call_once(once, [] {
        loaded = loadModule();
        published.store(&loaded);
    });
    return loaded;
}

}  // namespace

const ImageLibrary& imageLibrary(const std::string& forPath) {
    const LoadedModule& loaded = module();
    if (!loaded.library) throw fileError(forPath, loaded.failure);
    return *loaded.library;
}

bool imageLibraryLoaded() { return !imageLibraryPath().empty(); }

std::string imageLibraryPath() {
    const LoadedModule* loaded = published.load();  // never loads it: a question, not a request
    return loaded && loaded->library ? loaded->path : std::string();
}

}  // namespace celray
