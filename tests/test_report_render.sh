#!/bin/sh
# tests/test_report_render.sh - report.html renders in headless Chromium, and
# prints on A4.
#
# Usage: sh tests/test_report_render.sh /path/to/arwalloc /path/to/source
#
# A screenshot at 1240x1754 must not be one colour (PNG decoded with zlib
# and struct, tests/report/png_colours.py); an empty page, as a control,
# must be exactly one.  --print-to-pdf must give A4 pages (595 x 842 pt)
# and more than one of them.  Exit status 77 (a skip) when chromium is not
# installed; CI installs it (apt-get install chromium).

set -u
# shellcheck source=cli_lib.sh source-path=SCRIPTDIR
. "$(dirname "$0")/cli_lib.sh"
args_bin_src "$@"
CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$CHROMIUM" ]; then
    echo "test_report_render.sh: SKIP: chromium is not installed (apt-get install chromium)"
    exit 77
fi
temp_dir arwalloc_render

chrome() {
    # a private profile directory, so that runs do not share state
    HOME=$T "$CHROMIUM" --headless --no-sandbox --disable-gpu --user-data-dir="$T/profile" "$@" \
        >"$T/chrome.log" 2>&1
}

(cd "$T" && "$BIN" allocate "$SRC/mission_profiles/patrol_72h.json" \
    --requirements "$SRC/tests/report/patrol_requirements.json" \
    --cost "$SRC/tests/report/power_cost.json" --output-dir rep >/dev/null) || fail "allocate --output-dir"

chrome --screenshot="$T/shot.png" --window-size=1240,1754 "file://$T/rep/report.html"
if [ -s "$T/shot.png" ]; then pass; else fail "no screenshot: $(tail -2 "$T/chrome.log")"; fi
set -- $(python3 "$SRC/tests/report/png_colours.py" "$T/shot.png" 2>&1)
if [ "${1:-}" = 1240 ] && [ "${2:-}" = 1754 ] && [ "${3:-0}" -gt 16 ]; then pass; else
    fail "screenshot: width height colours = $*, expected 1240 1754 and more than 16 colours"; fi

printf '<!DOCTYPE html>\n<html><body style="background:#fff"></body></html>\n' >"$T/empty.html"
chrome --screenshot="$T/empty.png" --window-size=1240,1754 "file://$T/empty.html"
set -- $(python3 "$SRC/tests/report/png_colours.py" "$T/empty.png" 2>&1)
if [ "${3:-0}" = 1 ]; then pass; else fail "control: an empty page gives '$*', expected 1 colour"; fi

chrome --no-pdf-header-footer --print-to-pdf="$T/rep.pdf" "file://$T/rep/report.html"
if python3 - "$T/rep.pdf" <<'PY'
import re, sys
d = open(sys.argv[1], "rb").read()
boxes = re.findall(rb"/MediaBox\s*\[\s*0\s+0\s+([0-9.]+)\s+([0-9.]+)\s*\]", d)
a4 = [abs(float(w) - 595.28) < 1.5 and abs(float(h) - 841.89) < 1.5 for w, h in boxes]
print("pages:", len(boxes), "A4:", all(a4))
sys.exit(0 if d.startswith(b"%PDF") and len(boxes) >= 2 and all(a4) else 1)
PY
then pass; else fail "print-to-pdf: not A4 pages"; fi

finish
