// The lighting terms VTK's GPU ray caster computes per lit sample
// (vtkVolumeShaderComposer.h's computeLighting), each operation rounded once
// by an arithmetic back-end (IntegratorArithmetic.h's MpfrArith or
// FastArith, the same bits): shared by the idealized integrator
// (RayIntegrator.cxx, docs/numerics.md 3.11) and the vtk-gpu profile's
// emulation of the shader (Base/Pipeline/GpuRayCaster.cxx, docs/audit.md).
// Where the two differ in the order of operations, the difference is a
// parameter here, not a second copy.
#pragma once

namespace pdvr
{
namespace lighting
{

// How a vector is made unit length.
enum class Normalization
{
  Divide,                 // v_r = RN(v_r / RN(sqrt(dot(v, v)))): the idealized pipeline
  MultiplyReciprocalRoot  // v_r = RN(v_r * RN(1 / RN(sqrt(dot(v, v))))): GLSL's normalize on llvmpipe
};

// dot(a, b) = RN(RN(RN(a0 b0) + RN(a1 b1)) + RN(a2 b2)): three products,
// two sums, left to right; t is a temporary.
template <class Arith, class V>
inline void Dot(Arith& A, V& d, const V* a, const V* b, V& t)
{
  A.Mul(d, a[0], b[0]);
  A.Mul(t, a[1], b[1]);
  A.Add(d, d, t);
  A.Mul(t, a[2], b[2]);
  A.Add(d, d, t);
}

// v made unit length in place; false (v unchanged) when dot(v, v) is zero.
// length and t are temporaries; one is the constant 1 (for the reciprocal).
template <class Arith, class V>
inline bool Normalize(Arith& A, Normalization how, V* v, V& length, V& t, const V& one)
{
  Dot(A, length, v, v, t);
  if (Arith::IsZero(length))
  {
    return false;
  }
  A.Sqrt(length, length);
  if (how == Normalization::Divide)
  {
    for (int r = 0; r < 3; ++r)
    {
      A.Div(v[r], v[r], length);
    }
    return true;
  }
  A.Div(length, one, length);
  for (int r = 0; r < 3; ++r)
  {
    A.Mul(v[r], v[r], length);
  }
  return true;
}

// One directional light of the light-list model (VTK's light kit): with the
// unit normal N, the unit direction toward the light and the unit view
// vector (from the eye toward the sample): nl = dot(N, toward), made
// positive for back faces when twoSided; where nl > 0, D += RN(nl *
// diffuse) per channel and, with r = normalize(RN(RN(RN(nl + nl) N_r) -
// toward_r)) and rv = dot(r, view) > 0, S += RN(RN(pow(rv, power)) *
// specular) per channel. The temporaries: t, u, length, reflected[3].
template <class V>
struct LightTemporaries
{
  V T, U, Length, NDotL, RDotV;
  V Reflected[3];
};

template <class Arith, class V>
inline void AddDirectionalLight(Arith& A, Normalization how, bool twoSided, const V* normal, const V* toward,
  const V* view, const V* diffuse, const V* specular, const V& power, const V& one, V* D, V* S,
  LightTemporaries<V>& g)
{
  Dot(A, g.NDotL, normal, toward, g.T);
  if (twoSided && Arith::Sign(g.NDotL) < 0)
  {
    Arith::Neg(g.NDotL, g.NDotL);
  }
  if (!(Arith::Sign(g.NDotL) > 0))
  {
    return;
  }
  for (int c = 0; c < 3; ++c)
  {
    A.Mul(g.T, g.NDotL, diffuse[c]);
    A.Add(D[c], D[c], g.T);
  }
  A.Add(g.U, g.NDotL, g.NDotL);
  for (int r = 0; r < 3; ++r)
  {
    A.Mul(g.T, g.U, normal[r]);
    A.Sub(g.Reflected[r], g.T, toward[r]);
  }
  if (!Normalize(A, how, g.Reflected, g.Length, g.T, one))
  {
    return;
  }
  Dot(A, g.RDotV, g.Reflected, view, g.T);
  if (!(Arith::Sign(g.RDotV) > 0))
  {
    return;
  }
  A.Pow(g.U, g.RDotV, power);
  for (int c = 0; c < 3; ++c)
  {
    A.Mul(g.T, g.U, specular[c]);
    A.Add(S[c], S[c], g.T);
  }
}

// The lit colour of the light-list model, per channel:
// lit = RN(RN(RN(ka * ambient) + RN(RN(kd * D) * c)) + RN(ks * S)).
template <class Arith, class V>
inline void LitColour(Arith& A, const V& ka, const V* ambient, const V& kd, const V* D, const V* colour,
  const V& ks, const V* S, V* lit, V& t, V& u)
{
  for (int c = 0; c < 3; ++c)
  {
    A.Mul(t, ka, ambient[c]);
    A.Mul(u, kd, D[c]);
    A.Mul(u, u, colour[c]);
    A.Add(t, t, u);
    A.Mul(u, ks, S[c]);
    A.Add(lit[c], t, u);
  }
}

} // namespace lighting
} // namespace pdvr
