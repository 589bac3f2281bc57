"""What the Python test scripts share: a count of the checks that pass and
fail, each failure printed, and the summary line with the exit status."""
import sys

_count = {"passed": 0, "failed": 0}


def check(cond, what):
    """One check: counted as passed, or printed and counted as failed."""
    if cond:
        _count["passed"] += 1
    else:
        _count["failed"] += 1
        print("FAIL: " + what)


def failed():
    """How many checks failed so far."""
    return _count["failed"]


def finish():
    """The summary line, and exit 1 if a check failed."""
    print("%d passed, %d failed" % (_count["passed"], _count["failed"]))
    sys.exit(1 if _count["failed"] else 0)
