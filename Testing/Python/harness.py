"""Shared checks for the pvpython tests: each check prints ok/FAIL, and
finish() exits non-zero when any failed."""
import sys

_failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        _failures.append(what)
    return cond


def finish(name):
    print("%s: %d checks failed" % (name, len(_failures)))
    sys.exit(1 if _failures else 0)
