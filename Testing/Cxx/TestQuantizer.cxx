#include "FixedPointQuantizer.h"
#include "TestHarness.h"

#include <vector>

using namespace pdvr;

int main()
{
  // q = 2 over [0, 1]: levels 0, 1/3, 2/3, 1.
  const std::vector<double> in = { 0.0, 0.2, 0.5, 0.9, 1.0 };
  std::vector<double> out(in.size());
  PDVR_CHECK(QuantizeFixedPoint(in.data(), in.size(), 0.0, 1.0, 2, 53, out.data()).empty());
  PDVR_CHECK_EQ(out[0], 0.0);
  PDVR_CHECK_EQ(out[1], 1.0 / 3.0);       // 0.6 -> 1
  PDVR_CHECK_EQ(out[2], 2.0 * (1.0 / 3.0)); // 1.5 ties to even -> 2
  PDVR_CHECK_EQ(out[3], 3.0 * (1.0 / 3.0)); // 2.7 -> 3
  PDVR_CHECK_EQ(out[4], 3.0 * (1.0 / 3.0));
  // 8-bit data at q = 8 over 0..255 is the identity.
  std::vector<double> bytes(256), back(256);
  for (int i = 0; i < 256; ++i)
  {
    bytes[i] = i;
  }
  PDVR_CHECK(QuantizeFixedPoint(bytes.data(), 256, 0.0, 255.0, 8, 8, back.data()).empty());
  bool same = true;
  for (int i = 0; i < 256; ++i)
  {
    same = same && back[i] == bytes[i];
  }
  PDVR_CHECK(same);
  // More bits than the data has: a clear error naming both numbers.
  const std::string err = QuantizeFixedPoint(bytes.data(), 256, 0.0, 255.0, 12, 8, back.data());
  PDVR_CHECK(err.find("q=12") != std::string::npos && err.find("8 bits") != std::string::npos);
  PDVR_CHECK(!QuantizeFixedPoint(bytes.data(), 256, 0.0, 255.0, 1, 8, back.data()).empty());
  // Non-finite data is rejected with its index.
  std::vector<double> nan = { 0.0, 1.0 / 0.0 };
  PDVR_CHECK(QuantizeFixedPoint(nan.data(), 2, 0.0, 1.0, 4, 53, out.data()).find("voxel 1") !=
    std::string::npos);
  return PDVR_TEST_RESULT();
}
