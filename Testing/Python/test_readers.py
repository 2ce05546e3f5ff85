"""ParaView opens what the CLI opens (issue 14 item 6), through the same
reader factory as File > Open (OpenDataFile):

- synthetic raw volumes (always): Voreen and Inviwo descriptors, named .raw
  and .raw.gz in both byte orders, and bad files refused with a message and
  an empty output, never a crash or a wrong volume;
- every data set of shared/data (when that folder exists): the voxels,
  dimensions and spacing ParaView reads equal the CLI catalogue's.
"""
import gzip
import os
import struct
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
from harness import check, finish  # noqa: E402
import harness  # noqa: E402

import numpy as np  # noqa: E402
from paraview import simple, servermanager  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

from precisiondvr import paraview_support  # noqa: E402
from precisiondvr import data as D  # noqa: E402
import precisiondvr_vtk.PrecisionDVRIO  # noqa: E402,F401  (the readers' own methods, e.g. GetLastError)

paraview_support.load_plugin()


def harness_failures():
    return len(harness._failures)


def open_file(path, **properties):
    """The reader OpenDataFile picks, its output fetched, its last error."""
    reader = simple.OpenDataFile(path)
    if reader is None:
        return None, None, "no reader"
    for k, v in properties.items():
        setattr(reader, k, v)
    reader.UpdatePipeline()
    image = servermanager.Fetch(reader)
    vtk_reader = reader.GetClientSideObject()
    error = vtk_reader.GetLastError() if hasattr(vtk_reader, "GetLastError") else ""
    name = reader.GetXMLName()
    simple.Delete(reader)
    return name, image, error


def arrays(image):
    pd = image.GetPointData()
    return {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}


def write(path, payload, gz=False):
    with (gzip.open if gz else open)(path, "wb") as f:
        f.write(payload)
    return path


def synthetic(tmp):
    ramp = [1000 * i - 20000 for i in range(24)]  # int16 over 2x3x4, both bytes vary
    le = write(os.path.join(tmp, "ramp_2x3x4_int16le.raw"), struct.pack("<24h", *ramp))
    be = write(os.path.join(tmp, "ramp_2x3x4_int16be.raw.gz"), struct.pack(">24h", *ramp), gz=True)
    for path in (le, be):
        name, image, error = open_file(path)
        values = arrays(image).get("ramp_2x3x4_int16le" if path == le else "ramp_2x3x4_int16be")
        check(name == "DVRRawVolumeReader" and image.GetDimensions() == (2, 3, 4) and values is not None
              and values.tolist() == ramp and error == "",
              "%s opens with the plugin's reader, voxels in x-fastest order (%s, %s)"
              % (os.path.basename(path), name, error))
    # Voreen: the payload beside it, SliceThickness as spacing.
    write(os.path.join(tmp, "ct.bin"), struct.pack("<24H", *range(0, 24000, 1000)))
    with open(os.path.join(tmp, "ct.dat"), "w") as f:
        f.write("# a CT\nObjectFileName:\tct.bin\nResolution:\t2 3 4\nSliceThickness:\t0.5 0.5 2\n"
                "Format:\t\tUSHORT\nObjectModel:\tI\n")
    name, image, error = open_file(os.path.join(tmp, "ct.dat"))
    check(name == "DVRRawVolumeReader" and image.GetSpacing() == (0.5, 0.5, 2.0)
          and arrays(image)["ct"].tolist() == list(range(0, 24000, 1000)),
          "a Voreen .dat opens with its spacing (%s, %s)" % (name, image.GetSpacing()))
    # DataSpacing overrides what the file says.
    name, image, error = open_file(os.path.join(tmp, "ct.dat"), DataSpacing=[1.5, 0, 0])
    check(image.GetSpacing() == (1.5, 0.5, 2.0), "DataSpacing > 0 overrides the file's (%s)" % (image.GetSpacing(),))
    # Inviwo: two components become two arrays, basis over dims as spacing.
    pairs = [float(i) for i in range(48)]
    write(os.path.join(tmp, "pair.raw"), struct.pack("<48f", *pairs))
    with open(os.path.join(tmp, "pair.dat"), "w") as f:
        f.write("RawFile: pair.raw\nResolution: 2 3 4\nFormat: Vec2FLOAT32\nDataRange: 0 1\n"
                "BasisVector1: 2 0 0\nBasisVector2: 0 3 0\nBasisVector3: 0 0 8\n")
    name, image, error = open_file(os.path.join(tmp, "pair.dat"))
    a = arrays(image)
    check(sorted(a) == ["pair 0", "pair 1"] and a["pair 0"].tolist() == pairs[0::2]
          and a["pair 1"].tolist() == pairs[1::2] and image.GetSpacing() == (1.0, 1.0, 2.0),
          "an Inviwo Vec2 .dat gives one array per component (%s, %s)" % (sorted(a), image.GetSpacing()))

    # Bad files: an error naming the problem, an empty output, no crash.
    bad = [
        (write(os.path.join(tmp, "cut_4x4x4_uint8.raw"), bytes(50)), "holds 50 (truncated)"),
        (write(os.path.join(tmp, "long_4x4x4_uint8.raw.gz"), bytes(70), gz=True), "unpacks to more than 64"),
        (write(os.path.join(tmp, "bad_4x4x4_uint8.raw.gz"), b"not a gzip stream, but long enough"), "not gzip-compressed"),
    ]
    with open(os.path.join(tmp, "gone.dat"), "w") as f:
        f.write("ObjectFileName: gone.raw\nResolution: 4 4 4\nFormat: UCHAR\n")
    bad.append((os.path.join(tmp, "gone.dat"), "gone.raw it names does not exist"))
    with open(os.path.join(tmp, "huge.dat"), "w") as f:
        f.write("ObjectFileName: ct.bin\nResolution: 400000 400000 400000\nFormat: UCHAR\n")
    bad.append((os.path.join(tmp, "huge.dat"), "MiB allowed"))
    for path, needle in bad:
        name, image, error = open_file(path)
        check(name == "DVRRawVolumeReader" and image.GetNumberOfPoints() == 0 and needle in error,
              "%s is refused with '%s' and an empty output (%s: %s)" % (os.path.basename(path), needle, name, error))
    # SLC: a header the check refuses never reaches vtkSLCReader.
    with open(os.path.join(tmp, "bad.slc"), "w") as f:
        f.write("11111\n-4 66 66 8\n1 1 1\n1 0 1 0\n")
    name, image, error = open_file(os.path.join(tmp, "bad.slc"))
    check(name == "DVRSLCReader" and image.GetNumberOfPoints() == 0 and "'-4' is not a positive integer" in error,
          "a bad .slc is refused by the plugin's SLC reader (%s: %s)" % (name, error))


# shared/data: (folder/file, catalogue name or None, extra reader properties).
SHARED = [
    ("hydrogen_atom/hydrogen_atom_128x128x128_uint8.raw", "hydrogen-atom", {}),
    ("walnut_ct/walnut.dat", "walnut", {}),
    ("nucleon/nucleon_41x41x41_uint8.raw", None, {}),
    ("headsq_ct/quarter.nhdr", "headsq", {}),
    ("head_mr_vtk/HeadMRVolume.mhd", "head-mr", {}),
    ("neghip_vtk/neghip.slc", "neghip", {}),
    ("embryo/embryo.slc", "embryo", {}),
    ("iron_protein/ironProt.vtk", "iron-protein", {}),
    ("hydrogen_orbital_float/hydrogen.vti", "hydrogen-orbital", {}),
    # The spacing is in the vtk-js index.json beside it, not in the name.
    ("lidc2_ct/LIDC2_256x256x133_uint8.raw.gz", "lidc2", {"DataSpacing": [1.40625, 1.40625, 2.5]}),
    ("bi2o3_density/Bi2O3.dat", None, {}),
    ("vhf_head_ct/vhf_head_512x512x234_int16le.raw.gz", None, {}),
]


# The raw payloads read here with numpy, independently of every reader:
# voxel (i, j, k) is value i + W (j + H k) of the file (Voreen, Inviwo and
# Open SciVis all store volumes so; no row is flipped).
RAW_BYTES = {
    "hydrogen_atom/hydrogen_atom_128x128x128_uint8.raw": ("hydrogen_atom/hydrogen_atom_128x128x128_uint8.raw", "u1"),
    "walnut_ct/walnut.dat": ("walnut_ct/walnut.raw", "<u2"),
    "nucleon/nucleon_41x41x41_uint8.raw": ("nucleon/nucleon_41x41x41_uint8.raw", "u1"),
    "lidc2_ct/LIDC2_256x256x133_uint8.raw.gz": ("lidc2_ct/LIDC2_256x256x133_uint8.raw.gz", "u1"),
    "vhf_head_ct/vhf_head_512x512x234_int16le.raw.gz": ("vhf_head_ct/vhf_head_512x512x234_int16le.raw.gz", "<i2"),
}


def file_voxels(data_dir, rel):
    path, dtype = RAW_BYTES[rel]
    path = os.path.join(data_dir, path)
    with (gzip.open if path.endswith(".gz") else open)(path, "rb") as f:
        return np.frombuffer(f.read(), dtype=dtype)


def shared(data_dir):
    for rel, name, properties in SHARED:
        path = os.path.join(data_dir, rel)
        reader, image, error = open_file(path, **properties)
        got = arrays(image) if image is not None else {}
        if rel in RAW_BYTES:
            scalars = image.GetPointData().GetScalars()
            check(scalars is not None and np.array_equal(vtk_to_numpy(scalars), file_voxels(data_dir, rel)),
                  "%s: ParaView's voxels are the file's, in the file's order" % rel)
        if rel == "bi2o3_density/Bi2O3.dat":
            both = np.frombuffer(open(os.path.join(data_dir, "bi2o3_density/Bi2O3.raw"), "rb").read(), "<f4")
            check(sorted(got) == ["Bi2O3 0", "Bi2O3 1"] and np.array_equal(got["Bi2O3 0"], both[0::2])
                  and np.array_equal(got["Bi2O3 1"], both[1::2])
                  and np.allclose(image.GetSpacing(), (5.684 / 80,) * 3, rtol=1e-15),
                  "Bi2O3.dat: its two components as two arrays, spacing basis / 80 (%s)" % (image.GetSpacing(),))
        if name is None:
            check(image is not None and image.GetNumberOfPoints() > 0 and error == "" and got,
                  "%s opens (%s, %s points)" % (rel, reader, image.GetNumberOfPoints() if image else 0))
            continue
        want = D.load(name)
        want_values = vtk_to_numpy(want.GetPointData().GetScalars())
        scalars = image.GetPointData().GetScalars() if image else None
        values = vtk_to_numpy(scalars) if scalars is not None else np.zeros(0)
        check(image.GetDimensions() == want.GetDimensions()
              and np.allclose(image.GetSpacing(), want.GetSpacing(), rtol=0, atol=1e-12)
              and values.dtype == want_values.dtype and np.array_equal(values, want_values),
              "%s in ParaView (%s) holds the catalogue's '%s' voxel for voxel (dims %s, spacing %s)"
              % (rel, reader, name, image.GetDimensions(), image.GetSpacing()))


with tempfile.TemporaryDirectory() as tmp:
    synthetic(tmp)

data_dir = D.shared_data_dir()
if os.path.isdir(data_dir):
    shared(data_dir)
elif harness_failures() == 0:
    # The synthetic part passed; the real-data part is skipped, visibly.
    print("SKIP (shared data part): no shared data folder at %s (set PRECISIONDVR_DATA)" % data_dir)
    harness.leave(77)
finish("test_readers")
