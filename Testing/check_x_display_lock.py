"""Testing.x_display_lock: every test that starts an X server holds the
RESOURCE_LOCK x_display (cmake/PrecisionDVRTesting.cmake says why), read
from ctest's own description of the tests (--show-only=json-v1).

A test starts an X server when its command runs xvfb-run, Xvfb or
with-x-server, the launcher bin/precision-dvr (which runs with-x-server
without a DISPLAY, and the tests empty it), or a script of Testing/GUI or
Testing/Install (their own Xvfb, or with-x-server inside).

  python3 check_x_display_lock.py CTEST BUILD_DIR
"""
import json
import os
import subprocess
import sys

ctest, build = sys.argv[1], sys.argv[2]
here = os.path.dirname(os.path.abspath(__file__))
x_scripts = [os.path.join(here, "GUI") + os.sep, os.path.join(here, "Install") + os.sep]

out = subprocess.run([ctest, "--show-only=json-v1"], cwd=build, capture_output=True, text=True, check=True).stdout
tests = json.loads(out)["tests"]


def starts_x(command):
    for arg in command:
        name = os.path.basename(arg)
        if name in ("xvfb-run", "Xvfb", "with-x-server", "precision-dvr") or any(arg.startswith(d) for d in x_scripts):
            return True
    return False


missing, locked = [], 0
for t in tests:
    if t["name"] == "Testing.x_display_lock" or not starts_x(t.get("command", [])):
        continue
    locks = []
    for p in t.get("properties", []):
        if p["name"] == "RESOURCE_LOCK":
            locks = p["value"]
    if "x_display" in locks:
        locked += 1
    else:
        missing.append(t["name"])
print("%d tests start an X server; %d hold the x_display lock" % (locked + len(missing), locked))
for name in missing:
    print("FAIL %s starts an X server without RESOURCE_LOCK x_display" % name)
if locked + len(missing) == 0:
    print("FAIL no test starts an X server: the command patterns above no longer match the tests")
sys.exit(1 if missing or locked == 0 else 0)
