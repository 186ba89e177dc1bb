// Coin 4 finds every GL > 1.1 function (VBOs, shaders, FBOs) through dlsym(process,
// "glXGetProcAddress"). GLVND's libGLX answers with dispatch stubs that do nothing unless a GLX
// context is current, so with an OSMesa context indexed face sets silently vanish
// (stack-notes §4a). These definitions come first in the lookup and answer with OSMesa's
// functions; glX* names still go to the real libGLX.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstring>

#include "render_offscreen/internal_osmesa_shim.h"

namespace {

using Function = void (*)();
using GetProcAddress = Function (*)(const unsigned char*);

Function RealGetProcAddress(const unsigned char* name, bool arb) {
  static const auto real = reinterpret_cast<GetProcAddress>(dlsym(RTLD_NEXT, "glXGetProcAddress"));
  static const auto real_arb =
      reinterpret_cast<GetProcAddress>(dlsym(RTLD_NEXT, "glXGetProcAddressARB"));
  const GetProcAddress lookup = arb ? real_arb : real;
  return lookup ? lookup(name) : nullptr;
}

Function Lookup(const unsigned char* name, bool arb) {
  const char* text = reinterpret_cast<const char*>(name);
  if (std::strcmp(text, GRASPSIM_OSMESA_SHIM_PROBE) == 0) {
    return reinterpret_cast<Function>(&graspsim_osmesa_shim_anchor);
  }
  if (std::strncmp(text, "glX", 3) != 0) {
    if (Function f = reinterpret_cast<Function>(OSMesaGetProcAddress(text))) return f;
  }
  return RealGetProcAddress(name, arb);
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int graspsim_osmesa_shim_anchor() { return 1; }

__attribute__((visibility("default"))) Function glXGetProcAddress(const unsigned char* name) {
  return Lookup(name, false);
}

__attribute__((visibility("default"))) Function glXGetProcAddressARB(const unsigned char* name) {
  return Lookup(name, true);
}
}
