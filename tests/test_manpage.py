#!/usr/bin/env python3
"""test_manpage.py - the man page and the bash completion against the tool.

Usage: test_manpage.py ARWALLOC SOURCE_DIR

Every option that a subcommand's --help lists must appear in that
subcommand's section of docs/arwalloc.1 and in its completion list, and
neither may name an option the command does not have; the completion
script, run in bash, completes subcommands, options and values.
"""
import os
import re
import shutil
import subprocess
import sys

arw, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
passed = failed = 0


def check(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print("FAIL: " + what)


def options_of(text):
    text = re.sub(r"'arwalloc [^']*'", "", text)  # a quoted command line names another command's options
    return set(re.findall(r"(?<![\w-])(--[a-z][a-z0-9-]*|-[a-z])(?![\w-])", text))


man = open(os.path.join(src, "docs", "arwalloc.1"), encoding="utf-8").read()
sections = dict(re.findall(r"^\.SS (\w+)\n(.*?)(?=^\.S[SH] )", man, re.S | re.M))
completion = os.path.join(src, "completions", "arwalloc.bash")
commands = ["allocate", "predict", "sweep", "validate", "report"]
check(sorted(sections) == sorted(commands), "man page sections: %s" % sorted(sections))

for cmd in commands:
    h = subprocess.run([arw, cmd, "--help"], capture_output=True, text=True)
    check(h.returncode == 0, cmd + " --help")
    helped = options_of(h.stdout) - {"--option"}
    # the man page section (validate and sweep refer to predict's and
    # allocate's for the shared ones)
    page = sections.get(cmd, "").replace("\\-", "-")
    shared = {"validate": "predict", "sweep": "allocate"}.get(cmd)
    if shared:
        page += sections.get(shared, "").replace("\\-", "-")
    missing = sorted(o for o in helped if o not in options_of(page) and o not in ("-h", "--help"))
    check(not missing, "%s: options in --help missing from the man page: %s" % (cmd, missing))
    # the completion list: exactly the options of --help
    r = subprocess.run(["bash", "-c", 'source "$1"; _arwalloc_options "$2"', "x", completion, cmd],
                       capture_output=True, text=True)
    listed = set(r.stdout.split())
    check(listed == helped | {"-h", "--help"},
          "%s: completion %s against --help %s" % (cmd, sorted(listed ^ (helped | {"-h", "--help"})),
                                                   sorted(helped)))


def complete(words):
    """COMPREPLY for the command line `words`, completing its last word."""
    script = ('source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _arwalloc; '
              'printf "%s\\n" "${COMPREPLY[@]}"')
    r = subprocess.run(["bash", "-c", script, "x", completion] + words, capture_output=True, text=True,
                       cwd=os.path.join(src, "mission_profiles"))
    return [x for x in r.stdout.split("\n") if x]


check(complete(["arwalloc", "al"]) == ["allocate"], "completes a subcommand")
check(complete(["arwalloc", "sweep", "--rot"]) == ["--rotation", "--rotation-rate-deg-per-s"],
      "completes options: %r" % complete(["arwalloc", "sweep", "--rot"]))
check(complete(["arwalloc", "predict", "--model", ""]) == ["closed", "exact", "paper"], "completes --model")
check(complete(["arwalloc", "allocate", "--format", ""]) == ["table", "json"], "allocate has no csv")
check("patrol_72h.json" in complete(["arwalloc", "allocate", "pat"]), "completes a profile")
check(complete(["arwalloc", "predict", "--arw", ""]) == [], "offers nothing for a number")

if shutil.which("groff"):
    r = subprocess.run(["groff", "-man", "-ww", "-z", os.path.join(src, "docs", "arwalloc.1")],
                       capture_output=True, text=True)
    check(r.returncode == 0 and r.stderr == "", "groff renders the man page cleanly: " + r.stderr)

print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
