"""How the plant's functions are compiled (numba), in one place.

Every compiled function is cached on disk (``cache=True``). numba builds, for each function,
a wrapper that Python can call and another that C can call; the plant's functions that only
compiled code calls do without both (less to compile and cache on the first run):

* :data:`jit_internal` -- called from compiled code only;
* :data:`jit_entry` -- also called from Python (the integrators' entry points, the energy
  audit, the laws the tests and the run composition evaluate directly);
* :data:`jit_inline` -- inlined into its caller at numba IR level (the component blocks of
  :func:`sim.plant.evaluate`, small helpers whose constant arguments should fold); never
  compiled on its own, so its argument types never reach a cache index;
* :data:`jit_vectorised` -- as :data:`jit_internal`, for the loops over the wave components
  whose sums LLVM may reassociate (vectorise) and contract to fused multiply-adds (rounding at
  the 1e-16 relative level).
"""

from __future__ import annotations

from numba import njit

jit_internal = njit(cache=True, no_cfunc_wrapper=True, no_cpython_wrapper=True)
jit_entry = njit(cache=True, no_cfunc_wrapper=True)
jit_inline = njit(cache=True, inline="always", no_cfunc_wrapper=True)
jit_vectorised = njit(cache=True, fastmath={"reassoc", "contract"}, no_cfunc_wrapper=True,
                      no_cpython_wrapper=True)
