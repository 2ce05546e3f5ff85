"""The advisor dock from outside, for the GUI tests: what it shows (the
"advisor" section of the plugin's test probe, probe.py), real clicks on
its widgets where the probe says they are (xdotool), commands to the
session script (files in $work/commands) and screenshots."""
import json
import os
import subprocess
import time

from probe import Probe


class Dock:
    def __init__(self, work, shot):
        self.work, self.shot = work, shot
        self.probe = Probe(os.path.join(work, "probe.json"))

    def state(self):
        return self.probe.section("advisor")

    def wait(self, what, test, seconds=120):
        return self.probe.wait(what, test, seconds, section="advisor")

    def click(self, name, settle=1.0):
        return self.probe.click(name, settle)

    def shown(self, name):
        w = self.probe.widget(name)
        return bool(w and w["visible"] and w["enabled"])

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
        time.sleep(1.0)  # the dock repaints after the probe was written
        path = self.shot[:-4] + suffix + ".png"
        subprocess.run("xwd -root -silent | convert xwd:- '%s'" % path, shell=True, check=True)
        print("screenshot: %s" % path)
        return path
