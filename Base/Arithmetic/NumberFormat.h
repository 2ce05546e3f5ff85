// NumberFormat: the floating-point system F(p, emin, emax) one pipeline stage
// computes in, and the per-stage table the ray caster is configured with.
// VTK-free so the numerics can be tested on their own.
#pragma once

#include <array>
#include <string>

namespace pdvr
{

// Exponents follow MPFR's convention: a number is m * 2^e with m in [0.5, 1),
// so MPFR's exponent of a value is its IEEE exponent + 1.
struct NumberFormat
{
  int Precision = 53;      // significand bits, the leading one included
  long EMin = -1000;       // the paper's default range (MPFR convention)
  long EMax = 1000;
  bool Subnormals = false; // gradual underflow via mpfr_subnormalize

  bool operator==(const NumberFormat& o) const
  {
    return Precision == o.Precision && EMin == o.EMin && EMax == o.EMax &&
      Subnormals == o.Subnormals;
  }
  bool operator!=(const NumberFormat& o) const { return !(*this == o); }
};

// Hardware formats by name (IEEE 754 and the common ML formats), with their
// real exponent ranges and subnormals: fp64, fp32, tf32, fp16, bf16,
// fp8-e4m3, fp8-e5m2. Returns false for an unknown name.
bool FormatByName(const std::string& name, NumberFormat* f);
// The i-th named format's name (0 = fp64, ..., in the order listed above),
// or nullptr past the end.
const char* FormatNameAt(int i);
// The names FormatByName accepts, comma separated (for messages and docs).
std::string FormatNames();
// The name of a format if it is one of the named ones, else "custom".
std::string FormatName(const NumberFormat& f);

// Bounds enforced everywhere a precision can be given.
constexpr int MinPrecision = 2;
constexpr int MaxPrecision = 4096;

// The five stages the paper rounds (Sec. 3), and the lighting of shaded
// scenes the paper leaves out: each may run at its own format.
enum class Stage : int
{
  Position = 0,
  Interpolation = 1,
  Classification = 2,
  Correction = 3,
  Compositing = 4,
  Shading = 5 // gradients and lighting (Shade on; docs/numerics.md 3.11)
};
constexpr int NumberOfStages = 6;
const char* StageName(Stage s);

struct StageFormats
{
  std::array<NumberFormat, NumberOfStages> Formats;

  const NumberFormat& operator[](Stage s) const { return Formats[static_cast<int>(s)]; }
  NumberFormat& operator[](Stage s) { return Formats[static_cast<int>(s)]; }

  // Every stage at the same format.
  static StageFormats Uniform(const NumberFormat& f);
};

// Pipelines that real low-precision renderers run, by name: one format for
// the arithmetic, another for the sample positions. A GPU ray caster
// addresses its 3-D texture with fp32 coordinates whatever precision its
// shader computes in, so "fp16 everywhere" (the paper's reading of p) and
// "fp16 arithmetic, fp32 addressing" are different renderers
// (docs/numerics.md, 3.13). fp16-fp32-addressing, bf16-fp32-addressing.
bool PipelinePresetByName(const std::string& name, StageFormats* f);
// The i-th preset's name, or nullptr past the end.
const char* PipelinePresetNameAt(int i);
// The preset names, comma separated (for messages).
std::string PipelinePresetNames();
// What the i-th preset is, in a phrase ("fp16 arithmetic, fp32 sample
// positions"), or nullptr past the end.
const char* PipelinePresetMeaningAt(int i);

// Returns an empty string when valid, else a message naming the bad value.
// The exponent range is one per pipeline (MPFR's emin/emax are per thread),
// so all stages must agree on it.
std::string Validate(const NumberFormat& f);
std::string Validate(const StageFormats& f);

} // namespace pdvr
