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
import tempfile

arw, src = sys.argv[1], sys.argv[2]
passed = failed = 0


def check(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print("FAIL: " + what)


def cost_of(model, k):
    """The cost of ARW k (deg/sqrt(h), per axis) under a cost model object."""
    total = 0.0
    for a in "xyz":
        m = model.get(a, model)
        if m.get("model") == "catalog":
            return None
        total += m["reference_cost"] * (m["reference_arw_deg_per_sqrt_h"] / k[a]) ** m["exponent"]
    return total


def allocate(args, what, cost_model=None):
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
            allocate([path], "bundled %s" % name, prof.get("cost"))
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

print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
