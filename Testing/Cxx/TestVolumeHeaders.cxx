// Volume-file headers against their payloads (issue 6, bad input): sizes
// that overflow 64 bits, exceed the memory limit, or promise more bytes than
// the file holds are refused with the numbers; valid headers pass.
#include "TestHarness.h"
#include "VolumeHeaders.h"

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

using namespace pdvr;

namespace
{
bool Has(const std::string& s, const char* what)
{
  if (s.find(what) == std::string::npos)
  {
    std::printf("expected '%s' in: '%s'\n", what, s.c_str());
    return false;
  }
  return true;
}
}

int main()
{
  VolumeHeader h;
  const std::string mhd = "ObjectType = Image\nNDims = 3\nDimSize = 4 5 6\nElementType = MET_USHORT\n"
                          "ElementDataFile = LOCAL\n";
  PDVR_CHECK(ParseMetaImageHeader(mhd, &h).empty());
  PDVR_CHECK(h.Dims[0] == 4 && h.Dims[1] == 5 && h.Dims[2] == 6 && h.ScalarBytes == 2 && h.DataFile == "LOCAL");
  PDVR_CHECK_EQ(h.HeaderBytes, mhd.size());
  PDVR_CHECK(CheckPayload(h, 240, 1 << 20, true).empty());
  PDVR_CHECK(Has(CheckPayload(h, 239, 1 << 20, true), "truncated"));
  PDVR_CHECK(Has(CheckPayload(h, 241, 1 << 20, true), "not this header's data"));
  // Overflowing and absurd sizes.
  PDVR_CHECK(ParseMetaImageHeader("DimSize = 4294967296 4294967296 4294967296\nElementType = MET_UCHAR\n"
                                  "ElementDataFile = x.raw\n", &h).empty());
  PDVR_CHECK(Has(CheckPayload(h, 0, 0, true), "overflows 64-bit"));
  PDVR_CHECK(ParseMetaImageHeader("DimSize = 2048 2048 2048\nElementType = MET_UCHAR\nElementDataFile = x.raw\n",
               &h).empty());
  PDVR_CHECK(Has(CheckPayload(h, 1ull << 33, 1ull << 30, true), "more than the 1024 MiB allowed"));
  PDVR_CHECK(Has(ParseMetaImageHeader("DimSize = 4 -5 6\nElementType = MET_UCHAR\nElementDataFile = x\n", &h),
    "'-5' is not a positive integer"));
  PDVR_CHECK(Has(ParseMetaImageHeader("DimSize = 4 5 99999999999999999999\nElementType = MET_UCHAR\n"
                                      "ElementDataFile = x\n", &h), "at most 18 digits"));
  PDVR_CHECK(Has(ParseMetaImageHeader("DimSize = 4 5\nElementType = MET_UCHAR\nElementDataFile = x\n", &h),
    "three sizes"));
  PDVR_CHECK(Has(ParseMetaImageHeader("DimSize = 4 5 6\nElementType = MET_COMPLEX\nElementDataFile = x\n", &h),
    "MET_COMPLEX"));
  PDVR_CHECK(Has(ParseMetaImageHeader("DimSize = 4 5 6\nElementDataFile = x\n", &h), "no ElementType"));
  PDVR_CHECK(Has(ParseMetaImageHeader("ElementType = MET_UCHAR\nElementDataFile = x\n", &h), "no DimSize"));
  PDVR_CHECK(Has(ParseMetaImageHeader("DimSize = 4 5 6\nElementType = MET_UCHAR\n", &h), "no ElementDataFile"));
  PDVR_CHECK(Has(ParseMetaImageHeader("garbage\n", &h), "not 'Key = Value'"));
  PDVR_CHECK(ParseMetaImageHeader("DimSize = 4 5 6\nElementType = MET_UCHAR\nCompressedData = True\n"
                                  "ElementDataFile = LOCAL\n", &h).empty());
  PDVR_CHECK(h.Compressed && CheckPayload(h, 3, 1 << 20, true).empty()); // size unknown: left to the reader

  // Legacy VTK structured points.
  const std::string vtk = "# vtk DataFile Version 3.0\ntitle\n\nBINARY\nDATASET STRUCTURED_POINTS\n"
                          "DIMENSIONS 3 4 5\nSPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 60\n"
                          "SCALARS s unsigned_char 1\nLOOKUP_TABLE default\n";
  PDVR_CHECK(ParseLegacyVtkHeader(vtk, &h).empty());
  PDVR_CHECK(h.Binary && h.ScalarBytes == 1 && h.HeaderBytes == vtk.size());
  PDVR_CHECK(CheckPayload(h, 61, 1 << 20, false).empty());
  PDVR_CHECK(Has(CheckPayload(h, 59, 1 << 20, false), "truncated"));
  std::string bad = vtk;
  bad.replace(bad.find("POINT_DATA 60"), 13, "POINT_DATA 61");
  PDVR_CHECK(Has(ParseLegacyVtkHeader(bad, &h), "differs from DIMENSIONS"));
  PDVR_CHECK(Has(ParseLegacyVtkHeader("# vtk DataFile Version 3.0\nt\nBINARY\nDATASET POLYDATA\n", &h),
    "not STRUCTURED_POINTS"));
  PDVR_CHECK(Has(ParseLegacyVtkHeader("hello\n", &h), "not a legacy VTK file"));
  PDVR_CHECK(Has(ParseLegacyVtkHeader("# vtk DataFile Version 3.0\nt\nBINARY\nDIMENSIONS 3 4 5\n", &h),
    "no SCALARS"));

  // SLC.
  PDVR_CHECK(ParseSlcHeader("11111\n66 66 66 8\n1.0 1.0 1.0\n1 0 1 0\n", &h).empty() && h.Dims[2] == 66);
  PDVR_CHECK(Has(ParseSlcHeader("11111\n66 66 66 16\n1 1 1\n1 0 1 0\n", &h), "must be 8"));
  PDVR_CHECK(Has(ParseSlcHeader("12345 1 1 1 8", &h), "magic number"));

  // Files end to end: a truncated .mhd/.raw pair and a missing data file.
  char dir[] = "/tmp/pdvr-headers-XXXXXX";
  PDVR_CHECK(mkdtemp(dir) != nullptr);
  const std::string base = dir;
  std::ofstream(base + "/v.mhd") << "NDims = 3\nDimSize = 4 5 6\nElementType = MET_UCHAR\nElementDataFile = v.raw\n";
  std::ofstream(base + "/v.raw") << std::string(100, 'x');
  PDVR_CHECK(Has(CheckVolumeFile(base + "/v.mhd"), "promises 120 bytes of voxels but the file holds 100"));
  std::ofstream(base + "/v.raw") << std::string(120, 'x');
  PDVR_CHECK(CheckVolumeFile(base + "/v.mhd").empty());
  std::ofstream(base + "/w.mhd") << "DimSize = 4 5 6\nElementType = MET_UCHAR\nElementDataFile = nope.raw\n";
  PDVR_CHECK(Has(CheckVolumeFile(base + "/w.mhd"), "nope.raw does not exist"));
  PDVR_CHECK(Has(CheckVolumeFile(base + "/missing.mhd"), "does not exist"));
  std::remove((base + "/v.mhd").c_str());
  std::remove((base + "/v.raw").c_str());
  std::remove((base + "/w.mhd").c_str());
  ::rmdir(dir);
  return PDVR_TEST_RESULT();
}
