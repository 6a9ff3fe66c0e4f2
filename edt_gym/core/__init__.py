"""Compiled kernels: flat functions over plain arrays and floats, no objects, no units.

Threading: the batch kernels use numba's default threading layer (OpenMP here), the
fastest on an idle machine (64 systems: 144k system-steps/s against 125k with
workqueue). OpenMP's threads busy-wait at every parallel region's barrier, so on a
two-core machine with other work running a batch step can be ten times slower; set
NUMBA_THREADING_LAYER=workqueue there (it kept 55k env-steps/s under a load of 2).
"""
