#!/bin/sh
# tests/test_cost_input_cli.sh - a cost model outside the documented ranges
# (docs/requirements.md, "Cost model") is an input error of 'arwalloc
# allocate --cost FILE'.
#
# Usage: sh tests/test_cost_input_cli.sh /path/to/arwalloc
#
# Each bad cost file: exit status 2, exactly the expected one-line message
# (naming the file, the JSON path, the value and what is allowed) on stderr,
# nothing on stdout and no file left (once as given and once with -o in
# front, in an empty directory that must stay empty).

set -u
# shellcheck source=cli_lib.sh source-path=SCRIPTDIR
. "$(dirname "$0")/cli_lib.sh"

args_bin "$@"
temp_dir arwalloc_cost_input

# bad NAME MESSAGE COST-JSON: 'arwalloc allocate --cost FILE' with COST-JSON
# in FILE exits 2 with exactly "arwalloc allocate: FILE: MESSAGE".
n=0
bad() {
    n=$((n + 1))
    bad_file=$T/in/cost$n.json
    printf '%s\n' "$3" >"$bad_file"
    refuse allocate "$1" 2 "$bad_file: $2" --cost "$bad_file"
}

mkdir "$T/in"
POWER='"model": "power", "reference_arw_deg_per_sqrt_h": 0.01, "reference_cost": 1, "exponent": 1'
ARW_A='(allowed: 1e-9 to 1000 deg/sqrt(h))'

bad "reference_cost 1e308" \
    '$.reference_cost: 1e+308 is out of range (allowed: 0 to 1e15)' \
    '{"model": "power", "reference_arw_deg_per_sqrt_h": 0.01, "reference_cost": 1e308, "exponent": 1}'
bad "exponent 1e300" \
    '$.exponent: 1e+300 is out of range (allowed: 0.01 to 10)' \
    '{"model": "power", "reference_arw_deg_per_sqrt_h": 0.01, "reference_cost": 1, "exponent": 1e300}'
bad "bounds [0, 0]" \
    "\$.arw_bounds_deg_per_sqrt_h[1]: 0 is out of range $ARW_A" \
    "{$POWER, \"arw_bounds_deg_per_sqrt_h\": [0, 0]}"
bad "catalog grade cost 1e308" \
    '$.grades[0].cost: 1e+308 is out of range (allowed: 0 to 1e15)' \
    '{"model": "catalog", "grades": [{"name": "FOG-A", "arw_deg_per_sqrt_h": 0.0005, "cost": 1e308}]}'
bad "same_for axes whose bounds do not overlap" \
    '$.same_for: the bounds of x [0.001, 0.002] and y [0.003, 0.004] deg/sqrt(h) do not overlap (tied axes need a common ARW)' \
    "{$POWER, \"x\": {$POWER, \"arw_bounds_deg_per_sqrt_h\": [0.001, 0.002]},
 \"y\": {$POWER, \"arw_bounds_deg_per_sqrt_h\": [0.003, 0.004]}, \"same_for\": [\"x\", \"y\"]}"

finish
