"""What predict, allocate and validate share: owned library handles, mission
profiles from a file or a dict, JSON text for the library's parsers, and the
report-time grid the CLI makes."""

import ctypes
import json
import math
import os
import sys

from . import _lib
from ._lib import ArwallocError


class Handle:
    """An owned library object released with its *_destroy() function."""

    def __init__(self, lib, ptr, destroy):
        self.lib = lib
        self.ptr = ptr
        self._destroy = destroy

    def close(self):
        if self.ptr:
            self._destroy(self.ptr)
            self.ptr = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:  # pragma: no cover - interpreter shutdown
            pass


def is_path(x):
    return isinstance(x, (str, bytes, os.PathLike))


def to_json_text(obj, what):
    """UTF-8 JSON text of a dict or list, for the library's own parsers.

    Python writes every float with repr(), the shortest text that reads back
    as the same double, so the library parses the numbers that were given.
    NaN and infinity have no JSON form and are refused here."""
    try:
        return json.dumps(obj, allow_nan=False).encode("utf-8")
    except ValueError as e:
        raise ValueError("%s: %s (JSON has no NaN or infinity)" % (what, e)) from None
    except TypeError as e:
        raise TypeError("%s: %s" % (what, e)) from None


def read_input_file(path, what):
    """The bytes of a requirements or cost file (at most 16 MiB, as the CLI)."""
    p = os.fsdecode(path)
    try:
        size = os.path.getsize(p)
        if size > _lib.PROFILE_MAX_BYTES:
            raise ArwallocError("%s: '%s' is larger than %d MiB" %
                                (what, p, _lib.PROFILE_MAX_BYTES >> 20))
        with open(p, "rb") as f:
            return f.read()
    except OSError as e:
        raise ArwallocError("%s: cannot read '%s': %s" % (what, p, e.strerror or e)) from None


def err_buffer():
    return ctypes.create_string_buffer(_lib.ERR_SIZE)


def load_mission(lib, profile, label=None, base_dir=None):
    """A Handle on an arw_mission from a profile file (arw_mission_load, its
    path the label of messages) or a dict (JSON text to arw_mission_parse;
    label names it in messages, base_dir resolves a relative samples_csv)."""
    out = ctypes.c_void_p()
    err = err_buffer()
    if is_path(profile):
        st = lib.arw_mission_load(os.fsencode(profile), ctypes.byref(out), err, len(err))
    elif isinstance(profile, dict):
        data = to_json_text(profile, label or "profile")
        bd = os.fsencode(base_dir) if base_dir is not None else None
        st = lib.arw_mission_parse(data, len(data), (label or "profile").encode(), bd,
                                   ctypes.byref(out), err, len(err))
    else:
        raise TypeError("a profile is a file path or a dict, not %s" % type(profile).__name__)
    if st != 0:
        raise lib.error(st, _lib.text(err.value))
    return Handle(lib, out.value, lib.arw_mission_destroy)


def mission_label(lib, mission, fallback):
    name = _lib.text(lib.arw_mission_name(mission.ptr))
    return name if name else fallback


def profile_label(profile, i, label=None):
    """How messages name profile i: its path, or label / "profile[i]"."""
    if is_path(profile):
        return os.fsdecode(profile)
    return label if label is not None else "profile[%d]" % i


def make_grid(duration_h, step_min, max_steps):
    """Report times 0, S, 2S, ... up to T inclusive (h), exactly as the CLI
    makes them (cli/mission_opts.c), so that the same options give the same
    doubles."""
    duration_h = float(duration_h)
    step_min = float(step_min)
    if not (duration_h > 0 and math.isfinite(duration_h) and duration_h <= 1e5):
        raise ValueError("duration_h: %r (allowed: 0 < duration <= 100000 h)" % duration_h)
    if not (step_min > 0 and math.isfinite(step_min)):
        raise ValueError("step_min: %r (allowed: step > 0 min)" % step_min)
    steps = duration_h * 60.0 / step_min
    tol = 16.0 * sys.float_info.epsilon * max(1.0, steps)
    if not steps <= max_steps + tol:
        raise ValueError("step_min: a step of %g min over %g h gives %.6g steps (allowed: at "
                         "most %d steps)" % (step_min, duration_h, steps, max_steps))
    last = math.floor(steps)
    if steps - last >= 1.0 - tol:
        last += 1.0
    n = int(last) + 1
    times = [float(k) * step_min / 60.0 for k in range(n)]
    if times[-1] > duration_h or abs(times[-1] - duration_h) <= 16.0 * sys.float_info.epsilon \
            * duration_h:
        times[-1] = duration_h
    return times


def triple(values, what):
    """Three finite-or-not floats from a sequence (x, y, z order)."""
    if isinstance(values, dict):
        raise TypeError("%s: give three numbers (x, y, z), not a dict" % what)
    v = [float(x) for x in values]
    if len(v) != 3:
        raise ValueError("%s: expected 3 numbers, got %d" % (what, len(v)))
    return v


class MissionSetup:
    """The mission options that predict and validate share (profile,
    latitude, report times, gyros, attitude, model), resolved as the CLI's
    cli/mission_opts.c resolves them."""

    def __init__(self, lib, stack, profile, arw, arw_enu, latitude_deg, times_h, duration_h,
                 step_min, heading_deg, pitch_deg, roll_deg, model, base_dir, label,
                 max_grid_steps, enu_excludes_attitude):
        if arw is not None and arw_enu is not None:
            raise ValueError("arw_enu_deg_per_sqrt_h conflicts with arw_deg_per_sqrt_h (give "
                             "body-axis or navigation-axis ARW, not both)")
        attitude_given = [a is not None for a in (heading_deg, pitch_deg, roll_deg)]
        if enu_excludes_attitude and arw_enu is not None and any(attitude_given):
            raise ValueError("arw_enu_deg_per_sqrt_h conflicts with the attitude "
                             "(navigation-axis ARW does not depend on attitude)")
        if times_h is not None and (duration_h is not None or step_min is not None):
            raise ValueError("times_h conflicts with duration_h/step_min (give report times "
                             "or a grid, not both)")
        if model not in _lib.MODEL_KINDS:
            raise ValueError("model: unknown model %r (allowed: closed, exact, paper)" % (model,))
        self.model = model
        self.navigation_axes = arw_enu is not None
        self.arw_deg = triple(arw_enu if self.navigation_axes else
                              (arw if arw is not None else [_lib.PAPER_ARW_DEG_PER_SQRT_H] * 3),
                              "arw_enu_deg_per_sqrt_h" if self.navigation_axes
                              else "arw_deg_per_sqrt_h")
        self.attitude_deg = [float(a) if a is not None else 0.0
                             for a in (heading_deg, pitch_deg, roll_deg)]
        self.latitude_deg = float(latitude_deg) if latitude_deg is not None \
            else _lib.PAPER_LATITUDE_DEG
        self.mission = None
        self.profile_name = None
        self.profile_duration_h = None
        self.attitude_from_profile = False
        grid_duration = 10.0
        if profile is not None:
            self.mission = stack.enter_context(load_mission(lib, profile, label, base_dir))
            m = self.mission.ptr
            self.profile_name = _lib.text(lib.arw_mission_name(m))
            self.profile_duration_h = lib.arw_mission_duration_s(m) / _lib.HOUR_S
            if latitude_deg is None:
                self.latitude_deg = lib.arw_mission_latitude_rad(m) / _lib.DEG_TO_RAD
            k = (ctypes.c_double * 3)()
            if arw is None and arw_enu is None and lib.arw_mission_gyros(m, k):
                self.arw_deg = [k[i] / _lib.DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S for i in range(3)]
            grid_duration = self.profile_duration_h
            self.attitude_from_profile = not any(attitude_given)
        if times_h is None:
            times_h = make_grid(duration_h if duration_h is not None else grid_duration,
                                step_min if step_min is not None else 10.0, max_grid_steps)
        self.times_h = [float(t) for t in _flat(times_h, "times_h")]
        self.times_s = [t * _lib.HOUR_S for t in self.times_h]
        self.arw_rad = [k * _lib.DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S for k in self.arw_deg]

    def earth(self, lib):
        if self.mission is not None:
            return lib.arw_mission_earth(self.mission.ptr)
        return lib.arw_earth_default()

    def history(self, lib):
        return lib.arw_mission_history(self.mission.ptr) if self.mission is not None else None


def _flat(values, what):
    try:
        import numpy as np
        a = np.asarray(values, dtype=np.float64)
        if a.ndim != 1:
            raise ValueError("%s: a one-dimensional sequence of times in h" % what)
        return a.tolist()
    except ImportError:  # pragma: no cover
        return list(values)
