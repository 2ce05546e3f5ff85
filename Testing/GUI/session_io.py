"""For the session scripts the GUI tests run inside ParaView (paraview
--script): their result file, written whole or not at all, since the test
polls for it while ParaView runs."""
import json
import os


def write_result(path, result):
    with open(path + ".tmp", "w") as f:
        json.dump(result, f)
    os.replace(path + ".tmp", path)
