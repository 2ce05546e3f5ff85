"""Volume data: the built-in sources and the real volumes in shared/data.

Every loader returns a vtkImageData with single-component point scalars, or
raises DataError naming the problem (missing file, wrong size, bad header).
"""
import os

from . import installation


class DataError(ValueError):
    """A data set that cannot be loaded, with the reason."""


def shared_data_dir():
    """$PRECISIONDVR_DATA, else PREFIX/share/PrecisionDVR/data: in an
    install the folder to put the volumes (or a link to them) in; in the build
    tree a link to the checkout's ../shared/data (CMake's
    PRECISIONDVR_DATA_DIR)."""
    env = os.environ.get("PRECISIONDVR_DATA")
    if env:
        return env
    return installation.DATA_DEFAULT


def _require(path, size=None):
    if not os.path.isfile(path):
        raise DataError("data file %s does not exist (set PRECISIONDVR_DATA to the shared data folder)" % path)
    if size is not None and os.path.getsize(path) != size:
        raise DataError("%s has %d bytes, expected %d: truncated or not this data set"
                        % (path, os.path.getsize(path), size))


def _finish(reader, name):
    reader.Update()
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    if scalars is None or image.GetNumberOfPoints() == 0:
        raise DataError("%s: the reader produced no point scalars (the file is truncated, damaged or not a "
                        "volume in this format)" % name)
    if not scalars.GetName():
        scalars.SetName("scalars")
    out = image.NewInstance()
    out.ShallowCopy(image)
    return out


def marschner_lobb(resolution=40):
    from precisiondvr_vtk.PrecisionDVRFilters import vtkMarschnerLobbSource
    s = vtkMarschnerLobbSource()
    s.SetResolution(resolution)
    return _finish(s, "marschner-lobb")


def shepp_logan(resolution=128):
    from precisiondvr_vtk.PrecisionDVRFilters import vtkSheppLoganSource
    s = vtkSheppLoganSource()
    s.SetResolution(resolution)
    return _finish(s, "shepp-logan")


def _hydrogen_atom():
    return _raw_volume(_shared("hydrogen_atom", "hydrogen_atom_128x128x128_uint8.raw"))


def _walnut():
    # walnut.dat: Resolution 128 96 114, SliceThickness 1 1 1, Format USHORT.
    return _raw_volume(_shared("walnut_ct", "walnut.dat"))


def _headsq():
    # 93 little-endian int16 slices of 64x64, spacing 3.2 x 3.2 x 1.5.
    from vtkmodules.vtkIOImage import vtkImageReader2
    from vtkmodules.util import vtkConstants as C
    folder = os.path.join(shared_data_dir(), "headsq_ct")
    for k in (1, 93):
        _require(os.path.join(folder, "quarter.%d" % k), 64 * 64 * 2)
    r = vtkImageReader2()
    r.SetFilePrefix(os.path.join(folder, "quarter"))
    r.SetFilePattern("%s.%d")
    r.SetFileNameSliceOffset(1)
    r.SetFileDimensionality(2)
    r.SetDataExtent(0, 63, 0, 63, 0, 92)
    r.SetDataScalarType(C.VTK_SHORT)
    r.SetDataByteOrderToLittleEndian()
    r.SetDataSpacing(3.2, 3.2, 1.5)
    return _finish(r, "headsq")


def _head_mr():
    from vtkmodules.vtkIOImage import vtkMetaImageReader
    path = os.path.join(shared_data_dir(), "head_mr_vtk", "HeadMRVolume.mhd")
    _require(path)
    _require(os.path.join(os.path.dirname(path), "HeadMRVolume.raw"), 48 * 62 * 42)
    _check_header(path)
    r = vtkMetaImageReader()
    r.SetFileName(path)
    return _finish(r, "head-mr")


def _check_header(path):
    """The header against the payload, before a VTK reader trusts it."""
    from precisiondvr_vtk.PrecisionDVRFilters import vtkVolumeFileCheck
    c = vtkVolumeFileCheck()
    c.SetFileName(path)
    limit = os.environ.get("PRECISIONDVR_MEMORY_LIMIT_MIB")
    if limit:
        c.SetMemoryLimitMiB(float(limit))
    if not c.Check():
        raise DataError(c.GetLastError())


def _shared(*parts):
    return os.path.join(shared_data_dir(), *parts)


def _slc(path):
    from vtkmodules.vtkIOImage import vtkSLCReader
    _require(path)
    _check_header(path)
    r = vtkSLCReader()
    r.SetFileName(path)
    return _finish(r, os.path.basename(path))


def _raw_volume(path, spacing=None):
    """A Voreen/Inviwo .dat or a name_WxHxD_type.raw[.gz], read as the plugin's
    reader reads it in ParaView: voxel (i, j, k) at offset i + W (j + H k),
    no row flip (vtkImageReader2's default would mirror y)."""
    from precisiondvr_vtk.PrecisionDVRIO import vtkRawVolumeReader
    _require(path)
    _check_header(path)
    r = vtkRawVolumeReader()
    r.SetFileName(path)
    if spacing:
        r.SetDataSpacing(*spacing)
    limit = os.environ.get("PRECISIONDVR_MEMORY_LIMIT_MIB")
    if limit:
        r.SetMemoryLimitMiB(float(limit))
    r.Update()
    if r.GetLastError():
        raise DataError(r.GetLastError())
    return _finish(r, os.path.basename(path))


def _legacy_vtk(path):
    from vtkmodules.vtkIOLegacy import vtkStructuredPointsReader
    _require(path)
    _check_header(path)
    r = vtkStructuredPointsReader()
    r.SetFileName(path)
    return _finish(r, os.path.basename(path))


def _vti(path):
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    _require(path)
    r = vtkXMLImageDataReader()
    r.SetFileName(path)
    return _finish(r, os.path.basename(path))


def _lidc2():
    # gzip raw, 256x256x133 uint8; the spacing is in the vtk-js index.json beside it.
    return _raw_volume(_shared("lidc2_ct", "LIDC2_256x256x133_uint8.raw.gz"), spacing=(1.40625, 1.40625, 2.5))


CATALOGUE = {
    "marschner-lobb": (marschner_lobb, "Marschner-Lobb 40^3 (synthetic, double)"),
    "shepp-logan": (shepp_logan, "3-D Shepp-Logan phantom 128^3 (synthetic, double)"),
    "hydrogen-atom": (_hydrogen_atom, "hydrogen atom 128^3 uint8 (simulated)"),
    "headsq": (_headsq, "VTK headsq CT 64x64x93 int16 (real CT)"),
    "head-mr": (_head_mr, "VTK HeadMRVolume 48x62x42 uint8 (real MRI)"),
    "neghip": (lambda: _slc(_shared("neghip_vtk", "neghip.slc")), "neghip 66^3 uint8 (simulated)"),
    "embryo": (lambda: _slc(_shared("embryo", "embryo.slc")), "embryo 256^3 uint8 (real scan)"),
    "iron-protein": (lambda: _legacy_vtk(_shared("iron_protein", "ironProt.vtk")), "iron protein 68^3 uint8"),
    "hydrogen-orbital": (lambda: _vti(os.path.join(shared_data_dir(), "hydrogen_orbital_float", "hydrogen.vti")),
                         "hydrogen orbital 64^3 float32"),
    "lidc2": (_lidc2, "LIDC2 chest CT 256x256x133 uint8 (real CT)"),
    "walnut": (_walnut, "walnut CT 128x96x114 uint16 (real CT, EIMI Muenster)"),
}


def load(name):
    """A catalogue name or a path to a .vti / .mhd / .vtk / .slc / .dat / .raw[.gz] file."""
    if name in CATALOGUE:
        return CATALOGUE[name][0]()
    lower = name.lower()
    if lower.endswith(".vti"):
        return _vti(name)
    if lower.endswith(".mhd") or lower.endswith(".mha"):
        from vtkmodules.vtkIOImage import vtkMetaImageReader
        _require(name)
        _check_header(name)
        r = vtkMetaImageReader()
        r.SetFileName(name)
        return _finish(r, name)
    if lower.endswith(".vtk"):
        return _legacy_vtk(name)
    if lower.endswith(".slc"):
        return _slc(name)
    if lower.endswith(".dat") or lower.endswith(".raw") or lower.endswith(".raw.gz"):
        return _raw_volume(name)
    raise DataError("unknown data '%s': use one of %s or a .vti/.mhd/.vtk/.slc/.dat/.raw[.gz] file"
                    % (name, ", ".join(sorted(CATALOGUE))))
