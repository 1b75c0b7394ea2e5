#include "toon/raster/egl_library.hpp"

#include <atomic>
#include <mutex>
#include <string>

#include <dlfcn.h>

#include <celray/error.hpp>

namespace celray::raster {

namespace {

constexpr const char* kEglLibrary = "libEGL.so.1";  // glvnd's dispatcher, which picks the vendor (Mesa)

std::atomic<bool> loaded{false};

struct LoadedEgl {
    EglLibrary functions;
    std::string failure;
};

LoadedEgl load() {
    LoadedEgl result;
    // Never unloaded: a driver loaded through it keeps threads and atexit handlers of its own.
    void* handle = ::dlopen(kEglLibrary, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* reason = ::dlerror();
        result.failure = std::string("opengl: ") + kEglLibrary + " cannot be loaded (" + (reason ? reason : "no reason given") +
                         "; the raster version needs EGL, e.g. Debian's libegl1 and libegl-mesa0)";
        return result;
    }
#define CELRAY_EGL_LOAD(name)                                                                              \
    result.functions.name = reinterpret_cast<decltype(result.functions.name)>(::dlsym(handle, "egl" #name)); \
    if (!result.functions.name) {                                                                          \
        result.failure = std::string("opengl: ") + kEglLibrary + " has no egl" #name;                     \
        return result;                                                                                     \
    }
    CELRAY_EGL_FUNCTIONS(CELRAY_EGL_LOAD)
#undef CELRAY_EGL_LOAD
    return result;
}

}  // namespace

const EglLibrary& egl() {
    static std::once_flag once;
    static LoadedEgl library;
    std::call_once(once, [] {
        library = load();
        loaded.store(library.failure.empty());
    });
    if (!library.failure.empty()) throw Error(library.failure);
    return library.functions;
}

bool eglLoaded() { return loaded.load(); }

}  // namespace celray::raster
