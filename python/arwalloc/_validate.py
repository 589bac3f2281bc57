"""validate(): Monte Carlo runs of a strapdown mechanisation against the
fast model (an arw_montecarlo handle, as 'arwalloc validate' uses it)."""

import contextlib
import ctypes

import numpy as np

from . import _lib
from ._common import MissionSetup
from ._predict import QUANTITIES

# the library's quantity index (arw_quantity) -> key, and its model outputs
# (arw_output, the order of arw_montecarlo_sample) -> key
_MC_KEY = QUANTITIES
_OUT_KEY = ("position_east_m", "position_north_m", "velocity_east_mps", "velocity_north_mps",
            "heading_deg", "tilt_east_deg", "tilt_north_deg")
_RAD_TO_DEG = 1.0 / _lib.DEG_TO_RAD  # the CLI multiplies by this factor
_UNIT = tuple(_RAD_TO_DEG if k.endswith("_deg") else 1.0 for k in _MC_KEY)
_OUT_UNIT = tuple(_RAD_TO_DEG if k.endswith("_deg") else 1.0 for k in _OUT_KEY)


class Validation:
    """The result of validate().

    times_h
        ndarray (n,): the report times reached, h (each at the nearest IMU
        step of the time asked for).
    monte_carlo
        {"sigma": {key: ndarray (n,)}, "lower": {...}, "upper": {...},
        "dof": {...}}: the 1-sigma errors estimated from the runs and the
        ends of their confidence band (chi-square), in the keys' units
        (m, m/s, deg); dof holds the chi-square degrees of freedom.
    model
        {"name": "closed" | "exact" | "paper", "sigma": {key: ndarray (n,)}}:
        the fast model's sigma at the same times.
    inside_band_fraction
        the fraction of (time, quantity) points after time 0 where the
        model's sigma lies inside the band (NaN when there are none).
    completed
        False when the progress callback stopped the runs (the arrays then
        cover the times reached by every run).
    runs, seed, imu_rate_hz, confidence, latitude_deg, noise, axes,
    arw_deg_per_sqrt_h
        the settings ("noise": "body" or "navigation"; axes x, y, z or
        east, north, up; ARW in deg/sqrt(h)).
    step_count
        strapdown steps of one run.
    samples
        with samples=True: {key: ndarray (runs, n)} of each run's error at
        each report time for the seven model outputs (position, velocity
        east/north in m, m/s; heading, tilts in deg); else None.
    """

    def __init__(self, **kw):
        self.__dict__.update(kw)

    def __repr__(self):
        return "<arwalloc.Validation %d runs, %d times, inside band %.4f>" % (
            self.runs, len(self.times_h), self.inside_band_fraction)


def validate(profile=None, *, arw_deg_per_sqrt_h=None, arw_enu_deg_per_sqrt_h=None,
             latitude_deg=None, times_h=None, duration_h=None, step_min=None,
             heading_deg=None, pitch_deg=None, roll_deg=None, model="closed", runs=200,
             seed=1, threads=0, imu_rate_hz=20.0, confidence=0.99, progress=None,
             samples=False, base_dir=None, label=None, library=None):
    """Check the fast model by Monte Carlo: the computation of ``arwalloc
    validate ... --format json`` (same seed and runs: the same numbers).

    ``runs`` runs (1 to 1e6) of a strapdown mechanisation in the ENU frame
    (vertical channel held, perfect alignment) on the ideal IMU of a vehicle
    at rest that follows the mission's attitude history, with ARW added on
    the body gyros (``arw_deg_per_sqrt_h``, x, y, z in deg/sqrt(h)) or in
    the east, north, up directions (``arw_enu_deg_per_sqrt_h``, the paper's
    Eq. 17).  Run r draws from its own stream seeded by (seed, r), so the
    numbers do not depend on ``threads`` (0: OpenMP's default).

    The mission arguments are those of predict(); report times (h) must be
    non-decreasing, the grid has at most 1e5 steps, and runs x times is at
    most 1e7.  imu_rate_hz: 1 to 10000 Hz; confidence: the band's level,
    0 < c < 1 (the CLI uses 0.99).

    progress
        optional callable(fraction_done) called between blocks of steps;
        a true return value stops the runs (``completed`` is then False).
        Ctrl-C (KeyboardInterrupt) also stops them, and is raised after.
    samples
        True to return every run's errors (see Validation.samples).

    Returns a :class:`Validation`.  Raises ArwallocError with the
    library's message for what it refuses.
    """
    lib = _lib.load(library)
    with contextlib.ExitStack() as stack:
        ms = MissionSetup(lib, stack, profile, arw_deg_per_sqrt_h, arw_enu_deg_per_sqrt_h,
                          latitude_deg, times_h, duration_h, step_min, heading_deg, pitch_deg,
                          roll_deg, model, base_dir, label, 100000, False)
        if len(ms.times_s) == 0:
            raise ValueError("times_h: no report times")
        earth = ms.earth(lib)
        if ms.mission is not None and ms.attitude_from_profile:
            history = ms.history(lib)
        elif all(a == 0.0 for a in ms.attitude_deg):
            history = None  # level, heading 0
        else:
            # as the CLI: a constant attitude over the report times (at least 1 s)
            t_last = ms.times_s[-1]
            h = ctypes.c_void_p()
            a = ms.attitude_deg
            st = lib.arw_history_constant(a[0] * _lib.DEG_TO_RAD, a[1] * _lib.DEG_TO_RAD,
                                          a[2] * _lib.DEG_TO_RAD, t_last if t_last > 1.0 else 1.0,
                                          ctypes.byref(h))
            if st != 0:
                raise lib.error(st, "attitude: " + lib.status_text(st))
            stack.callback(lib.arw_history_destroy, h.value)
            history = h.value

        mc = lib.arw_montecarlo_create()
        if not mc:
            raise lib.error(5)
        stack.callback(lib.arw_montecarlo_destroy, mc)

        def check(st):
            lib.check(st, lib.arw_montecarlo_errmsg, mc)

        arw = (ctypes.c_double * 3)(*ms.arw_rad)
        check(lib.arw_montecarlo_set_latitude(mc, ms.latitude_deg * _lib.DEG_TO_RAD))
        check(lib.arw_montecarlo_set_earth(mc, ctypes.byref(earth)))
        check(lib.arw_montecarlo_set_attitude_history(mc, history))
        if ms.navigation_axes:
            check(lib.arw_montecarlo_set_navigation_noise(mc, arw))
        else:
            check(lib.arw_montecarlo_set_gyros(mc, arw))
        runs_i, seed_i, threads_i = int(runs), int(seed), int(threads)
        if runs_i != runs or seed_i != seed or threads_i != threads:
            raise ValueError("runs, seed and threads are whole numbers")
        if not 0 <= seed_i < 2 ** 64:
            raise ValueError("seed: %d (allowed: 0 to 2^64 - 1)" % seed_i)
        if runs_i < 0:
            raise ValueError("runs: %d (allowed: 1 to 1000000)" % runs_i)
        if not -2 ** 31 <= threads_i < 2 ** 31:
            raise ValueError("threads: %d (allowed: 0 to 1024)" % threads_i)
        check(lib.arw_montecarlo_set_runs(mc, runs_i, seed_i))
        check(lib.arw_montecarlo_set_threads(mc, threads_i))
        check(lib.arw_montecarlo_set_imu_rate(mc, float(imu_rate_hz)))
        check(lib.arw_montecarlo_set_confidence(mc, float(confidence)))
        n = len(ms.times_s)
        check(lib.arw_montecarlo_set_times(mc, (ctypes.c_double * n)(*ms.times_s), n))

        raised = []

        def on_progress(user, fraction):
            if raised:
                return 1
            try:
                return 1 if (progress is not None and progress(fraction)) else 0
            except BaseException as e:  # KeyboardInterrupt too: stop, raise after
                raised.append(e)
                return 1

        cb = _lib.PROGRESS_FN(on_progress)  # kept alive until the run returns
        check(lib.arw_montecarlo_set_progress(mc, cb, None))
        st = lib.arw_montecarlo_run(mc)
        if raised:
            raise raised[0]
        check(st)
        return _collect(lib, mc, ms, history, samples, runs_i, seed_i, imu_rate_hz, confidence)


def _model_sigma(lib, ms, history, t_s):
    """The model's sigma (library order, SI) at times t_s, as the CLI gets it."""
    n = len(t_s)
    out = np.zeros((n, _lib.QUANTITY_COUNT))
    p = lib.arw_predictor_create()
    if not p:
        raise lib.error(5)
    try:
        def check(st):
            if st != 0:
                msg = _lib.text(lib.arw_predictor_errmsg(p))
                raise lib.error(st, "model: " + (msg or lib.status_text(st)))

        earth = ms.earth(lib)
        check(lib.arw_predictor_set_latitude(p, ms.latitude_deg * _lib.DEG_TO_RAD))
        check(lib.arw_predictor_set_earth(p, ctypes.byref(earth)))
        check(lib.arw_predictor_set_model(p, _lib.MODEL_KINDS[ms.model]))
        if ms.navigation_axes:
            check(lib.arw_predictor_set_navigation_axes(p))
        elif history:
            check(lib.arw_predictor_set_attitude_history(p, history))
        check(lib.arw_predictor_set_times(p, (ctypes.c_double * n)(*t_s), n))
        check(lib.arw_predictor_run(p))
        arw = (ctypes.c_double * 3)(*ms.arw_rad)
        for k in range(n):
            st, e = lib.out_struct(_lib.Errors,
                                   lambda addr: lib.arw_predictor_errors(p, k, arw, addr))
            check(st)
            for m in range(_lib.OUTPUT_COUNT):
                out[k, _MC_KEY.index(_OUT_KEY[m])] = lib.arw_errors_sigma(ctypes.byref(e), m)
            out[k, _MC_KEY.index("position_horizontal_m")] = e.position_horizontal_m
            out[k, _MC_KEY.index("velocity_horizontal_mps")] = e.velocity_horizontal_mps
    finally:
        lib.arw_predictor_destroy(p)
    return out


def _collect(lib, mc, ms, history, samples, runs, seed, imu_rate_hz, confidence):
    n = lib.arw_montecarlo_time_count(mc)
    completed = not lib.arw_montecarlo_cancelled(mc)
    pts = (_lib.McPoint * max(n, 1))()
    for k in range(n):
        st, pt = lib.out_struct(_lib.McPoint, lambda addr: lib.arw_montecarlo_point(mc, k, addr))
        lib.check(st, lib.arw_montecarlo_errmsg, mc)
        pts[k] = pt
    t_s = [pts[k].time_s for k in range(n)]
    mod = _model_sigma(lib, ms, history, t_s) if n > 0 else np.zeros((0, 9))
    mod_c = np.ascontiguousarray(mod, dtype=np.float64)
    inside = lib.arw_montecarlo_inside_fraction(pts, mod_c.ctypes.data_as(ctypes.POINTER(ctypes.c_double)),
                                        n)

    def table(get):
        out = {q: np.empty(n) for q in QUANTITIES}
        for j, key in enumerate(_MC_KEY):
            col = out[key]
            for k in range(n):
                col[k] = get(k, j) * _UNIT[j]
            col.setflags(write=False)
        return out

    mc_out = {
        "sigma": table(lambda k, j: pts[k].sigma[j]),
        "lower": table(lambda k, j: pts[k].lower[j]),
        "upper": table(lambda k, j: pts[k].upper[j]),
        "dof": {q: np.array([pts[k].dof[_MC_KEY.index(q)] for k in range(n)])
                for q in QUANTITIES},
    }
    model = {"name": ms.model, "sigma": table(lambda k, j: mod[k, j])}
    times_h = np.array([pts[k].time_s / _lib.HOUR_S for k in range(n)])
    smp = None
    if samples:
        nr = lib.arw_montecarlo_run_count(mc)
        raw = np.empty((nr, n, _lib.OUTPUT_COUNT))
        err = (ctypes.c_double * _lib.OUTPUT_COUNT)()
        for r in range(nr):
            for k in range(n):
                lib.check(lib.arw_montecarlo_sample(mc, r, k, err), lib.arw_montecarlo_errmsg, mc)
                raw[r, k] = err[:]
        smp = {key: raw[:, :, j] * _OUT_UNIT[j] for j, key in enumerate(_OUT_KEY)}
    return Validation(
        times_h=times_h, monte_carlo=mc_out, model=model,
        inside_band_fraction=inside, completed=completed, runs=runs, seed=seed,
        imu_rate_hz=float(imu_rate_hz), confidence=float(confidence),
        latitude_deg=ms.latitude_deg, noise="navigation" if ms.navigation_axes else "body",
        axes=("east", "north", "up") if ms.navigation_axes else ("x", "y", "z"),
        arw_deg_per_sqrt_h=np.asarray(ms.arw_deg, dtype=np.float64),
        step_count=lib.arw_montecarlo_step_count(mc), samples=smp)
