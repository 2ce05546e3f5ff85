"""Each real volume of shared/data loads through the catalogue and renders
(tiny image). Without the shared data folder the test is reported as
skipped by ctest (exit code 77), never as passed."""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
from harness import check, finish  # noqa: E402

cli = sys.argv[1]
# The catalogue's own rule: PRECISIONDVR_DATA, else the build's
# share/PrecisionDVR/data (a link to CMake's PRECISIONDVR_DATA_DIR).
from precisiondvr.data import shared_data_dir  # noqa: E402
data_dir = shared_data_dir()
if not os.path.isdir(data_dir):
    print("SKIP: no shared data folder at %s (set PRECISIONDVR_DATA)" % data_dir)
    sys.exit(77)

names = ("hydrogen-atom", "headsq", "head-mr", "neghip", "iron-protein", "hydrogen-orbital", "lidc2")
with tempfile.TemporaryDirectory() as tmp:
    for name in names:
        out = os.path.join(tmp, name)
        # The command line finds the folder by the same rule, unaided.
        p = subprocess.run([cli, "render", "--data", name, "--size", "8", "--p", "11", "--out", out],
                           capture_output=True, text=True, timeout=600)
        check(p.returncode == 0 and os.path.isfile(out + ".vti"),
              "real data %s loads and renders (%s)" % (name, p.stderr.strip()[-200:]))
finish("test_real_data")
