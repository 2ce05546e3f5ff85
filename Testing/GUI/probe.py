"""The GUI tests' view of a running ParaView: the plugin's test probe
(pqTestProbe; the file PDVR_TEST_PROBE names), written whole four times a
second and soon after every change:
  {"sequence": n, "msecs": t, "sections": {"advisor": {...}, "panel": {...}},
   "widgets": {"FitButton": {"rect": [x, y, w, h], "visible": b, "enabled": b, "text": s}, ...},
   "logs": {"frames": [...], "still_frames": [...], "stalls": [...]}}
As a program: probe.py FILE EXPRESSION prints the expression over the state
as "d" (empty when the file or a key is not there yet)."""
import json
import os
import subprocess
import sys
import time


def read(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


class Probe:
    def __init__(self, path):
        self.path = path

    def state(self):
        return read(self.path)

    def section(self, name):
        return self.state().get("sections", {}).get(name, {})

    def widget(self, name):
        return self.state().get("widgets", {}).get(name)

    def log(self, name):
        return self.state().get("logs", {}).get(name, [])

    def wait(self, what, test, seconds=120, section=None):
        """Polls until test(state) (of a section when given) holds; the last state."""
        deadline = time.time() + seconds
        s = {}
        while time.time() < deadline:
            full = self.state()
            s = full.get("sections", {}).get(section, {}) if section else full
            if s and test(s):
                return s
            time.sleep(0.1)
        print("timed out waiting for %s; the probe: %s" % (what, json.dumps(s, indent=1)[:6000]))
        return s

    def click(self, name, settle=1.0):
        """A real click (xdotool) in the middle of a watched widget, once it
        has stayed in place for two writes (the dock's layout moves as its
        labels change). True when the widget was shown and enabled."""
        time.sleep(settle)
        place = self.widget(name)
        for _ in range(20):
            time.sleep(0.6)
            now = self.widget(name)
            if now and place and now["rect"] == place["rect"]:
                break
            place = now
        if not place:
            print("no widget %s in the probe" % name)
            return False
        x, y, w, h = place["rect"]
        print("click %s at (%d, %d) %dx%d, visible %s, enabled %s"
              % (name, x + w // 2, y + h // 2, w, h, place["visible"], place["enabled"]))
        # Move, let Qt see the pointer over it, press, release, then leave
        # (a widget hidden under a resting pointer keeps Qt's hover state).
        subprocess.run(["xdotool", "mousemove", str(x + w // 2), str(y + h // 2), "sleep", "0.3", "mousedown", "1",
                        "sleep", "0.1", "mouseup", "1", "sleep", "0.2", "mousemove", "5", "5"], check=True)
        return place["visible"] and place["enabled"]


if __name__ == "__main__":
    d = read(sys.argv[1])
    try:
        print(eval(sys.argv[2]))
    except Exception:
        print("")
