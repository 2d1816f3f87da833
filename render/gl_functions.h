#pragma once
// The OpenGL 4.5 core functions Dovetail calls, loaded through the current
// context's getProcAddress. They live in namespace gl (gl::DrawArrays) so that
// they never collide with the symbols that libOSMesa or libGL export.
#include <GL/glcorearb.h>

#define DOVETAIL_GL_FUNCTIONS(X)                                            \
    X(PFNGLGETSTRINGPROC, GetString)                                        \
    X(PFNGLGETERRORPROC, GetError)                                          \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                    \
    X(PFNGLENABLEPROC, Enable)                                              \
    X(PFNGLDISABLEPROC, Disable)                                            \
    X(PFNGLVIEWPORTPROC, Viewport)                                          \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                      \
    X(PFNGLCLEARDEPTHPROC, ClearDepth)                                      \
    X(PFNGLCLEARPROC, Clear)                                                \
    X(PFNGLBLENDFUNCPROC, BlendFunc)                                        \
    X(PFNGLDEPTHFUNCPROC, DepthFunc)                                        \
    X(PFNGLCLIPCONTROLPROC, ClipControl)                                    \
    X(PFNGLDEPTHMASKPROC, DepthMask)                                        \
    X(PFNGLCOLORMASKPROC, ColorMask)                                        \
    X(PFNGLFINISHPROC, Finish)                                              \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                      \
    X(PFNGLREADBUFFERPROC, ReadBuffer)                                      \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                    \
    X(PFNGLCREATESHADERPROC, CreateShader)                                  \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                  \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                    \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                          \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                  \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                  \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                    \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                  \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                        \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                      \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                      \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                        \
    X(PFNGLUNIFORM1FPROC, Uniform1f)                                        \
    X(PFNGLUNIFORM2FPROC, Uniform2f)                                        \
    X(PFNGLUNIFORM3FPROC, Uniform3f)                                        \
    X(PFNGLUNIFORM4FPROC, Uniform4f)                                        \
    X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                          \
    X(PFNGLUNIFORM2FVPROC, Uniform2fv)                                      \
    X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                      \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                      \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                      \
    X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                              \
    X(PFNGLBUFFERDATAPROC, BufferData)                                      \
    X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                \
    X(PFNGLCOPYBUFFERSUBDATAPROC, CopyBufferSubData)                        \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                            \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                      \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                            \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                    \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)            \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                    \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                              \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                    \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                \
    X(PFNGLTEXIMAGE1DPROC, TexImage1D)                                      \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                      \
    X(PFNGLTEXIMAGE3DPROC, TexImage3D)                                      \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                            \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                      \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                            \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)            \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)              \
    X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                            \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                          \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                    \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                          \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
    X(PFNGLGETMULTISAMPLEFVPROC, GetMultisamplefv)                          \
    X(PFNGLBINDIMAGETEXTUREPROC, BindImageTexture)                          \
    X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)                                \
    X(PFNGLCLEARTEXIMAGEPROC, ClearTexImage)                                \
    X(PFNGLGETBUFFERSUBDATAPROC, GetBufferSubData)                          \
    X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                        \
    X(PFNGLGETSTRINGIPROC, GetStringi)                                      \
    X(PFNGLGETBOOLEANVPROC, GetBooleanv)                                    \
    X(PFNGLSTENCILFUNCPROC, StencilFunc)                                    \
    X(PFNGLSTENCILOPPROC, StencilOp)                                        \
    X(PFNGLSTENCILMASKPROC, StencilMask)                                    \
    X(PFNGLCLEARSTENCILPROC, ClearStencil)                                  \
    X(PFNGLTEXTUREBARRIERPROC, TextureBarrier)                              \
    X(PFNGLTEXIMAGE2DMULTISAMPLEPROC, TexImage2DMultisample)                \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                  \
    X(PFNGLGENQUERIESPROC, GenQueries)                                      \
    X(PFNGLDELETEQUERIESPROC, DeleteQueries)                                \
    X(PFNGLBEGINQUERYPROC, BeginQuery)                                      \
    X(PFNGLENDQUERYPROC, EndQuery)                                          \
    X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)                    \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)

namespace dovetail::gl {

#define DOVETAIL_DECLARE_GL(type, name) extern type name;
DOVETAIL_GL_FUNCTIONS(DOVETAIL_DECLARE_GL)
#undef DOVETAIL_DECLARE_GL

using ProcAddressFunction = void* (*)(const char* name);

// Loads every function above; returns the name of the first one missing, or "".
const char* loadFunctions(ProcAddressFunction getProcAddress);

}  // namespace dovetail::gl
