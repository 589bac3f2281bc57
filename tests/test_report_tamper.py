#!/usr/bin/env python3
"""tests/test_report_tamper.py - 'arwalloc report' refuses a changed result.json.

Usage: python3 tests/test_report_tamper.py /path/to/arwalloc /path/to/source

For four real reports (the default mission; a catalog cost; an infeasible
allocation; two profiles with a requirements and a cost file), every value
of result.json is changed in turn (a number to the next double up, a string
with one more character, a flag flipped, null to 0), and 'arwalloc report'
must refuse each: exit status 2, one line on stderr naming that value's JSON
path, and no report directory.  A member removed, one added and one given
twice are refused the same way.  The untouched file is accepted, and the
report it gives is byte for byte the first one.

Not changed here: arwalloc_version (the writer's, not compared), and each
input's label and base_dir (given, not computed: the report shows them as
they are).  The design margin of a power-law specification is the one input
recorded outside "inputs"; it is moved by 20 points, and the line must name
it.
"""
import concurrent.futures
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

BIN, SRC = sys.argv[1], sys.argv[2]
P = os.path.join(SRC, "mission_profiles")
failures = []
passed = 0

TIGHT = """[{"id": "cep10", "quantity": "position_horizontal", "statistic": "cep", "limit_nmi": 0.01, "at_h": [10]},
 {"id": "hdg10", "quantity": "heading", "limit_deg": 1, "at_h": [10]}]"""
BOUNDED = """{"model": "power", "reference_arw_deg_per_sqrt_h": 0.01, "reference_cost": 1, "exponent": 1,
 "arw_bounds_deg_per_sqrt_h": [0.001, 1]}"""
CATALOG = """{"model": "catalog", "grades": [
  {"name": "A", "arw_deg_per_sqrt_h": 0.001, "cost": 100}, {"name": "B", "arw_deg_per_sqrt_h": 0.003, "cost": 40},
  {"name": "C", "arw_deg_per_sqrt_h": 0.01, "cost": 10}, {"name": "D", "arw_deg_per_sqrt_h": 0.03, "cost": 4}]}"""
REQS = """{"requirements": [
  {"id": "cep", "quantity": "position_horizontal", "statistic": "cep", "limit_nmi": 1, "window_h": [0, 8]},
  {"quantity": "heading", "limit_arcmin": 1.2, "at_h": [4, 8]}]}"""
COST = """{"model": "power", "reference_arw_deg_per_sqrt_h": 0.01, "reference_cost": 1, "exponent": 1}"""

CASES = [  # name, allocate arguments, its exit status
    ("default", [], 0),
    ("catalog", ["--cost", "cat.json"], 0),
    ("infeasible", ["--requirements", "tight.json", "--cost", "bounded.json"], 3),
    ("two", [os.path.join(P, "default.json"), os.path.join(P, "equator.json"),
             "--requirements", "reqs.json", "--cost", "cost.json"], 0),
]


def check(ok, what, detail=""):
    global passed
    if ok:
        passed += 1
    else:
        failures.append(f"{what}: {detail}" if detail else what)


def run(cwd, *args):
    p = subprocess.run([BIN, *args], cwd=cwd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def leaves(v, path="$"):
    """(path, container, key) of every value that is not an object or array."""
    if isinstance(v, dict):
        for k in v:
            yield from leaves_of(v, k, f"{path}.{k}")
    elif isinstance(v, list):
        for i in range(len(v)):
            yield from leaves_of(v, i, f"{path}[{i}]")


def leaves_of(container, key, path):
    x = container[key]
    if isinstance(x, (dict, list)):
        yield from leaves(x, path)
    else:
        yield path, container, key


def changed(x):
    if isinstance(x, bool):
        return not x
    if x is None:
        return 0
    if isinstance(x, (int, float)):
        return math.nextafter(float(x), math.inf)
    return x + "x"


def edits(doc):
    """(path, what the refusal must say, a function that edits a copy)."""
    power = "grades" not in doc
    for path, _, _ in list(leaves(doc)):
        last = path.rsplit(".", 1)[-1]
        if path == "$.arwalloc_version" or (path.startswith("$.inputs") and last in ("label", "base_dir")):
            continue
        named = path + ": "
        if path.startswith("$.inputs.") and last in ("text", "sha256"):
            named = path.rsplit(".", 1)[0] + ": sha256 '"  # the digest check names the input
        if path == "$.specification.design_margin_percent" and power:
            def edit(d, p=path):
                c, k = find(d, p)
                c[k] = c[k] + 20 if c[k] < 70 else c[k] - 20
            yield path, "design_margin_percent", edit
            continue

        def edit(d, p=path):
            c, k = find(d, p)
            c[k] = changed(c[k])
        yield path, named, edit
    # a member removed, one added
    yield ("$.optimality.method (removed)", '$.optimality: missing member "method"',
           lambda d: d["optimality"].pop("method"))
    yield ("$.report.requirements[0].share.x (removed)", "$.report.requirements[0].share.x: missing",
           lambda d: d["report"]["requirements"][0]["share"].pop("x"))
    yield "$.report.extra (added)", "$.report.extra: 1 is not in", lambda d: d["report"].__setitem__("extra", 1)


def find(doc, path):
    for p, c, k in leaves(doc):
        if p == path:
            return c, k
    raise KeyError(path)


def tamper_one(work, base, n, path, named, edit):
    doc = json.loads(json.dumps(base))
    edit(doc)
    name = f"t{n}.json"
    with open(os.path.join(work, name), "w") as f:
        json.dump(doc, f, indent=1)
    st, out, err = run(work, "report", name, "--output-dir", f"o{n}")
    lines = err.splitlines()
    ok = st == 2 and len(lines) == 1 and lines[0].startswith(f"arwalloc report: {name}: ")
    ok = ok and named in lines[0]
    left = os.path.exists(os.path.join(work, f"o{n}"))
    return path, ok and not left and out == "", f"exit {st}, stderr {err.strip()!r}, report left: {left}"


def main():
    tmp = tempfile.mkdtemp(prefix="arwalloc_tamper")
    try:
        for fname, text in (("tight.json", TIGHT), ("bounded.json", BOUNDED), ("cat.json", CATALOG),
                            ("reqs.json", REQS), ("cost.json", COST)):
            with open(os.path.join(tmp, fname), "w") as f:
                f.write(text)
        n = 0
        for case, args, want in CASES:
            work = os.path.join(tmp, case)
            os.mkdir(work)
            for fname in ("tight.json", "bounded.json", "cat.json", "reqs.json", "cost.json"):
                shutil.copy(os.path.join(tmp, fname), work)
            st, _, err = run(work, "allocate", *args, "--output-dir", "rep")
            check(st == want, f"{case}: allocate --output-dir", f"exit {st}, {err.strip()}")
            if st != want:
                continue
            with open(os.path.join(work, "rep", "result.json")) as f:
                base = json.load(f)
            # untouched: accepted, the same report
            st, _, err = run(work, "report", "rep/result.json", "--output-dir", "again")
            check(st == 0, f"{case}: the untouched result.json", f"exit {st}, {err.strip()}")
            for fname in ("report.html", "report.md", "result.json", "sigma.csv"):
                a = open(os.path.join(work, "rep", fname), "rb").read()
                b = open(os.path.join(work, "again", fname), "rb").read() if st == 0 else b""
                check(a == b, f"{case}: rebuilt {fname} differs")
            # every value changed in turn
            jobs = []
            with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
                for path, named, edit in edits(base):
                    n += 1
                    jobs.append(pool.submit(tamper_one, work, base, n, path, named, edit))
                count = 0
                for j in jobs:
                    path, ok, detail = j.result()
                    check(ok, f"{case}: {path} changed", detail)
                    count += 1
            check(count >= 40, f"{case}: only {count} values changed")
            # a member given twice, with the same value
            with open(os.path.join(work, "rep", "result.json")) as f:
                text = f.read()
            key = '"model":\t"closed"'
            check(key in text, f"{case}: {key!r} not found")
            with open(os.path.join(work, "twice.json"), "w") as f:
                f.write(text.replace(key, key + ",\n\t" + key, 1))
            st, _, err = run(work, "report", "twice.json", "--output-dir", "o_twice")
            check(st == 2 and err.strip() == "arwalloc report: twice.json: $.model: given twice: "
                  "the file was changed after it was written", f"{case}: a member given twice",
                  f"exit {st}, {err.strip()!r}")
    finally:
        shutil.rmtree(tmp)
    for f in failures:
        print("FAIL:", f)
    print(f"{passed} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
