#!/usr/bin/env python3
"""check_report.py DIR [SOURCE_FILE ...] - the numbers of a report directory.

Checks, with Python's own parsers (independent of the C code that wrote
the files):
  - report.html is XHTML that xml.etree parses; each inline <svg> parses on
    its own as well;
  - every data-value in report.html equals the number at its data-field in
    result.json (exactly: both are printed to round-trip);
  - the mission table equals the embedded profiles' latitude and duration;
  - deg/h/sqrt(Hz) = deg/sqrt(h) * sqrt(3600 s/h) = 60 x;
  - each gyro's shares add up to 1; closed against exact within 1e-9 and the
    relative difference as stated; margins = 100 (limit - predicted) / limit;
  - the report's closed values equal allocate's predicted within 1e-9;
  - every SVG is also written to $CHECK_SVG_DIR/plotN.svg when that is set
    (for xmllint);
  - every SHA-256 in result.json (and in the page) is hashlib's digest of
    the embedded text, and of the SOURCE_FILEs given (in input order);
  - sigma.csv has the expected columns and one row per curve point.
Prints "ok: N checks" or the first failure, exit status 1.
"""
import csv
import hashlib
import json
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

NS = "{http://www.w3.org/1999/xhtml}"
checks = 0


def fail(msg):
    print("check_report: FAIL: " + msg)
    sys.exit(1)


def check(cond, msg):
    global checks
    checks += 1
    if not cond:
        fail(msg)


def close(a, b, rel, what):
    check(math.isfinite(a) and math.isfinite(b) and abs(a - b) <= rel * max(abs(a), abs(b), 1e-300),
          "%s: %.17g against %.17g" % (what, a, b))


d = sys.argv[1]
sources = sys.argv[2:]
res = json.load(open(os.path.join(d, "result.json")))
html_text = open(os.path.join(d, "report.html"), encoding="utf-8").read()
check(html_text.startswith("<!DOCTYPE html>"), "report.html starts with <!DOCTYPE html>")
root = ET.fromstring(html_text.split("\n", 1)[1])
check(root.tag == NS + "html", "the root is an XHTML html element")

svgs = re.findall(r"<svg\b.*?</svg>", html_text, re.S)
n_req = len(res["requirements"])
n_prof = len(res["inputs"]["profiles"])
check(len(svgs) == n_prof + n_req + 1, "%d inline svg, expected %d" % (len(svgs), n_prof + n_req + 1))
for i, s in enumerate(svgs):
    try:
        e = ET.fromstring(s)
    except ET.ParseError as ex:
        fail("svg %d does not parse: %s" % (i, ex))
    check(e.tag == "{http://www.w3.org/2000/svg}svg", "svg %d is an SVG element" % i)
    if os.environ.get("CHECK_SVG_DIR"):  # for xmllint
        with open(os.path.join(os.environ["CHECK_SVG_DIR"], "plot%d.svg" % i), "w", encoding="utf-8") as f:
            f.write(s)

profiles = [json.loads(p["text"]) for p in res["inputs"]["profiles"]]
inputs = list(res["inputs"]["profiles"]) + [x for x in (res["inputs"]["requirements"], res["inputs"]["cost"]) if x]


def lookup(field, idx, axis):
    parts = field.split(".")
    if parts[0] == "inputs" and parts[1] == "profiles":
        return profiles[idx][parts[2]]
    if field == "inputs.sha256":
        return inputs[idx]["sha256"]
    if field == "inputs.attitude_csv.sha256":
        return res["inputs"]["profiles"][idx]["attitude_csv"]["sha256"]
    node = res
    for p in parts:
        node = node[p]
        if isinstance(node, list):
            node = node[idx]
    if axis is not None:
        node = node[axis]
    return node


n_values = 0
for e in root.iter():
    f = e.get("data-field")
    if f is None:
        continue
    idx = int(e.get("data-req")) if e.get("data-req") is not None else None
    axis = e.get("data-axis")
    want = lookup(f, idx, axis)
    v = e.get("data-value")
    if v is None:
        check(e.text == want, "%s: page shows %r, result.json %r" % (f, e.text, want))
    elif isinstance(want, bool):
        check(v == ("true" if want else "false"), "%s[%s]: %s against %s" % (f, idx, v, want))
    else:
        check(float(v) == want, "%s[%s].%s: page %s, result.json %.17g" % (f, idx, axis, v, want))
    n_values += 1
check(n_values > 10 * n_req, "the page has %d data values" % n_values)

for a in "xyz":
    k = res["arw_deg_per_sqrt_h"][a]
    close(res["arw_deg_per_h_per_sqrt_hz"][a], k * math.sqrt(3600.0), 1e-15, "deg/h/sqrt(Hz) of " + a)

for i, (r, w) in enumerate(zip(res["requirements"], res["report"]["requirements"])):
    check(r["id"] == w["id"] and r["profile"] == w["profile"], "report row %d is requirement %d" % (i, i))
    close(sum(w["share"].values()), 1.0, 1e-12, "shares of %s" % r["id"])
    check(all(0 <= s <= 1 for s in w["share"].values()), "shares of %s in [0, 1]" % r["id"])
    close(w["exact"], w["predicted"], 1e-9, "closed against exact, " + r["id"])
    rd = abs(w["predicted"] - w["exact"]) / max(abs(w["predicted"]), abs(w["exact"]))
    check(abs(rd - w["relative_difference"]) <= 1e-15, "relative difference of " + r["id"])
    close(w["predicted"], r["predicted"], 1e-9, "report against allocate, " + r["id"])
    close(r["margin_percent"] + 100.0, 100.0 * (r["limit"] - r["predicted"]) / r["limit"] + 100.0, 1e-12,
          "margin of " + r["id"])
    for a in "xyz":
        close(w["worse_margin_percent"][a] + 100.0,
              100.0 * (r["limit"] - w["worse_predicted"][a]) / r["limit"] + 100.0, 1e-12, "worse margin")
        check(w["worse_predicted"][a] >= w["predicted"] * (1 - 1e-12), "a worse gyro is not better")

for x in inputs:
    h = hashlib.sha256(x["text"].encode("utf-8")).hexdigest()
    check(h == x["sha256"], "sha256 of the embedded " + x["label"])
    check(len(x["text"].encode("utf-8")) == x["bytes"], "bytes of " + x["label"])
for x in res["inputs"]["profiles"]:  # an attitude CSV is recorded by path and digest
    csv_in = x["attitude_csv"]
    if csv_in is not None:
        check(hashlib.sha256(open(csv_in["path"], "rb").read()).hexdigest() == csv_in["sha256"],
              "sha256 of the attitude CSV " + csv_in["path"])
for path, x in zip(sources, inputs):
    check(hashlib.sha256(open(path, "rb").read()).hexdigest() == x["sha256"], "sha256 of " + path)

rows = list(csv.reader(open(os.path.join(d, "sigma.csv"))))
check(rows[0] == ["profile", "time_h", "attitude_heading_deg", "attitude_pitch_deg", "attitude_roll_deg",
                  "position_east_m", "position_north_m", "position_horizontal_m", "velocity_east_mps",
                  "velocity_north_mps", "velocity_horizontal_mps", "heading_deg", "tilt_east_deg",
                  "tilt_north_deg"], "sigma.csv header")
check(len(rows) == 1 + 241 * n_prof, "sigma.csv has %d rows" % len(rows))
print("ok: %d checks" % checks)
