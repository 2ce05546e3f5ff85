"""precision-dvr: the command line of PrecisionDVR (runs under pvpython).

  precision-dvr                       demo: Marschner-Lobb at p = 4..12 against p = 100
  precision-dvr render ...            one image: PNG, float .vti and a JSON record
  precision-dvr compare REF TEST      SNR / RMSE / max error of two .vti images
  precision-dvr data                  the data sets it knows
  precision-dvr landscape ...         SNR error landscape over p x q or p x s, its features and figures
  precision-dvr banding ...           the same view at p = 6..10 with normalized difference images (Fig. 4)
  precision-dvr fit ...               fit an error model (instance, hybrid, or the mean over training landscapes)
  precision-dvr advise ...            which format and s reach a target SNR, and at what cost in time
  precision-dvr predict ...           a model's predicted SNR over p x s, p x q or p x q x s, as CSV
  precision-dvr audit ...             a real renderer (VTK GPU / fixed point) against the exact reference
"""
# One module per group of commands (render_commands: render, compare, data,
# demo, formats; landscape_commands: landscape, banding; model_commands: fit,
# advise, predict), each with the parsers of its commands; arguments.py holds the
# argument types and shared render options, scene.py what the commands build
# from them, contact_sheets.py the sweeps shown as contact sheets.
import argparse
import sys

from .. import data as datasets
from .. import render as R
from .. import transfer_function as TF
from . import audit_commands, landscape_commands, model_commands, render_commands
from .arguments import UsageError


def parser():
    top = argparse.ArgumentParser(prog="precision-dvr", description=__doc__,
                                  formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = top.add_subparsers(dest="command")
    # Each group adds its commands; this order is the order --help lists them.
    render_commands.add_parsers(sub)
    landscape_commands.add_parsers(sub)
    model_commands.add_parsers(sub)
    audit_commands.add_parsers(sub)
    return top


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    top = parser()
    args = top.parse_args(argv if argv else ["demo"])
    if getattr(args, "func", None) is None:
        args = top.parse_args(["demo"] + argv)
    try:
        return args.func(args)
    except (UsageError, datasets.DataError, TF.TransferFunctionError, R.RenderError) as e:
        print("precision-dvr: error: %s" % e, file=sys.stderr)
        return 2
    finally:
        _finish_mpi()


def _finish_mpi():
    """Under mpiexec pvbatch --symmetric: wait until rank 0 has written its
    files, then finalize MPI (mpiexec counts a rank that exits without it as
    failed and kills the others)."""
    try:
        from vtkmodules.vtkParallelCore import vtkMultiProcessController
    except ImportError:
        return
    c = vtkMultiProcessController.GetGlobalController()
    if c is not None and c.GetNumberOfProcesses() > 1:
        c.Barrier()
        c.Finalize(0)
