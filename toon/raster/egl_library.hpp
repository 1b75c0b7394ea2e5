#pragma once
// libEGL, opened with dlopen by the first raster context rather than linked: a run that never
// rasters (render, info, --version) then maps neither libEGL nor libGLdispatch (about 2 ms and
// 0.7 MiB of start-up on this machine, measured against an empty program). Every EGL call in this
// folder goes through egl(); GL entry points come from egl().GetProcAddress (gl_functions.hpp).
#include <EGL/egl.h>

namespace celray::raster {

// The EGL 1.5 core entry points celray calls (extensions come from GetProcAddress).
struct EglLibrary {
#define CELRAY_EGL_FUNCTIONS(X)                                                                   \
    X(GetError) X(GetProcAddress) X(QueryString) X(Initialize) X(Terminate) X(BindAPI)            \
    X(ChooseConfig) X(CreateContext) X(DestroyContext) X(CreatePbufferSurface) X(DestroySurface) \
    X(MakeCurrent) X(GetCurrentContext)
#define CELRAY_EGL_MEMBER(name) decltype(&::egl##name) name = nullptr;
    CELRAY_EGL_FUNCTIONS(CELRAY_EGL_MEMBER)
#undef CELRAY_EGL_MEMBER
};

// Loads libEGL.so.1 on first call (thread-safe); throws Error("opengl: ...") in one line naming it
// when it cannot be loaded or lacks a function.
const EglLibrary& egl();

// Whether it has been loaded in this process (tests: a render never loads it).
bool eglLoaded();

}  // namespace celray::raster
