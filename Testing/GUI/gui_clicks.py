"""The advisor dock from outside, for the GUI tests: its state file
(PDVR_ADVISOR_STATE, written by the dock), real clicks on its buttons at
the screen rectangles it reports (xdotool), commands to the session script
(files in $work/commands) and screenshots."""
import json
import os
import subprocess
import time


class Dock:
    def __init__(self, work, shot):
        self.work, self.shot = work, shot
        self.state_path = os.path.join(work, "advisor.json")

    def state(self):
        try:
            with open(self.state_path) as f:
                return json.load(f)
        except (OSError, ValueError):
            return {}

    def wait(self, what, test, seconds=120):
        deadline = time.time() + seconds
        while time.time() < deadline:
            s = self.state()
            if s and test(s):
                return s
            time.sleep(0.1)
        print("timed out waiting for %s; the dock's state: %s" % (what, json.dumps(self.state(), indent=1)))
        return self.state()

    def click(self, name, settle=1.0):
        # The dock rewrites its buttons' places every 0.5 s, and they move as
        # it changes (a chart note appears, a label wraps): click where the
        # button has stayed for two rewrites.
        time.sleep(settle)
        place = self.state()["buttons"][name]
        for _ in range(20):
            time.sleep(0.6)
            now = self.state()["buttons"][name]
            if now == place:
                break
            place = now
        x, y, w, h, visible = place
        print("click %s at (%d, %d) %dx%d, visible %s" % (name, x + w // 2, y + h // 2, w, h, visible))
        # Move, let Qt see the pointer over the button, press, release, then
        # leave (a button hidden under a resting pointer keeps Qt's hover state).
        subprocess.run(["xdotool", "mousemove", str(x + w // 2), str(y + h // 2), "sleep", "0.3", "mousedown", "1",
                        "sleep", "0.1", "mouseup", "1", "sleep", "0.2", "mousemove", "5", "5"], check=True)
        return visible

    def command(self, name):
        open(os.path.join(self.work, "commands", name), "w").close()

    def command_result(self, name, result, seconds=30):
        """Asks the session script for something it writes to $work/result."""
        path = os.path.join(self.work, result)
        if os.path.exists(path):
            os.remove(path)
        self.command(name)
        deadline = time.time() + seconds
        while not os.path.exists(path) and time.time() < deadline:
            time.sleep(0.2)
        time.sleep(0.5)
        if not os.path.exists(path):
            print(open(os.path.join(self.work, "paraview.log"), errors="replace").read()[-3000:])
            return {}
        with open(path) as f:
            return json.load(f)

    def screenshot(self, suffix):
        time.sleep(1.0)  # the dock repaints after its state was written
        path = self.shot[:-4] + suffix + ".png"
        subprocess.run("xwd -root -silent | convert xwd:- '%s'" % path, shell=True, check=True)
        print("screenshot: %s" % path)
