// The renderer is what docs/numerics.md says it is, not only the same bits
// on both back-ends (TestBackendsAgree checks that):
//  1. at fp64 with s = 1 or 2, every pixel of every blend mode (Composite,
//     Maximum, Minimum and Average Intensity, Additive, Isosurface) with
//     trilinear and nearest sampling equals a plain-double re-implementation
//     of the documented order of operations, written here from the
//     documentation (positions added up per step, the fraction per axis, the
//     seven lerps or the nearest voxel, the blend mode's own arithmetic);
//  2. on a volume of only 0 and 1 under an opacity that is 0 at both, nearest
//     sampling draws nothing (every sample is a voxel value) while trilinear
//     sampling draws the boundaries (samples in between);
//  3. a sample exactly half-way between two voxels takes the upper one.
#include "RayCastRenderer.h"
#include "TestHarness.h"
#include "TestScenes.h"

#include <mpfr.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

using namespace pdvr;

namespace
{
double Uniform(std::mt19937_64& rng, double lo, double hi)
{
  return lo + (hi - lo) * std::ldexp(static_cast<double>(rng() >> 11), -53);
}

// f(v) as docs/numerics.md section 2 gives it, in doubles.
double Classify(const PiecewiseLinear& f, double v)
{
  const size_t n = f.X.size();
  if (v <= f.X[0])
  {
    return f.Y[0];
  }
  if (v >= f.X[n - 1])
  {
    return f.Y[n - 1];
  }
  size_t j = 0;
  while (j + 2 < n && f.X[j + 1] <= v)
  {
    ++j;
  }
  const double dx = f.X[j + 1] - f.X[j];
  if (dx == 0.0)
  {
    return f.Y[j + 1];
  }
  return f.Y[j] + ((v - f.X[j]) / dx) * (f.Y[j + 1] - f.Y[j]);
}

// The sample at position x (index space) as section 3 step 2 gives it.
double Sample(const Scene& sc, const double x[3])
{
  const int* d = sc.Grid.Dimensions;
  long i0[3], i1[3];
  double f[3];
  for (int k = 0; k < 3; ++k)
  {
    i0[k] = std::min(std::max(static_cast<long>(std::floor(x[k])), 0L), std::max(d[k] - 2L, 0L));
    i1[k] = std::min(i0[k] + 1, d[k] - 1L);
    f[k] = std::min(std::max(x[k] - static_cast<double>(i0[k]), 0.0), 1.0);
  }
  auto voxel = [&](long a, long b, long c) {
    return sc.Values[static_cast<size_t>(a + d[0] * (b + static_cast<long>(d[1]) * c))];
  };
  if (sc.Settings.Interpolation == SampleInterpolation::Nearest)
  {
    return voxel(f[0] >= 0.5 ? i1[0] : i0[0], f[1] >= 0.5 ? i1[1] : i0[1], f[2] >= 0.5 ? i1[2] : i0[2]);
  }
  auto lerp = [](double a, double b, double t) { return a + t * (b - a); };
  const double x00 = lerp(voxel(i0[0], i0[1], i0[2]), voxel(i1[0], i0[1], i0[2]), f[0]);
  const double x10 = lerp(voxel(i0[0], i1[1], i0[2]), voxel(i1[0], i1[1], i0[2]), f[0]);
  const double x01 = lerp(voxel(i0[0], i0[1], i1[2]), voxel(i1[0], i0[1], i1[2]), f[0]);
  const double x11 = lerp(voxel(i0[0], i1[1], i1[2]), voxel(i1[0], i1[1], i1[2]), f[0]);
  return lerp(lerp(x00, x10, f[1]), lerp(x01, x11, f[1]), f[2]);
}

double Dot(const double* a, const double* b)
{
  double d = a[0] * b[0];
  d += a[1] * b[1];
  d += a[2] * b[2];
  return d;
}

// x^y correctly rounded (MPFR at 53 bits; glibc's pow is not).
double Pow(double x, double y)
{
  mpfr_t a, b;
  mpfr_inits2(53, a, b, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_d(a, x, MPFR_RNDN);
  mpfr_set_d(b, y, MPFR_RNDN);
  mpfr_pow(a, a, b, MPFR_RNDN);
  const double r = mpfr_get_d(a, MPFR_RNDN);
  mpfr_clears(a, b, static_cast<mpfr_ptr>(nullptr));
  return r;
}

// The lit colour of section 3.11 at position pos with classified colour c.
void Light(const Scene& sc, const double pos[3], const double dir[3], const double c[3], double lit[3])
{
  const LightingSettings& l = sc.Settings.Lighting;
  double diff[3];
  for (int k = 0; k < 3; ++k)
  {
    double up[3] = { pos[0], pos[1], pos[2] }, down[3] = { pos[0], pos[1], pos[2] };
    up[k] = pos[k] + 1.0;
    down[k] = pos[k] - 1.0;
    diff[k] = Sample(sc, up) - Sample(sc, down);
  }
  double n[3];
  for (int r = 0; r < 3; ++r)
  {
    n[r] = Dot(l.GradientToWorld[r], diff);
  }
  double D[3] = { 0, 0, 0 }, S[3] = { 0, 0, 0 }, ambient[3] = { 0, 0, 0 };
  for (const SceneLight& light : l.Lights)
  {
    for (int k = 0; k < 3; ++k)
    {
      ambient[k] += light.Ambient[k];
    }
  }
  const double len2 = Dot(n, n);
  if (len2 != 0.0)
  {
    const double len = std::sqrt(len2);
    for (double& x : n)
    {
      x /= len;
    }
    for (const SceneLight& light : l.Lights)
    {
      const double* toward = l.Headlight ? dir : light.Direction;
      double nl = Dot(n, toward);
      if (l.TwoSided && nl < 0.0)
      {
        nl = -nl;
      }
      if (!(nl > 0.0))
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        D[k] += nl * light.Diffuse[k];
      }
      double r[3];
      for (int k = 0; k < 3; ++k)
      {
        r[k] = (nl + nl) * n[k] - toward[k];
      }
      const double rl2 = Dot(r, r);
      if (rl2 == 0.0)
      {
        continue;
      }
      const double rl = std::sqrt(rl2);
      for (double& x : r)
      {
        x /= rl;
      }
      const double rv = Dot(r, dir);
      if (rv > 0.0)
      {
        const double sp = Pow(rv, l.SpecularPower);
        for (int k = 0; k < 3; ++k)
        {
          S[k] += sp * light.Specular[k];
        }
      }
      if (l.Headlight)
      {
        break;
      }
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    lit[k] = ((l.Ambient * (l.Headlight ? c[k] : ambient[k])) + ((l.Diffuse * D[k]) * c[k])) + (l.Specular * S[k]);
  }
}

// Front-to-back compositing of one sample's colours (classified at v, lit
// at pos when Shade is on) and opacity a_d.
void Composite(const Scene& sc, double v, const double pos[3], const double dir[3], double ad, double C[3], double& A)
{
  const double T = 1.0 - A;
  const std::vector<PiecewiseLinear>& colour = sc.Functions.Colour;
  if (sc.Settings.Lighting.Shade)
  {
    double c[3], lit[3];
    for (int k = 0; k < 3; ++k)
    {
      c[k] = Classify(colour[colour.size() == 1 ? 0 : k], v);
    }
    Light(sc, pos, dir, c, lit);
    for (int k = 0; k < 3; ++k)
    {
      C[k] += T * (lit[k] * ad);
    }
  }
  else
  {
    for (size_t k = 0; k < colour.size(); ++k)
    {
      C[k] += T * (Classify(colour[k], v) * ad);
    }
  }
  A += T * ad;
}

// One ray, every operation in binary64; s is 1 or 2 (the correction
// exponent 1/s is then exact and x^(1/2) is sqrt).
// The sample region as docs/numerics.md 3.12 states it, written apart from
// SampleRegion::Keeps: every plane's sum in its order, then the cropping
// region from the count of planes at or below the position per axis.
bool InRegion(const Scene& sc, const double pos[3], bool* inPlanes)
{
  const SampleRegion& r = sc.Settings.Region;
  for (const auto& p : r.Planes)
  {
    const double sum = ((p[0] * pos[0] + p[1] * pos[1]) + p[2] * pos[2]) + p[3];
    if (!(sum >= 0.0))
    {
      return false;
    }
  }
  *inPlanes = true;
  if (!r.Cropping)
  {
    return true;
  }
  int bit = 0, scale = 1;
  for (int k = 0; k < 3; ++k)
  {
    const int below = pos[k] < r.CropLo[k] ? 0 : (pos[k] < r.CropHi[k] ? 1 : 2);
    bit += below * scale;
    scale *= 3;
  }
  return ((r.CropFlags >> bit) & 1) != 0;
}

void ReferenceRay(const Scene& sc, const RaySetup& ray, double s, double rgba[4])
{
  const IntegrationSettings& st = sc.Settings;
  std::fill(rgba, rgba + 4, 0.0);
  if (ray.Samples == 0)
  {
    return; // a ray that misses the volume leaves its pixel empty
  }
  double C[3] = { 0, 0, 0 }, A = 0.0;
  double pos[3] = { ray.Entry[0], ray.Entry[1], ray.Entry[2] };
  double extreme = 0.0, sum = 0.0;
  bool hasExtreme = false, inPlanes = false;
  long long counted = 0;
  std::vector<double> iso = st.IsoValues;
  std::sort(iso.begin(), iso.end());
  iso.insert(iso.begin(), -HUGE_VAL);
  iso.push_back(HUGE_VAL);
  const int last = static_cast<int>(iso.size()) - 2;
  int k = 0;
  const double lo = st.NormalizationRange[0];
  const double w = st.NormalizationRange[1] - lo > 0.0 ? st.NormalizationRange[1] - lo : 1.0;
  for (long long n = 0; n < ray.Samples; ++n)
  {
    if (n > 0)
    {
      for (int j = 0; j < 3; ++j)
      {
        pos[j] += ray.Step[j];
      }
    }
    if (!InRegion(sc, pos, &inPlanes))
    {
      continue; // taken, and it does nothing (the grid does not move)
    }
    const double v = Sample(sc, pos);
    switch (st.Blend)
    {
      case BlendMode::Composite:
      {
        const double a = Classify(sc.Functions.Opacity, v);
        Composite(sc, v, pos, ray.Direction, s == 1.0 ? 1.0 - (1.0 - a) : 1.0 - std::sqrt(1.0 - a), C, A);
        break;
      }
      case BlendMode::MaximumIntensity:
      case BlendMode::MinimumIntensity:
        if (!hasExtreme || (st.Blend == BlendMode::MaximumIntensity ? v > extreme : v < extreme))
        {
          extreme = v;
          hasExtreme = true;
        }
        break;
      case BlendMode::AverageIntensity:
      case BlendMode::Additive:
      {
        if (st.Blend == BlendMode::AverageIntensity && (v < st.AverageRange[0] || v > st.AverageRange[1]))
        {
          break;
        }
        ++counted;
        const double a = Classify(sc.Functions.Opacity, v);
        const double weight = st.Blend == BlendMode::Additive ? a * (1.0 / s) : a;
        sum += weight * ((v - lo) / w);
        break;
      }
      case BlendMode::Isosurface:
      {
        if (n == 0)
        {
          k = last >> 1;
          while (v > iso[k])
          {
            ++k;
          }
          while (v < iso[k])
          {
            --k;
          }
          break;
        }
        k = std::min(std::max(k, 0), last);
        int surface = -1;
        if (v < iso[k])
        {
          surface = k--;
        }
        if (v > iso[k + 1])
        {
          surface = ++k;
        }
        if (surface >= 0)
        {
          Composite(sc, iso[surface], pos, ray.Direction, Classify(sc.Functions.Opacity, iso[surface]), C, A);
        }
        break;
      }
    }
    if (A == 1.0)
    {
      break;
    }
  }
  if ((st.Blend == BlendMode::MaximumIntensity || st.Blend == BlendMode::MinimumIntensity) && !hasExtreme)
  {
    if (!inPlanes)
    {
      return; // clipped away: no pixel
    }
    // Every sample cropped: the scalar range's end VTK's shader starts from.
    extreme = st.Blend == BlendMode::MaximumIntensity ? st.NormalizationRange[0] : st.NormalizationRange[1];
  }
  if (st.Blend == BlendMode::MaximumIntensity || st.Blend == BlendMode::MinimumIntensity)
  {
    // Never lit (VTK lights Composite and Isosurface only).
    Scene unlit = sc;
    unlit.Settings.Lighting.Shade = false;
    Composite(unlit, extreme, pos, ray.Direction, Classify(sc.Functions.Opacity, extreme), C, A);
  }
  if (st.Blend == BlendMode::AverageIntensity || st.Blend == BlendMode::Additive)
  {
    if (st.Blend == BlendMode::AverageIntensity)
    {
      if (counted == 0)
      {
        return;
      }
      sum /= static_cast<double>(counted);
    }
    sum = std::min(std::max(sum, 0.0), 1.0);
    rgba[0] = rgba[1] = rgba[2] = sum;
    rgba[3] = 1.0;
    return;
  }
  const bool grey = sc.Functions.Colour.size() == 1 && !(st.Lighting.Shade &&
    (st.Blend == BlendMode::Composite || st.Blend == BlendMode::Isosurface));
  for (int c = 0; c < 3; ++c)
  {
    rgba[c] = C[grey ? 0 : c];
  }
  rgba[3] = A;
}

Scene RandomScene(std::mt19937_64& rng, double s)
{
  Scene sc;
  sc.Width = 9;
  sc.Height = 8;
  int* d = sc.Grid.Dimensions;
  for (int k = 0; k < 3; ++k)
  {
    d[k] = 1 + static_cast<int>(rng() % 8);
  }
  sc.Values.resize(static_cast<size_t>(d[0]) * d[1] * d[2]);
  for (double& v : sc.Values)
  {
    v = std::floor(Uniform(rng, 0.0, 256.0));
  }
  double spacing[3];
  for (int k = 0; k < 3; ++k)
  {
    spacing[k] = Uniform(rng, 0.5, 2.0);
    sc.Grid.WorldToIndex[k][k] = 1.0 / spacing[k];
  }
  sc.Grid.StepWorld = std::min(spacing[0], std::min(spacing[1], spacing[2])) / s;
  double centre[3];
  for (int k = 0; k < 3; ++k)
  {
    centre[k] = 0.5 * (d[k] - 1) * spacing[k];
    sc.Camera.FocalPoint[k] = centre[k];
  }
  const double size = std::max(d[0] * spacing[0], std::max(d[1] * spacing[1], d[2] * spacing[2]));
  const double th = Uniform(rng, 0, 6.283), ph = Uniform(rng, -1.2, 1.2), dist = 2.5 * size + 1.0;
  sc.Camera.Position[0] = centre[0] + dist * std::cos(th) * std::cos(ph);
  sc.Camera.Position[1] = centre[1] + dist * std::sin(ph);
  sc.Camera.Position[2] = centre[2] + dist * std::sin(th) * std::cos(ph);
  sc.Camera.ViewUp[0] = 0.1;
  sc.Camera.ViewAngleDegrees = 25.0;
  sc.Functions.Opacity.X = { 20.0, 90.0, 150.0, 240.0 };
  sc.Functions.Opacity.Y = { 0.0, Uniform(rng, 0.0, 1.0), 0.05, 1.0 };
  const int channels = (rng() & 1) ? 1 : 3;
  for (int c = 0; c < channels; ++c)
  {
    PiecewiseLinear f;
    f.X = { 0.0, Uniform(rng, 50.0, 200.0), 255.0 };
    f.Y = { Uniform(rng, 0.0, 1.0), Uniform(rng, 0.0, 1.0), Uniform(rng, 0.0, 1.0) };
    sc.Functions.Colour.push_back(f);
  }
  sc.Settings.Formats = StageFormats::Uniform(NumberFormat());
  sc.Settings.CorrectionNumerator = 1.0;
  sc.Settings.CorrectionDenominator = s;
  sc.Settings.Interpolation = (rng() & 1) ? SampleInterpolation::Nearest : SampleInterpolation::Linear;
  sc.Settings.Blend = static_cast<BlendMode>(rng() % 6);
  for (int i = static_cast<int>(rng() % 4); i > 0; --i)
  {
    sc.Settings.IsoValues.push_back(std::floor(Uniform(rng, 0.0, 256.0)) + 0.5);
  }
  sc.Settings.NormalizationRange[0] = 0.0;
  sc.Settings.NormalizationRange[1] = 255.0;
  if (rng() % 3 != 0)
  {
    LightingSettings& l = sc.Settings.Lighting;
    l.Shade = true;
    l.Ambient = 0.2;
    l.Diffuse = 0.7;
    l.Specular = 0.3;
    l.SpecularPower = (rng() & 1) ? 20.0 : 7.5;
    l.TwoSided = (rng() & 1) != 0;
    l.Headlight = (rng() & 1) != 0;
    for (int j = l.Headlight ? 1 : 1 + static_cast<int>(rng() % 4); j > 0; --j)
    {
      SceneLight light;
      const double th = Uniform(rng, 0, 6.283), ph = Uniform(rng, -1.5, 1.5);
      light.Direction[0] = std::cos(th) * std::cos(ph);
      light.Direction[1] = std::sin(ph);
      light.Direction[2] = std::sin(th) * std::cos(ph);
      for (int k = 0; k < 3; ++k)
      {
        light.Ambient[k] = j == 1 ? 0.0 : Uniform(rng, 0.0, 0.2);
        light.Diffuse[k] = Uniform(rng, 0.3, 1.0);
        light.Specular[k] = Uniform(rng, 0.3, 1.0);
      }
      l.Lights.push_back(light);
    }
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        l.GradientToWorld[r][c] = sc.Grid.WorldToIndex[c][r];
      }
    }
  }
  if (rng() & 1)
  {
    sc.Settings.AverageRange[0] = 40.0;
    sc.Settings.AverageRange[1] = 200.0;
  }
  // A third of the scenes clipped, cropped or both.
  if (rng() % 3 == 0)
  {
    SampleRegion& r = sc.Settings.Region;
    const int kind = static_cast<int>(rng() % 3);
    const int* d = sc.Grid.Dimensions;
    if (kind != 1)
    {
      for (int j = 1 + static_cast<int>(rng() % 2); j > 0; --j)
      {
        std::array<double, 4> p;
        double through = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          p[k] = Uniform(rng, -1.0, 1.0);
          through += p[k] * Uniform(rng, 0.3, 0.7) * (d[k] - 1);
        }
        p[3] = -through;
        r.Planes.push_back(p);
      }
    }
    if (kind != 0)
    {
      r.Cropping = true;
      for (int k = 0; k < 3; ++k)
      {
        r.CropLo[k] = Uniform(rng, 0.0, 0.5 * (d[k] - 1));
        r.CropHi[k] = Uniform(rng, r.CropLo[k], d[k] - 1.0);
      }
      // VTK's presets half the time (vtkVolumeMapper.h: sub-volume, fence,
      // inverted fence, cross, inverted cross), else random flags.
      const int presets[] = { 0x0002000, 0x2ebfeba, 0x5140145, 0x0417410, 0x7be8bef };
      r.CropFlags = (rng() & 1) ? presets[rng() % 5] : static_cast<int>(rng() & 0x7ffffff);
    }
  }
  return sc;
}

std::vector<double> Render(const Scene& sc, Backend backend)
{
  RayGenerator rays(sc.Camera, sc.Grid, sc.Width, sc.Height);
  RenderJob job = SceneJob(sc, rays);
  job.Settings.Arithmetic = backend;
  job.Threads = 1;
  std::vector<double> out(4 * sc.Width * sc.Height, -1.0);
  const std::string err = RenderImage(job, out.data(), nullptr);
  if (!err.empty())
  {
    std::printf("render failed: %s\n", err.c_str());
    out.clear();
  }
  return out;
}

void CheckAgainstReference()
{
  std::mt19937_64 rng(20261222);
  long pixels = 0, hit = 0, mismatches = 0;
  long perMode[6] = { 0, 0, 0, 0, 0, 0 };
  long lit = 0, regionHits = 0;
  for (int n = 0; n < 400; ++n)
  {
    const double s = (n & 1) ? 2.0 : 1.0;
    const Scene sc = RandomScene(rng, s);
    RayGenerator rays(sc.Camera, sc.Grid, sc.Width, sc.Height);
    for (Backend b : { Backend::Mpfr, Backend::Fast })
    {
      const std::vector<double> img = Render(sc, b);
      PDVR_CHECK(!img.empty());
      if (img.empty())
      {
        continue;
      }
      for (int j = 0; j < sc.Height; ++j)
      {
        for (int i = 0; i < sc.Width; ++i)
        {
          const RaySetup ray = rays.Ray(i, j);
          double ref[4];
          ReferenceRay(sc, ray, s, ref);
          const double* got = &img[4 * (j * sc.Width + i)];
          ++pixels;
          hit += ray.Samples > 0;
          perMode[static_cast<int>(sc.Settings.Blend)] += ray.Samples > 0 && got[3] != 0.0;
          regionHits += sc.Settings.Region.Active() && ray.Samples > 0 && got[3] != 0.0;
          lit += sc.Settings.Lighting.Shade && ray.Samples > 0 && got[3] != 0.0 &&
            (sc.Settings.Blend == BlendMode::Composite || sc.Settings.Blend == BlendMode::Isosurface);
          if (std::memcmp(ref, got, sizeof ref) != 0)
          {
            if (++mismatches <= 5)
            {
              std::printf("scene %d pixel (%d, %d) %s: %a %a %a %a, reference %a %a %a %a\n", n, i, j,
                BackendName(b), got[0], got[1], got[2], got[3], ref[0], ref[1], ref[2], ref[3]);
            }
          }
        }
      }
    }
  }
  std::printf("fp64 against the plain-double reference: %ld pixels (%ld hit), %ld mismatches; drawn "
              "pixels per blend mode:", pixels, hit, mismatches);
  for (int m = 0; m < 6; ++m)
  {
    std::printf(" %s %ld", BlendModeName(static_cast<BlendMode>(m)), perMode[m]);
    // Every mode must have drawn something, or the comparison shows nothing.
    PDVR_CHECK(perMode[m] > 100);
  }
  std::printf(", lit %ld, clipped or cropped %ld\n", lit, regionHits);
  PDVR_CHECK(lit > 1000);
  PDVR_CHECK(regionHits > 1000);
  PDVR_CHECK(mismatches == 0);
  PDVR_CHECK(hit > pixels / 5);
}

// A volume of 0 and 1: samples between voxels exist only when interpolated.
void CheckOnlyVoxelValues()
{
  std::mt19937_64 rng(7);
  Scene sc;
  sc.Width = sc.Height = 24;
  for (int k = 0; k < 3; ++k)
  {
    sc.Grid.Dimensions[k] = 12;
  }
  sc.Values.resize(12 * 12 * 12);
  for (double& v : sc.Values)
  {
    v = static_cast<double>(rng() & 1);
  }
  sc.Grid.StepWorld = 1.0 / 3.0;
  sc.Camera.FocalPoint[0] = sc.Camera.FocalPoint[1] = sc.Camera.FocalPoint[2] = 5.5;
  sc.Camera.Position[0] = 30.0;
  sc.Camera.Position[1] = 22.0;
  sc.Camera.Position[2] = 40.0;
  sc.Camera.ViewAngleDegrees = 30.0;
  sc.Functions.Opacity.X = { 0.0, 0.5, 1.0 };
  sc.Functions.Opacity.Y = { 0.0, 1.0, 0.0 };
  sc.Functions.Colour.push_back(sc.Functions.Opacity);
  sc.Settings.CorrectionDenominator = 3.0;
  for (SampleInterpolation mode : { SampleInterpolation::Nearest, SampleInterpolation::Linear })
  {
    sc.Settings.Interpolation = mode;
    const std::vector<double> img = Render(sc, Backend::Automatic);
    PDVR_CHECK(!img.empty());
    double largest = 0.0;
    for (double x : img)
    {
      largest = std::max(largest, std::fabs(x));
    }
    std::printf("0/1 volume, opacity 0 at 0 and 1, %s: largest value %g\n", SampleInterpolationName(mode), largest);
    PDVR_CHECK(mode == SampleInterpolation::Nearest ? largest == 0.0 : largest > 0.1);
  }
}

// Two voxels along x, a ray along x with samples at 0, 0.5 and 1 (s = 2):
// the middle sample takes voxel 1, so with an opacity that is 1 only at
// voxel 1's value the ray is opaque from its second sample on.
void CheckHalfWay()
{
  Scene sc;
  sc.Width = sc.Height = 1;
  sc.Grid.Dimensions[0] = 2;
  sc.Grid.Dimensions[1] = sc.Grid.Dimensions[2] = 1;
  sc.Values = { 0.0, 1.0 };
  sc.Grid.StepWorld = 0.5;
  sc.Camera.Parallel = true;
  sc.Camera.ParallelScale = 0.25;
  sc.Camera.Position[0] = -10.0;
  sc.Camera.Position[1] = sc.Camera.Position[2] = 0.0;
  sc.Camera.FocalPoint[0] = 0.5;
  sc.Functions.Opacity.X = { 0.0, 1.0 };
  sc.Functions.Opacity.Y = { 0.0, 1.0 };
  sc.Functions.Colour.push_back(sc.Functions.Opacity);
  sc.Settings.CorrectionDenominator = 2.0;
  sc.Settings.Interpolation = SampleInterpolation::Nearest;
  RayGenerator rays(sc.Camera, sc.Grid, 1, 1);
  const RaySetup ray = rays.Ray(0, 0);
  std::printf("half-way ray: entry x %g, step x %g, %lld samples\n", ray.Entry[0], ray.Step[0], ray.Samples);
  PDVR_CHECK(ray.Entry[0] == 0.0 && ray.Step[0] == 0.5 && ray.Samples == 3);
  for (Backend b : { Backend::Mpfr, Backend::Fast })
  {
    RenderStatistics st;
    RenderJob job = SceneJob(sc, rays);
    job.Settings.Arithmetic = b;
    job.Settings.EarlyTermination = true;
    job.Settings.EmptySpaceSkipping = false;
    double rgba[4];
    PDVR_CHECK(RenderImage(job, rgba, &st).empty());
    // Sample 0 (voxel 0) is transparent; sample 1 (x = 1/2: voxel 1) opaque.
    std::printf("%s: alpha %g after %lld samples\n", BackendName(b), rgba[3], st.Samples);
    PDVR_CHECK(rgba[3] == 1.0 && st.Samples == 2);
  }
}
} // namespace

int main()
{
  CheckAgainstReference();
  CheckOnlyVoxelValues();
  CheckHalfWay();
  return PDVR_TEST_RESULT();
}
