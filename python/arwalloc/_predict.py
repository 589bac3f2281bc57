"""predict(): the 1-sigma navigation errors that gyro ARW causes over time
(an arw_predictor handle, as 'arwalloc predict' uses it)."""

import contextlib
import ctypes

import numpy as np

from . import _lib
from ._common import MissionSetup

#: The quantities of predict() and validate(), in the CLI's JSON order, with
#: their units: position in m, velocity in m/s, angles in deg.
QUANTITIES = (
    "position_east_m", "position_north_m", "position_horizontal_m",
    "velocity_east_mps", "velocity_north_mps", "velocity_horizontal_mps",
    "heading_deg", "tilt_east_deg", "tilt_north_deg",
)

# library output index (arw_output) -> quantity key
_OUT_KEY = ("position_east_m", "position_north_m", "velocity_east_mps", "velocity_north_mps",
            "heading_deg", "tilt_east_deg", "tilt_north_deg")
_ANGLES = ("heading_deg", "tilt_east_deg", "tilt_north_deg")
_HORIZONTAL = {"position_horizontal_m": (0, 1), "velocity_horizontal_mps": (2, 3)}


class Prediction:
    """The result of predict().

    Attributes (arrays have one entry, or row, per report time):

    times_h
        report times, h (ndarray, shape (n,)).
    sigma
        {key: ndarray (n,)}: the 1-sigma errors under the keys of the CLI's
        JSON: position_east_m, position_north_m, position_horizontal_m (m),
        velocity_east_mps, velocity_north_mps, velocity_horizontal_mps
        (m/s), heading_deg, tilt_east_deg, tilt_north_deg (deg).
        ``prediction[key]`` is ``prediction.sigma[key]``.
    covariance
        {"position_en_m2": ndarray (n,) in m^2, "velocity_en_m2ps2": (n,) in
        (m/s)^2}: the east-north covariances.
    share
        {key: ndarray (n, 3)}: each gyro's fraction of the variance of key
        (columns x, y, z, or east, north, up with navigation axes; a row
        adds up to 1, or is 0 where the variance is 0).
    sensitivity
        {key: ndarray (n, 3)}: the variance of key per unit ARW^2 of each
        gyro, (unit of the key)^2 per (deg/sqrt(h))^2, so that
        sigma^2 = sum_i K_i^2 S_i for any gyros K (see :meth:`sigma_for`).
    axes
        ("x", "y", "z") for body gyros, ("east", "north", "up") with
        navigation axes.
    arw_deg_per_sqrt_h
        the ARW used, deg/sqrt(h), in the order of axes (ndarray (3,)).
    latitude_deg, model
        latitude (deg) and model name ("closed", "exact", "paper").
    attitude_deg
        {"heading", "pitch", "roll"} in deg for a constant attitude;
        None with navigation axes or when the profile's history is used.
    attitude
        "profile" when the profile's attitude history is used, else
        "constant" (or "none" with navigation axes).
    profile
        {"name", "duration_h"} of the profile, or None.
    """

    def __init__(self, **kw):
        self.__dict__.update(kw)

    def __getitem__(self, key):
        return self.sigma[key]

    def keys(self):
        return self.sigma.keys()

    def __repr__(self):
        return "<arwalloc.Prediction %s model, %d times %g..%g h>" % (
            self.model, len(self.times_h), self.times_h[0] if len(self.times_h) else 0,
            self.times_h[-1] if len(self.times_h) else 0)

    def sigma_for(self, arw_deg_per_sqrt_h):
        """The 1-sigma errors for other gyros from the sensitivities:
        sqrt(sum_i K_i^2 S_i) for K in deg/sqrt(h) (three values, in the
        order of axes).  {key: ndarray (n,)} in the units of the keys.
        Agrees with a new predict() to round-off (not bit for bit)."""
        k2 = np.asarray([float(v) for v in arw_deg_per_sqrt_h], dtype=np.float64) ** 2
        if k2.shape != (3,):
            raise ValueError("arw_deg_per_sqrt_h: expected 3 numbers")
        return {q: np.sqrt(self.sensitivity[q] @ k2) for q in QUANTITIES}


def _horizontal_share(e, cov, east, north):
    var_e, var_n = cov[0][0], cov[1][1]
    var_h = var_e + var_n
    return [(var_e * e.share[east][i] + var_n * e.share[north][i]) / var_h if var_h > 0.0
            else 0.0 for i in range(3)]


def predict(profile=None, *, arw_deg_per_sqrt_h=None, arw_enu_deg_per_sqrt_h=None,
            latitude_deg=None, times_h=None, duration_h=None, step_min=None,
            heading_deg=None, pitch_deg=None, roll_deg=None, model="closed",
            base_dir=None, label=None, library=None):
    """Predict the 1-sigma navigation errors that gyro ARW causes.

    The same computation as ``arwalloc predict ... --format json``, with the
    same defaults: the paper's case (latitude 39.9121 deg, 0.003 deg/sqrt(h)
    on each gyro, level, heading 0), 0 to 10 h every 10 min, closed model.

    profile
        a mission profile: a JSON file path, or a dict in the same format
        (docs/profiles.md; parsed by the library's arw_mission_parse, with
        ``label`` naming it in messages and ``base_dir`` resolving a relative
        "samples_csv").  It gives the latitude, duration (the grid's end),
        Earth, gyros and attitude history; the arguments below override it,
        and an attitude argument replaces its history with a constant
        attitude.
    arw_deg_per_sqrt_h
        body-axis gyro ARW (x, y, z), deg/sqrt(h), >= 0.
    arw_enu_deg_per_sqrt_h
        instead: independent east, north, up equivalent ARW, deg/sqrt(h)
        (the paper's view; attitude then plays no part).
    latitude_deg
        -89 to 89 deg.
    times_h
        report times, h (any order); or the grid ``duration_h`` (h) every
        ``step_min`` (min), made exactly as the CLI makes it.
    heading_deg, pitch_deg, roll_deg
        constant attitude, deg (C_b^n = Rz(-heading) Rx(pitch) Ry(roll);
        heading clockwise from north, body x right, y forward, z up).
    model
        "closed" (default), "exact" or "paper".
    library
        a path to libarwalloc.so or a Library (default: load_library()).

    Returns a :class:`Prediction` (numpy arrays keyed as the CLI's JSON).
    Raises ArwallocError with the library's message for what it refuses
    (latitude, times beyond the profile, ...), ValueError for arguments that
    conflict.
    """
    lib = _lib.load(library)
    with contextlib.ExitStack() as stack:
        ms = MissionSetup(lib, stack, profile, arw_deg_per_sqrt_h, arw_enu_deg_per_sqrt_h,
                          latitude_deg, times_h, duration_h, step_min, heading_deg, pitch_deg,
                          roll_deg, model, base_dir, label, 1000000, True)
        from_profile = ms.attitude_from_profile and not ms.navigation_axes
        p = lib.arw_predictor_create()
        if not p:
            raise lib.error(5)  # ARW_ERR_NO_MEMORY
        stack.callback(lib.arw_predictor_destroy, p)

        def check(st):
            lib.check(st, lib.arw_predictor_errmsg, p)

        check(lib.arw_predictor_set_latitude(p, ms.latitude_deg * _lib.DEG_TO_RAD))
        check(lib.arw_predictor_set_model(p, _lib.MODEL_KINDS[ms.model]))
        if ms.mission is not None:
            earth = ms.earth(lib)
            check(lib.arw_predictor_set_earth(p, ctypes.byref(earth)))
        if ms.navigation_axes:
            check(lib.arw_predictor_set_navigation_axes(p))
        elif from_profile:
            check(lib.arw_predictor_set_attitude_history(p, ms.history(lib)))
        else:
            a = ms.attitude_deg
            check(lib.arw_predictor_set_attitude(p, a[0] * _lib.DEG_TO_RAD,
                                                 a[1] * _lib.DEG_TO_RAD, a[2] * _lib.DEG_TO_RAD))
        n = len(ms.times_s)
        times = (ctypes.c_double * n)(*ms.times_s)
        check(lib.arw_predictor_set_times(p, times, n))
        check(lib.arw_predictor_run(p))
        return _collect(lib, p, ms, from_profile, check)


def _collect(lib, p, ms, from_profile, check):
    n = len(ms.times_s)
    arw = (ctypes.c_double * 3)(*ms.arw_rad)
    sigma = {q: np.empty(n) for q in QUANTITIES}
    share = {q: np.empty((n, 3)) for q in QUANTITIES}
    sens = {q: np.empty((n, 3)) for q in QUANTITIES}
    cov_p = np.empty(n)
    cov_v = np.empty(n)
    s = (ctypes.c_double * (_lib.MOMENT_COUNT * 3))()
    per_arw2 = _lib.DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S * _lib.DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S
    deg2 = _lib.DEG_TO_RAD * _lib.DEG_TO_RAD
    for k in range(n):
        st, e = lib.out_struct(_lib.Errors,
                               lambda addr: lib.arw_predictor_errors(p, k, arw, addr))
        check(st)
        sigma["position_east_m"][k] = e.position_east_m
        sigma["position_north_m"][k] = e.position_north_m
        sigma["position_horizontal_m"][k] = e.position_horizontal_m
        sigma["velocity_east_mps"][k] = e.velocity_east_mps
        sigma["velocity_north_mps"][k] = e.velocity_north_mps
        sigma["velocity_horizontal_mps"][k] = e.velocity_horizontal_mps
        sigma["heading_deg"][k] = e.heading_rad / _lib.DEG_TO_RAD
        sigma["tilt_east_deg"][k] = e.tilt_east_rad / _lib.DEG_TO_RAD
        sigma["tilt_north_deg"][k] = e.tilt_north_rad / _lib.DEG_TO_RAD
        cov_p[k] = e.position_cov_m2[0][1]
        cov_v[k] = e.velocity_cov_m2ps2[0][1]
        for m, q in enumerate(_OUT_KEY):
            share[q][k] = e.share[m][:]
        share["position_horizontal_m"][k] = _horizontal_share(e, e.position_cov_m2, 0, 1)
        share["velocity_horizontal_mps"][k] = _horizontal_share(e, e.velocity_cov_m2ps2, 2, 3)
        check(lib.arw_predictor_sensitivity(p, k, s))
        for m, q in enumerate(_OUT_KEY):
            for i in range(3):
                v = s[3 * m + i]
                if q in _ANGLES:
                    v /= deg2
                sens[q][k, i] = v * per_arw2
        for q, (east, north) in _HORIZONTAL.items():
            for i in range(3):
                sens[q][k, i] = (s[3 * east + i] + s[3 * north + i]) * per_arw2
    # as the CLI: every sigma, share and covariance finite
    finite = np.isfinite(cov_p) & np.isfinite(cov_v)
    for q in QUANTITIES:
        finite &= np.isfinite(sigma[q]) & np.all(np.isfinite(share[q]), axis=1)
    if not np.all(finite):
        raise _lib.ArwallocError("the errors at %g h are not finite (ARW or time too large?)"
                                 % ms.times_h[int(np.argmin(finite))])
    for a in (sigma, share, sens):
        for v in a.values():
            v.setflags(write=False)
    if ms.navigation_axes:
        attitude, attitude_deg = "none", None
    elif from_profile:
        attitude, attitude_deg = "profile", None
    else:
        attitude = "constant"
        attitude_deg = dict(zip(("heading", "pitch", "roll"), ms.attitude_deg))
    return Prediction(
        times_h=np.asarray(ms.times_h, dtype=np.float64), sigma=sigma,
        covariance={"position_en_m2": cov_p, "velocity_en_m2ps2": cov_v},
        share=share, sensitivity=sens,
        axes=("east", "north", "up") if ms.navigation_axes else ("x", "y", "z"),
        arw_deg_per_sqrt_h=np.asarray(ms.arw_deg, dtype=np.float64),
        latitude_deg=ms.latitude_deg, model=ms.model, attitude=attitude,
        attitude_deg=attitude_deg,
        profile=None if ms.mission is None else {"name": ms.profile_name,
                                                 "duration_h": ms.profile_duration_h})
