"""Bad input to the mapper gives a clear error naming the problem, a zeroed
(never stale) image, and no crash."""
import os
import math

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkRectilinearGrid
from vtkmodules.vtkRenderingCore import vtkCamera

from precisiondvr import render as R
from precisiondvr import transfer_function as TF
from harness import check, finish


def volume(n=4, comps=1, value=0.5):
    img = vtkImageData()
    img.SetDimensions(n, n, n)
    a = vtkDoubleArray()
    a.SetName("v")
    a.SetNumberOfComponents(comps)
    a.SetNumberOfTuples(n ** 3)
    a.Fill(value)
    img.GetPointData().SetScalars(a)
    return img


def attempt(image, **settings):
    op, col = TF.build(TF.load("transparent"), (0.0, 1.0))
    vol, mapper = R.make_volume(image, op, col, settings)
    cam = R.default_camera(image) if isinstance(image, vtkImageData) and image.GetNumberOfPoints() else vtkCamera()
    ok = mapper.ComputeImage(vol, cam, 8, 8)
    out = mapper.GetOutputImage().GetPointData().GetScalars()
    zero = all(out.GetRange(c) == (0.0, 0.0) for c in range(4))
    return ok, mapper.GetLastError(), zero


ok, err, zero = attempt(volume(), Precision=16)
check(ok and err == "", "a valid volume renders (%s)" % err)

ok, err, zero = attempt(volume(), Precision=1)
check(not ok and "p=1" in err and zero, "p = 1 is an error: %s" % err)
ok, err, zero = attempt(volume(), Precision=5000)
check(not ok and "p=5000" in err, "p = 5000 is an error: %s" % err)
ok, err, zero = attempt(volume(), Precision=24, CompositingPrecision=-3)
check(not ok and "negative" in err, "negative stage override is an error: %s" % err)

ok, err, zero = attempt(volume(), Format="fp17")
check(not ok and "fp17" in err and "fp16" in err and zero, "an unknown format name is an error listing the known ones: %s" % err)
ok, err, zero = attempt(volume(), InterpolationFormat="half")
check(not ok and "interpolation" in err and "'half'" in err, "an unknown stage format is an error: %s" % err)
ok, err, zero = attempt(volume(), Precision=18, ExponentMin=-7, ExponentMax=3, Subnormals=True)
check(not ok and "no normal numbers" in err and zero, "subnormals without a normal binade are refused: %s" % err)
ok, err, zero = attempt(volume(), Precision=64, Backend=2)
check(not ok and "fast back-end" in err and zero, "the fast back-end refuses p > 53: %s" % err)

ok, err, zero = attempt(volume(comps=3))
check(not ok and "3 components" in err and zero, "3-component scalars are an error: %s" % err)

nan = volume()
nan.GetPointData().GetScalars().SetValue(5, math.nan)
ok, err, zero = attempt(nan)
check(not ok and "voxel (1, 1, 0)" in err and zero, "a NaN voxel is rejected with its index: %s" % err)
inf = volume()
inf.GetPointData().GetScalars().SetValue(0, math.inf)
ok, err, zero = attempt(inf)
check(not ok and "voxel (0, 0, 0)" in err, "an Inf voxel is rejected: %s" % err)

byte = vtkImageData()
byte.SetDimensions(4, 4, 4)
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
b = vtkUnsignedCharArray()
b.SetNumberOfTuples(64)
b.Fill(7)
b.SetName("bytes")
byte.GetPointData().SetScalars(b)
ok, err, zero = attempt(byte, Quantization=12)
check(not ok and "q=12" in err and "8 bits" in err, "q above an 8-bit data's resolution: %s" % err)
ok, err, zero = attempt(byte, Quantization=8)
check(ok, "q equal to the data's resolution is fine (%s)" % err)

empty = vtkImageData()
empty.SetDimensions(0, 0, 0)
ok, err, zero = attempt(empty)
check(not ok and err != "", "an empty volume is an error: %s" % err)

grid = vtkRectilinearGrid()
grid.SetDimensions(2, 2, 2)
f = vtkFloatArray()
f.SetNumberOfTuples(8)
f.Fill(1.0)
grid.GetPointData().SetScalars(f)
ok, err, zero = attempt(grid)
check(not ok and "vtkImageData" in err, "non-image input is an error: %s" % err)

ok, err, zero = attempt(volume(), SamplesPerVoxel=-1.0)
check(not ok and "s=-1" in err, "s = -1 is an error: %s" % err)

# A TF JSON with unsorted, NaN or missing nodes is refused with the reason.
for bad, needle in (({"Points": [0, 0, 0.5, 0]}, "RGBPoints"),
                    ({"RGBPoints": [1, 0, 0, 0, 0, 1, 1, 1]}, "sorted"),
                    ({"RGBPoints": [0, 0, 0, 0, 1, float("nan"), 1, 1]}, "non-finite"),
                    ({"RGBPoints": [0, 0, 0, 0], "Points": [0, 2.0, 0.5, 0]}, "outside [0, 1]")):
    try:
        TF.parse(bad, "bad.json")
        check(False, "malformed TF %s refused" % bad)
    except TF.TransferFunctionError as e:
        check(needle in str(e), "malformed TF refused: %s" % e)

# Volume files whose headers lie: each refused by name and numbers before a
# VTK reader trusts them (no crash, no huge allocation, no garbage volume).
import tempfile
from precisiondvr import data as D


def check_refused(cases):
    """Each (path, needle): loading is refused with a message naming the file and the problem."""
    for path, needle in cases:
        try:
            img = D.load(path)
            check(False, "%s refused (it loaded %s)" % (os.path.basename(path), img.GetDimensions()))
        except D.DataError as e:
            check(needle in str(e) and os.path.basename(path) in str(e), "%s: %s" % (os.path.basename(path), e))


with tempfile.TemporaryDirectory() as tmp:
    def write(name, text, payload=b""):
        path = os.path.join(tmp, name)
        with open(path, "wb") as f:
            f.write(text.encode() + payload)
        return path

    cases = [
        (write("trunc.mhd", "NDims = 3\nDimSize = 8 8 8\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n",
               b"x" * 300), "promises 512 bytes of voxels but the file holds 300 (truncated)"),
        (write("huge.mhd", "NDims = 3\nDimSize = 4294967296 4294967296 4294967296\nElementType = MET_UCHAR\n"
               "ElementDataFile = LOCAL\n"), "overflows 64-bit arithmetic"),
        (write("big.mhd", "NDims = 3\nDimSize = 100000 100000 1000\nElementType = MET_UCHAR\n"
               "ElementDataFile = LOCAL\n"), "MiB allowed"),
        (write("gone.mhd", "NDims = 3\nDimSize = 8 8 8\nElementType = MET_UCHAR\nElementDataFile = gone.raw\n"),
         "gone.raw does not exist"),
        (write("type.mhd", "NDims = 3\nDimSize = 8 8 8\nElementType = MET_FLOAT16\nElementDataFile = LOCAL\n"),
         "MET_FLOAT16"),
        (write("trunc.vtk", "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 8 8 8\n"
               "SPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 512\nSCALARS s unsigned_char 1\nLOOKUP_TABLE default\n",
               b"x" * 100), "truncated"),
        (write("count.vtk", "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 8 8 8\n"
               "POINT_DATA 500\nSCALARS s unsigned_char 1\nLOOKUP_TABLE default\n", b"x" * 512), "differs from"),
        (write("bad.slc", "11111\n-4 66 66 8\n1 1 1\n1 0 1 0\n"), "'-4' is not a positive integer"),
        (write("empty.mhd", ""), "no DimSize"),
        (write("cut_8x8x8_uint16.raw", "", b"x" * 1000), "promises 1024 bytes of voxels but the file holds 1000"),
        (write("lost.dat", "ObjectFileName: lost.raw\nResolution: 8 8 8\nFormat: UCHAR\n"),
         "lost.raw it names does not exist"),
        (write("plain_8x8x8_uint8.raw.gz", "", b"x" * 512), "is named .gz but is not gzip-compressed"),
    ]
    # A .vti cut in the middle of its payload.
    whole = D.marschner_lobb(8)
    vti = os.path.join(tmp, "whole.vti")
    R.write_vti(whole, vti)
    with open(vti, "rb") as f:
        head = f.read()
    cases.append((write("cut.vti", "", head[: len(head) // 2]), "truncated, damaged"))
    check_refused(cases)
    ok = write("ok.mhd", "NDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n",
               bytes(range(64)))
    img = D.load(ok)
    check(img.GetDimensions() == (4, 4, 4) and img.GetPointData().GetScalars().GetRange() == (0.0, 63.0),
          "a valid LOCAL .mhd loads (%s)" % (img.GetDimensions(),))

    # MetaImage layouts MetaIO honours (issue 17) pass the header check and
    # vtkMetaImageReader then reads the right voxels: HeaderSize 16 and -1 on
    # a .raw, HeaderSize on a LOCAL .mha, one big-endian channel, CRLF lines
    # with ':' and MetaIO's synonyms, zlib data with its CompressedDataSize,
    # ASCII values, a LIST of slice files.
    import struct
    import zlib
    meta = "NDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\n"
    ramp = bytes(range(64))

    def voxels(path):
        img = D.load(path)
        a = img.GetPointData().GetScalars()
        return img.GetDimensions(), [a.GetValue(i) for i in range(a.GetNumberOfValues())]

    write("skip.raw", "", b"\xff" * 16 + ramp)
    write("end.raw", "", b"junk" * 10 + ramp)
    for z in range(4):
        write("slice%d.raw" % z, "", ramp[16 * z:16 * z + 16])
    local = meta + "HeaderSize = 256\nElementDataFile = LOCAL\n"
    msb = ("NDims = 3\nDimSize = 4 4 4\nElementNumberOfChannels = 1\nElementByteOrderMSB = True\n"
           "ElementType = MET_USHORT\nElementDataFile = LOCAL\n")
    crlf = ("ObjectType = Image\r\nNDims = 3\r\nBinaryData = True\r\nBinaryDataByteOrderMSB = False\r\n"
            "CompressedData = False\r\nTransformMatrix = 1 0 0 0 1 0 0 0 1\r\nOffset = 0 0 0\r\n"
            "AnatomicalOrientation = RAI\r\nElementSpacing: 1 1 1\r\nDimSize: 4 4 4\r\n"
            "ElementType = MET_UCHAR\r\nElementDataFile = LOCAL\r\n")
    packed = zlib.compress(ramp)
    valid = [
        (write("skip.mhd", meta + "HeaderSize = 16\nElementDataFile = skip.raw\n"), list(range(64))),
        (write("end.mhd", meta + "HeaderSize = -1\nElementDataFile = end.raw\n"), list(range(64))),
        (write("local.mha", local.ljust(256), ramp), list(range(64))),
        (write("msb.mha", msb, struct.pack(">64H", *[1000 * i for i in range(64)])), [1000 * i for i in range(64)]),
        (write("crlf.mha", crlf, ramp), list(range(64))),
        (write("zlib.mha", meta + "CompressedData = True\nCompressedDataSize = %d\nElementDataFile = LOCAL\n"
               % len(packed), packed), list(range(64))),
        (write("ascii.mha", meta + "BinaryData = False\nElementDataFile = LOCAL\n" +
               " ".join(str(v) for v in range(64)) + "\n"), list(range(64))),
        (write("list.mhd", meta + "ElementDataFile = LIST\n" + "".join("slice%d.raw\n" % z for z in range(4))),
         list(range(64))),
    ]
    for path, expected in valid:
        try:
            dims, values = voxels(path)
            check(dims == (4, 4, 4) and values == expected,
                  "%s loads its voxels through vtkMetaImageReader (%s, %s...)"
                  % (os.path.basename(path), dims, values[:4]))
        except D.DataError as e:
            check(False, "%s is a valid MetaImage file: %s" % (os.path.basename(path), e))
    # Still refused, by name: a short payload after HeaderSize, HeaderSize
    # past the end of the file or negative other than -1, zlib data without
    # its size in a LOCAL file, absurd sizes.
    write("short.raw", "", b"\xff" * 16 + ramp[:50])
    write("tiny.raw", "", b"\xff" * 10)
    refused = [
        (write("short.mhd", meta + "HeaderSize = 16\nElementDataFile = short.raw\n"),
         "promises 64 bytes of voxels but the file holds 50 (truncated)"),
        (write("past.mhd", meta + "HeaderSize = 16\nElementDataFile = tiny.raw\n"), "HeaderSize 16 is larger than"),
        (write("shortend.mhd", meta + "HeaderSize = -1\nElementDataFile = tiny.raw\n"), "holds 10 (truncated)"),
        (write("minus.mhd", meta + "HeaderSize = -2\nElementDataFile = skip.raw\n"), "HeaderSize '-2' must be -1"),
        (write("nosize.mha", meta + "CompressedData = True\nElementDataFile = LOCAL\n", packed),
         "needs CompressedDataSize"),
        (write("absurd.mhd", "NDims = 3\nDimSize = 4294967296 4294967296 4294967296\nElementType = MET_UCHAR\n"
               "HeaderSize = -1\nElementDataFile = end.raw\n"), "overflows 64-bit arithmetic"),
    ]
    check_refused(refused)

finish("test_bad_input")
