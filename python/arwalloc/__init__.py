"""arwalloc: gyro angle random walk (ARW) -> INS navigation errors, and the
least-cost per-axis gyro ARW specification.

A thin ctypes layer over the C library libarwalloc.so (no compiled
extension; numpy arrays in and out).  The numbers are the library's, so
they are the same doubles the ``arwalloc`` command prints with
``--format json``.

    >>> import arwalloc
    >>> p = arwalloc.predict(latitude_deg=60, duration_h=72, step_min=30,
    ...                      arw_deg_per_sqrt_h=[0.002, 0.002, 0.004])
    >>> p.times_h[-1], p["position_horizontal_m"][-1]        # h, m
    >>> a = arwalloc.allocate("mission_profiles/paper.json")
    >>> a.arw_deg_per_sqrt_h, a.cost, a.optimality["guarantee"]
    >>> v = arwalloc.validate(duration_h=1, step_min=30, runs=50, seed=7)
    >>> v.monte_carlo["sigma"]["heading_deg"], v.model["sigma"]["heading_deg"]

Functions:

- :func:`predict`  -- 1-sigma position (m), velocity (m/s), heading and
  tilt (deg) errors over time, with each gyro's share and sensitivities
  (arw_predictor);
- :func:`allocate` -- per-axis ARW (deg/sqrt(h)) at least cost, with the
  optimality certificate and per-requirement results (arw_allocator);
- :func:`validate` -- Monte Carlo on a strapdown mechanisation against the
  fast model (arw_montecarlo);
- :func:`load_library` -- find and load libarwalloc.so.

Units: the arguments and results say theirs in their names, as the CLI's
JSON does (deg, h, min, deg/sqrt(h), m, m/s); 1 deg/sqrt(h) =
2.908882e-4 rad/sqrt(s) = 60 deg/h/sqrt(Hz).

Errors the library reports raise :class:`ArwallocError` whose text is the
library's one-line message (the same line the CLI prints after its
"arwalloc COMMAND: " prefix when given the same input).

The library is found (see :func:`load_library`) from an explicit path, the
ARWALLOC_LIBRARY environment variable, next to this package / in the same
install, or the dynamic linker's path.
"""

from ._lib import (ArwallocError, LayoutError, Library, LibraryNotFoundError,  # noqa: F401
                   DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S, DEG_PER_SQRT_H_TO_DEG_PER_H_PER_SQRT_HZ)
from ._lib import load as _load

__version__ = "0.1.0"

try:
    import numpy as _np  # noqa: F401
except ImportError as _e:  # pragma: no cover
    raise ImportError("arwalloc needs numpy (Debian: apt-get install python3-numpy)") from _e

from ._predict import QUANTITIES, Prediction, predict  # noqa: E402,F401
from ._allocate import Allocation, AllocationWarning, allocate  # noqa: E402,F401
from ._validate import Validation, validate  # noqa: E402,F401


def load_library(path=None):
    """Load libarwalloc.so and return its :class:`Library` (each path is
    loaded once).  With a path (a file), that library becomes the default
    of every later call.  Without one, the default: the last path given
    here, else the first found of

    1. the ARWALLOC_LIBRARY environment variable (a file path);
    2. libarwalloc.so.0 / libarwalloc.so next to this package, then the
       library installed with it by ``cmake --install`` (its place relative
       to the package is recorded at install time);
    3. ctypes.util.find_library("arwalloc").

    Every function also takes ``library=`` (a path or a Library) to use
    another one for that call only.  Raises LibraryNotFoundError saying
    where it looked.
    """
    return _load(path, make_default=path is not None)


def version(library=None):
    """arw_version() of the library ("MAJOR.MINOR.PATCH")."""
    return _load(library).version


__all__ = ["predict", "allocate", "validate", "load_library", "version", "Prediction",
           "Allocation", "Validation", "ArwallocError", "LibraryNotFoundError", "LayoutError",
           "AllocationWarning", "Library", "QUANTITIES", "DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S",
           "DEG_PER_SQRT_H_TO_DEG_PER_H_PER_SQRT_HZ"]
