"""allocate(): the least-cost per-axis gyro ARW that meets every requirement
of one or more missions (an arw_allocator handle, as 'arwalloc allocate'
uses it)."""

import contextlib
import ctypes
import math
import os
import warnings

import numpy as np

from . import _lib
from ._common import (Handle, err_buffer, is_path, load_mission, mission_label, profile_label,
                      read_input_file, to_json_text)
from ._lib import ArwallocError

GUARANTEES = ("global", "local", "exhaustive", "infeasible")


class AllocationWarning(UserWarning):
    """The allocator's warning (arw_allocator_errmsg() starting "warning"),
    which the CLI prints on stderr."""


class Allocation:
    """The result of allocate().

    feasible
        True when the allocated gyros meet every requirement.
    arw_deg_per_sqrt_h
        ndarray (3,): the ARW of the x, y, z gyros, deg/sqrt(h) (for an
        infeasible problem: the best gyros allowed).
    arw_deg_per_h_per_sqrt_hz
        the same in deg/h/sqrt(Hz) (x 60).
    arw_rad_per_sqrt_s
        the same in rad/sqrt(s), as the library returns it.
    cost
        the total cost (the cost model's unit).
    grades, alternatives
        catalog costs: the grade name of each axis (x, y, z) and the
        next-best feasible combinations [{"grades": (x, y, z), "cost"}];
        None and [] for power-law costs.
    optimality
        the certificate (arw_allocator_optimality): {"certified": bool,
        "guarantee": "global" | "local" | "exhaustive" | "infeasible",
        "method": str, "kkt_residual", "duality_gap", "max_violation"}
        (relative numbers; NaN where not available; the CLI's JSON writes
        NaN as null).
    requirements
        one dict per requirement of every mission, in the CLI's order and
        with its JSON keys: profile, id, quantity, statistic, limit, unit
        (the limit as written), predicted (the worst value, in unit),
        margin_percent, binding, worst_time_h, and best_achievable (the
        value with the best gyros allowed, in unit; 0 for a feasible run;
        the CLI writes it for infeasible runs only); plus exact (the exact
        model's value at the worst time, in unit), predicted_si, limit_si
        (m, m/s or rad), multiplier (the KKT multiplier),
        cost_per_percent_tighter_limit, mission and requirement (indices).
    sensitivity
        [{"profile", "id", "cost_per_percent_tighter_limit"}] for the
        binding requirements of a feasible run (the CLI's "sensitivity").
    message
        None, or for an infeasible run the CLI's one-line explanation
        (which requirements fail, their best values and limits).
    warning
        the allocator's warning, or None (also issued as AllocationWarning).
    """

    def __init__(self, **kw):
        self.__dict__.update(kw)

    def __repr__(self):
        k = self.arw_deg_per_sqrt_h
        return "<arwalloc.Allocation %s: x %.6g, y %.6g, z %.6g deg/sqrt(h), cost %.8g>" % (
            "feasible" if self.feasible else "INFEASIBLE", k[0], k[1], k[2], self.cost)


def _parse_requirements(lib, data, label, duration_s):
    out = ctypes.c_void_p()
    err = err_buffer()
    st = lib.arw_requirements_parse(data, len(data), label.encode(), duration_s,
                                    ctypes.byref(out), err, len(err))
    if st != 0:
        raise lib.error(st, _lib.text(err.value))
    return Handle(lib, out.value, lib.arw_requirements_destroy)


def _mission_requirements(lib, m, rj, label):
    """A profile's own requirements, with messages that name
    $.requirements[i] as in the profile (as the CLI parses them)."""
    if lib.arw_requirements_parse_mission is not None:
        out = ctypes.c_void_p()
        err = err_buffer()
        st = lib.arw_requirements_parse_mission(m.ptr, label.encode(), ctypes.byref(out), err,
                                                len(err))
        if st != 0:
            raise lib.error(st, _lib.text(err.value))
        return Handle(lib, out.value, lib.arw_requirements_destroy)
    # older libraries: wrapped, as the CLI then did
    data = b'{"requirements": ' + rj + b"}"
    return _parse_requirements(lib, data, label, lib.arw_mission_duration_s(m.ptr))


def _parse_cost(lib, data, label):
    out = ctypes.c_void_p()
    err = err_buffer()
    st = lib.arw_cost_parse(data, len(data), label.encode(), ctypes.byref(out), err, len(err))
    if st != 0:
        raise lib.error(st, _lib.text(err.value))
    return Handle(lib, out.value, lib.arw_cost_destroy)


def _input_text(x, what, label):
    """(JSON bytes, label) of a requirements or cost input: a path (its text
    and path) or a dict/list (its JSON and label, or what)."""
    if is_path(x):
        return read_input_file(x, "--" + what), os.fsdecode(x)
    if isinstance(x, (dict, list)):
        lab = label if label is not None else what
        return to_json_text(x, lab), lab
    raise TypeError("%s: a file path, a dict or a list, not %s" % (what, type(x).__name__))


def allocate(*profiles, requirements=None, cost=None, base_dir=None, labels=None,
             requirements_label=None, cost_label=None, library=None):
    """The least-cost x, y, z gyro ARW that meets every requirement of every
    profile: the computation of ``arwalloc allocate PROFILE... [--requirements
    FILE] [--cost FILE] --format json``.

    profiles
        one or more mission profiles (or one list of them), each a JSON file
        path or a dict in the same format (docs/profiles.md).  The CLI's
        built-in default mission is mission_profiles/default.json.
    requirements
        requirements for every profile instead of each profile's own: a
        file path, or a list of requirements (or {"requirements": [...]})
        as in docs/requirements.md, e.g.
        [{"id": "pos", "quantity": "position_horizontal", "statistic":
        "cep", "limit_nmi": 1.0, "at_h": [10]}].
    cost
        the cost model instead of the first profile's "cost": a file path or
        a dict, e.g. {"model": "power", "reference_arw_deg_per_sqrt_h": 0.01,
        "reference_cost": 1.0, "exponent": 1.0}.
    labels, requirements_label, cost_label
        how messages name dict inputs (default "profile[i]",
        "requirements", "cost"; a file is named by its path, as the CLI
        names it).
    base_dir
        resolves a relative "samples_csv" of dict profiles (default: the
        current directory).

    Dicts are written as JSON text and parsed by the library's own parsers
    (arw_mission_parse, arw_requirements_parse, arw_cost_parse), so they
    are checked exactly as files are.

    Returns an :class:`Allocation`; an infeasible problem is not an error
    (``feasible`` is False and ``message`` says why).  Raises ArwallocError
    with the library's one-line message for bad input (e.g. "cost:
    $.exponent: ...") and when the solver cannot certify an answer.
    """
    if len(profiles) == 1 and isinstance(profiles[0], (list, tuple)):
        profiles = tuple(profiles[0])
    if not profiles:
        raise ValueError("allocate: give at least one profile (the CLI's default mission is "
                         "mission_profiles/default.json)")
    lib = _lib.load(library)
    with contextlib.ExitStack() as stack:
        missions, plabels = [], []
        for i, prof in enumerate(profiles):
            lab = profile_label(prof, i, labels[i] if labels is not None else None)
            missions.append(stack.enter_context(load_mission(lib, prof, lab, base_dir)))
            plabels.append(lab)
        shared = None
        reqs = []
        if requirements is not None:
            data, rlabel = _input_text(requirements, "requirements", requirements_label)
            shared = stack.enter_context(_parse_requirements(lib, data, rlabel, 0.0))
            for m, lab in zip(missions, plabels):
                err = err_buffer()
                st = lib.arw_requirements_check_duration(
                    shared.ptr, lib.arw_mission_duration_s(m.ptr), rlabel.encode(), err,
                    len(err))
                if st != 0:
                    raise lib.error(st, "%s (mission %s)" % (_lib.text(err.value), lab))
        else:
            for m, lab in zip(missions, plabels):
                rj = lib.arw_mission_requirements_json(m.ptr)
                if not rj:
                    raise ArwallocError("%s: no requirements (give them in the profile's "
                                        "\"requirements\" or with requirements=...)" % lab)
                reqs.append(stack.enter_context(_mission_requirements(lib, m, rj, lab)))
        if cost is not None:
            data, clabel = _input_text(cost, "cost", cost_label)
            cost_h = stack.enter_context(_parse_cost(lib, data, clabel))
        else:
            cj = None
            for m, lab in zip(missions, plabels):
                cj = lib.arw_mission_cost_json(m.ptr)
                if cj:
                    clabel = lab
                    break
            if not cj:
                raise ArwallocError("no cost model (give one in a profile's \"cost\" or with "
                                    "cost=...)")
            cost_h = stack.enter_context(_parse_cost(lib, cj, clabel))

        a = lib.arw_allocator_create()
        if not a:
            raise lib.error(5)
        stack.callback(lib.arw_allocator_destroy, a)  # first out: it points at the inputs
        for i, m in enumerate(missions):
            earth = lib.arw_mission_earth(m.ptr)
            st = lib.arw_allocator_add_mission(a, ctypes.byref(earth),
                                               lib.arw_mission_latitude_rad(m.ptr),
                                               lib.arw_mission_history(m.ptr),
                                               (shared or reqs[i]).ptr)
            lib.check(st, lib.arw_allocator_errmsg, a)
        lib.check(lib.arw_allocator_set_cost(a, cost_h.ptr), lib.arw_allocator_errmsg, a)
        lib.check(lib.arw_allocator_run(a), lib.arw_allocator_errmsg, a)
        warning = _lib.text(lib.arw_allocator_errmsg(a))
        warning = warning if warning.startswith("warning") else None
        if warning:
            warnings.warn(warning, AllocationWarning, stacklevel=2)
        names = [mission_label(lib, m, lab) for m, lab in zip(missions, plabels)]
        return _collect(lib, a, names, shared, reqs, cost_h, len(missions), warning)


def _grade_names(lib, cost_h, gi):
    return tuple(_lib.text(lib.arw_cost_axis(cost_h.ptr, i).contents.grades[gi[i]].name)
                 for i in range(3))


def _collect(lib, a, names, shared, reqs, cost_h, n_missions, warning):
    k = (ctypes.c_double * 3)()
    lib.check(lib.arw_allocator_arw(a, k), lib.arw_allocator_errmsg, a)
    k_rad = np.array(k[:], dtype=np.float64)
    k_deg = np.array([k[i] / _lib.DEG_PER_SQRT_H_TO_RAD_PER_SQRT_S for i in range(3)])
    feasible = lib.arw_allocator_feasible(a) != 0
    rows, sens = [], []
    for i in range(lib.arw_allocator_requirement_count(a)):
        st, r = lib.out_struct(_lib.AllocRequirement,
                               lambda addr: lib.arw_allocator_requirement(a, i, addr))
        lib.check(st, lib.arw_allocator_errmsg, a)
        rs = shared if shared is not None else reqs[r.mission]
        q = lib.arw_requirements_get(rs.ptr, r.requirement).contents
        to_unit = q.limit_value / q.limit_si
        rid = _lib.text(q.id) or "#%d" % (r.requirement + 1)
        row = {
            "profile": names[r.mission], "id": rid,
            "quantity": _lib.text(lib.arw_quantity_name(q.quantity)),
            "statistic": _lib.text(q.statistic.name), "limit": q.limit_value,
            "unit": _lib.text(q.limit_unit), "predicted": r.predicted_si * to_unit,
            "margin_percent": r.margin_percent, "binding": r.binding != 0,
            "worst_time_h": r.worst_time_s / _lib.HOUR_S,
            "best_achievable": r.best_si * to_unit,
            "exact": r.exact_si * to_unit, "predicted_si": r.predicted_si,
            "limit_si": r.limit_si, "multiplier": r.multiplier,
            "cost_per_percent_tighter_limit": r.cost_per_percent,
            "mission": r.mission, "requirement": r.requirement,
        }
        rows.append(row)
        if feasible and row["binding"]:
            sens.append({"profile": row["profile"], "id": rid,
                         "cost_per_percent_tighter_limit": r.cost_per_percent})
    grades = None
    gi = (ctypes.c_size_t * 3)()
    if lib.arw_allocator_grades(a, gi) == 0:
        grades = _grade_names(lib, cost_h, gi)
    alternatives = []
    for j in range(lib.arw_allocator_alternative_count(a)):
        c = ctypes.c_double()
        lib.check(lib.arw_allocator_alternative(a, j, gi, ctypes.byref(c)),
                  lib.arw_allocator_errmsg, a)
        alternatives.append({"grades": _grade_names(lib, cost_h, gi), "cost": c.value})
    st, opt = lib.out_struct(_lib.AllocOptimality,
                             lambda addr: lib.arw_allocator_optimality(a, addr))
    if st == 0:
        optimality = {"certified": opt.certified != 0,
                      "guarantee": _lib.text(lib.arw_alloc_guarantee_name(opt.guarantee)),
                      "method": _lib.text(opt.method), "kkt_residual": opt.kkt_residual,
                      "duality_gap": opt.duality_gap, "max_violation": opt.max_violation}
    else:
        optimality = {"certified": False, "guarantee": "", "method": "",
                      "kkt_residual": math.nan, "duality_gap": math.nan,
                      "max_violation": math.nan}
    message = None if feasible else _infeasible_message(rows, n_missions)
    for v in (k_rad, k_deg):
        v.setflags(write=False)
    psd = k_deg * _lib.DEG_PER_SQRT_H_TO_DEG_PER_H_PER_SQRT_HZ
    psd.setflags(write=False)
    return Allocation(feasible=feasible, arw_deg_per_sqrt_h=k_deg, arw_rad_per_sqrt_s=k_rad,
                      arw_deg_per_h_per_sqrt_hz=psd, cost=lib.arw_allocator_cost(a),
                      grades=grades, alternatives=alternatives, optimality=optimality,
                      requirements=rows, sensitivity=sens, message=message, warning=warning)


def _infeasible_message(rows, n_missions):
    """The CLI's line for an infeasible run (cli/allocate_cmd.c)."""
    bad = 0
    parts = ""
    for r in rows:
        if not r["best_achievable"] > r["limit"]:
            continue
        bad += 1
        if len(parts) + 80 < 400:
            parts += "%s%s%s%s (best %.6g, limit %.6g %s)" % (
                "; " if parts else "", r["profile"] if n_missions > 1 else "",
                " " if n_missions > 1 else "", r["id"], r["best_achievable"], r["limit"],
                r["unit"])
            parts = parts[:399]
        elif len(parts) + 6 < 400 and "; ..." not in parts:
            parts += "; ..."
    return "infeasible: %d requirement%s cannot be met even with the best gyros allowed: %s" % (
        bad, "" if bad == 1 else "s", parts)
