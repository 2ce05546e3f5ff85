"""Error landscapes from Python: runs vtkSNRLandscape, writes its outputs
(.vti, CSV, features JSON, a JSON record) and draws the figures: the heat map
(SNR colour-mapped, iso-lines every 10 dB, p = 11 and p = 24 marked) and the
SNR-against-p curves per fixed q or s.

Under `mpiexec -np N pvbatch --symmetric` every rank runs the same script;
the filter shares the points out and rank 0 writes the files.
"""
import json
import math
import os
import sys
import time

from . import render as R

KINDS = {"pq": 0, "ps": 1, "pqs": 2}
REFERENCES = {"same": 0, "converged": 1}


def rank():
    try:
        from vtkmodules.vtkParallelCore import vtkMultiProcessController
        c = vtkMultiProcessController.GetGlobalController()
        return (c.GetLocalProcessId(), c.GetNumberOfProcesses()) if c else (0, 1)
    except ImportError:
        return 0, 1


def default_cache_dir():
    """The render cache's folder: the landscape filter's one rule
    (vtkSNRLandscape::DefaultCacheDirectory)."""
    from precisiondvr_vtk.PrecisionDVRLandscape import vtkSNRLandscape
    return vtkSNRLandscape.DefaultCacheDirectory()


def make_filter(image, tf_json, normalized, settings, scene=None):
    """A configured vtkSNRLandscape over `image`; settings: Set<Name> values
    (the filter's, its render settings' and its camera's); scene: the
    lighting, blend mode, interpolation and region (render.scene_settings'
    dict; default the plain scene)."""
    from precisiondvr_vtk.PrecisionDVRLandscape import vtkSNRLandscape
    f = vtkSNRLandscape()
    f.SetInputDataObject(0, image)
    f.SetTransferFunctionJSON(tf_json)
    f.SetNormalizedTransferFunction(bool(normalized))
    R.set_values(f, settings)
    f.GetSceneSettings().DeepCopy(R.scene_settings(scene))
    return f


def run(f, progress=True):
    """Updates the filter, printing progress to stderr; raises RenderError."""
    from vtkmodules.vtkCommonCore import vtkCommand
    me, _ = rank()
    state = {"last": -1.0, "t0": time.time()}

    def report(obj, event):
        frac = obj.GetProgress()
        if frac - state["last"] >= 0.05 or frac >= 1.0:
            state["last"] = frac
            print("landscape: %3.0f%% (%.0f s)" % (100 * frac, time.time() - state["t0"]),
                  file=sys.stderr, flush=True)
    if progress and me == 0:
        f.AddObserver(vtkCommand.ProgressEvent, report)
    f.Update()
    if f.GetLastError():
        raise R.RenderError(f.GetLastError())
    return f


def table_rows(table):
    cols = [table.GetColumn(i) for i in range(table.GetNumberOfColumns())]
    names = [c.GetName() for c in cols]
    rows = []
    for r in range(table.GetNumberOfRows()):
        row = {}
        for n, c in zip(names, cols):
            v = c.GetValue(r)
            row[n] = v
        rows.append(row)
    return names, rows


def write_csv(table, path):
    names, rows = table_rows(table)

    def fmt(v):
        if isinstance(v, float):
            if math.isinf(v):
                return "inf" if v > 0 else "-inf"
            if math.isnan(v):
                return ""
            return repr(v)
        return str(v)

    def write(tmp):
        with open(tmp, "w") as out:
            out.write(",".join(names) + "\n")
            for row in rows:
                out.write(",".join(fmt(row[n]) for n in names) + "\n")
    R._atomic(path, write)


def grid(landscape, name="SNR_dB"):
    """The landscape array as a numpy array [s or q][p] (2-D) or [s][q][p]."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    d = landscape.GetDimensions()
    a = vtk_to_numpy(landscape.GetPointData().GetArray(name)).astype(float)
    if d[2] > 1:
        return a.reshape(d[2], d[1], d[0])
    return a.reshape(d[1], d[0])


def axes(landscape):
    import numpy as np
    d, o, s = landscape.GetDimensions(), landscape.GetOrigin(), landscape.GetSpacing()
    return [o[k] + s[k] * np.arange(d[k]) for k in range(3)]


def heat_map(ax, p, x, snr, ylabel, title, vmax=None):
    """One landscape panel: SNR colour-mapped over (p, x), iso-lines every
    10 dB, p = 11 (IEEE half) and p = 24 (single) marked."""
    import numpy as np
    shown = np.array(snr, dtype=float)
    finite = shown[np.isfinite(shown)]
    top = vmax if vmax is not None else (finite.max() if finite.size else 1.0)
    shown[np.isposinf(shown)] = top  # identical images: drawn at the top
    mesh = ax.pcolormesh(p, x, shown, shading="nearest", cmap="viridis", vmin=0.0, vmax=max(top, 1.0))
    if len(p) > 1 and len(x) > 1:
        levels = np.arange(10.0, max(top, 10.0) + 1e-9, 10.0)
        if levels.size:
            cs = ax.contour(p, x, shown, levels=levels, colors="white", linewidths=0.6)
            ax.clabel(cs, fmt="%d", fontsize=6)
    for pv, label in ((11, "fp16 (p=11)"), (24, "fp32 (p=24)")):
        if p[0] <= pv <= p[-1]:
            ax.axvline(pv, color="red", linestyle="--", linewidth=0.8)
            ax.text(pv + 0.2, x[-1], label, color="red", fontsize=7, va="top", rotation=90)
    ax.set_xlabel("pipeline precision p (bits)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    return mesh


def figures(landscape, kind, title, out_dir):
    """landscape.png (heat map) and snr_vs_p.png; returns their paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    p, x1, x2 = axes(landscape)
    snr = grid(landscape)
    paths = []
    if kind == "pqs":
        n = snr.shape[0]
        picks = sorted(set([0, n // 3, (2 * n) // 3, n - 1]))
        fig, axs = plt.subplots(1, len(picks), figsize=(4.2 * len(picks), 4.0), squeeze=False)
        top = np.nanmax(np.where(np.isfinite(snr), snr, np.nan))
        for ax, k in zip(axs[0], picks):
            mesh = heat_map(ax, p, x1, snr[k], "input quantization q (bits)", "s = %g" % x2[k], vmax=top)
        fig.colorbar(mesh, ax=axs[0].tolist(), label="SNR (dB)")
        fig.suptitle(title, fontsize=10)
    else:
        fig, ax = plt.subplots(figsize=(6.4, 4.6))
        ylabel = "input quantization q (bits)" if kind == "pq" else "samples per voxel s"
        mesh = heat_map(ax, p, x1, snr, ylabel, title)
        fig.colorbar(mesh, ax=ax, label="SNR (dB)")
        fig.tight_layout()
    path = os.path.join(out_dir, "landscape.png")
    R.write_figure(fig, path)
    plt.close(fig)
    paths.append(path)

    # SNR against p, one curve per fixed q or s (the first slice of p-q-s).
    curves = snr if kind != "pqs" else snr[0]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    cmap = plt.get_cmap("plasma")
    for j, xv in enumerate(x1):
        y = np.array(curves[j], dtype=float)
        y[np.isposinf(y)] = np.nan
        ax.plot(p, y, color=cmap(j / max(len(x1) - 1, 1)), linewidth=1.0,
                label=("q = %g" if kind != "ps" else "s = %g") % xv)
    for pv in (11, 24):
        if p[0] <= pv <= p[-1]:
            ax.axvline(pv, color="grey", linestyle="--", linewidth=0.8)
    ax.set_xlabel("pipeline precision p (bits)")
    ax.set_ylabel("SNR (dB)")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    if len(x1) <= 24:
        ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    path = os.path.join(out_dir, "snr_vs_p.png")
    R.write_figure(fig, path)
    plt.close(fig)
    paths.append(path)
    return paths


def write_outputs(f, kind, title, out_dir, record):
    """All files of one landscape into out_dir (rank 0 only)."""
    landscape, table = f.GetLandscape(), f.GetTable()
    files = {"vti": os.path.join(out_dir, "landscape.vti"), "csv": os.path.join(out_dir, "landscape.csv"),
             "features": os.path.join(out_dir, "features.json"), "record": os.path.join(out_dir, "landscape.json")}
    R.write_vti(landscape, files["vti"])
    write_csv(table, files["csv"])
    features = json.loads(f.GetFeaturesJSON()) if f.GetFeaturesJSON() else {"kind": "p-q-s", "notes": [
        "features are extracted from 2-D landscapes (p-q or p-s)"]}

    def write_features(tmp):
        with open(tmp, "w") as out:
            json.dump(features, out, indent=2)
            out.write("\n")
    R._atomic(files["features"], write_features)
    files["figures"] = figures(landscape, kind, title, out_dir)
    R.write_json(R.json_safe(record), files["record"])
    return files, features
