"""ctypes bindings of libarwalloc.so: finding and loading the library, the
prototypes of the functions this package calls, and exact mirrors of the
public structs the caller allocates (include/arwalloc/*.h, version 0.1).

Nothing here is public API: use the functions of the arwalloc package.
"""

import ctypes
import ctypes.util
import math
import os
import threading

__all__ = []  # private module

#: The header version these mirrors follow (ARWALLOC_VERSION_STRING).
HEADER_VERSION = "0.1.0"

# ---- unit constants, as common.h defines them (the same doubles) ----
ARW_PI = math.pi                                # ARW_PI, rounded to a double
DEG_TO_RAD = ARW_PI / 180.0                     # ARW_DEG_TO_RAD
DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S = DEG_TO_RAD / 60.0  # 2.908882e-4
DEG_PER_SQRT_H_TO_DEG_PER_H_PER_SQRT_HZ = 60.0
HOUR_S = 3600.0
MAX_LATITUDE_DEG = 89.0
PAPER_LATITUDE_DEG = 39.9121                    # ARW_PAPER_LATITUDE_DEG
PAPER_ARW_DEG_PER_SQRT_H = 0.003                # ARW_PAPER_ARW_DEG_PER_SQRT_H
PROFILE_MAX_BYTES = 16 * 1024 * 1024            # ARW_PROFILE_MAX_BYTES
ERR_SIZE = 512  # the message buffer the CLI gives the parsers (same truncation)

OUTPUT_COUNT = 7        # ARW_OUTPUT_COUNT
MOMENT_COUNT = 9        # ARW_MOMENT_COUNT
QUANTITY_COUNT = 9      # ARW_QUANTITY_COUNT
ALLOC_MAX_ALTERNATIVES = 3

MODEL_KINDS = {"closed": 0, "exact": 1, "paper": 2}


class ArwallocError(Exception):
    """An error reported by libarwalloc.

    ``str(e)`` is the library's one-line message (the handle's errmsg or the
    parser's message, else arw_status_to_string()); ``e.status`` is the
    arw_status code (an int, or None when the error did not come with one)
    and ``e.status_name`` its arw_status_to_string() text.
    """

    def __init__(self, message, status=None, status_name=None):
        super().__init__(message)
        self.message = message
        self.status = status
        self.status_name = status_name


class LibraryNotFoundError(ArwallocError, OSError):
    """libarwalloc.so could not be found or loaded (the message lists where
    it was looked for)."""


class LayoutError(ArwallocError):
    """A ctypes mirror of a public struct does not match the library."""


# ---- struct mirrors ----
# Each is the exact field list of its header; the sizes below are those of
# the LP64 ABI (x86-64, aarch64 Linux), worked out from the headers, and are
# asserted at import on LP64.  tests/test_python.py also compiles the
# headers and compares every size and offset.

c_double, c_int, c_size_t, c_char = ctypes.c_double, ctypes.c_int, ctypes.c_size_t, ctypes.c_char


class Earth(ctypes.Structure):
    """arw_earth (model.h): 3 doubles = 24 bytes."""
    _fields_ = [("radius_m", c_double), ("gravity_mps2", c_double),
                ("rate_rad_per_s", c_double)]


class Errors(ctypes.Structure):
    """arw_errors (predict.h): 10 + 4 + 4 + 21 doubles = 312 bytes."""
    _fields_ = [("time_s", c_double),
                ("position_east_m", c_double), ("position_north_m", c_double),
                ("position_horizontal_m", c_double),
                ("velocity_east_mps", c_double), ("velocity_north_mps", c_double),
                ("velocity_horizontal_mps", c_double),
                ("heading_rad", c_double), ("tilt_east_rad", c_double),
                ("tilt_north_rad", c_double),
                ("position_cov_m2", (c_double * 2) * 2),
                ("velocity_cov_m2ps2", (c_double * 2) * 2),
                ("share", (c_double * 3) * OUTPUT_COUNT)]


class AllocRequirement(ctypes.Structure):
    """arw_alloc_requirement (allocate.h): 2 size_t, 4 doubles, int (+4
    padding), 4 doubles = 88 bytes."""
    _fields_ = [("mission", c_size_t), ("requirement", c_size_t),
                ("predicted_si", c_double), ("exact_si", c_double), ("limit_si", c_double),
                ("margin_percent", c_double), ("binding", c_int),
                ("worst_time_s", c_double), ("best_si", c_double), ("multiplier", c_double),
                ("cost_per_percent", c_double)]


class AllocOptimality(ctypes.Structure):
    """arw_alloc_optimality (allocate.h): int, enum, 3 doubles, char[96] =
    128 bytes."""
    _fields_ = [("certified", c_int), ("guarantee", c_int),
                ("kkt_residual", c_double), ("duality_gap", c_double),
                ("max_violation", c_double), ("method", c_char * 96)]


class McPoint(ctypes.Structure):
    """arw_montecarlo_estimate (validate.h): 1 + 4 x 9 doubles = 296 bytes."""
    _fields_ = [("time_s", c_double), ("sigma", c_double * QUANTITY_COUNT),
                ("lower", c_double * QUANTITY_COUNT),
                ("upper", c_double * QUANTITY_COUNT),
                ("dof", c_double * QUANTITY_COUNT)]


class Statistic(ctypes.Structure):
    """arw_statistic (requirements.h): enum (+4), double, char[24] = 40 bytes."""
    _fields_ = [("kind", c_int), ("value", c_double), ("name", c_char * 24)]


class Requirement(ctypes.Structure):
    """arw_requirement (requirements.h), read through arw_requirements_get():
    char[64], enum (+4), arw_statistic, 2 doubles, char[8], int (+4),
    size_t, pointer, 2 doubles = 176 bytes."""
    _fields_ = [("id", c_char * 64), ("quantity", c_int), ("statistic", Statistic),
                ("limit_si", c_double), ("limit_value", c_double),
                ("limit_unit", c_char * 8), ("window", c_int),
                ("time_count", c_size_t), ("times_s", ctypes.POINTER(c_double)),
                ("window_s", c_double * 2)]


class Grade(ctypes.Structure):
    """arw_grade (requirements.h): char[64], 2 doubles = 80 bytes."""
    _fields_ = [("name", c_char * 64), ("arw_rad_per_sqrt_s", c_double), ("cost", c_double)]


class AxisCost(ctypes.Structure):
    """arw_axis_cost (requirements.h), read through arw_cost_axis(): enum
    (+4), 3 doubles, size_t, pointer, 2 doubles = 64 bytes."""
    _fields_ = [("kind", c_int), ("reference_arw_rad_per_sqrt_s", c_double),
                ("reference_cost", c_double), ("exponent", c_double),
                ("grade_count", c_size_t), ("grades", ctypes.POINTER(Grade)),
                ("bounds_rad_per_sqrt_s", c_double * 2)]


#: name in the headers -> (mirror, size on LP64)
STRUCTS = {
    "arw_earth": (Earth, 24),
    "arw_errors": (Errors, 312),
    "arw_alloc_requirement": (AllocRequirement, 88),
    "arw_alloc_optimality": (AllocOptimality, 128),
    "arw_montecarlo_estimate": (McPoint, 296),
    "arw_statistic": (Statistic, 40),
    "arw_requirement": (Requirement, 176),
    "arw_grade": (Grade, 80),
    "arw_axis_cost": (AxisCost, 64),
}

_LP64 = ctypes.sizeof(ctypes.c_void_p) == 8 and ctypes.sizeof(ctypes.c_long) == 8 \
    and ctypes.sizeof(ctypes.c_int) == 4
if _LP64:
    for _name, (_t, _size) in STRUCTS.items():
        if ctypes.sizeof(_t) != _size:  # pragma: no cover - a typo in a mirror
            raise LayoutError("ctypes mirror of %s is %d bytes, the header's is %d"
                              % (_name, ctypes.sizeof(_t), _size))


def layout():
    """{header struct name: (size, {field: offset})} of the ctypes mirrors
    (for the test that compares them with the C compiler's)."""
    out = {}
    for name, (t, _) in STRUCTS.items():
        out[name] = (ctypes.sizeof(t), {f[0]: getattr(t, f[0]).offset for f in t._fields_})
    return out


PROGRESS_FN = ctypes.CFUNCTYPE(c_int, ctypes.c_void_p, c_double)

_P = ctypes.c_void_p              # every opaque handle
_DP = ctypes.POINTER(c_double)
_S = c_int                        # arw_status
_STR = ctypes.c_char_p

# name: (restype, argtypes)
_PROTOTYPES = {
    "arw_status_to_string": (_STR, [_S]),
    "arw_version": (_STR, []),
    "arw_earth_default": (Earth, []),
    "arw_output_key": (_STR, [c_int]),
    "arw_errors_sigma": (c_double, [ctypes.POINTER(Errors), c_int]),
    "arw_history_constant": (_S, [c_double, c_double, c_double, c_double,
                                  ctypes.POINTER(_P)]),
    "arw_history_destroy": (None, [_P]),
    "arw_history_duration_s": (c_double, [_P]),
    "arw_history_is_constant": (c_int, [_P, _DP]),
    # predictor
    "arw_predictor_create": (_P, []),
    "arw_predictor_destroy": (None, [_P]),
    "arw_predictor_set_earth": (_S, [_P, ctypes.POINTER(Earth)]),
    "arw_predictor_set_latitude": (_S, [_P, c_double]),
    "arw_predictor_set_model": (_S, [_P, c_int]),
    "arw_predictor_set_attitude": (_S, [_P, c_double, c_double, c_double]),
    "arw_predictor_set_attitude_history": (_S, [_P, _P]),
    "arw_predictor_set_navigation_axes": (_S, [_P]),
    "arw_predictor_set_times": (_S, [_P, _DP, c_size_t]),
    "arw_predictor_run": (_S, [_P]),
    "arw_predictor_time_count": (c_size_t, [_P]),
    "arw_predictor_sensitivity": (_S, [_P, c_size_t, _DP]),
    "arw_predictor_errors": (_S, [_P, c_size_t, _DP, ctypes.c_void_p]),
    "arw_predictor_errmsg": (_STR, [_P]),
    # missions
    "arw_mission_load": (_S, [_STR, ctypes.POINTER(_P), ctypes.c_char_p, c_size_t]),
    "arw_mission_parse": (_S, [ctypes.c_char_p, c_size_t, _STR, _STR, ctypes.POINTER(_P),
                               ctypes.c_char_p, c_size_t]),
    "arw_mission_destroy": (None, [_P]),
    "arw_mission_name": (_STR, [_P]),
    "arw_mission_description": (_STR, [_P]),
    "arw_mission_latitude_rad": (c_double, [_P]),
    "arw_mission_duration_s": (c_double, [_P]),
    "arw_mission_earth": (Earth, [_P]),
    "arw_mission_history": (_P, [_P]),
    "arw_mission_gyros": (c_int, [_P, _DP]),
    "arw_mission_requirements_json": (_STR, [_P]),
    "arw_mission_cost_json": (_STR, [_P]),
    # requirements and cost
    "arw_requirements_parse": (_S, [ctypes.c_char_p, c_size_t, _STR, c_double,
                                    ctypes.POINTER(_P), ctypes.c_char_p, c_size_t]),
    "arw_requirements_check_duration": (_S, [_P, c_double, _STR, ctypes.c_char_p, c_size_t]),
    "arw_requirements_count": (c_size_t, [_P]),
    "arw_requirements_get": (ctypes.POINTER(Requirement), [_P, c_size_t]),
    "arw_requirements_destroy": (None, [_P]),
    "arw_quantity_name": (_STR, [c_int]),
    "arw_cost_parse": (_S, [ctypes.c_char_p, c_size_t, _STR, ctypes.POINTER(_P),
                            ctypes.c_char_p, c_size_t]),
    "arw_cost_axis": (ctypes.POINTER(AxisCost), [_P, c_int]),
    "arw_cost_destroy": (None, [_P]),
    # allocator
    "arw_allocator_create": (_P, []),
    "arw_allocator_destroy": (None, [_P]),
    "arw_allocator_add_mission": (_S, [_P, ctypes.POINTER(Earth), c_double, _P, _P]),
    "arw_allocator_set_cost": (_S, [_P, _P]),
    "arw_allocator_run": (_S, [_P]),
    "arw_allocator_feasible": (c_int, [_P]),
    "arw_allocator_arw": (_S, [_P, _DP]),
    "arw_allocator_cost": (c_double, [_P]),
    "arw_allocator_requirement_count": (c_size_t, [_P]),
    "arw_allocator_requirement": (_S, [_P, c_size_t, ctypes.c_void_p]),
    "arw_allocator_grades": (_S, [_P, ctypes.POINTER(c_size_t)]),
    "arw_allocator_alternative_count": (c_size_t, [_P]),
    "arw_allocator_alternative": (_S, [_P, c_size_t, ctypes.POINTER(c_size_t), _DP]),
    "arw_allocator_optimality": (_S, [_P, ctypes.c_void_p]),
    "arw_alloc_guarantee_name": (_STR, [c_int]),
    "arw_allocator_errmsg": (_STR, [_P]),
    # Monte Carlo
    "arw_montecarlo_create": (_P, []),
    "arw_montecarlo_destroy": (None, [_P]),
    "arw_montecarlo_set_earth": (_S, [_P, ctypes.POINTER(Earth)]),
    "arw_montecarlo_set_latitude": (_S, [_P, c_double]),
    "arw_montecarlo_set_attitude_history": (_S, [_P, _P]),
    "arw_montecarlo_set_gyros": (_S, [_P, _DP]),
    "arw_montecarlo_set_navigation_noise": (_S, [_P, _DP]),
    "arw_montecarlo_set_runs": (_S, [_P, c_size_t, ctypes.c_uint64]),
    "arw_montecarlo_set_imu_rate": (_S, [_P, c_double]),
    "arw_montecarlo_set_confidence": (_S, [_P, c_double]),
    "arw_montecarlo_set_threads": (_S, [_P, c_int]),
    "arw_montecarlo_set_times": (_S, [_P, _DP, c_size_t]),
    "arw_montecarlo_set_progress": (_S, [_P, PROGRESS_FN, ctypes.c_void_p]),
    "arw_montecarlo_run": (_S, [_P]),
    "arw_montecarlo_cancelled": (c_int, [_P]),
    "arw_montecarlo_time_count": (c_size_t, [_P]),
    "arw_montecarlo_run_count": (c_size_t, [_P]),
    "arw_montecarlo_step_count": (c_size_t, [_P]),
    "arw_montecarlo_point": (_S, [_P, c_size_t, ctypes.c_void_p]),
    "arw_montecarlo_sample": (_S, [_P, c_size_t, c_size_t, _DP]),
    "arw_montecarlo_errmsg": (_STR, [_P]),
    "arw_montecarlo_inside_fraction": (c_double, [ctypes.POINTER(McPoint), _DP, c_size_t]),
}

# newer functions, used when the library has them (else None)
_OPTIONAL = {
    "arw_requirements_parse_mission": (_S, [_P, _STR, ctypes.POINTER(_P), ctypes.c_char_p,
                                            c_size_t]),
}

_SONAME = "libarwalloc.so.0"
_LIBNAMES = (_SONAME, "libarwalloc.so")


def text(b):
    """A C string from the library as str (None -> "")."""
    return b.decode("utf-8", "replace") if b else ""


class Library:
    """A loaded libarwalloc.so with its prototypes set.

    ``path`` is what was loaded (a file path, or the name that
    ctypes.util.find_library gave); ``version`` is arw_version().
    """

    def __init__(self, path):
        self.path = path
        try:
            self.dll = ctypes.CDLL(path)
        except OSError as e:
            raise LibraryNotFoundError("cannot load libarwalloc from %s: %s" % (path, e)) from e
        for name, (res, args) in _PROTOTYPES.items():
            try:
                f = getattr(self.dll, name)
            except AttributeError as e:
                raise LibraryNotFoundError("%s does not export %s (not libarwalloc %s?)"
                                           % (path, name, HEADER_VERSION)) from e
            f.restype = res
            f.argtypes = args
            setattr(self, name, f)
        for name, (res, args) in _OPTIONAL.items():
            f = getattr(self.dll, name, None)
            if f is not None:
                f.restype = res
                f.argtypes = args
            setattr(self, name, f)
        self.version = text(self.arw_version())
        if self.version.split(".")[:2] != HEADER_VERSION.split(".")[:2]:
            raise LibraryNotFoundError(
                "%s is libarwalloc %s; this module mirrors the structs of version %s"
                % (path, self.version, HEADER_VERSION))
        self._checked = set()
        self._lock = threading.Lock()

    def __repr__(self):
        return "<arwalloc.Library %s (%s)>" % (self.path, self.version)

    # ---- errors ----
    def status_text(self, st):
        return text(self.arw_status_to_string(st))

    def error(self, st, msg=""):
        """ArwallocError for status st with msg (or the status's text)."""
        name = self.status_text(st)
        return ArwallocError(msg if msg else name, st, name)

    def check(self, st, errmsg_fn=None, handle=None):
        """Raise ArwallocError unless st is ARW_OK; the message is the
        handle's errmsg when it has one."""
        if st != 0:
            msg = text(errmsg_fn(handle)) if errmsg_fn is not None and handle else ""
            raise self.error(st, msg)

    # ---- output structs: a guard after the first one of each type ----
    def out_struct(self, t, call):
        """A new t filled by call(address).  The first call for each type
        writes into a buffer with 64 guard bytes after the struct and checks
        that the library wrote none of them (a mirror smaller than the
        library's struct would be caught here)."""
        if t in self._checked:
            obj = t()
            st = call(ctypes.addressof(obj))
            return st, obj
        size = ctypes.sizeof(t)
        buf = (ctypes.c_ubyte * (size + 64))()
        ctypes.memset(buf, 0xA5, size + 64)
        st = call(ctypes.addressof(buf))
        if st == 0 and any(b != 0xA5 for b in buf[size:]):
            raise LayoutError("%s wrote past the %d bytes of the ctypes mirror of %s"
                              % (self.path, size, t.__name__))
        obj = t.from_buffer_copy(bytes(buf[:size]))
        if st == 0:
            with self._lock:
                self._checked.add(t)
        return st, obj


def _package_dir():
    return os.path.dirname(os.path.abspath(__file__))


def _candidates():
    """(where, path) in search order, after an explicit path and
    ARWALLOC_LIBRARY."""
    pkg = _package_dir()
    out = [("next to the module", os.path.join(pkg, n)) for n in _LIBNAMES]
    try:
        from . import _install  # written by CMake at install time
        d = _install.LIBRARY_DIR
        if not os.path.isabs(d):
            d = os.path.normpath(os.path.join(pkg, d))
        out.append(("the installed library", os.path.join(d, _install.LIBRARY_NAME)))
    except ImportError:
        pass
    return out


_cache = {}
_cache_lock = threading.Lock()
_default = None  # set by load(path, make_default=True) and by the first search


def load(path=None, make_default=False):
    """The Library at path, or (path None) the default one: the last given
    to load_library(PATH), else the one found by the package's search order:

    1. the ARWALLOC_LIBRARY environment variable;
    2. libarwalloc.so.0 or libarwalloc.so next to this module, then the
       library of the same install (``cmake --install`` records where the
       library goes relative to the module);
    3. ctypes.util.find_library("arwalloc") (the dynamic linker's path).

    Libraries are loaded once per path and kept.
    """
    global _default
    if isinstance(path, Library):
        if make_default:
            _default = path
        return path
    if path is None and _default is not None:
        return _default
    search = path is None
    tried = []
    if path is None:
        env = os.environ.get("ARWALLOC_LIBRARY")
        if env:
            path = env
            tried.append("ARWALLOC_LIBRARY=" + env)
    if path is None:
        for where, p in _candidates():
            tried.append("%s (%s)" % (p, where))
            if os.path.exists(p):
                path = p
                break
    if path is None:
        name = ctypes.util.find_library("arwalloc")
        tried.append("ctypes.util.find_library('arwalloc')")
        if name:
            path = name
    if path is None:
        raise LibraryNotFoundError(
            "libarwalloc.so not found; looked at: %s (give arwalloc.load_library(PATH) or set "
            "ARWALLOC_LIBRARY)" % "; ".join(tried))
    path = os.fspath(path)
    with _cache_lock:
        lib = _cache.get(path)
        if lib is None:
            lib = Library(path)
            _cache[path] = lib
        if search or make_default:
            _default = lib
    return lib
