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
#define IPVF_RESOLVE_OSMESA(name) &&Resolve(library, "OSMesa" #name, &gl->name, error)
#define IPVF_RESOLVE_GL(name) &&Resolve(library, "gl" #name, &gl->name, error)
  return true IPVF_OSMESA_FUNCTIONS(IPVF_RESOLVE_OSMESA) IPVF_GL_FUNCTIONS(IPVF_RESOLVE_GL);
#undef IPVF_RESOLVE_OSMESA
#undef IPVF_RESOLVE_GL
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
