#!/bin/sh
# tests/test_report_cli.sh - requirement reports: 'arwalloc allocate
# --output-dir DIR' and 'arwalloc report RESULT.json --output-dir DIR'.
#
# Usage: sh tests/test_report_cli.sh /path/to/arwalloc /path/to/source
#
# Well-formed XHTML and SVG (xmllint), the page's numbers equal
# result.json's, result.json's and sigma.csv's numbers against separate
# 'arwalloc predict' runs and hashlib (tests/report/*.py), a rebuilt report
# byte for byte the same, infeasible reports, --force and no-overwrite,
# failures that leave no report and no temporary directory (the directory
# listing before and after), a report undone when the output it goes with
# fails, the old spellings (--report, report -o and --output: the same
# report, and a note), and the exact one-line errors of 'arwalloc report'
# on bad files.
# Needs python3 and xmllint (Debian: libxml2-utils).

set -u
# shellcheck source=cli_lib.sh source-path=SCRIPTDIR
. "$(dirname "$0")/cli_lib.sh"

args_bin_src "$@"
command -v xmllint >/dev/null 2>&1 || {
    echo "test_report_cli.sh: xmllint not found (apt-get install libxml2-utils)" >&2; exit 2; }
CHECK="$SRC/tests/report/check_report.py"
PREDICT="$SRC/tests/report/check_predict.py"
P="$SRC/mission_profiles"

temp_dir arwalloc_report
W=$T/w
mkdir "$W"

# run ARGS...: arwalloc in $W; stdout $T/out, stderr $T/err, status $status
run() { run_in "$W" "$@"; }

# expect NAME STATUS: the last run's exit status
expect() {
    if [ "$status" -eq "$2" ]; then pass; else fail "$1: exit status $status, expected $2" "$(cat "$T/err")"; fi
}

# no_temp NAME: no temporary report directory left in $W
no_temp() {
    left=$(cd "$W" && ls -A | grep '^\.' || true)
    if [ -n "$left" ]; then fail "$1: temporary files left" "$left"; else pass; fi
}

# well_formed NAME DIR: xmllint on the page and on each of its SVGs, then
# the page-against-result.json and hashlib checks (check_report.py)
well_formed() {
    name=$1
    dir=$2
    shift 2
    for f in report.html report.md result.json sigma.csv; do
        [ -s "$dir/$f" ] || { fail "$name: $f missing or empty"; return; }
    done
    if xmllint --noout "$dir/report.html" 2>"$T/xerr"; then pass; else
        fail "$name: report.html is not well-formed" "$(head -3 "$T/xerr")"; fi
    rm -rf "$T/svg" && mkdir "$T/svg"
    if CHECK_SVG_DIR="$T/svg" python3 "$CHECK" "$dir" "$@" >"$T/pyout" 2>&1; then pass; else
        fail "$name: check_report.py" "$(tail -3 "$T/pyout")"; fi
    nsvg=0
    for s in "$T"/svg/*.svg; do
        [ -f "$s" ] || continue
        nsvg=$((nsvg + 1))
        if xmllint --noout "$s" 2>"$T/xerr"; then pass; else
            fail "$name: $(basename "$s") is not well-formed" "$(head -3 "$T/xerr")"; fi
    done
    [ "$nsvg" -ge 3 ] && pass || fail "$name: only $nsvg SVG plots"
}

# ---- the default mission ----
run allocate --output-dir rep --format json -o alloc.json
expect "allocate --output-dir" 0
[ -s "$T/out" ] && fail "allocate --output-dir -o: stdout not empty" || pass
[ -s "$T/err" ] && fail "allocate --output-dir: stderr not empty" "$(cat "$T/err")" || pass
well_formed "default mission" "$W/rep" "$P/default.json"
no_temp "default mission"
# result.json holds allocate's JSON keys unchanged
if python3 - "$W/alloc.json" "$W/rep/result.json" <<'PY'
import json, sys
a = json.load(open(sys.argv[1])); r = json.load(open(sys.argv[2]))
bad = [k for k in a if r.get(k) != a[k]]
extra = sorted(set(r) - set(a))
sys.exit(1 if bad or extra != ["inputs", "report"] else 0)
PY
then pass; else fail "result.json does not hold allocate's JSON keys unchanged"; fi
if python3 "$PREDICT" "$BIN" "$W/rep" 0 >"$T/pyout" 2>&1; then pass; else
    fail "default mission against predict" "$(tail -3 "$T/pyout")"; fi
# rebuilt from result.json alone (in another directory): the same files
mkdir "$W/elsewhere" && cp "$W/rep/result.json" "$W/elsewhere/r.json"
(cd "$W/elsewhere" && "$BIN" report r.json --output-dir again) >"$T/out" 2>"$T/err"
status=$?
expect "report r.json" 0
for f in report.html report.md result.json sigma.csv; do
    if cmp -s "$W/rep/$f" "$W/elsewhere/again/$f"; then pass; else fail "rebuilt $f differs"; fi
done
[ "$(ls -A "$W/elsewhere/again" | wc -l)" -eq 4 ] && pass || fail "report wrote $(ls -A "$W/elsewhere/again")"

# ---- the old spellings: the same report, with a note on stderr ----
note() { # NAME COMMAND OLD: stderr is exactly the note for OLD
    if [ "$(cat "$T/err")" = "arwalloc $2: $3 is now --output-dir; the old spelling still works" ]; then pass; else
        fail "$1: the note" "got: $(cat "$T/err")"; fi
}
run allocate --report old1 --format json
expect "allocate --report (old spelling)" 0
note "allocate --report" allocate --report
cmp -s "$W/old1/report.md" "$W/rep/report.md" && cmp -s "$W/old1/result.json" "$W/rep/result.json" &&
    pass || fail "allocate --report does not write the --output-dir report"
for old in -o --output; do
    (cd "$W/elsewhere" && "$BIN" report r.json "$old" "again$old") >"$T/out" 2>"$T/err"
    status=$?
    expect "report $old DIR (old spelling)" 0
    note "report $old" report "$old"
    diff -r "$W/elsewhere/again" "$W/elsewhere/again$old" >/dev/null && pass ||
        fail "report $old DIR does not write the --output-dir report"
done
run report rep/result.json -o x --output-dir y
expect_err "old and new spelling together" 2 "arwalloc report: -o is now --output-dir; the old spelling still works
arwalloc report: --output-dir: given more than once"
[ -e "$W/x" ] || [ -e "$W/y" ] && fail "old and new spelling together wrote a report" || pass
rm -rf "$W/old1"

# ---- two profiles, shared requirements and cost files ----
cat >"$W/reqs.json" <<'J'
{"requirements": [
  {"id": "cep24", "quantity": "position_horizontal", "statistic": "cep", "limit_nmi": 2, "window_h": [0, 24]},
  {"id": "hdg", "quantity": "heading", "limit_arcmin": 1.2, "at_h": [12, 24]},
  {"id": "pn", "quantity": "position_north", "statistic": "2sigma", "limit_km": 6, "window_h": [2, 20]},
  {"id": "tilt", "quantity": "tilt_east", "statistic": {"probability": 0.95}, "limit_arcsec": 40, "at_h": [6]}
]}
J
cat >"$W/cost.json" <<'J'
{"model": "power", "reference_arw_deg_per_sqrt_h": 0.01, "reference_cost": 1, "exponent": 1}
J
run allocate "$P/patrol_72h.json" "$P/equator.json" --requirements reqs.json --cost cost.json --output-dir two
expect "allocate two profiles --output-dir" 0
well_formed "two profiles" "$W/two" "$P/patrol_72h.json" "$P/equator.json" "$W/reqs.json" "$W/cost.json"
if python3 "$PREDICT" "$BIN" "$W/two" 0 "$P/patrol_72h.json" >"$T/pyout" 2>&1; then pass; else
    fail "patrol against predict" "$(tail -3 "$T/pyout")"; fi
if python3 "$PREDICT" "$BIN" "$W/two" 1 "$P/equator.json" >"$T/pyout" 2>&1; then pass; else
    fail "equator against predict" "$(tail -3 "$T/pyout")"; fi
# the attitude plot draws heading as a compass reads it: the patrol's legs at
# 275, 300 and 350 deg show there (read back through the y-axis ticks, whose
# labels sit 4 px below their lines), every point within 0 to 360
if python3 - "$W/two/report.html" "$P/patrol_72h.json" >"$T/pyout" 2>&1 <<'PY'; then pass; else
import json, re, sys
svg = re.findall(r"<svg.*?</svg>", open(sys.argv[1]).read(), re.S)[0]
ticks = [(float(y) - 4.0, float(v)) for y, v in re.findall(r'<text x="66.00" y="([0-9.]+)" text-anchor="end">(-?[0-9.]+)</text>', svg)]
(y0, v0), (y1, v1) = ticks[0], ticks[-1]
path = re.search(r'stroke="#0072B2"[^>]* d="([^"]*)"', svg).group(1)
ys = [float(y) for y in re.findall(r"[ML][0-9.]+ ([0-9.]+)", path)]
vals = [v0 + (y - y0) * (v1 - v0) / (y1 - y0) for y in ys]
assert min(vals) >= -1.0 and max(vals) <= 361.0, (min(vals), max(vals))
want = {s.get("heading_deg", 0) % 360 for s in json.load(open(sys.argv[2]))["attitude"]["segments"]}
for h in (275, 300, 350):
    if h in want:
        assert any(abs(v - h) < 2.0 for v in vals), (h, sorted(set(round(v) for v in vals)))
PY
    fail "attitude plot heading 0 to 360" "$(tail -3 "$T/pyout")"; fi

# ---- user text is literal text in report.md: markup escaped, tables whole ----
cat >"$W/odd.json" <<'J'
[{"id": "<b>x|y*z</b>", "quantity": "heading", "limit_deg": 0.05, "at_h": [10]},
 {"id": "a_b", "quantity": "tilt_east", "limit_arcsec": 40, "at_h": [10]}]
J
run allocate --requirements odd.json --output-dir odd
expect "allocate with odd ids --output-dir" 0
if python3 - "$W/odd/report.md" >"$T/pyout" 2>&1 <<'PY'; then pass; else
import re, sys
md = open(sys.argv[1]).read()
assert "<b>" not in md and "&lt;b&gt;x\\|y\\*z&lt;/b&gt;" in md, [l for l in md.splitlines() if "x" in l and "y" in l][:3]
assert "a_b" in md   # an underscore inside a word stays as it is
for table in re.findall(r"(?:^\|.*\n)+", md, re.M):
    rows = table.splitlines()
    cells = [len(re.findall(r"(?<!\\)\|", r)) for r in rows]
    assert len(set(cells)) == 1, rows
PY
    fail "report.md escapes user text" "$(tail -3 "$T/pyout")"; fi

# ---- infeasible: exit 3, and a report that says so ----
cat >"$W/tight.json" <<'J'
[{"id": "cep10", "quantity": "position_horizontal", "statistic": "cep", "limit_nmi": 0.01, "at_h": [10]},
 {"id": "hdg10", "quantity": "heading", "limit_deg": 1, "at_h": [10]}]
J
cat >"$W/bounded.json" <<'J'
{"model": "power", "reference_arw_deg_per_sqrt_h": 0.01, "reference_cost": 1, "exponent": 1,
 "arw_bounds_deg_per_sqrt_h": [0.001, 1]}
J
run allocate --requirements tight.json --cost bounded.json --output-dir inf
expect "infeasible --output-dir" 3
well_formed "infeasible" "$W/inf"
if grep -q 'data-field="feasible" data-value="false">INFEASIBLE' "$W/inf/report.html" &&
   grep -q '^\*\*INFEASIBLE\*\*' "$W/inf/report.md" &&
   grep -q 'data-field="requirements.best_achievable"' "$W/inf/report.html"; then pass; else
    fail "the infeasible report does not say so"; fi
run report inf/result.json --output-dir inf2
expect "report of an infeasible result" 0
cmp -s "$W/inf/report.html" "$W/inf2/report.html" && pass || fail "rebuilt infeasible report differs"

# ---- no overwrite without --force; --force replaces a report directory only ----
listing "$W" >"$T/before"
run allocate --output-dir two
expect_err "existing DIR" 2 "arwalloc allocate: --output-dir: 'two' already exists (use --force to overwrite it)"
unchanged "existing DIR" "$W" "$T/before"
run report rep/result.json --output-dir two
expect_err "report: existing DIR" 2 "arwalloc report: --output-dir: 'two' already exists (use --force to overwrite it)"
unchanged "report: existing DIR" "$W" "$T/before"
run report rep/result.json --output-dir two --force
expect "report --force" 0
cmp -s "$W/rep/report.md" "$W/two/report.md" && pass || fail "--force did not replace the report"
[ "$(ls -A "$W/two" | wc -l)" -eq 4 ] && pass || fail "--force left $(ls -A "$W/two")"
no_temp "--force"
run allocate "$P/patrol_72h.json" "$P/equator.json" --requirements reqs.json --cost cost.json --output-dir two --force
expect "allocate --force" 0
grep -q equator "$W/two/report.md" && [ "$(ls -A "$W/two" | wc -l)" -eq 4 ] && pass ||
    fail "allocate --force did not replace the report"
no_temp "allocate --force"
mkdir "$W/notes" && echo keep >"$W/notes/todo.txt"
listing "$W" >"$T/before"
run allocate --output-dir notes --force
expect_err "--force on a foreign directory" 2 \
    "arwalloc allocate: --output-dir: 'notes' is not a report directory: it holds 'todo.txt' (--force replaces only report.html, report.md, result.json and sigma.csv)"
unchanged "--force on a foreign directory" "$W" "$T/before"
echo data >"$W/plain"
run allocate --output-dir plain --force
expect_err "--force on a file" 2 \
    "arwalloc allocate: --output-dir: 'plain' is not a directory (allowed: a new directory, or with --force a report directory)"

# ---- failures leave no report and nothing temporary ----
listing "$W" >"$T/before"
run allocate --output-dir plain/sub
expect_err "parent is a file" 2 "arwalloc allocate: --output-dir: cannot create 'plain/sub': Not a directory (allowed: a new directory in an existing one)"
run report rep/result.json --output-dir nodir/sub
expect_err "report: no parent" 2 "arwalloc report: --output-dir: cannot create 'nodir/sub': No such file or directory (allowed: a new directory in an existing one)"
run allocate --output-dir ""
expect_err "an empty name" 2 "arwalloc allocate: --output-dir: '' is not a directory name (allowed: a new directory in an existing one)"
run allocate --output-dir new --requirements nope.json
expect_err "a bad input" 2 "arwalloc allocate: --requirements: cannot open 'nope.json': No such file or directory"
unchanged "bad input" "$W" "$T/before"
# writing fails part-way: the file size limit lets result.json through and stops sigma.csv
sum_before=$(cat "$W"/rep/* | cksum)
(cd "$W" && trap '' XFSZ && ulimit -f 32 && exec "$BIN" allocate --output-dir part) >"$T/out" 2>"$T/err"
status=$?
expect_err "write fails part-way" 1 "arwalloc allocate: --output-dir: cannot write 'part/sigma.csv': File too large"
[ -e "$W/part" ] && fail "a half report was left" || pass
(cd "$W" && trap '' XFSZ && ulimit -f 32 && exec "$BIN" report rep/result.json --output-dir rep --force) >"$T/out" 2>"$T/err"
status=$?
expect_err "write fails part-way with --force" 1 "arwalloc report: --output-dir: cannot write 'rep/sigma.csv': File too large"
[ "$(cat "$W"/rep/* | cksum)" = "$sum_before" ] && pass || fail "a failed --force changed the old report"
unchanged "failures" "$W" "$T/before"
# the output the report goes with fails (-o on a full device): the report is
# undone, a new one removed and a replaced one put back
if [ -c /dev/full ]; then
    run allocate --output-dir full -o /dev/full --force
    expect_err "-o fails after the report" 1 "arwalloc allocate: -o: cannot write '/dev/full': No space left on device"
    run allocate "$P/equator.json" --output-dir rep -o /dev/full --force
    expect_err "-o fails after the report with --force" 1 "arwalloc allocate: -o: cannot write '/dev/full': No space left on device"
    unchanged "-o fails after the report" "$W" "$T/before"
fi

# ---- arwalloc report on bad input: one line, exit 2, nothing written ----
run report
expect_err "no file" 2 "arwalloc report: no RESULT.json given (allowed: the result.json of 'arwalloc allocate --output-dir DIR')"
run report rep/result.json
expect_err "no --output-dir" 2 "arwalloc report: --output-dir: missing (allowed: a new directory in an existing one)"
run report nope.json --output-dir out
expect_err "missing file" 2 "arwalloc report: 'nope.json': cannot open: No such file or directory"
printf '{"feasible": true,\n  "model": }\n' >"$W/bad.json"
run report bad.json --output-dir out
expect_err "malformed" 2 "arwalloc report: bad.json:2:12: malformed JSON (allowed: the result.json that 'arwalloc allocate --output-dir' writes)"
python3 - "$W/rep/result.json" "$W/tampered.json" "$W/noinputs.json" "$W/badarw.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t = json.loads(json.dumps(r))
t["inputs"]["profiles"][0]["text"] = t["inputs"]["profiles"][0]["text"].replace("39.9121", "39.9122")
json.dump(t, open(sys.argv[2], "w"), indent=1)
n = dict(r); del n["inputs"]
json.dump(n, open(sys.argv[3], "w"))
b = json.loads(json.dumps(r)); b["arw_deg_per_sqrt_h"]["y"] = -1
json.dump(b, open(sys.argv[4], "w"))
PY
good=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["inputs"]["profiles"][0]["sha256"][:16])' "$W/rep/result.json")
now=$(python3 -c 'import json,sys,hashlib; print(hashlib.sha256(json.load(open(sys.argv[1]))["inputs"]["profiles"][0]["text"].encode()).hexdigest()[:16])' "$W/tampered.json")
run report tampered.json --output-dir out
expect_err "tampered input" 2 "arwalloc report: tampered.json: \$.inputs.profiles[0]: sha256 '$good...' does not match the embedded text (sha256 $now...): the file was changed after it was written"
run report noinputs.json --output-dir out
expect_err "no inputs" 2 "arwalloc report: noinputs.json: \$: missing member \"inputs\" (allowed: the result.json that 'arwalloc allocate --output-dir' writes)"
run report badarw.json --output-dir out
expect_err "bad ARW" 2 "arwalloc report: badarw.json: \$.arw_deg_per_sqrt_h: y: -1 is out of range (allowed: > 0 deg/sqrt(h))"
# values that are not those the embedded inputs give: the allocation is run
# again, and the first difference is named (tests/test_report_tamper.py
# changes every value in turn)
python3 - "$W/rep/result.json" "$W/limit.json" "$W/margin.json" "$W/rowid.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t = json.loads(json.dumps(r)); t["requirements"][0]["limit"] = 0.55
json.dump(t, open(sys.argv[2], "w"), indent=1)
t = json.loads(json.dumps(r)); t["specification"]["design_margin_percent"] = 30
json.dump(t, open(sys.argv[3], "w"), indent=1)
t = json.loads(json.dumps(r)); t["requirements"][1]["id"] = "other"
json.dump(t, open(sys.argv[4], "w"), indent=1)
PY
run report limit.json --output-dir out
expect_err "changed limit" 2 "arwalloc report: limit.json: \$.requirements[0].limit: 0.55 is not what the embedded inputs give (0.5): the file was changed after it was written"
run report margin.json --output-dir out
if [ "$status" -eq 2 ] && grep -q '^arwalloc report: margin.json: \$\.specification\.arw_deg_per_sqrt_h\.x: .* is not what the embedded inputs give at design_margin_percent 30 (.*): the file was changed after it was written$' "$T/err"; then
    pass; else fail "changed design margin: exit $status" "$(cat "$T/err")"; fi
id1=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["requirements"][1]["id"])' "$W/rep/result.json")
run report rowid.json --output-dir out
expect_err "changed row id" 2 "arwalloc report: rowid.json: \$.requirements[1].id: 'other' of profile 'default' is not the inputs' requirement '$id1' of 'default'"
[ -e "$W/out" ] && fail "a changed value left a report" || pass
# ---- an attitude CSV: recorded by path and SHA-256, checked again on rebuild ----
mkdir "$W/csvp"
python3 - "$W/csvp" <<'PY'
import json, math, sys
d = sys.argv[1]
with open(d + "/att.csv", "w") as f:
    f.write("time_s,heading_deg,pitch_deg,roll_deg\n")
    for i in range(0, 7200, 10):
        f.write("%d,%.6f,%.6f,%.6f\n" % (i, 30 + 20 * math.sin(i / 900.0), 1.0, -2.0 * math.sin(i / 60.0)))
json.dump({"name": "csv_case", "latitude_deg": 45, "duration_h": 2,
           "attitude": {"samples_csv": "att.csv"},
           "requirements": [{"id": "hdg", "quantity": "heading", "limit_arcmin": 1, "at_h": [2]},
                            {"id": "pos", "quantity": "position_horizontal", "limit_m": 800,
                             "window_h": [0.5, 2]}],
           "cost": {"model": "power", "reference_arw_deg_per_sqrt_h": 0.01, "reference_cost": 1,
                    "exponent": 1}}, open(d + "/p.json", "w"))
PY
run allocate csvp/p.json --output-dir csvrep
expect "allocate --output-dir with an attitude CSV" 0
well_formed "attitude CSV" "$W/csvrep" "$W/csvp/p.json"
csvsum=$(python3 -c 'import hashlib,sys; print(hashlib.sha256(open(sys.argv[1],"rb").read()).hexdigest())' "$W/csvp/att.csv")
grep -q "$csvsum" "$W/csvrep/report.html" && grep -q "$csvsum" "$W/csvrep/report.md" && pass ||
    fail "the attitude CSV's SHA-256 is not in the report"
run report csvrep/result.json --output-dir csvagain
expect "report with an unchanged attitude CSV" 0
cmp -s "$W/csvrep/report.html" "$W/csvagain/report.html" && pass || fail "rebuilt CSV report differs"
sed -i "s/^10,/10.5,/" "$W/csvp/att.csv"
nowsum=$(python3 -c 'import hashlib,sys; print(hashlib.sha256(open(sys.argv[1],"rb").read()).hexdigest()[:16])' "$W/csvp/att.csv")
run report csvrep/result.json --output-dir csvbad
expect_err "changed attitude CSV" 2 "arwalloc report: csvp/p.json: attitude CSV '$W/csvp/att.csv': sha256 $nowsum... is not the recorded $(echo "$csvsum" | cut -c1-16)...: the file changed after the report was made"
[ -e "$W/csvbad" ] && fail "a changed CSV left a report" || pass
python3 - "$W/csvrep/result.json" "$W/nocsv.json" "$W/rep/result.json" "$W/extracsv.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
r["inputs"]["profiles"][0]["attitude_csv"] = None
json.dump(r, open(sys.argv[2], "w"))
d = json.load(open(sys.argv[3]))
d["inputs"]["profiles"][0]["attitude_csv"] = {"path": "/x.csv", "sha256": "0" * 64}
json.dump(d, open(sys.argv[4], "w"))
PY
run report nocsv.json --output-dir csvbad
expect_err "attitude CSV record removed" 2 "arwalloc report: csvp/p.json: \$.inputs.profiles[0].attitude_csv: missing, but the profile reads an attitude CSV (allowed: the record that 'arwalloc allocate --output-dir' writes)"
run report extracsv.json --output-dir csvbad
expect_err "attitude CSV record added" 2 "arwalloc report: default mission: \$.inputs.profiles[0].attitude_csv: given, but the profile reads no attitude CSV (allowed: the record that 'arwalloc allocate --output-dir' writes)"
[ -e "$W/csvbad" ] && fail "a bad CSV record left a report" || pass

run report rep/result.json rep/result.json --output-dir out
expect_err "two files" 2 "arwalloc report: 'rep/result.json': more than one result file (allowed: one RESULT.json)"
[ -e "$W/out" ] && fail "a bad input left a report" || pass
no_temp "bad input"

finish
