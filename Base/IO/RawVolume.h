// Raw volumes: a payload of voxels with no header of its own, described
// either by a descriptor file beside it (Voreen's and Inviwo's .dat) or by
// its file name (the Open SciVis convention name_WxHxD_type[le|be].raw,
// optionally gzip-compressed). ParaView 5.11 has no reader for either: its
// Tecplot reader claims .dat and fails, its raw image reader claims .raw and
// reads one voxel until every field is typed by hand. The parsers here say
// what the payload must be; ReadRawVolume reads exactly that, or names why
// it cannot.
#pragma once

#include <cstdint>
#include <string>

namespace pdvr
{

enum class RawScalar
{
  UInt8,
  Int8,
  UInt16,
  Int16,
  UInt32,
  Int32,
  Float32,
  Float64
};

int RawScalarBytes(RawScalar t);

struct RawVolumeLayout
{
  long long Dims[3] = { 0, 0, 0 };
  RawScalar Type = RawScalar::UInt8;
  int Components = 1;       // interleaved per voxel, x fastest, then y, then z
  bool LittleEndian = true;
  double Spacing[3] = { 1, 1, 1 };
  double Origin[3] = { 0, 0, 0 };
  bool SpacingGiven = false; // false: the file says nothing (spacing 1)
  std::string DataFile;      // the payload's path
  bool Gzip = false;         // DataFile is gzip-compressed (.gz)
};

// A Voreen (ObjectFileName, Resolution, SliceThickness, Format, ObjectModel)
// or Inviwo (RawFile, Resolution, Format, ByteOrder, BasisVector1..3,
// Offset) descriptor. Keys are case-insensitive and end at ':'; '#' starts a
// comment; unknown keys are ignored. `folder` is where the descriptor lives:
// the payload's name is taken relative to it.
std::string ParseVolumeDescriptor(const std::string& text, const std::string& folder, RawVolumeLayout* layout);

// Dims and type from a file name: "<stem>_<W>x<H>x<D>_<type>[le|be].raw"
// or ".raw.gz", type one of uint8 int8 uint16 int16 uint32 int32 float32
// float64 (also float, double). Big-endian only when the name says "be".
std::string ParseRawFileName(const std::string& path, RawVolumeLayout* layout);

// By extension: .dat a descriptor, .raw / .raw.gz a named raw file. Checks
// that the payload exists and that its size (unpacked, for gzip: checked
// while reading) is what the layout promises and fits memoryLimit bytes
// (0: half the physical memory).
std::string DescribeRawVolume(const std::string& path, std::uint64_t memoryLimit, RawVolumeLayout* layout);

// The payload's bytes into `out` (Dims x Components x bytes of the type),
// in the host's byte order. A payload shorter or longer than promised is an
// error naming both sizes; `out` is then left partly written.
std::string ReadRawVolume(const RawVolumeLayout& layout, void* out, std::uint64_t outBytes);

} // namespace pdvr
