// Checks of volume files before a VTK reader sees them. VTK's readers trust
// their headers: a header whose dimensions overflow size_t, or promise more
// voxels than the file holds or the machine can keep, makes them allocate
// absurdly, read past the end, or leave garbage. These parsers read the
// headers of the formats the CLI takes (MetaImage .mhd/.mha, legacy VTK
// structured points, SLC) and compare what they promise with what is there,
// in overflow-safe arithmetic, naming the first problem.
#pragma once

#include <cstdint>
#include <string>

namespace pdvr
{

struct VolumeHeader
{
  long long Dims[3] = { 0, 0, 0 };
  int ScalarBytes = 0;       // bytes per component
  int Components = 1;
  bool Binary = true;        // false: ASCII payload (sizes not checkable exactly)
  bool Compressed = false;   // zlib (MetaImage) or RLE (SLC): payload size not known
  std::string DataFile;      // MetaImage: ElementDataFile ("LOCAL": same file)
  std::uint64_t HeaderBytes = 0; // where the header text ends in its file
  // MetaImage layout, as MetaIO (VTK's reader) reads it:
  std::uint64_t SkipBytes = 0;       // HeaderSize > 0: the payload starts this far into its file
  bool PayloadAtEnd = false;         // HeaderSize = -1: the payload is the last bytes of its file
  std::uint64_t CompressedBytes = 0; // CompressedDataSize; 0: not given (the whole file is inflated)
  bool SeveralFiles = false;         // ElementDataFile LIST or a printf pattern: sizes left to the reader
};

// MetaImage as MetaIO reads it: case-sensitive keys separated from their
// values by '=' or ':', LF or CRLF lines, NDims before the keys sized by it,
// ElementDataFile last. Every key MetaIO knows is accepted; those that change
// where or how big the payload is (HeaderSize, ElementNumberOfChannels,
// BinaryData, CompressedData, CompressedDataSize) are honoured.

std::string ParseMetaImageHeader(const std::string& text, VolumeHeader* h);
std::string ParseLegacyVtkHeader(const std::string& text, VolumeHeader* h);
std::string ParseSlcHeader(const std::string& text, VolumeHeader* h);

// Voxels x components x bytes must not overflow, must fit memoryLimit
// (bytes, as the doubles the renderer keeps: 8 per voxel), and, for an
// uncompressed binary payload, must equal (or, for legacy VTK, SLC and a
// MetaImage payload at the end of its file, not exceed) availableBytes. A
// compressed payload must match its CompressedBytes when given and be
// non-empty; an ASCII one must hold at least one character and separator per
// value.
std::string CheckPayload(const VolumeHeader& h, std::uint64_t availableBytes, std::uint64_t memoryLimit,
  bool exact);

// By extension: .mhd/.mha, .vtk, .slc, and the raw volumes of RawVolume.h
// (.dat descriptors, named .raw / .raw.gz); others: empty string, not checked.
// memoryLimit 0: half the physical memory.
std::string CheckVolumeFile(const std::string& path, std::uint64_t memoryLimit = 0);

} // namespace pdvr
