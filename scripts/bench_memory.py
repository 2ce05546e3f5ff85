"""Peak memory of a render against the size of its volume (issue 29 item 1;
docs/bench.md "Memory (issue 29)"); a measurement, not a test.

    scripts/bench_memory.sh [--work DIR] [--size N] [--resolution N]
                            [--formats p24 fp16 p53] [--no-embryo]
                            [--render-args "--q 12"] [--json FILE]

For each volume (a synthetic --resolution^3 uint16 volume, ParaView's
Wavelet quantized to 16 bits and written once to --work as a .raw file,
and the embryo 256^3 uint8 of the shared data) and each format (default
p = 24, fp16, p = 53; also p8 and p64, the MPFR back-end) it runs
`bin/precision-dvr render` at s = 1 under /usr/bin/time, whose maximum
resident set size is that of the largest process (pvpython). The
baseline is the same command on a 2^3 volume of the same type: the
interpreter, VTK, the plugin and the X connection, everything but the
volume. Printed per row: the peak, the peak above the baseline in MiB and
as a multiple of the input array's bytes (issue 29's target: at most 3x
for 16- and 32-bit data, 6x for 8-bit data), the render's own seconds
(preparation and rays, from its JSON record), and the SHA-1 of the float
image (.vti) the render wrote, so that runs before and after a change can
be checked to give the same bits. PRECISIONDVR_BUILD=DIR measures another
build with the same script.
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CLI = os.path.join(HERE, "bin", "precision-dvr")
FORMATS = {"p8": ["--p", "8"], "p24": ["--p", "24"], "fp16": ["--format", "fp16"], "p53": ["--p", "53"],
           "p64": ["--p", "64"]}
MIB = 1024.0 * 1024.0


def write_wavelet(path, n, type_name):
    """ParaView's Wavelet on n^3 points, scaled to the type's full range."""
    from vtkmodules.vtkImagingCore import vtkRTAnalyticSource, vtkImageShiftScale
    from vtkmodules.vtkIOImage import vtkImageWriter
    src = vtkRTAnalyticSource()
    src.SetWholeExtent(0, n - 1, 0, n - 1, 0, n - 1)
    src.Update()
    lo, hi = src.GetOutput().GetPointData().GetScalars().GetRange(0)
    top = {"uint16": 65535.0, "uint8": 255.0}[type_name]
    cast = vtkImageShiftScale()
    cast.SetInputConnection(src.GetOutputPort())
    cast.SetShift(-lo)
    cast.SetScale(top / (hi - lo))
    cast.ClampOverflowOn()
    if type_name == "uint16":
        cast.SetOutputScalarTypeToUnsignedShort()
    else:
        cast.SetOutputScalarTypeToUnsignedChar()
    w = vtkImageWriter()
    w.SetInputConnection(cast.GetOutputPort())
    w.SetFileDimensionality(3)
    w.SetFileName(path)
    w.Write()


def volume_file(work, n, type_name):
    path = os.path.join(work, "wavelet_%dx%dx%d_%s.raw" % (n, n, n, type_name))
    size = n ** 3 * {"uint16": 2, "uint8": 1}[type_name]
    if not (os.path.isfile(path) and os.path.getsize(path) == size):
        print("writing %s" % path, flush=True)
        write_wavelet(path, n, type_name)
    return path


def peak_kib(data, fmt, size, out, extra):
    """The render's maximum resident set size in KiB (/usr/bin/time %M)."""
    cmd = ["/usr/bin/time", "-f", "PEAK_KIB %M", CLI, "render", "--data", data, "--s", "1",
           "--size", str(size), "--out", out, "--overwrite"] + FORMATS[fmt] + extra
    print("$ " + " ".join(cmd), flush=True)
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines = done.stdout.splitlines()
    peaks = [int(l.split()[1]) for l in lines if l.startswith("PEAK_KIB ")]
    if done.returncode != 0 or not peaks:
        sys.exit("failed (%d): %s\n%s" % (done.returncode, " ".join(cmd), done.stdout))
    for l in lines:
        if l.startswith("rendered "):
            print("  " + l, flush=True)
    with open(out + ".vti", "rb") as f:
        digest = hashlib.sha1(f.read()).hexdigest()
    with open(out + ".json") as f:
        seconds = json.load(f)["render_seconds"]
    return peaks[-1], digest, seconds


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--work", default=os.path.join(os.environ.get("TMPDIR", "/tmp"), "pdvr-bench-memory"),
                    help="folder for the synthetic volumes and the images (default $TMPDIR/pdvr-bench-memory)")
    ap.add_argument("--resolution", type=int, default=512, help="edge of the synthetic uint16 volume (default 512)")
    ap.add_argument("--size", type=int, default=300, help="image edge in pixels (default 300)")
    ap.add_argument("--formats", nargs="+", choices=sorted(FORMATS), default=["p24", "fp16", "p53"])
    ap.add_argument("--no-embryo", action="store_true", help="only the synthetic volume")
    ap.add_argument("--render-args", default="", help="more options for every render, e.g. \"--q 12\"")
    ap.add_argument("--json", help="also write the rows as JSON")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    n = args.resolution
    volumes = [("wavelet %d^3 uint16" % n, volume_file(args.work, n, "uint16"), 2 * n ** 3,
                volume_file(args.work, 2, "uint16"))]
    if not args.no_embryo:
        from precisiondvr import data as datasets
        embryo = os.path.join(datasets.shared_data_dir(), "embryo", "embryo.slc")
        volumes.append(("embryo 256^3 uint8", embryo, 256 ** 3, volume_file(args.work, 2, "uint8")))
    rows = []
    for name, path, nbytes, tiny in volumes:
        for fmt in args.formats:
            out = os.path.join(args.work, "image")
            extra = args.render_args.split()
            base, _, _ = peak_kib(tiny, fmt, args.size, out, extra)
            peak, digest, seconds = peak_kib(path, fmt, args.size, out, extra)
            above = (peak - base) * 1024.0
            rows.append({"volume": name, "format": " ".join([fmt] + extra), "array_mib": nbytes / MIB, "baseline_mib": base / 1024.0,
                         "peak_mib": peak / 1024.0, "above_mib": above / MIB, "ratio": above / nbytes,
                         "image_sha1": digest, "render_seconds": seconds})
    print()
    print("| volume | format | array MiB | baseline MiB | peak MiB | above baseline MiB | x array | render s | image SHA-1 |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---|")
    for r in rows:
        print("| %s | %s | %.0f | %.0f | %.0f | %.0f | %.2f | %.2f | %s |" % (r["volume"], r["format"], r["array_mib"],
              r["baseline_mib"], r["peak_mib"], r["above_mib"], r["ratio"], r["render_seconds"], r["image_sha1"][:12]))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
