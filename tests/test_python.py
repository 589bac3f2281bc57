#!/usr/bin/env python3
"""The Python module (python/arwalloc) against the CLI.

Usage: test_python.py LIBARWALLOC.so ARWALLOC_CLI SOURCE_DIR

predict, allocate and validate through the module must give the numbers the
CLI's --format json gives for the same inputs (the library is the same, so
they are expected bit for bit; compared to 1e-12 relative), and bad input
must raise ArwallocError with the line the CLI prints.  Also: the ctypes
struct mirrors against the C compiler's sizes and offsets, and a scratch
'cmake --install' imported from its own prefix.

Skips (exit 0, "0 passed, 0 failed, 1 skipped") only when no python3 with
numpy is found.  Prints "N passed, M failed" last.
"""

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))


def find_numpy_python():
    """Re-run under Debian's python3 when this interpreter has no numpy (a
    pyenv or venv python3 first in PATH does not see python3-numpy)."""
    try:
        import numpy  # noqa: F401
        return
    except ImportError:
        pass
    if os.environ.get("ARW_TEST_PYTHON_REEXEC") != "1":
        for cand in ("/usr/bin/python3", "/usr/local/bin/python3"):
            if not os.path.exists(cand) or os.path.realpath(cand) == os.path.realpath(
                    sys.executable):
                continue
            if subprocess.call([cand, "-c", "import numpy"], stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL) == 0:
                print("test_python: %s has no numpy; running under %s" % (sys.executable, cand))
                sys.stdout.flush()
                env = dict(os.environ, ARW_TEST_PYTHON_REEXEC="1")
                os.execve(cand, [cand] + sys.argv, env)
    print("test_python: numpy is not installed (Debian: apt-get install python3-numpy): "
          "skipped")
    print("0 passed, 0 failed, 1 skipped")
    sys.exit(0)


if len(sys.argv) != 4:
    sys.exit("usage: test_python.py LIBARWALLOC.so ARWALLOC_CLI SOURCE_DIR")
LIB, CLI, SRC = (os.path.abspath(a) for a in sys.argv[1:])
find_numpy_python()

import numpy as np  # noqa: E402

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
os.environ["PYTHONDONTWRITEBYTECODE"] = "1"
sys.path.insert(0, os.path.join(SRC, "python"))
import arwalloc  # noqa: E402

PROFILES = os.path.join(SRC, "mission_profiles")
REL = 1e-12
passed = failed = skipped = 0
exact_numbers = total_numbers = 0
tmp = tempfile.mkdtemp(prefix="arw_test_python_")


class Fail(Exception):
    pass


def check(name, fn):
    global passed, failed, skipped
    try:
        r = fn()
    except Fail as e:
        failed += 1
        print("FAIL %s: %s" % (name, e))
    except Exception:
        failed += 1
        print("FAIL %s: exception" % name)
        traceback.print_exc(file=sys.stdout)
    else:
        if r == "skip":
            skipped += 1
            print("skip %s" % name)
        else:
            passed += 1
            print("ok   %s" % name)
    sys.stdout.flush()


def expect(cond, what):
    if not cond:
        raise Fail(what)


def close(got, want, what):
    """got (module) against want (CLI JSON) to REL relative; None in the
    JSON stands for NaN."""
    global exact_numbers, total_numbers
    g = np.asarray(got, dtype=np.float64).ravel()
    w = np.asarray([math.nan if x is None else x for x in np.ravel(np.asarray(want, dtype=object))],
                   dtype=np.float64)
    expect(g.shape == w.shape, "%s: %d numbers, the CLI has %d" % (what, g.size, w.size))
    both_nan = np.isnan(g) & np.isnan(w)
    ok = both_nan | (np.abs(g - w) <= REL * np.maximum(np.abs(g), np.abs(w)))
    if not np.all(ok):
        k = int(np.argmin(ok))
        raise Fail("%s[%d]: module %r, CLI %r" % (what, k, g[k], w[k]))
    total_numbers += g.size
    exact_numbers += int(np.sum(both_nan | (g == w)))


def run_cli(*args, status=0):
    r = subprocess.run([CLI] + [str(a) for a in args], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True)
    expect(r.returncode == status, "arwalloc %s: exit %d (expected %d): %s" % (
        " ".join(map(str, args)), r.returncode, status, r.stderr.strip()))
    return r


def cli_json(*args, status=0):
    return json.loads(run_cli(*args, "--format", "json", status=status).stdout)


lib = arwalloc.load_library(LIB)

# ---- the library and the struct mirrors ----


def t_library():
    expect(lib.version == arwalloc.__version__, "library %s, module %s" % (
        lib.version, arwalloc.__version__))
    expect(arwalloc.load_library(LIB) is lib, "a second load is not the cached library")
    expect(arwalloc.load_library() is lib and arwalloc.version() == lib.version,
           "load_library(PATH) did not become the default")
    try:
        arwalloc.load_library(os.path.join(tmp, "no", "libarwalloc.so"))
    except arwalloc.LibraryNotFoundError as e:
        expect("cannot load" in str(e), "message: %s" % e)
    else:
        raise Fail("a missing library loaded")


def t_layout():
    cc = shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")
    if not cc:
        return "skip"
    lay = arwalloc._lib.layout()
    lines = ["#include <stddef.h>", "#include <stdio.h>", "#include <arwalloc/arwalloc.h>",
             "int main(void) {"]
    for name, (size, fields) in lay.items():
        lines.append('printf("%s . %%zu\\n", sizeof(%s));' % (name, name))
        for f in fields:
            lines.append('printf("%s %s %%zu\\n", offsetof(%s, %s));' % (name, f, name, f))
    lines += ["return 0;", "}"]
    c = os.path.join(tmp, "layout.c")
    exe = os.path.join(tmp, "layout")
    with open(c, "w") as f:
        f.write("\n".join(lines) + "\n")
    subprocess.check_call([cc, "-std=c11", "-I", os.path.join(SRC, "include"), c, "-o", exe])
    got = {}
    for line in subprocess.check_output([exe], universal_newlines=True).splitlines():
        s, f, v = line.split()
        got[(s, f)] = int(v)
    for name, (size, fields) in lay.items():
        expect(got[(name, ".")] == size, "sizeof(%s): C %d, ctypes %d" % (
            name, got[(name, ".")], size))
        for f, off in fields.items():
            expect(got[(name, f)] == off, "offsetof(%s, %s): C %d, ctypes %d" % (
                name, f, got[(name, f)], off))


check("library: load, version, a missing path", t_library)
check("layout: every ctypes mirror has the C compiler's size and offsets", t_layout)

# ---- predict ----


def compare_prediction(p, cli, axes=("x", "y", "z")):
    close(p.times_h, cli["times_h"], "times_h")
    expect(p.model == cli["model"], "model")
    close(p.latitude_deg, cli["latitude_deg"], "latitude_deg")
    expect(tuple(p.axes) == tuple(axes) and tuple(cli["arw_deg_per_sqrt_h"]) == tuple(axes),
           "axes %s / %s" % (p.axes, list(cli["arw_deg_per_sqrt_h"])))
    close(p.arw_deg_per_sqrt_h, [cli["arw_deg_per_sqrt_h"][a] for a in axes], "arw")
    expect(set(p.sigma) == set(cli["sigma"]) == set(arwalloc.QUANTITIES), "sigma keys")
    for q in arwalloc.QUANTITIES:
        close(p[q], cli["sigma"][q], "sigma." + q)
        for i, a in enumerate(axes):
            close(p.share[q][:, i], cli["share"][q][a], "share.%s.%s" % (q, a))
            close(p.sensitivity[q][:, i], cli["sensitivity"][q][a],
                  "sensitivity.%s.%s" % (q, a))
    for key in ("position_en_m2", "velocity_en_m2ps2"):
        close(p.covariance[key], cli["covariance"][key], "covariance." + key)
    if "attitude_deg" in cli:
        expect(p.attitude_deg is not None, "attitude_deg missing")
        for k in ("heading", "pitch", "roll"):
            close(p.attitude_deg[k], cli["attitude_deg"][k], "attitude_deg." + k)
    expect((cli.get("attitude") == "profile") == (p.attitude == "profile"), "attitude")
    if "profile" in cli:
        expect(p.profile["name"] == cli["profile"]["name"], "profile name")
        close(p.profile["duration_h"], cli["profile"]["duration_h"], "profile duration")


def t_predict_default():
    p = arwalloc.predict(library=lib)
    compare_prediction(p, cli_json("predict"))
    expect(len(p.times_h) == 61, "61 report times, got %d" % len(p.times_h))


def t_predict_options():
    args = ["--latitude-deg", "60", "--duration-h", "72", "--step-min", "30", "--arw",
            "0.002,0.002,0.004", "--heading-deg", "30", "--pitch-deg", "5", "--roll-deg", "-3"]
    p = arwalloc.predict(latitude_deg=60, duration_h=72, step_min=30,
                         arw_deg_per_sqrt_h=[0.002, 0.002, 0.004], heading_deg=30,
                         pitch_deg=5, roll_deg=-3, library=lib)
    compare_prediction(p, cli_json("predict", *args))


def t_predict_enu_times():
    p = arwalloc.predict(arw_enu_deg_per_sqrt_h=(0.001, 0.002, 0.003),
                         times_h=np.array([0, 0.5, 3, 10, 7.25]), latitude_deg=-35.5,
                         library=lib)
    cli = cli_json("predict", "--arw-enu", "0.001,0.002,0.003", "--times-h", "0,0.5,3,10,7.25",
                   "--latitude-deg", "-35.5")
    compare_prediction(p, cli, ("east", "north", "up"))
    expect(p.attitude == "none" and p.attitude_deg is None, "navigation axes have no attitude")


def t_predict_models():
    for model, lat in (("exact", 12.5), ("paper", 20)):
        p = arwalloc.predict(model=model, latitude_deg=lat, duration_h=3, step_min=7,
                             library=lib)
        compare_prediction(p, cli_json("predict", "--model", model, "--latitude-deg", lat,
                                       "--duration-h", 3, "--step-min", 7))


def t_predict_profile_file():
    path = os.path.join(PROFILES, "patrol_72h.json")
    p = arwalloc.predict(path, step_min=60, library=lib)
    compare_prediction(p, cli_json("predict", path, "--step-min", 60))
    expect(p.attitude == "profile", "the profile's history")
    path = os.path.join(PROFILES, "rotation_single_axis.json")
    p = arwalloc.predict(path, model="exact", duration_h=2, step_min=20, library=lib)
    compare_prediction(p, cli_json("predict", path, "--model", "exact", "--duration-h", 2,
                                   "--step-min", 20))
    # an attitude option replaces the profile's history
    p = arwalloc.predict(path, heading_deg=45, times_h=[0.5, 1], library=lib)
    compare_prediction(p, cli_json("predict", path, "--heading-deg", 45, "--times-h", "0.5,1"))


def t_predict_profile_dict():
    for name, extra in (("patrol_72h.json", {}), ("rotation_two_axis_indexed.json", {}),
                        ("ship_1hz_72h.json", {"base_dir": PROFILES})):
        path = os.path.join(PROFILES, name)
        with open(path) as f:
            d = json.load(f)
        p = arwalloc.predict(d, step_min=120, library=lib, **extra)
        compare_prediction(p, cli_json("predict", path, "--step-min", 120))


def t_predict_sigma_for():
    p = arwalloc.predict(duration_h=24, step_min=60, heading_deg=17, library=lib)
    k = [0.001, 0.004, 0.0025]
    q = arwalloc.predict(duration_h=24, step_min=60, heading_deg=17, arw_deg_per_sqrt_h=k,
                         library=lib)
    s = p.sigma_for(k)
    for key in arwalloc.QUANTITIES:
        a, b = s[key], q[key]
        expect(np.all(np.abs(a - b) <= 1e-12 * np.maximum(np.abs(a), np.abs(b))),
               "%s: %r against %r" % (key, a, b))


check("predict: the paper's default case", t_predict_default)
check("predict: latitude, grid, ARW, constant attitude", t_predict_options)
check("predict: navigation-axis ARW at given times", t_predict_enu_times)
check("predict: the exact and paper models", t_predict_models)
check("predict: profile files (history, exact model, attitude override)",
      t_predict_profile_file)
check("predict: profiles as dicts (segments, indexed rotation, 1 Hz CSV samples)",
      t_predict_profile_dict)
check("predict: sigma_for() from the sensitivities", t_predict_sigma_for)

# ---- allocate ----


def compare_allocation(a, cli):
    expect(a.feasible == cli["feasible"], "feasible")
    for i, ax in enumerate("xyz"):
        close(a.arw_deg_per_sqrt_h[i], cli["arw_deg_per_sqrt_h"][ax], "arw." + ax)
        close(a.arw_deg_per_h_per_sqrt_hz[i], cli["arw_deg_per_h_per_sqrt_hz"][ax], "psd." + ax)
    close(a.cost, cli["cost"], "cost")
    if "grades" in cli:
        expect(a.grades == tuple(cli["grades"][ax] for ax in "xyz"), "grades %s" % (a.grades,))
        expect(len(a.alternatives) == len(cli["alternatives"]), "alternatives")
        for got, want in zip(a.alternatives, cli["alternatives"]):
            expect(got["grades"] == tuple(want["grades"][ax] for ax in "xyz"), "alt grades")
            close(got["cost"], want["cost"], "alternative cost")
    else:
        expect(a.grades is None and a.alternatives == [], "grades of a power-law cost")
    o = cli["optimality"]
    for key in ("certified", "guarantee", "method"):
        expect(a.optimality[key] == o[key], "optimality.%s: %r, CLI %r" % (
            key, a.optimality[key], o[key]))
    for key in ("kkt_residual", "duality_gap", "max_violation"):
        close(a.optimality[key], o[key], "optimality." + key)
    expect(len(a.requirements) == len(cli["requirements"]), "requirement count")
    for got, want in zip(a.requirements, cli["requirements"]):
        for key, v in want.items():
            if isinstance(v, (str, bool)):
                expect(got[key] == v, "requirement %s.%s: %r, CLI %r" % (
                    want["id"], key, got[key], v))
            else:
                close(got[key], v, "requirement %s.%s" % (want["id"], key))
    expect(len(a.sensitivity) == len(cli["sensitivity"]), "sensitivity count")
    for got, want in zip(a.sensitivity, cli["sensitivity"]):
        expect(got["id"] == want["id"] and got["profile"] == want["profile"], "sensitivity id")
        close(got["cost_per_percent_tighter_limit"], want["cost_per_percent_tighter_limit"],
              "sensitivity " + want["id"])


def bundled():
    return sorted(os.path.join(PROFILES, f) for f in os.listdir(PROFILES)
                  if f.endswith(".json") and f != "schema.json")


def make_allocate_check(path):
    def t():
        a = arwalloc.allocate(path, library=lib)
        compare_allocation(a, cli_json("allocate", path))
        expect(a.feasible and a.optimality["certified"], "bundled profiles are feasible")
    return t


for path in bundled():
    check("allocate: %s" % os.path.basename(path), make_allocate_check(path))


def write_json(name, obj):
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        json.dump(obj, f)
    return path


def load_json(name):
    with open(os.path.join(PROFILES, name)) as f:
        return json.load(f)


REQS = [{"id": "pos", "quantity": "position_horizontal", "statistic": "cep", "limit_nmi": 0.8,
         "at_h": [10]},
        {"id": "vel", "quantity": "velocity_horizontal", "statistic": "drms", "limit_mps": 1.2,
         "window_h": [0, 10]},
        {"quantity": "heading", "statistic": "2sigma", "limit_deg": 0.03, "at_h": [5, 10]}]
COST = {"model": "power", "reference_arw_deg_per_sqrt_h": 0.01, "reference_cost": 2.5,
        "exponent": 1.5, "same_for": ["x", "y"], "arw_bounds_deg_per_sqrt_h": [0.0001, 0.1]}


def t_allocate_dicts():
    prof = load_json("paper.json")
    a = arwalloc.allocate(prof, requirements=REQS, cost=COST, library=lib)
    rf, cf = write_json("reqs.json", REQS), write_json("cost.json", COST)
    pf = os.path.join(PROFILES, "paper.json")
    compare_allocation(a, cli_json("allocate", pf, "--requirements", rf, "--cost", cf))
    expect(a.requirements[2]["id"] == "#3", "an unnamed requirement is #N")
    # the same from files through the module
    b = arwalloc.allocate(pf, requirements=rf, cost=cf, library=lib)
    expect(np.array_equal(a.arw_deg_per_sqrt_h, b.arw_deg_per_sqrt_h) and a.cost == b.cost,
           "dicts and files differ")
    # {"requirements": [...]} is accepted too
    c = arwalloc.allocate(prof, requirements={"requirements": REQS}, cost=COST, library=lib)
    expect(np.array_equal(a.arw_deg_per_sqrt_h, c.arw_deg_per_sqrt_h), "wrapped requirements")


def t_allocate_missions():
    ps = [os.path.join(PROFILES, n) for n in ("equator.json", "high_latitude_75n.json")]
    a = arwalloc.allocate(*ps, library=lib)
    compare_allocation(a, cli_json("allocate", *ps))
    b = arwalloc.allocate([load_json("equator.json"), ps[1]], library=lib)
    expect(np.array_equal(a.arw_deg_per_sqrt_h, b.arw_deg_per_sqrt_h), "a list of profiles")
    expect({r["profile"] for r in a.requirements} == {"equator", "high_latitude_75n"},
           "profile names")


def t_allocate_infeasible():
    reqs = [{"id": "tight", "quantity": "heading", "limit_arcsec": 0.01, "at_h": [10]},
            {"id": "easy", "quantity": "tilt_east", "limit_deg": 1, "at_h": [10]}]
    pf = os.path.join(PROFILES, "paper.json")
    rf = write_json("infeasible.json", reqs)
    r = run_cli("allocate", pf, "--requirements", rf, "--format", "json", status=3)
    a = arwalloc.allocate(pf, requirements=reqs, requirements_label=rf, library=lib)
    compare_allocation(a, json.loads(r.stdout))
    expect(not a.feasible and a.optimality["guarantee"] == "infeasible", "infeasible")
    want = r.stderr.strip()
    expect(want == "arwalloc allocate: " + a.message, "message %r, CLI %r" % (a.message, want))


check("allocate: dict profile, requirements and cost against files", t_allocate_dicts)
check("allocate: two missions", t_allocate_missions)
check("allocate: infeasible requirements (result and message)", t_allocate_infeasible)

# ---- errors: the CLI's message ----


def cli_error(*args, status=2):
    r = run_cli(*args, status=status)
    line = r.stderr.strip()
    prefix = "arwalloc %s: " % args[0]
    expect(line.startswith(prefix) and "\n" not in line, "CLI message %r" % line)
    return line[len(prefix):]


def expect_error(fn, want, status=None):
    try:
        fn()
    except arwalloc.ArwallocError as e:
        expect(str(e) == want, "message %r, CLI %r" % (str(e), want))
        if status is not None:
            expect(e.status == status, "status %r, expected %r" % (e.status, status))
        return e
    raise Fail("no ArwallocError (expected %r)" % want)


def t_error_cost():
    pf = os.path.join(PROFILES, "paper.json")
    for i, bad in enumerate((
            {"model": "power", "reference_arw_deg_per_sqrt_h": 0.01, "reference_cost": 1,
             "exponent": 50},
            {"model": "catalog", "grades": [{"name": "A", "arw_deg_per_sqrt_h": 0.001,
                                             "cost": 5}],
             "arw_bounds_deg_per_sqrt_h": [0.01, 0.1]},
            {"model": "quadratic"})):
        cf = write_json("bad_cost_%d.json" % i, bad)
        want = cli_error("allocate", pf, "--cost", cf)
        expect(want.startswith(cf + ": "), "the CLI names the file: %r" % want)
        e = expect_error(lambda: arwalloc.allocate(pf, cost=bad, cost_label=cf, library=lib),
                         want)
        expect(e.status != 0 and e.status_name, "status")
        # the default label of a dict
        expect_error(lambda: arwalloc.allocate(pf, cost=bad, library=lib),
                     "cost: " + want[len(cf) + 2:])


def t_error_requirements():
    pf = os.path.join(PROFILES, "paper.json")
    bad = [{"id": "p", "quantity": "position_up", "limit_m": 5, "at_h": [1]}]
    rf = write_json("bad_reqs.json", bad)
    want = cli_error("allocate", pf, "--requirements", rf)
    expect_error(lambda: arwalloc.allocate(pf, requirements=bad, requirements_label=rf,
                                           library=lib), want)
    late = [{"id": "late", "quantity": "heading", "limit_deg": 1, "at_h": [11]}]
    rf = write_json("late_reqs.json", late)
    want = cli_error("allocate", pf, "--requirements", rf)
    expect_error(lambda: arwalloc.allocate(pf, requirements=late, requirements_label=rf,
                                           library=lib), want)


def t_error_profile():
    bad = load_json("paper.json")
    bad["latitude_deg"] = 95
    pf = write_json("bad_profile.json", bad)
    want = cli_error("predict", pf)
    expect_error(lambda: arwalloc.predict(bad, label=pf, library=lib), want)
    want = cli_error("allocate", pf)
    expect_error(lambda: arwalloc.allocate(bad, labels=[pf], library=lib), want)
    expect_error(lambda: arwalloc.allocate(pf, library=lib), want)
    # a bad requirement inside a profile: named by its path in the profile
    bad = load_json("paper.json")
    bad["requirements"][1]["limit_deg"] = -0.02
    pf = write_json("bad_profile_reqs.json", bad)
    want = cli_error("allocate", pf)
    expect("$.requirements[1]" in want, "the CLI names $.requirements[1]: %r" % want)
    expect_error(lambda: arwalloc.allocate(bad, labels=[pf], library=lib), want)
    expect_error(lambda: arwalloc.allocate(pf, library=lib), want)


def t_error_library():
    try:
        arwalloc.predict(latitude_deg=95, library=lib)
    except arwalloc.ArwallocError as e:
        expect(e.status == 4 and str(e), "latitude: status %r, %r" % (e.status, str(e)))
    else:
        raise Fail("latitude 95 accepted")
    try:
        arwalloc.predict(os.path.join(PROFILES, "paper.json"), times_h=[11], library=lib)
    except arwalloc.ArwallocError as e:
        expect(str(e) and e.status != 0, "a time beyond the profile: %r" % str(e))
    else:
        raise Fail("a time beyond the profile accepted")
    try:
        arwalloc.validate(times_h=[1, 0.5], runs=2, library=lib)
    except arwalloc.ArwallocError as e:
        expect(str(e) and e.status != 0, "times out of order: %r" % str(e))
    else:
        raise Fail("decreasing validation times accepted")
    for kw in ({"arw_deg_per_sqrt_h": [1, 1, 1], "arw_enu_deg_per_sqrt_h": [1, 1, 1]},
               {"times_h": [1], "duration_h": 2}, {"model": "best"}):
        try:
            arwalloc.predict(library=lib, **kw)
        except ValueError:
            pass
        else:
            raise Fail("conflicting arguments accepted: %r" % kw)


check("errors: bad cost dicts give the CLI's message", t_error_cost)
check("errors: bad requirements give the CLI's message", t_error_requirements)
check("errors: a bad profile dict gives the CLI's message", t_error_profile)
check("errors: the library's refusals and argument conflicts", t_error_library)

# ---- validate ----


def compare_validation(v, cli, axes=("x", "y", "z")):
    close(v.times_h, cli["times_h"], "times_h")
    expect(v.runs == cli["runs"] and v.seed == cli["seed"], "runs, seed")
    expect(v.completed == cli["completed"], "completed")
    expect(v.noise == cli["noise"], "noise")
    close(v.arw_deg_per_sqrt_h, [cli["arw_deg_per_sqrt_h"][a] for a in axes], "arw")
    close(v.latitude_deg, cli["latitude_deg"], "latitude")
    for part in ("sigma", "lower", "upper"):
        for q in arwalloc.QUANTITIES:
            close(v.monte_carlo[part][q], cli["monte_carlo"][part][q],
                  "monte_carlo.%s.%s" % (part, q))
    expect(v.model["name"] == cli["model"]["name"], "model name")
    for q in arwalloc.QUANTITIES:
        close(v.model["sigma"][q], cli["model"]["sigma"][q], "model.sigma." + q)
    close(v.inside_band_fraction, cli["inside_band_fraction"], "inside_band_fraction")


def t_validate_default():
    v = arwalloc.validate(duration_h=1, step_min=20, runs=30, seed=5, samples=True, library=lib)
    compare_validation(v, cli_json("validate", "--duration-h", 1, "--step-min", 20, "--runs", 30,
                                   "--seed", 5))
    expect(v.samples["heading_deg"].shape == (30, 4), "samples shape")
    rms = np.sqrt(np.mean(v.samples["heading_deg"] ** 2, axis=0))
    expect(np.allclose(rms, v.monte_carlo["sigma"]["heading_deg"], rtol=1e-12, atol=0),
           "samples' RMS is the sigma estimate")


def t_validate_attitude():
    v = arwalloc.validate(heading_deg=30, pitch_deg=2, times_h=[0.25, 0.5, 0.5, 1],
                          arw_deg_per_sqrt_h=[0.002, 0.003, 0.004], runs=20, seed=11, threads=1,
                          imu_rate_hz=10, model="exact", library=lib)
    compare_validation(v, cli_json("validate", "--heading-deg", 30, "--pitch-deg", 2,
                                   "--times-h", "0.25,0.5,0.5,1", "--arw", "0.002,0.003,0.004",
                                   "--runs", 20, "--seed", 11, "--threads", 1,
                                   "--imu-rate-hz", 10, "--model", "exact"))


def t_validate_profile():
    path = os.path.join(PROFILES, "rotation_single_axis.json")
    v = arwalloc.validate(path, duration_h=0.5, step_min=10, runs=16, seed=3,
                          arw_enu_deg_per_sqrt_h=[0.003, 0, 0.001], library=lib)
    compare_validation(v, cli_json("validate", path, "--duration-h", 0.5, "--step-min", 10,
                                   "--runs", 16, "--seed", 3, "--arw-enu", "0.003,0,0.001"),
                       ("east", "north", "up"))
    w = arwalloc.validate(load_json("rotation_single_axis.json"), duration_h=0.5, step_min=10,
                          runs=16, seed=3, arw_enu_deg_per_sqrt_h=[0.003, 0, 0.001], library=lib)
    for q in arwalloc.QUANTITIES:
        expect(np.array_equal(v.monte_carlo["sigma"][q], w.monte_carlo["sigma"][q]),
               "file and dict profiles differ in " + q)


def t_validate_progress():
    calls = []
    v = arwalloc.validate(duration_h=2, step_min=30, runs=4,
                          progress=lambda f: calls.append(f) or len(calls) >= 1, library=lib)
    expect(calls and not v.completed, "stopped by the callback: %r, %r" % (calls, v.completed))
    expect(len(v.times_h) < 5, "%d times after a stop" % len(v.times_h))

    def boom(f):
        raise KeyError("from the callback")
    try:
        arwalloc.validate(duration_h=1, runs=2, progress=boom, library=lib)
    except KeyError:
        pass
    else:
        raise Fail("the callback's exception was lost")


check("validate: default case, same seed and runs (and samples)", t_validate_default)
check("validate: constant attitude, times, body ARW, exact model, 10 Hz", t_validate_attitude)
check("validate: a rotation profile (file and dict), navigation noise", t_validate_profile)
check("validate: progress callback stops the runs; its exception is raised", t_validate_progress)

# ---- a scratch install, imported from its own prefix ----


def build_dir():
    d = os.path.dirname(LIB)
    while d != os.path.dirname(d):
        if os.path.exists(os.path.join(d, "CMakeCache.txt")):
            return d
        d = os.path.dirname(d)
    raise Fail("no CMakeCache.txt above %s" % LIB)


def t_install():
    b = build_dir()
    pydir = "lib/python3/dist-packages"
    with open(os.path.join(b, "CMakeCache.txt")) as f:
        for line in f:
            if line.startswith("ARW_INSTALL_PYTHONDIR:"):
                pydir = line.split("=", 1)[1].strip()
    prefix = os.path.join(tmp, "prefix")
    cmake = shutil.which("cmake")
    expect(cmake, "cmake not found")
    subprocess.check_call([cmake, "--install", b, "--prefix", prefix], stdout=subprocess.DEVNULL)
    site = pydir if os.path.isabs(pydir) else os.path.join(prefix, pydir)
    expect(os.path.exists(os.path.join(site, "arwalloc", "_install.py")), "no _install.py")
    expect(not os.path.exists(os.path.join(site, "arwalloc", "__pycache__")),
           "__pycache__ installed")
    env = {k: v for k, v in os.environ.items()
           if k not in ("ARWALLOC_LIBRARY", "LD_LIBRARY_PATH", "PYTHONPATH")}
    env["PYTHONPATH"] = site
    code = ("import arwalloc, json, os; l = arwalloc.load_library(); "
            "print(json.dumps([arwalloc.__file__, os.path.realpath(l.path), "
            "list(arwalloc.predict(times_h=[1, 2]).sigma['heading_deg'])]))")
    out = subprocess.check_output([sys.executable, "-c", code], env=env, cwd=tmp,
                                  universal_newlines=True)
    mod_file, lib_path, heading = json.loads(out)
    real = os.path.realpath(prefix)
    expect(os.path.realpath(mod_file).startswith(real + os.sep), "imported %s" % mod_file)
    expect(lib_path.startswith(real + os.sep), "loaded %s" % lib_path)
    want = arwalloc.predict(times_h=[1, 2], library=lib).sigma["heading_deg"]
    close(heading, want, "installed predict")


check("install: cmake --install, then import arwalloc from the prefix", t_install)

shutil.rmtree(tmp, ignore_errors=True)
print("numbers compared with the CLI: %d, bit-identical: %d" % (total_numbers, exact_numbers))
if skipped:
    print("%d passed, %d failed, %d skipped" % (passed, failed, skipped))
else:
    print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
