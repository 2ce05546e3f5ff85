// libFuzzer target of the volume-file header checks (MetaImage, legacy VTK,
// SLC): any text gives a message or a header whose payload check then runs
// without overflow, and a MetaImage layout MetaIO can read (HeaderSize,
// compression); crashes, hangs and UB are findings (ASan + UBSan).
#include "VolumeHeaders.h"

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
  return 0;
}
