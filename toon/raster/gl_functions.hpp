#pragma once
// The OpenGL 3.3 core entry points celray uses, loaded through eglGetProcAddress (EGL 1.5 and
// EGL_KHR_get_all_proc_addresses return core functions too). Loading them into a table instead of
// linking libGL keeps GLX and X11 out of the process, and a driver that lacks one is a clear error
// rather than a crash on a null pointer.
#include <GL/glcorearb.h>

#define CELRAY_GL_FUNCTIONS(X)                                                   \
    X(PFNGLGETSTRINGPROC, GetString)                                             \
    X(PFNGLGETERRORPROC, GetError)                                               \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                         \
    X(PFNGLVIEWPORTPROC, Viewport)                                               \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                           \
    X(PFNGLCLEARDEPTHPROC, ClearDepth)                                           \
    X(PFNGLCLEARPROC, Clear)                                                     \
    X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv)                                     \
    X(PFNGLCLEARBUFFERUIVPROC, ClearBufferuiv)                                   \
    X(PFNGLENABLEPROC, Enable)                                                   \
    X(PFNGLDISABLEPROC, Disable)                                                 \
    X(PFNGLDEPTHFUNCPROC, DepthFunc)                                             \
    X(PFNGLDEPTHMASKPROC, DepthMask)                                             \
    X(PFNGLBLENDCOLORPROC, BlendColor)                                           \
    X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                             \
    X(PFNGLFINISHPROC, Finish)                                                   \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                         \
    X(PFNGLREADBUFFERPROC, ReadBuffer)                                           \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                           \
    X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                                         \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                 \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                           \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                 \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                 \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                   \
    X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                                 \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                               \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                         \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                               \
    X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                         \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)   \
    X(PFNGLCREATESHADERPROC, CreateShader)                                       \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                       \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                     \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                         \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                               \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                       \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                     \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                       \
    X(PFNGLDETACHSHADERPROC, DetachShader)                                       \
    X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                           \
    X(PFNGLBINDFRAGDATALOCATIONPROC, BindFragDataLocation)                       \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                         \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                       \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                             \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                     \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                           \
    X(PFNGLGETATTRIBLOCATIONPROC, GetAttribLocation)                             \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                           \
    X(PFNGLUNIFORM1FPROC, Uniform1f)                                             \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                             \
    X(PFNGLUNIFORM1UIPROC, Uniform1ui)                                           \
    X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                           \
    X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                           \
    X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                               \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                 \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                           \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                 \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                           \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                     \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                           \
    X(PFNGLBUFFERDATAPROC, BufferData)                                           \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                         \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                 \
    X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, DisableVertexAttribArray)               \
    X(PFNGLDRAWELEMENTSPROC, DrawElements)                                       \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                         \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                   \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                         \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                     \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                           \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                     \
    X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)

namespace celray::raster {

struct GlFunctions {
#define CELRAY_GL_DECLARE(type, name) type name = nullptr;
    CELRAY_GL_FUNCTIONS(CELRAY_GL_DECLARE)
#undef CELRAY_GL_DECLARE

    // Needs a current context. Throws Error("opengl: <function> is not provided by the driver").
    void load();

    // Throws Error("opengl: <call>: GL_INVALID_OPERATION (0x0502)") when glGetError reports an
    // error, after draining any further queued ones.
    void check(const char* call) const;
};

const char* glErrorName(GLenum code);

}  // namespace celray::raster
