// The glXGetProcAddress interposer (osmesa_glx_shim.cc, a shared library of its own).
#pragma once

extern "C" {

/// Asking any glXGetProcAddress for this name returns graspsim_osmesa_shim_anchor itself if, and
/// only if, the shim is the one the process's symbol lookup finds first (as Coin's dlsym does).
#define GRASPSIM_OSMESA_SHIM_PROBE "graspsimOsmesaShimProbe"

/// Referenced from render_offscreen so the linker keeps the shim despite --as-needed. Returns 1.
int graspsim_osmesa_shim_anchor();
}
