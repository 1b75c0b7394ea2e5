#include "toon/raster/headless_context.hpp"

#include <cstdio>
#include <cstring>
#include <set>
#include <mutex>
#include <vector>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <celray/error.hpp>
#include "toon/raster/egl_library.hpp"
#include "toon/raster/gl_platform_names.hpp"

namespace celray::raster {

namespace {

const char* eglErrorName(EGLint code) {
    switch (code) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
        case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
        case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
        default: return "unknown EGL error";
    }
}

// An EGL failure as "<call>: EGL_BAD_MATCH (0x3009)".
std::string eglFailure(const char* call) {
    const EGLint code = egl().GetError();
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", unsigned(code));
    return std::string(call) + ": " + eglErrorName(code) + " (" + hex + ")";
}

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

// A display, once initialised, stays so for the life of the process: eglInitialize and
// eglTerminate are not reference counted, so two renderers must not terminate the display under
// each other, and terminating it makes Mesa unload its driver, which a second renderer would
// then load again (a tenth of a second) and leak-checkers see as leaks in an unloaded library.
std::mutex displayMutex;
std::set<EGLDisplay> initialisedDisplays;

bool acquireDisplay(EGLDisplay display, std::string& error) {
    std::lock_guard<std::mutex> lock(displayMutex);
    if (initialisedDisplays.count(display)) return true;
    EGLint major = 0, minor = 0;
    if (!egl().Initialize(display, &major, &minor)) {
        error = eglFailure("eglInitialize");
        return false;
    }
    initialisedDisplays.insert(display);
    return true;
}

struct Candidate {
    std::string name;
    EGLenum platform;
    void* nativeDisplay;
};

// Device candidates: hardware ones first; Mesa's software device (llvmpipe, the same renderer the
// surfaceless platform gives) only when EGL devices were asked for explicitly.
std::vector<Candidate> deviceCandidates(bool includeSoftware, std::vector<std::string>& notes) {
    std::vector<Candidate> hardware, software;
    const char* client = egl().QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(client, "EGL_EXT_platform_device") || !hasExtension(client, "EGL_EXT_device_enumeration")) {
        notes.push_back("EGL device platform: not offered by this EGL (no EGL_EXT_platform_device)");
        return {};
    }
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(egl().GetProcAddress("eglQueryDevicesEXT"));
    auto queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(egl().GetProcAddress("eglQueryDeviceStringEXT"));
    if (!queryDevices || !queryDeviceString) {
        notes.push_back("EGL device platform: eglQueryDevicesEXT is missing");
        return {};
    }
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!queryDevices(16, devices, &count)) {
        notes.push_back("EGL device platform: " + eglFailure("eglQueryDevicesEXT"));
        return {};
    }
    for (EGLint i = 0; i < count; ++i) {
        const bool isSoftware = hasExtension(queryDeviceString(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software");
        Candidate c{"device " + std::to_string(i) + (isSoftware ? " (software)" : ""), EGL_PLATFORM_DEVICE_EXT, devices[i]};
        (isSoftware ? software : hardware).push_back(c);
    }
    if (hardware.empty() && !includeSoftware) notes.push_back("EGL device platform: no hardware device");
    if (includeSoftware) hardware.insert(hardware.end(), software.begin(), software.end());
    return hardware;
}

}  // namespace

HeadlessContext::HeadlessContext(GlPlatform platform) {
    std::vector<std::string> notes;
    std::vector<Candidate> candidates;
    if (platform != GlPlatform::Surfaceless) candidates = deviceCandidates(platform == GlPlatform::Device, notes);
    if (platform != GlPlatform::Device) {
        if (hasExtension(egl().QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS), "EGL_MESA_platform_surfaceless"))
            candidates.push_back({"surfaceless", EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY});
        else
            notes.push_back("surfaceless: not offered by this EGL (no EGL_MESA_platform_surfaceless; install libegl-mesa0)");
    }
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(egl().GetProcAddress("eglGetPlatformDisplayEXT"));

    for (const Candidate& candidate : candidates) {
        auto fail = [&](const std::string& what) { notes.push_back(candidate.name + ": " + what); };
        if (!getPlatformDisplay) { fail("eglGetPlatformDisplayEXT is missing"); break; }
        EGLDisplay display = getPlatformDisplay(candidate.platform, candidate.nativeDisplay, nullptr);
        if (display == EGL_NO_DISPLAY) { fail(eglFailure("eglGetPlatformDisplayEXT")); continue; }
        std::string error;
        if (!acquireDisplay(display, error)) { fail(error); continue; }
        if (!egl().BindAPI(EGL_OPENGL_API)) { fail(eglFailure("egl().BindAPI(EGL_OPENGL_API)")); continue; }

        const char* extensions = egl().QueryString(display, EGL_EXTENSIONS);
        EGLConfig config = EGL_NO_CONFIG_KHR;
        const bool surfaceless = hasExtension(extensions, "EGL_KHR_surfaceless_context");
        if (!surfaceless || !hasExtension(extensions, "EGL_KHR_no_config_context")) {
            const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                               EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
            EGLint found = 0;
            if (!egl().ChooseConfig(display, configAttributes, &config, 1, &found) || found == 0) {
                fail(found == 0 ? "eglChooseConfig: no OpenGL pbuffer config" : eglFailure("eglChooseConfig"));
                continue;
            }
        }
        const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        EGLContext context = egl().CreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
        if (context == EGL_NO_CONTEXT) { fail(eglFailure("egl().CreateContext(OpenGL 3.3 core)")); continue; }
        EGLSurface surface = EGL_NO_SURFACE;
        if (!surfaceless) {
            const EGLint pbufferAttributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
            surface = egl().CreatePbufferSurface(display, config, pbufferAttributes);
            if (surface == EGL_NO_SURFACE) {
                fail(eglFailure("eglCreatePbufferSurface"));
                egl().DestroyContext(display, context);
                continue;
            }
        }
        if (!egl().MakeCurrent(display, surface, surface, context)) {
            fail(eglFailure("eglMakeCurrent"));
            if (surface != EGL_NO_SURFACE) egl().DestroySurface(display, surface);
            egl().DestroyContext(display, context);
            continue;
        }
        display_ = display;
        context_ = context;
        surface_ = surface;
        platform_ = candidate.name;
        break;
    }
    if (!context_) {
        std::string list;
        for (const std::string& n : notes) list += (list.empty() ? "" : "; ") + n;
        throw Error("opengl: no headless OpenGL 3.3 core context (" + (list.empty() ? std::string("no EGL platform to try") : list) + ")");
    }
    try {
        gl_.load();
        GLint major = 0, minor = 0;
        gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
        gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
        gl_.check("glGetIntegerv(GL_MAJOR_VERSION)");
        auto text = [&](GLenum name) {
            const GLubyte* s = gl_.GetString(name);
            return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
        };
        renderer_ = text(GL_RENDERER);
        version_ = text(GL_VERSION);
        if (major < 3 || (major == 3 && minor < 3))
            throw Error("opengl: " + renderer_ + " offers OpenGL " + version_ + ", celray needs 3.3 core");
    } catch (...) {
        release();
        throw;
    }
}

HeadlessContext::~HeadlessContext() { release(); }

void HeadlessContext::release() {
    if (!context_) return;
    if (egl().GetCurrentContext() == context_) egl().MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface_) egl().DestroySurface(display_, surface_);
    egl().DestroyContext(display_, context_);
    context_ = nullptr;
}

void HeadlessContext::makeCurrent() const {
    // The bound client API is per thread and eglGetCurrentContext answers for it.
    if (!egl().BindAPI(EGL_OPENGL_API)) throw Error("opengl: " + eglFailure("egl().BindAPI(EGL_OPENGL_API)"));
    if (egl().GetCurrentContext() == context_) return;
    auto surface = static_cast<EGLSurface>(surface_);
    if (!egl().MakeCurrent(display_, surface, surface, context_)) throw Error("opengl: " + eglFailure("eglMakeCurrent"));
}

}  // namespace celray::raster

namespace celray {

bool parseGlPlatform(const std::string& name, GlPlatform& out) {
    if (name == "auto") { out = GlPlatform::Auto; return true; }
    if (name == "device") { out = GlPlatform::Device; return true; }
    if (name == "surfaceless") { out = GlPlatform::Surfaceless; return true; }
    return false;
}

const char* glPlatformName(GlPlatform platform) {
    switch (platform) {
        case GlPlatform::Device: return "device";
        case GlPlatform::Surfaceless: return "surfaceless";
        default: return "auto";
    }
}

}  // namespace celray
