// libFuzzer target of the volume-file header checks (MetaImage, legacy VTK,
// SLC, Voreen/Inviwo descriptors and raw file names): any text gives a message or a header whose payload check then runs
// without overflow, and a MetaImage layout MetaIO can read (HeaderSize,
// compression); crashes, hangs and UB are findings (ASan + UBSan).
#include "RawVolume.h"
#include "VolumeHeaders.h"

#include <cmath>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  pdvr::VolumeHeader h;
  std::string (*parsers[3])(const std::string&, pdvr::VolumeHeader*) = { pdvr::ParseMetaImageHeader,
    pdvr::ParseLegacyVtkHeader, pdvr::ParseSlcHeader };
  for (auto parse : parsers)
  {
    if (parse(text, &h).empty())
    {
      for (int k = 0; k < 3; ++k)
      {
        if (h.Dims[k] <= 0)
        {
          std::fprintf(stderr, "INVARIANT BROKEN: a header accepted with size %lld\n", h.Dims[k]);
          std::abort();
        }
      }
      // MetaImage layout as MetaIO reads it: HeaderSize is -1 or an int
      // byte count, never both; ASCII is never inflated.
      if ((h.PayloadAtEnd && h.SkipBytes) || h.SkipBytes > 2147483647ull || (h.Compressed && !h.Binary))
      {
        std::fprintf(stderr, "INVARIANT BROKEN: MetaImage layout skip %llu at-end %d compressed %d binary %d\n",
          static_cast<unsigned long long>(h.SkipBytes), h.PayloadAtEnd, h.Compressed, h.Binary);
        std::abort();
      }
      (void)pdvr::CheckPayload(h, size, 1ull << 30, true);
      (void)pdvr::CheckPayload(h, h.CompressedBytes, 1ull << 30, true);
      (void)pdvr::CheckPayload(h, 0, 0, false);
    }
  }
  // A raw volume's layout, from a descriptor or a file name: positive sizes,
  // 1..4 components, positive finite spacing.
  pdvr::RawVolumeLayout l2;
  for (int which = 0; which < 2; ++which)
  {
    const bool ok = which == 0 ? pdvr::ParseVolumeDescriptor(text, "folder", &l2).empty()
                               : pdvr::ParseRawFileName(text, &l2).empty();
    if (!ok)
    {
      continue;
    }
    bool good = l2.Components >= 1 && l2.Components <= 4 && pdvr::RawScalarBytes(l2.Type) > 0;
    for (int k = 0; k < 3; ++k)
    {
      good = good && l2.Dims[k] > 0 && l2.Spacing[k] > 0 && std::isfinite(l2.Spacing[k]) && std::isfinite(l2.Origin[k]);
    }
    if (!good)
    {
      std::fprintf(stderr, "INVARIANT BROKEN: raw layout %lld %lld %lld x%d spacing %g %g %g\n", l2.Dims[0],
        l2.Dims[1], l2.Dims[2], l2.Components, l2.Spacing[0], l2.Spacing[1], l2.Spacing[2]);
      std::abort();
    }
  }
  return 0;
}
