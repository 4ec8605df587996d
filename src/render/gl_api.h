// OpenGL 1.x and OSMesa, loaded when the first picture is drawn (dlopen of Mesa's libOSMesa)
// instead of linked: linking it loads Mesa's LLVM back end into every ipvf process, and the
// dynamic loader's relocations of libLLVM alone grow the resident memory of a run that draws
// nothing several times over (benchmarks/README.md, "Peak memory: where each KB per face
// goes"). Only the functions the renderer calls are resolved.
#ifndef IPVF_RENDER_GL_API_H_
#define IPVF_RENDER_GL_API_H_

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <string>

namespace ipvf {

// The functions the renderer calls, each listed once: its name without the "gl" or "OSMesa"
// prefix. The pointer types come from Mesa's own prototypes (decltype, no link).
// clang-format off
#define IPVF_OSMESA_FUNCTIONS(X) X(CreateContextAttribs) X(MakeCurrent) X(DestroyContext)
#define IPVF_GL_FUNCTIONS(X)                                                                \
  X(BindTexture) X(Clear) X(ClearColor) X(Color3f) X(ColorMaterial) X(Disable)              \
  X(DisableClientState) X(DrawArrays) X(Enable) X(EnableClientState) X(Finish)              \
  X(GenTextures) X(LightModelfv) X(LightModeli) X(Lightfv) X(LineWidth) X(LoadIdentity)     \
  X(LoadMatrixd) X(MatrixMode) X(NormalPointer) X(Ortho) X(PolygonOffset) X(ReadPixels)     \
  X(TexCoordPointer) X(TexEnvi) X(TexImage2D) X(TexParameteri) X(VertexPointer) X(Viewport)
// clang-format on

struct GlApi {
#define IPVF_OSMESA_MEMBER(name) decltype(&::OSMesa##name) name = nullptr;
#define IPVF_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
  IPVF_OSMESA_FUNCTIONS(IPVF_OSMESA_MEMBER)
  IPVF_GL_FUNCTIONS(IPVF_GL_MEMBER)
#undef IPVF_OSMESA_MEMBER
#undef IPVF_GL_MEMBER
};

// The API from libOSMesa, loaded once (later calls return the same table). Null with a message
// naming the library and the missing symbol if it cannot be loaded.
const GlApi* LoadGl(std::string* error);

}  // namespace ipvf

#endif  // IPVF_RENDER_GL_API_H_
