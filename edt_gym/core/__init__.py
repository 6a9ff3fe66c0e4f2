"""Compiled kernels: flat functions over plain arrays and floats, no objects, no units.

Threading: numba's OpenMP layer busy-waits at every parallel region's barrier, and on a
two-core machine with anything else running it made a batch step ten times slower; the
workqueue layer does not. It is the default here unless NUMBA_THREADING_LAYER is set.
"""

import os

if "NUMBA_THREADING_LAYER" not in os.environ:
    import numba

    numba.config.THREADING_LAYER = "workqueue"
