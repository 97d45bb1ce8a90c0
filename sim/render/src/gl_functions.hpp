// The OpenGL 3.3 core functions the renderer calls, as a table of pointers loaded through the
// backend's GetProcAddress (eglGetProcAddress or OSMesaGetProcAddress): nothing links libGL or
// libOpenGL, so OSMesa and EGL can live in one process (docs/platform-notes.md, "Offscreen rendering").
#pragma once

#include <GL/glcorearb.h>

#include <functional>
#include <string>

namespace agarre::sim::detail {

// X(Name, NAME): the function glName, of type PFNGLNAMEPROC (GL/glcorearb.h).
#define AGARRE_GL_FUNCTIONS(X)                                              \
  X(GetString, GETSTRING)                                                   \
  X(GetIntegerv, GETINTEGERV)                                               \
  X(GetError, GETERROR)                                                     \
  X(Viewport, VIEWPORT)                                                     \
  X(Enable, ENABLE)                                                         \
  X(Disable, DISABLE)                                                       \
  X(FrontFace, FRONTFACE)                                                   \
  X(DepthFunc, DEPTHFUNC)                                                   \
  X(ClearBufferfv, CLEARBUFFERFV)                                           \
  X(ClearBufferuiv, CLEARBUFFERUIV)                                         \
  X(DrawBuffers, DRAWBUFFERS)                                               \
  X(ReadBuffer, READBUFFER)                                                 \
  X(ReadPixels, READPIXELS)                                                 \
  X(PixelStorei, PIXELSTOREI)                                               \
  X(Finish, FINISH)                                                         \
  X(DrawElements, DRAWELEMENTS)                                             \
  X(GenFramebuffers, GENFRAMEBUFFERS)                                       \
  X(DeleteFramebuffers, DELETEFRAMEBUFFERS)                                 \
  X(BindFramebuffer, BINDFRAMEBUFFER)                                       \
  X(FramebufferRenderbuffer, FRAMEBUFFERRENDERBUFFER)                       \
  X(CheckFramebufferStatus, CHECKFRAMEBUFFERSTATUS)                         \
  X(BlitFramebuffer, BLITFRAMEBUFFER)                                       \
  X(GenRenderbuffers, GENRENDERBUFFERS)                                     \
  X(DeleteRenderbuffers, DELETERENDERBUFFERS)                               \
  X(BindRenderbuffer, BINDRENDERBUFFER)                                     \
  X(RenderbufferStorage, RENDERBUFFERSTORAGE)                               \
  X(RenderbufferStorageMultisample, RENDERBUFFERSTORAGEMULTISAMPLE)         \
  X(GenVertexArrays, GENVERTEXARRAYS)                                       \
  X(DeleteVertexArrays, DELETEVERTEXARRAYS)                                 \
  X(BindVertexArray, BINDVERTEXARRAY)                                       \
  X(GenBuffers, GENBUFFERS)                                                 \
  X(DeleteBuffers, DELETEBUFFERS)                                           \
  X(BindBuffer, BINDBUFFER)                                                 \
  X(BufferData, BUFFERDATA)                                                 \
  X(VertexAttribPointer, VERTEXATTRIBPOINTER)                               \
  X(EnableVertexAttribArray, ENABLEVERTEXATTRIBARRAY)                       \
  X(CreateShader, CREATESHADER)                                             \
  X(ShaderSource, SHADERSOURCE)                                             \
  X(CompileShader, COMPILESHADER)                                           \
  X(GetShaderiv, GETSHADERIV)                                               \
  X(GetShaderInfoLog, GETSHADERINFOLOG)                                     \
  X(DeleteShader, DELETESHADER)                                             \
  X(CreateProgram, CREATEPROGRAM)                                           \
  X(AttachShader, ATTACHSHADER)                                             \
  X(LinkProgram, LINKPROGRAM)                                               \
  X(GetProgramiv, GETPROGRAMIV)                                             \
  X(GetProgramInfoLog, GETPROGRAMINFOLOG)                                   \
  X(DeleteProgram, DELETEPROGRAM)                                           \
  X(UseProgram, USEPROGRAM)                                                 \
  X(GetUniformLocation, GETUNIFORMLOCATION)                                 \
  X(UniformMatrix4fv, UNIFORMMATRIX4FV)                                     \
  X(UniformMatrix3fv, UNIFORMMATRIX3FV)                                     \
  X(Uniform2fv, UNIFORM2FV)                                                 \
  X(Uniform3fv, UNIFORM3FV)                                                 \
  X(Uniform1f, UNIFORM1F)                                                   \
  X(Uniform1i, UNIFORM1I)                                                   \
  X(Uniform1ui, UNIFORM1UI)                                                 \
  X(GenTextures, GENTEXTURES)                                               \
  X(DeleteTextures, DELETETEXTURES)                                         \
  X(BindTexture, BINDTEXTURE)                                               \
  X(ActiveTexture, ACTIVETEXTURE)                                           \
  X(TexImage2D, TEXIMAGE2D)                                                 \
  X(TexParameteri, TEXPARAMETERI)

struct GlFunctions {
#define AGARRE_GL_MEMBER(name, upper) PFNGL##upper##PROC name = nullptr;
  AGARRE_GL_FUNCTIONS(AGARRE_GL_MEMBER)
#undef AGARRE_GL_MEMBER
};

using ProcAddressLoader = std::function<void*(const char* name)>;

// Fills every entry; on failure returns the sentence naming the missing functions (empty on success).
std::string load_gl_functions(const ProcAddressLoader& loader, GlFunctions& gl);

}  // namespace agarre::sim::detail
