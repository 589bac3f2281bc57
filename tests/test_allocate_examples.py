#!/usr/bin/env python3
"""test_allocate_examples.py - every requirements and cost example of
docs/requirements.md, and every bundled profile, allocated as written.

Usage: test_allocate_examples.py ARWALLOC SOURCE_DIR

Each run must exit 0 with a certified optimum (or 3, infeasible, with the
failing requirements named), and its JSON must agree with itself: every
predicted value within its limit, the margins consistent, and the cost equal
to the cost model evaluated at the ARW the run printed (recomputed here).
"""
import json
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402
import tempfile

arw, src = sys.argv[1], sys.argv[2]


def cost_of(model, k):
    """The cost of ARW k (deg/sqrt(h), per axis) under a cost model object."""
    total = 0.0
    for a in "xyz":
        m = model.get(a, model)
        if m.get("model") == "catalog":
            return None
        total += m["reference_cost"] * (m["reference_arw_deg_per_sqrt_h"] / k[a]) ** m["exponent"]
    return total


SIGMA_KEY = {"position_east": "position_east_m", "position_north": "position_north_m",
             "velocity_east": "velocity_east_mps", "velocity_north": "velocity_north_mps",
             "heading": "heading_deg", "tilt_east": "tilt_east_deg", "tilt_north": "tilt_north_deg"}
HORIZ = {"position_horizontal": ("position_east_m", "position_north_m"),
         "velocity_horizontal": ("velocity_east_mps", "velocity_north_mps")}
TO_UNIT = {"m": 1.0, "km": 1e-3, "nmi": 1 / 1852.0, "mps": 1.0, "deg": 1.0, "arcmin": 60.0,
           "arcsec": 3600.0, "mrad": math.pi / 0.18}


def stated_margins(res, spec, profile_path, reqs, what):
    """The margins at the stated ARW against 'arwalloc predict' at those gyros,
    for the sigma and DRMS requirements at listed times (an independent pass
    over the attitude history)."""
    k = spec["arw_deg_per_sqrt_h"]
    for i, q in enumerate(reqs):
        stat = q.get("statistic", "drms" if q["quantity"] in HORIZ else "1sigma")
        mult = {"1sigma": 1, "2sigma": 2, "3sigma": 3, "drms": 1, "2drms": 2}.get(stat) if isinstance(stat, str) else None
        if mult is None or "at_h" not in q:
            continue
        r = subprocess.run([arw, "predict", profile_path, "--arw", "%.17g,%.17g,%.17g" % (k["x"], k["y"], k["z"]),
                            "--times-h", ",".join("%.17g" % t for t in q["at_h"]), "--format", "json"],
                           capture_output=True, text=True)
        check(r.returncode == 0, what + ": predict at the stated ARW: " + r.stderr)
        if r.returncode != 0:
            continue
        sig = json.loads(r.stdout)["sigma"]
        unit = [u for u in TO_UNIT if "limit_" + u in q][0]
        scale = TO_UNIT[unit]
        if q["quantity"] in HORIZ:
            e, n = HORIZ[q["quantity"]]
            vals = [math.hypot(a, b) for a, b in zip(sig[e], sig[n])]
        else:
            vals = sig[SIGMA_KEY[q["quantity"]]]
        v = mult * max(vals) * scale
        got = spec["requirements"][i]["predicted"]
        check(abs(got - v) <= 1e-8 * v, "%s: %s at the stated ARW %r, predict gives %r" % (what, q.get("id", i), got, v))
        lim = q["limit_" + unit]
        check(abs(spec["requirements"][i]["margin_percent"] - 100 * (lim - v) / lim) <= 1e-6,
              "%s: margin of %s at the stated ARW" % (what, q.get("id", i)))


def allocate(args, what, cost_model=None, profile_path=None, requirements_json=None):
    r = subprocess.run([arw, "allocate"] + args + ["--format", "json"], capture_output=True, text=True)
    if r.returncode == 3:
        check(r.stderr.startswith("arwalloc allocate: infeasible: ") and "(best " in r.stderr,
              what + ": infeasible, and the message names the failing requirements: " + r.stderr)
        return None
    check(r.returncode == 0, "%s: exit %d (%s)" % (what, r.returncode, r.stderr.strip()))
    if r.returncode != 0:
        return None
    res = json.loads(r.stdout)
    opt = res["optimality"]
    check(opt["certified"] is True, what + ": certified")
    check(opt["max_violation"] <= 1e-12, what + ": every limit met (max_violation %g)" % opt["max_violation"])
    if opt["guarantee"] == "global":
        check(opt["duality_gap"] <= 1e-9 and opt["kkt_residual"] <= 1e-6,
              what + ": global certificate %r" % opt)
    elif opt["guarantee"] == "local":
        check(opt["kkt_residual"] <= 1e-6, what + ": local certificate %r" % opt)
    else:
        check(opt["guarantee"] == "exhaustive", what + ": guarantee %r" % opt["guarantee"])
    for q in res["requirements"]:
        check(q["predicted"] <= q["limit"] * (1 + 1e-12), "%s: %s met" % (what, q["id"]))
        check(abs(q["margin_percent"] - 100 * (q["limit"] - q["predicted"]) / q["limit"]) <= 1e-9,
              "%s: margin of %s" % (what, q["id"]))
    spec = res.get("specification")
    check(spec is not None, what + ": a stated specification")
    if spec is not None and "grades" not in res:
        p = spec["design_margin_percent"]
        for a in "xyz":
            x = res["arw_deg_per_sqrt_h"][a] * (1 - p / 100)
            e = math.floor(math.log10(x)) - 1
            want = math.floor(x / 10 ** e) * 10 ** e
            got = spec["arw_deg_per_sqrt_h"][a]
            check(got <= x and abs(got - want) <= 1e-12 * want and len(("%.15g" % (got / 10 ** e)).rstrip("0").rstrip(".")) <= 2,
                  "%s: stated %s %r from %r (want %r)" % (what, a, got, res["arw_deg_per_sqrt_h"][a], want))
    if spec is not None and profile_path is not None:
        stated_margins(res, spec, profile_path, requirements_json, what)
    if cost_model is not None:
        c = cost_of(cost_model, res["arw_deg_per_sqrt_h"])
        if c is not None:
            check(abs(c - res["cost"]) <= 1e-9 * c, "%s: cost %r against %r recomputed" % (what, res["cost"], c))
    return res


docs = open(os.path.join(src, "docs", "requirements.md"), encoding="utf-8").read()
blocks = [json.loads(b) for b in re.findall(r"```json\n(.*?)```", docs, re.S)]
req_examples = [b for b in blocks if isinstance(b, list)]
cost_examples = [b for b in blocks if isinstance(b, dict) and ("model" in b or "x" in b)]
check(len(req_examples) >= 1 and len(cost_examples) >= 2,
      "docs/requirements.md has its examples (%d, %d)" % (len(req_examples), len(cost_examples)))

profiles = os.path.join(src, "mission_profiles")
default_cost = json.load(open(os.path.join(profiles, "default.json")))["cost"]
with tempfile.TemporaryDirectory() as d:
    # every cost example on the default mission, as written
    for i, c in enumerate(cost_examples):
        p = os.path.join(d, "cost%d.json" % i)
        json.dump(c, open(p, "w"))
        allocate(["--cost", p], "docs cost example %d" % i, c)
    # every requirements example on every 72-h bundled profile
    for i, rq in enumerate(req_examples):
        p = os.path.join(d, "reqs%d.json" % i)
        json.dump(rq, open(p, "w"))
        for name in sorted(os.listdir(profiles)):
            if not name.endswith(".json") or name == "schema.json":
                continue
            prof = json.load(open(os.path.join(profiles, name)))
            if prof["duration_h"] == 72:
                allocate([os.path.join(profiles, name), "--requirements", p, "--cost",
                          os.path.join(d, "cost0.json")],
                         "docs requirements example %d on %s" % (i, name), cost_examples[0])
    # every bundled profile: its own requirements, or the default mission's
    # over its own duration
    for name in sorted(os.listdir(profiles)):
        if not name.endswith(".json") or name == "schema.json":
            continue
        path = os.path.join(profiles, name)
        prof = json.load(open(path))
        if "requirements" in prof:
            allocate([path], "bundled %s" % name, prof.get("cost"), path, prof["requirements"])
            continue
        T = prof["duration_h"]
        rq = [{"id": "pos", "quantity": "position_horizontal", "statistic": "cep",
               "limit_nmi": 0.5 * T / 10, "window_h": [0, T]},
              {"id": "vel", "quantity": "velocity_horizontal", "limit_mps": 1.0, "window_h": [0, T]},
              {"id": "hdg", "quantity": "heading", "limit_deg": 0.01 * math.sqrt(T / 10), "at_h": [T]}]
        p = os.path.join(d, "reqs_" + name)
        json.dump(rq, open(p, "w"))
        c = os.path.join(d, "default_cost.json")
        json.dump(default_cost, open(c, "w"))
        allocate([path, "--requirements", p, "--cost", c], "bundled %s" % name, default_cost)



def cep(pee, pnn, pen, prob=0.5):
    """The radius of probability prob of a 2-D Gaussian (periodic trapezoid in
    the angle, bisection in the radius): independent of the library."""
    tr, det = pee + pnn, pee * pnn - pen * pen
    if tr == 0:
        return 0.0
    d = math.sqrt(max(tr * tr / 4 - det, 0.0))
    l1, l2 = tr / 2 + d, max(tr / 2 - d, 1e-300)
    th = [2 * math.pi * (j + 0.5) / 64 for j in range(64)]
    a = [math.cos(t) ** 2 / l1 + math.sin(t) ** 2 / l2 for t in th]

    def p(r):
        return sum((1 - math.exp(-r * r * x / 2)) / x for x in a) / 64 / math.sqrt(l1 * l2)

    lo, hi = 0.0, 10 * math.sqrt(tr)
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if p(mid) < prob else (lo, mid)
    return 0.5 * (lo + hi)


# a long patrol: 720 h, a heading change every 6 h, window limits on heading,
# tilt and CEP; then the window maxima checked on an independent dense
# prediction at the allocated ARW (every 2 min)
with tempfile.TemporaryDirectory() as d:
    prof = {"name": "patrol720", "latitude_deg": 45, "duration_h": 720,
            "attitude": {"segments": [{"start_h": 6 * i, "heading_deg": (97 * i) % 360} for i in range(120)]},
            "requirements": [
                {"id": "hdg", "quantity": "heading", "limit_deg": 0.05, "window_h": [1, 720]},
                {"id": "tilt", "quantity": "tilt_east", "limit_arcsec": 20, "window_h": [1, 720]},
                {"id": "cep", "quantity": "position_horizontal", "statistic": "cep", "limit_nmi": 30,
                 "window_h": [0, 720]}],
            "cost": {"model": "power", "reference_arw_deg_per_sqrt_h": 0.01, "reference_cost": 1000,
                     "exponent": 1.5}}
    path = os.path.join(d, "patrol720.json")
    json.dump(prof, open(path, "w"))
    res = allocate([path], "720-h patrol with windows", prof["cost"])
    if res is not None:
        k = res["arw_deg_per_sqrt_h"]
        r = subprocess.run([arw, "predict", path, "--arw", "%.17g,%.17g,%.17g" % (k["x"], k["y"], k["z"]),
                            "--step-min", "2", "--format", "json"], capture_output=True, text=True)
        check(r.returncode == 0, "720-h predict: " + r.stderr)
        pr = json.loads(r.stdout)
        t = pr["times_h"]
        sig = pr["sigma"]
        hdg = max(v for ti, v in zip(t, sig["heading_deg"]) if ti >= 1)
        tilt = max(v for ti, v in zip(t, sig["tilt_east_deg"]) if ti >= 1) * 3600
        check(hdg <= 0.05 * (1 + 1e-6), "720 h: heading %.9g deg within 0.05" % hdg)
        check(tilt <= 20 * (1 + 1e-6), "720 h: tilt %.9g arcsec within 20" % tilt)
        cov = pr["covariance"]["position_en_m2"]
        worst = 0.0
        for i in range(0, len(t), 30):  # hourly
            worst = max(worst, cep(sig["position_east_m"][i] ** 2, sig["position_north_m"][i] ** 2, cov[i]))
        check(worst <= 30 * 1852 * (1 + 1e-6), "720 h: CEP %.9g m within 30 nmi" % worst)
        binding = max(hdg / 0.05, tilt / 20, worst / (30 * 1852))
        check(binding >= 1 - 1e-4, "720 h: a limit binds (largest ratio %.9g)" % binding)

finish()
