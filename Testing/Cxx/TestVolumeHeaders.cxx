// Volume-file headers against their payloads (issue 6, bad input): sizes
// that overflow 64 bits, exceed the memory limit, or promise more bytes than
// the file holds are refused with the numbers; valid headers pass, MetaImage
// ones with every layout key MetaIO honours (issue 17).
#include "TestHarness.h"
#include "VolumeHeaders.h"

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

using namespace pdvr;

namespace
{

bool Accepted(const std::string& error)
{
  if (!error.empty())
  {
    std::printf("expected no error, got: '%s'\n", error.c_str());
  }
  return error.empty();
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
  PDVR_CHECK(PdvrHas(CheckPayload(h, 239, 1 << 20, true), "truncated"));
  PDVR_CHECK(PdvrHas(CheckPayload(h, 241, 1 << 20, true), "not this header's data"));
  // Overflowing and absurd sizes.
  PDVR_CHECK(ParseMetaImageHeader("NDims = 3\nDimSize = 4294967296 4294967296 4294967296\nElementType = MET_UCHAR\n"
                                  "ElementDataFile = x.raw\n", &h).empty());
  PDVR_CHECK(PdvrHas(CheckPayload(h, 0, 0, true), "overflows 64-bit"));
  PDVR_CHECK(ParseMetaImageHeader("NDims = 3\nDimSize = 2048 2048 2048\nElementType = MET_UCHAR\n"
                                  "ElementDataFile = x.raw\n", &h).empty());
  PDVR_CHECK(PdvrHas(CheckPayload(h, 1ull << 33, 1ull << 30, true), "more than the 1024 MiB allowed"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("NDims = 3\nDimSize = 4 -5 6\nElementType = MET_UCHAR\nElementDataFile = x\n",
    &h), "'-5' is not a positive integer"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("NDims = 3\nDimSize = 4 5 99999999999999999999\nElementType = MET_UCHAR\n"
                                      "ElementDataFile = x\n", &h), "at most 18 digits"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("NDims = 3\nDimSize = 4 5\nElementType = MET_UCHAR\nElementDataFile = x\n",
    &h), "needs 3 sizes"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("NDims = 3\nDimSize = 4 5 6\nElementType = MET_COMPLEX\nElementDataFile = x\n",
    &h), "MET_COMPLEX"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("NDims = 3\nDimSize = 4 5 6\nElementDataFile = x\n", &h), "no ElementType"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("ElementType = MET_UCHAR\nElementDataFile = x\n", &h), "no DimSize"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("NDims = 3\nDimSize = 4 5 6\nElementType = MET_UCHAR\n", &h),
    "no ElementDataFile"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("garbage\n", &h), "not 'Key = Value'"));
  PDVR_CHECK(ParseMetaImageHeader("NDims = 3\nDimSize = 4 5 6\nElementType = MET_UCHAR\nCompressedData = True\n"
                                  "ElementDataFile = v.zraw\n", &h).empty());
  PDVR_CHECK(h.Compressed && CheckPayload(h, 3, 1 << 20, true).empty()); // size unknown: left to the reader
  PDVR_CHECK(PdvrHas(CheckPayload(h, 0, 1 << 20, true), "compressed payload is empty"));

  // MetaImage as MetaIO reads it (issue 17): its synonyms and flags, ':' as
  // separator, CRLF lines; HeaderSize moves the payload, channels multiply it.
  const std::string full = "ObjectType = Image\r\nNDims = 3\r\nBinaryData = True\r\nBinaryDataByteOrderMSB = False\r\n"
                           "ElementByteOrderMSB = True\r\nCompressedData = False\r\nComment = scan 10:30\r\n"
                           "TransformMatrix = 1 0 0 0 1 0 0 0 1\r\nOffset = 0 0 0\r\nCenterOfRotation = 0 0 0\r\n"
                           "AnatomicalOrientation = RAI\r\nElementSpacing = 1 1 1\r\nDimSize: 4 5 6\r\n"
                           "ElementNumberOfChannels = 2\r\nElementType = MET_SHORT\r\nElementDataFile = LOCAL\r\n";
  PDVR_CHECK(ParseMetaImageHeader(full, &h).empty());
  PDVR_CHECK(h.Dims[2] == 6 && h.Components == 2 && h.ScalarBytes == 2 && h.DataFile == "LOCAL" && h.Binary &&
    !h.Compressed && !h.PayloadAtEnd && h.SkipBytes == 0);
  PDVR_CHECK_EQ(h.HeaderBytes, full.size());
  PDVR_CHECK(CheckPayload(h, 480, 1 << 20, true).empty());
  PDVR_CHECK(PdvrHas(CheckPayload(h, 240, 1 << 20, true), "promises 480 bytes"));
  const std::string head = "NDims = 3\nDimSize = 4 5 6\nElementType = MET_UCHAR\n";
  PDVR_CHECK(ParseMetaImageHeader(head + "HeaderSize = 16\nElementDataFile = v.raw\n", &h).empty() &&
    h.SkipBytes == 16 && !h.PayloadAtEnd);
  PDVR_CHECK(ParseMetaImageHeader(head + "HeaderSize = -1\nElementDataFile = v.raw\n", &h).empty() &&
    h.PayloadAtEnd && h.SkipBytes == 0);
  PDVR_CHECK(CheckPayload(h, 500, 1 << 20, true).empty()); // whatever precedes the last 120 bytes
  PDVR_CHECK(PdvrHas(CheckPayload(h, 119, 1 << 20, true), "truncated"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader(head + "HeaderSize = -2\nElementDataFile = v.raw\n", &h), "must be -1"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader(head + "HeaderSize = 3000000000\nElementDataFile = v.raw\n", &h),
    "'3000000000' must be -1"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader(head + "HeaderSize = 16 bytes\nElementDataFile = v.raw\n", &h), "HeaderSize"));
  // Keys are case-sensitive, and NDims must come before what it sizes.
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("NDims = 3\ndimsize = 4 5 6\nElementType = MET_UCHAR\nElementDataFile = x\n",
    &h), "case-sensitive: it skips 'dimsize'"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("DimSize = 4 5 6\nNDims = 3\nElementType = MET_UCHAR\nElementDataFile = x\n",
    &h), "DimSize comes before NDims"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("ElementSpacing = 1 1 1\nNDims = 3\n", &h), "ElementSpacing comes before NDims"));
  PDVR_CHECK(ParseMetaImageHeader("NDims = 2\nDimSize = 7 9\nElementType = MET_FLOAT\nElementDataFile = x\n", &h)
      .empty() && h.Dims[0] == 7 && h.Dims[1] == 9 && h.Dims[2] == 1);
  PDVR_CHECK(ParseMetaImageHeader("NDims = 1\nDimSize = 7\nElementType = MET_UCHAR_ARRAY\nElementDataFile = x\n", &h)
      .empty() && h.Dims[0] == 7 && h.Dims[1] == 1 && h.ScalarBytes == 1);
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("NDims = 4\n", &h), "must be 1, 2 or 3"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("NDims = 3\nDimSize = 2 2 2\nElementType = MET_LONG\nElementDataFile = x\n",
    &h), "use MET_INT"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader("NDims = 3\nDimSize = 2 2 2\nElementType = MET_ULONG_LONG\nElementDataFile = "
                                      "x\n", &h), "does not read it"));
  // Compression: CompressedDataSize is exact; without it MetaIO inflates the
  // whole data file, so LOCAL, HeaderSize and -1 need it (or cannot work).
  PDVR_CHECK(ParseMetaImageHeader(head + "CompressedData = true\nCompressedDataSize = 77\nElementDataFile = LOCAL\n",
    &h).empty() && h.Compressed && h.CompressedBytes == 77);
  PDVR_CHECK(CheckPayload(h, 77, 1 << 20, true).empty());
  PDVR_CHECK(PdvrHas(CheckPayload(h, 76, 1 << 20, true), "CompressedDataSize promises 77 bytes but the file holds 76"));
  PDVR_CHECK(PdvrHas(CheckPayload(h, 78, 1 << 20, true), "not this header's data"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader(head + "CompressedData = 1\nElementDataFile = LOCAL\n", &h),
    "LOCAL data needs CompressedDataSize"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader(head + "CompressedData = True\nHeaderSize = 16\nElementDataFile = v.zraw\n", &h),
    "HeaderSize with compressed data needs CompressedDataSize"));
  PDVR_CHECK(PdvrHas(ParseMetaImageHeader(head + "CompressedData = True\nHeaderSize = -1\nElementDataFile = v.zraw\n", &h),
    "cannot locate compressed data"));
  // ASCII payloads (compressed or not): at least a character and separator a value.
  PDVR_CHECK(ParseMetaImageHeader(head + "BinaryData = False\nCompressedData = True\nElementDataFile = LOCAL\n", &h)
      .empty() && !h.Binary && !h.Compressed);
  PDVR_CHECK(CheckPayload(h, 239, 1 << 20, true).empty() && CheckPayload(h, 4000, 1 << 20, true).empty());
  PDVR_CHECK(PdvrHas(CheckPayload(h, 238, 1 << 20, true), "120 ASCII values but the file holds only 238 bytes"));
  // Several files, and the spellings of LOCAL.
  PDVR_CHECK(ParseMetaImageHeader(head + "ElementDataFile = LIST 2D\n", &h).empty() && h.SeveralFiles);
  PDVR_CHECK(ParseMetaImageHeader(head + "ElementDataFile = s%03d.raw 1 6 1\n", &h).empty() && h.SeveralFiles);
  PDVR_CHECK(CheckPayload(h, 0, 1 << 20, true).empty());
  PDVR_CHECK(ParseMetaImageHeader(head + "ElementDataFile = Local\n", &h).empty() && !h.SeveralFiles);

  // Legacy VTK structured points.
  const std::string vtk = "# vtk DataFile Version 3.0\ntitle\n\nBINARY\nDATASET STRUCTURED_POINTS\n"
                          "DIMENSIONS 3 4 5\nSPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 60\n"
                          "SCALARS s unsigned_char 1\nLOOKUP_TABLE default\n";
  PDVR_CHECK(ParseLegacyVtkHeader(vtk, &h).empty());
  PDVR_CHECK(h.Binary && h.ScalarBytes == 1 && h.HeaderBytes == vtk.size());
  PDVR_CHECK(CheckPayload(h, 61, 1 << 20, false).empty());
  PDVR_CHECK(PdvrHas(CheckPayload(h, 59, 1 << 20, false), "truncated"));
  std::string bad = vtk;
  bad.replace(bad.find("POINT_DATA 60"), 13, "POINT_DATA 61");
  PDVR_CHECK(PdvrHas(ParseLegacyVtkHeader(bad, &h), "differs from DIMENSIONS"));
  PDVR_CHECK(PdvrHas(ParseLegacyVtkHeader("# vtk DataFile Version 3.0\nt\nBINARY\nDATASET POLYDATA\n", &h),
    "not STRUCTURED_POINTS"));
  PDVR_CHECK(PdvrHas(ParseLegacyVtkHeader("hello\n", &h), "not a legacy VTK file"));
  PDVR_CHECK(PdvrHas(ParseLegacyVtkHeader("# vtk DataFile Version 3.0\nt\nBINARY\nDIMENSIONS 3 4 5\n", &h),
    "no SCALARS"));

  // SLC.
  PDVR_CHECK(ParseSlcHeader("11111\n66 66 66 8\n1.0 1.0 1.0\n1 0 1 0\n", &h).empty() && h.Dims[2] == 66);
  PDVR_CHECK(PdvrHas(ParseSlcHeader("11111\n66 66 66 16\n1 1 1\n1 0 1 0\n", &h), "must be 8"));
  PDVR_CHECK(PdvrHas(ParseSlcHeader("12345 1 1 1 8", &h), "magic number"));

  // Files end to end: a truncated .mhd/.raw pair and a missing data file.
  char dir[] = "/tmp/pdvr-headers-XXXXXX";
  PDVR_CHECK(mkdtemp(dir) != nullptr);
  const std::string base = dir;
  std::ofstream(base + "/v.mhd") << "NDims = 3\nDimSize = 4 5 6\nElementType = MET_UCHAR\nElementDataFile = v.raw\n";
  std::ofstream(base + "/v.raw") << std::string(100, 'x');
  PDVR_CHECK(PdvrHas(CheckVolumeFile(base + "/v.mhd"), "promises 120 bytes of voxels but the file holds 100"));
  std::ofstream(base + "/v.raw") << std::string(120, 'x');
  PDVR_CHECK(CheckVolumeFile(base + "/v.mhd").empty());
  std::ofstream(base + "/w.mhd") << "NDims = 3\nDimSize = 4 5 6\nElementType = MET_UCHAR\nElementDataFile = nope.raw\n";
  PDVR_CHECK(PdvrHas(CheckVolumeFile(base + "/w.mhd"), "nope.raw does not exist"));
  PDVR_CHECK(PdvrHas(CheckVolumeFile(base + "/missing.mhd"), "does not exist"));
  // HeaderSize 16 skips a prefix of the data file; -1 takes its last bytes.
  const std::string meta = "NDims = 3\nDimSize = 4 5 6\nElementType = MET_UCHAR\n";
  std::ofstream(base + "/h.mhd") << meta << "HeaderSize = 16\nElementDataFile = h.raw\n";
  std::ofstream(base + "/h.raw") << std::string(16 + 120, 'x');
  PDVR_CHECK(Accepted(CheckVolumeFile(base + "/h.mhd")));
  std::ofstream(base + "/h.raw") << std::string(16 + 100, 'x');
  PDVR_CHECK(PdvrHas(CheckVolumeFile(base + "/h.mhd"), "promises 120 bytes of voxels but the file holds 100"));
  std::ofstream(base + "/h.raw") << std::string(10, 'x');
  PDVR_CHECK(PdvrHas(CheckVolumeFile(base + "/h.mhd"), "HeaderSize 16 is larger than"));
  std::ofstream(base + "/e.mhd") << meta << "HeaderSize = -1\nElementDataFile = h.raw\n";
  std::ofstream(base + "/h.raw") << std::string(37 + 120, 'x');
  PDVR_CHECK(Accepted(CheckVolumeFile(base + "/e.mhd")));
  std::ofstream(base + "/h.raw") << std::string(119, 'x');
  PDVR_CHECK(PdvrHas(CheckVolumeFile(base + "/e.mhd"), "promises 120 bytes of voxels but the file holds 119"));
  // LOCAL with HeaderSize: counted from the start of the .mha itself.
  std::string text = meta + "HeaderSize = 200\nElementDataFile = LOCAL\n";
  std::ofstream(base + "/l.mha") << text << std::string(200 - text.size(), ' ') << std::string(120, 'v');
  PDVR_CHECK(Accepted(CheckVolumeFile(base + "/l.mha")));
  std::ofstream(base + "/l.mha") << meta << "HeaderSize = 20\nElementDataFile = LOCAL\n" << std::string(120, 'v');
  PDVR_CHECK(PdvrHas(CheckVolumeFile(base + "/l.mha"), "HeaderSize 20 starts the payload inside the header text"));
  std::ofstream(base + "/l.mha") << meta << "HeaderSize = -1\nElementDataFile = LOCAL\n" << std::string(120, 'v');
  PDVR_CHECK(Accepted(CheckVolumeFile(base + "/l.mha")));
  std::ofstream(base + "/l.mha") << meta << "HeaderSize = -1\nElementDataFile = LOCAL\n" << std::string(119, 'v');
  PDVR_CHECK(PdvrHas(CheckVolumeFile(base + "/l.mha"), "truncated")); // the last 120 bytes would reach the header
  // One channel, big-endian: no size effect; two channels double the payload.
  std::ofstream(base + "/c.mhd") << "NDims = 3\nDimSize = 4 5 6\nElementNumberOfChannels = 1\n"
                                    "ElementByteOrderMSB = True\nElementType = MET_USHORT\nElementDataFile = c.raw\n";
  std::ofstream(base + "/c.raw") << std::string(240, 'x');
  PDVR_CHECK(Accepted(CheckVolumeFile(base + "/c.mhd")));
  std::ofstream(base + "/c.mhd") << "NDims = 3\nDimSize = 4 5 6\nElementNumberOfChannels = 2\n"
                                    "ElementType = MET_USHORT\nElementDataFile = c.raw\n";
  PDVR_CHECK(PdvrHas(CheckVolumeFile(base + "/c.mhd"), "promises 480 bytes"));
  // Compressed LOCAL with its size; a missing data file found as .gz.
  std::ofstream(base + "/z.mha") << meta << "CompressedData = True\nCompressedDataSize = 9\nElementDataFile = LOCAL\n"
                                 << "123456789";
  PDVR_CHECK(Accepted(CheckVolumeFile(base + "/z.mha")));
  std::ofstream(base + "/z.mha") << meta << "CompressedData = True\nCompressedDataSize = 9\nElementDataFile = LOCAL\n"
                                 << "12345678";
  PDVR_CHECK(PdvrHas(CheckVolumeFile(base + "/z.mha"), "CompressedDataSize promises 9 bytes but the file holds 8"));
  std::ofstream(base + "/g.mhd") << meta << "ElementDataFile = g.raw\n";
  std::ofstream(base + "/g.raw.gz") << "gzipped";
  PDVR_CHECK(Accepted(CheckVolumeFile(base + "/g.mhd")));
  std::ofstream(base + "/g.mhd") << meta << "HeaderSize = 3\nElementDataFile = g.raw\n";
  PDVR_CHECK(PdvrHas(CheckVolumeFile(base + "/g.mhd"), "needs CompressedDataSize"));
  // A header longer than the 64 KiB read says so.
  std::ofstream(base + "/long.mhd") << meta << std::string(70000, '\n') << "ElementDataFile = h.raw\n";
  PDVR_CHECK(PdvrHas(CheckVolumeFile(base + "/long.mhd"), "no ElementDataFile in its first 64 KiB"));
  for (const char* f :
    { "h.mhd", "h.raw", "e.mhd", "l.mha", "c.mhd", "c.raw", "z.mha", "g.mhd", "g.raw.gz", "long.mhd" })
  {
    std::remove((base + "/" + f).c_str());
  }
  std::remove((base + "/v.mhd").c_str());
  std::remove((base + "/v.raw").c_str());
  std::remove((base + "/w.mhd").c_str());
  ::rmdir(dir);
  return PDVR_TEST_RESULT();
}
