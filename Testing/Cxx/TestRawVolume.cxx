// Raw volumes (issue 14 item 6): Voreen and Inviwo descriptors and Open
// SciVis file names give the layout ParaView cannot guess; the payload is
// read exactly, byte-swapped when the file says so, gunzipped, and every
// size that does not match is refused with both numbers.
#include "RawVolume.h"
#include "TestHarness.h"
#include "VolumeHeaders.h"

#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>
#include <vector>

using namespace pdvr;

namespace
{

void Write(const std::string& path, const std::string& bytes)
{
  FILE* f = std::fopen(path.c_str(), "wb");
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

void WriteGzip(const std::string& path, const std::string& bytes)
{
  gzFile f = gzopen(path.c_str(), "wb");
  gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size()));
  gzclose(f);
}

// 2x3x2 uint16 voxels 0..11 (times 257, so both bytes differ) in one byte order.
std::string Voxels16(bool little)
{
  std::string s;
  for (int v = 0; v < 12; ++v)
  {
    const unsigned w = 257u * static_cast<unsigned>(v) + 1u;
    const char lo = static_cast<char>(w & 0xff), hi = static_cast<char>(w >> 8);
    s += little ? std::string{ lo, hi } : std::string{ hi, lo };
  }
  return s;
}

bool Holds16(const RawVolumeLayout& layout)
{
  std::vector<std::uint16_t> v(12);
  const std::string err = ReadRawVolume(layout, v.data(), 24);
  if (!err.empty())
  {
    std::printf("read failed: %s\n", err.c_str());
    return false;
  }
  for (int k = 0; k < 12; ++k)
  {
    if (v[k] != 257u * k + 1u)
    {
      std::printf("voxel %d = %u, expected %u\n", k, v[k], 257u * k + 1u);
      return false;
    }
  }
  return true;
}

void DescriptorsParse()
{
  RawVolumeLayout l;
  // Voreen, as walnut.dat (tabs, comments, ObjectModel).
  PDVR_CHECK(ParseVolumeDescriptor("# CT scan\nObjectFileName:\twalnut.raw\nResolution:\t128 96 114\n"
                                   "SliceThickness:\t1 1 2.5\nFormat:\t\tUSHORT\nObjectModel:\tI\n",
    "/data/w", &l).empty());
  PDVR_CHECK(l.Dims[0] == 128 && l.Dims[1] == 96 && l.Dims[2] == 114 && l.Type == RawScalar::UInt16);
  PDVR_CHECK(l.DataFile == "/data/w/walnut.raw" && l.SpacingGiven && l.Spacing[2] == 2.5 && l.Components == 1);
  PDVR_CHECK(l.LittleEndian && !l.Gzip);
  // Inviwo, as Bi2O3.dat: vectors, lower-case keys, a basis edge to edge.
  PDVR_CHECK(ParseVolumeDescriptor("rawfile: b.raw\nresolution: 80 40 20\nformat: Vec2FLOAT32\n"
                                   "ByteOrder: BigEndian\nBasisVector1: 8 0 0\nBasisVector2: 0 4 0\n"
                                   "BasisVector3: 0 0 4\nOffset: -4 -2 -2\nDataRange: 0 1\n",
    "", &l).empty());
  PDVR_CHECK(l.Type == RawScalar::Float32 && l.Components == 2 && !l.LittleEndian && l.DataFile == "b.raw");
  PDVR_CHECK_EQ(l.Spacing[0], 0.1);
  PDVR_CHECK_EQ(l.Spacing[2], 0.2);
  PDVR_CHECK_EQ(l.Origin[0], -3.95);
  PDVR_CHECK_EQ(l.Origin[2], -1.9);
  // What is refused, with the line and the reason.
  PDVR_CHECK(PdvrHas(ParseVolumeDescriptor("ObjectFileName: a\nResolution: 2 2\nFormat: UCHAR\n", "", &l),
    "line 2: Resolution needs three sizes"));
  PDVR_CHECK(PdvrHas(ParseVolumeDescriptor("ObjectFileName: a\nResolution: 2 2 2\nFormat: HALF\n", "", &l),
    "Format 'HALF' is not a scalar format"));
  PDVR_CHECK(PdvrHas(ParseVolumeDescriptor("ObjectFileName: a\nResolution: 2 2 0\nFormat: UCHAR\n", "", &l),
    "'0' is not a positive integer"));
  PDVR_CHECK(PdvrHas(ParseVolumeDescriptor("Resolution: 2 2 2\nFormat: UCHAR\n", "", &l), "needs ObjectFileName"));
  PDVR_CHECK(PdvrHas(ParseVolumeDescriptor("ObjectFileName: a\nResolution: 2 2 2\nFormat: UCHAR\n"
                                       "BasisVector1: 1 1 0\nBasisVector2: 0 1 0\nBasisVector3: 0 0 1\n",
    "", &l), "axis-aligned"));
  PDVR_CHECK(PdvrHas(ParseVolumeDescriptor("ObjectFileName: a\nResolution: 2 2 2\nFormat: UCHAR\n"
                                       "SliceThickness: 1 nan 1\n", "", &l), "three finite numbers"));
  PDVR_CHECK(PdvrHas(ParseVolumeDescriptor("ZONE T=\"tecplot\"\n", "", &l), "has no 'Key: value'"));
}

void FileNamesParse()
{
  RawVolumeLayout l;
  PDVR_CHECK(ParseRawFileName("/d/hydrogen_atom_128x128x128_uint8.raw", &l).empty());
  PDVR_CHECK(l.Dims[0] == 128 && l.Dims[2] == 128 && l.Type == RawScalar::UInt8 && !l.Gzip);
  PDVR_CHECK(ParseRawFileName("vhf_head_512x512x234_int16le.raw.gz", &l).empty());
  PDVR_CHECK(l.Dims[0] == 512 && l.Dims[2] == 234 && l.Type == RawScalar::Int16 && l.LittleEndian && l.Gzip);
  PDVR_CHECK(ParseRawFileName("x_3x4x5_FLOAT64BE.RAW", &l).empty());
  PDVR_CHECK(l.Type == RawScalar::Float64 && !l.LittleEndian && !l.SpacingGiven);
  PDVR_CHECK(ParseRawFileName("x_3x4x5_float.raw", &l).empty() && l.Type == RawScalar::Float32);
  PDVR_CHECK(PdvrHas(ParseRawFileName("/d/walnut.raw", &l), "does not say the volume's layout"));
  PDVR_CHECK(PdvrHas(ParseRawFileName("a_3x4_uint8.raw", &l), "does not say"));
  PDVR_CHECK(PdvrHas(ParseRawFileName("a_3x4x5_uint12.raw", &l), "does not say"));
}

void PayloadsRead(const std::string& dir)
{
  RawVolumeLayout l;
  const std::string le = dir + "/v_2x3x2_uint16.raw", be = dir + "/v_2x3x2_uint16be.raw";
  Write(le, Voxels16(true));
  Write(be, Voxels16(false));
  PDVR_CHECK(DescribeRawVolume(le, 0, &l).empty() && Holds16(l));
  PDVR_CHECK(DescribeRawVolume(be, 0, &l).empty() && Holds16(l));
  // A descriptor naming its payload beside it, and a gzip payload.
  Write(dir + "/v.dat", "ObjectFileName: v_2x3x2_uint16be.raw.gz\nResolution: 2 3 2\nFormat: USHORT\n"
                        "ByteOrder: BigEndian\n");
  WriteGzip(dir + "/v_2x3x2_uint16be.raw.gz", Voxels16(false));
  PDVR_CHECK(DescribeRawVolume(dir + "/v.dat", 0, &l).empty() && l.Gzip && Holds16(l));
  PDVR_CHECK(DescribeRawVolume(dir + "/v_2x3x2_uint16be.raw.gz", 0, &l).empty() && Holds16(l));
  PDVR_CHECK(CheckVolumeFile(dir + "/v.dat").empty());
  // Sizes that do not match: refused before reading, or while unpacking.
  Write(dir + "/t_2x3x2_uint16.raw", Voxels16(true).substr(0, 23));
  PDVR_CHECK(PdvrHas(DescribeRawVolume(dir + "/t_2x3x2_uint16.raw", 0, &l), "promises 24 bytes of voxels but the "
                                                                      "file holds 23 (truncated)"));
  PDVR_CHECK(PdvrHas(CheckVolumeFile(dir + "/t_2x3x2_uint16.raw"), "(truncated)"));
  WriteGzip(dir + "/s_2x3x2_uint16.raw.gz", Voxels16(true).substr(0, 20));
  PDVR_CHECK(DescribeRawVolume(dir + "/s_2x3x2_uint16.raw.gz", 0, &l).empty());
  std::vector<std::uint16_t> v(12);
  PDVR_CHECK(PdvrHas(ReadRawVolume(l, v.data(), 24), "unpacks to 20 bytes, expected 24 (truncated)"));
  WriteGzip(dir + "/g_2x3x2_uint16.raw.gz", Voxels16(true) + "xx");
  PDVR_CHECK(DescribeRawVolume(dir + "/g_2x3x2_uint16.raw.gz", 0, &l).empty());
  PDVR_CHECK(PdvrHas(ReadRawVolume(l, v.data(), 24), "unpacks to more than 24 bytes"));
  Write(dir + "/n_2x3x2_uint16.raw.gz", "not gzip at all, and long enough to be read as such");
  PDVR_CHECK(DescribeRawVolume(dir + "/n_2x3x2_uint16.raw.gz", 0, &l).empty());
  PDVR_CHECK(PdvrHas(ReadRawVolume(l, v.data(), 24), "is named .gz but is not gzip-compressed"));
  Write(dir + "/m.dat", "ObjectFileName: missing.raw\nResolution: 2 3 2\nFormat: USHORT\n");
  PDVR_CHECK(PdvrHas(DescribeRawVolume(dir + "/m.dat", 0, &l), "missing.raw it names does not exist"));
  Write(dir + "/h.dat", "ObjectFileName: v_2x3x2_uint16.raw\nResolution: 2000 3000 2000\nFormat: USHORT\n");
  PDVR_CHECK(PdvrHas(DescribeRawVolume(dir + "/h.dat", 1 << 20, &l), "more than the 1 MiB allowed"));
  PDVR_CHECK(PdvrHas(DescribeRawVolume(dir + "/nothing.dat", 0, &l), "does not exist"));
}
}

int main()
{
  DescriptorsParse();
  FileNamesParse();
  char tmpl[] = "/tmp/pdvr_rawvolume_XXXXXX";
  const char* dir = ::mkdtemp(tmpl);
  PDVR_CHECK(dir != nullptr);
  if (dir)
  {
    PayloadsRead(dir);
    const std::string cleanup = std::string("rm -rf '") + dir + "'";
    PDVR_CHECK(std::system(cleanup.c_str()) == 0);
  }
  return PDVR_TEST_RESULT();
}
