#!/usr/bin/env python3
"""check_predict.py ARWALLOC DIR PROFILE_INDEX PROFILE_ARG... - a report's
numbers against separate 'arwalloc predict' runs (a different code path:
the predictor handle, and the EXACT model for the curves).

  - sigma.csv rows of profile PROFILE_INDEX against 'predict PROFILE_ARG...
    --model exact' at the same times (every 10th row), every quantity;
  - for each requirement of that profile on a scalar quantity or DRMS, the
    10 %-worse value of each gyro against 'predict' with that gyro's ARW
    times 1.1: at its listed times, or the maximum over its window sampled
    every minute (the report's refined maximum may exceed that by a little,
    never fall below it).
PROFILE_ARG... is what predict needs to run that mission (nothing for the
built-in paper case, or the profile path).  Prints "ok: N checks".
"""
import csv
import json
import math
import os
import subprocess
import sys

checks = 0


def fail(msg):
    print("check_predict: FAIL: " + msg)
    sys.exit(1)


def close(a, b, rel, what):
    global checks
    checks += 1
    if not (abs(a - b) <= rel * max(abs(a), abs(b))):
        fail("%s: %.17g against %.17g" % (what, a, b))


BIN, d, index = sys.argv[1], sys.argv[2], int(sys.argv[3])
pargs = sys.argv[4:]
res = json.load(open(os.path.join(d, "result.json")))
label = res["inputs"]["profiles"][index]
prof = json.loads(label["text"])
name = prof.get("name") or label["label"]
k = res["arw_deg_per_sqrt_h"]


def predict(times_h, arw, model="closed"):
    cmd = [BIN, "predict"] + pargs + ["--model", model, "--format", "json",
                                      "--arw", ",".join(repr(arw[a]) for a in "xyz"),
                                      "--times-h", ",".join(repr(t) for t in times_h)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        fail("%s: %s" % (" ".join(cmd[:4]), out.stderr.strip()))
    return json.loads(out.stdout)


rows = [r for r in csv.DictReader(open(os.path.join(d, "sigma.csv"))) if r["profile"] == name]
if not rows:
    fail("no sigma.csv rows for " + name)
sample = rows[1::10]
p = predict([float(r["time_h"]) for r in sample], k, "exact")
for key in p["sigma"]:
    for r, v in zip(sample, p["sigma"][key]):
        close(float(r[key]), v, 1e-9, "sigma.csv %s at %s h" % (key, r["time_h"]))

reqs = [(i, r, w) for i, (r, w) in enumerate(zip(res["requirements"], res["report"]["requirements"]))
        if r["profile"] == name]
if res["inputs"]["requirements"]:
    spec = json.loads(res["inputs"]["requirements"]["text"])
else:
    spec = prof["requirements"]
if isinstance(spec, dict):
    spec = spec["requirements"]
units = {"m": 1.0, "km": 1000.0, "nmi": 1852.0, "mps": 1.0, "deg": 1.0, "arcmin": 1 / 60.0,
         "arcsec": 1 / 3600.0, "mrad": 0.18 / math.pi}
tested = 0
for (i, r, w), q in zip(reqs, spec):
    stat = q.get("statistic", "drms" if q["quantity"].endswith("horizontal") else "1sigma")
    if not isinstance(stat, str) or stat not in ("1sigma", "2sigma", "3sigma", "drms", "2drms"):
        continue
    mult = float(stat[0]) if stat[0].isdigit() else 1.0
    key = [kk for kk in p["sigma"] if kk.startswith(q["quantity"] + "_")][0]
    to_unit = 1.0 / units[r["unit"]]  # from m, m/s or deg
    if "window_h" in q:
        t0, t1 = q["window_h"]
        n = int(round((t1 - t0) * 60))
        times = [t0 + (t1 - t0) * j / n for j in range(n + 1)]
    else:
        times = q["at_h"]
    for a in "xyz":
        kw = dict(k)
        kw[a] = k[a] * 1.1
        pw = predict(times, kw)
        v = max(pw["sigma"][key]) * mult * to_unit
        got = w["worse_predicted"][a]
        if "window_h" in q:
            if not got >= v * (1 - 1e-12):
                fail("%s gyro %s worse: refined window maximum %.17g below the sampled %.17g" % (r["id"], a, got, v))
            close(got, v, 1e-4, "%s gyro %s worse (window)" % (r["id"], a))
        else:
            close(got, v, 1e-9, "%s gyro %s worse" % (r["id"], a))
        tested += 1
if tested == 0:
    fail("no requirement of %s was checked" % name)
print("ok: %d checks" % checks)
