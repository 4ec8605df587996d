// OpenGL 1.x and OSMesa, loaded when the first picture is drawn (dlopen of Mesa's libOSMesa)
// instead of linked: linking it loads Mesa's LLVM back end into every ipvf process, and the
// dynamic loader's relocations of libLLVM alone add 43 MB to the resident memory of a run
// that draws nothing (measured: an ipvf run that fails on a missing mesh peaked at 62 MB;
// benchmarks/README.md, "Peak memory"). Only the functions the renderer calls are resolved.
#ifndef IPVF_RENDER_GL_API_H_
#define IPVF_RENDER_GL_API_H_

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <string>

namespace ipvf {

struct GlApi {
  // OSMesa
  OSMesaContext (*CreateContextAttribs)(const int* attribs, OSMesaContext sharelist);
  GLboolean (*MakeCurrent)(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                           GLsizei height);
  void (*DestroyContext)(OSMesaContext ctx);
  // OpenGL 1.x
  void (*BindTexture)(GLenum, GLuint);
  void (*Clear)(GLbitfield);
  void (*ClearColor)(GLclampf, GLclampf, GLclampf, GLclampf);
  void (*Color3f)(GLfloat, GLfloat, GLfloat);
  void (*ColorMaterial)(GLenum, GLenum);
  void (*Disable)(GLenum);
  void (*DisableClientState)(GLenum);
  void (*DrawArrays)(GLenum, GLint, GLsizei);
  void (*Enable)(GLenum);
  void (*EnableClientState)(GLenum);
  void (*Finish)();
  void (*GenTextures)(GLsizei, GLuint*);
  void (*LightModelfv)(GLenum, const GLfloat*);
  void (*LightModeli)(GLenum, GLint);
  void (*Lightfv)(GLenum, GLenum, const GLfloat*);
  void (*LineWidth)(GLfloat);
  void (*LoadIdentity)();
  void (*LoadMatrixd)(const GLdouble*);
  void (*MatrixMode)(GLenum);
  void (*NormalPointer)(GLenum, GLsizei, const GLvoid*);
  void (*Ortho)(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble);
  void (*PolygonOffset)(GLfloat, GLfloat);
  void (*ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, GLvoid*);
  void (*TexCoordPointer)(GLint, GLenum, GLsizei, const GLvoid*);
  void (*TexEnvi)(GLenum, GLenum, GLint);
  void (*TexImage2D)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const GLvoid*);
  void (*TexParameteri)(GLenum, GLenum, GLint);
  void (*VertexPointer)(GLint, GLenum, GLsizei, const GLvoid*);
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei);
};

// The API from libOSMesa, loaded once (later calls return the same table). Null with a message
// naming the library and the missing symbol if it cannot be loaded.
const GlApi* LoadGl(std::string* error);

}  // namespace ipvf

#endif  // IPVF_RENDER_GL_API_H_
