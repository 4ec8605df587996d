#include "render/gl_api.h"

#include <dlfcn.h>

#include <mutex>

#ifndef IPVF_OSMESA_LIBRARY
#define IPVF_OSMESA_LIBRARY "libOSMesa.so.8"
#endif

namespace ipvf {
namespace {

template <typename F>
bool Resolve(void* library, const char* name, F* out, std::string* error) {
  *out = reinterpret_cast<F>(dlsym(library, name));
  if (*out == nullptr) *error = std::string(IPVF_OSMESA_LIBRARY) + ": no symbol " + name;
  return *out != nullptr;
}

bool Load(GlApi* gl, std::string* error) {
  void* library = dlopen(IPVF_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = dlerror();
    *error = std::string("render: cannot load OSMesa (") + (why ? why : IPVF_OSMESA_LIBRARY) + ")";
    return false;
  }
  // Kept loaded for the process' lifetime (contexts may be destroyed at exit).
  return Resolve(library, "OSMesaCreateContextAttribs", &gl->CreateContextAttribs, error) &&
         Resolve(library, "OSMesaMakeCurrent", &gl->MakeCurrent, error) &&
         Resolve(library, "OSMesaDestroyContext", &gl->DestroyContext, error) &&
         Resolve(library, "glBindTexture", &gl->BindTexture, error) &&
         Resolve(library, "glClear", &gl->Clear, error) &&
         Resolve(library, "glClearColor", &gl->ClearColor, error) &&
         Resolve(library, "glColor3f", &gl->Color3f, error) &&
         Resolve(library, "glColorMaterial", &gl->ColorMaterial, error) &&
         Resolve(library, "glDisable", &gl->Disable, error) &&
         Resolve(library, "glDisableClientState", &gl->DisableClientState, error) &&
         Resolve(library, "glDrawArrays", &gl->DrawArrays, error) &&
         Resolve(library, "glEnable", &gl->Enable, error) &&
         Resolve(library, "glEnableClientState", &gl->EnableClientState, error) &&
         Resolve(library, "glFinish", &gl->Finish, error) &&
         Resolve(library, "glGenTextures", &gl->GenTextures, error) &&
         Resolve(library, "glLightModelfv", &gl->LightModelfv, error) &&
         Resolve(library, "glLightModeli", &gl->LightModeli, error) &&
         Resolve(library, "glLightfv", &gl->Lightfv, error) &&
         Resolve(library, "glLineWidth", &gl->LineWidth, error) &&
         Resolve(library, "glLoadIdentity", &gl->LoadIdentity, error) &&
         Resolve(library, "glLoadMatrixd", &gl->LoadMatrixd, error) &&
         Resolve(library, "glMatrixMode", &gl->MatrixMode, error) &&
         Resolve(library, "glNormalPointer", &gl->NormalPointer, error) &&
         Resolve(library, "glOrtho", &gl->Ortho, error) &&
         Resolve(library, "glPolygonOffset", &gl->PolygonOffset, error) &&
         Resolve(library, "glReadPixels", &gl->ReadPixels, error) &&
         Resolve(library, "glTexCoordPointer", &gl->TexCoordPointer, error) &&
         Resolve(library, "glTexEnvi", &gl->TexEnvi, error) &&
         Resolve(library, "glTexImage2D", &gl->TexImage2D, error) &&
         Resolve(library, "glTexParameteri", &gl->TexParameteri, error) &&
         Resolve(library, "glVertexPointer", &gl->VertexPointer, error) &&
         Resolve(library, "glViewport", &gl->Viewport, error);
}

}  // namespace

const GlApi* LoadGl(std::string* error) {
  static GlApi gl;
  static bool ok = false;
  static std::string load_error;
  static std::once_flag once;
  std::call_once(once, [] { ok = Load(&gl, &load_error); });
  if (!ok) *error = load_error;
  return ok ? &gl : nullptr;
}

}  // namespace ipvf
