// Scene descriptors and the descriptor mean model (docs/models.md, "The
// descriptor mean model"): the octave form's scene-dependent parameters
// predicted from quantities computed without rendering. The same numbers as
// Python/precisiondvr/descriptors.py, which trains the model; this is what
// the advisor dock computes where the data is.
//
//   log2_l      octaves of the lattice resolution along the rays (l, the
//               largest dimension)
//   log2_depth  log2 of the mean optical depth along a ray: l times the mean
//               opacity the transfer function gives the voxels (+ 2^-20)
//   coverage    the fraction of voxels made visible (opacity above 0.001)
//   sharpness   mean |gradient of the opacity| over the visible voxels,
//               relative to their mean opacity (central differences inside,
//               one-sided at the faces, unit spacing; 0 for a flat volume)
//   tf_width    the fraction of 4097 samples over the data range where the
//               opacity is above 0.1% of its largest
//   data_bits   the data's resolution in bits, at most 24
// The opacity between nodes is linear (midpoints and sharpness ignored, as
// in training) and constant beyond the ends; a transfer function without
// opacity nodes is opaque.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace pdvr
{

struct SceneDescriptors
{
  double Log2L = 0.0, Log2Depth = 0.0, Coverage = 0.0, Sharpness = 0.0, TfWidth = 0.0, DataBits = 0.0;
  // By the names the model's terms use.
  double Get(const std::string& name, bool* known = nullptr) const;
};

// values: the voxels, x fastest (dims[0] * dims[1] * dims[2] of them);
// opacity: (x, a) nodes in data units, x increasing (empty: opaque);
// bits: the data type's resolution (vtkFixedPointQuantizer::ResolutionBits).
// False with *error for an empty volume or non-finite values.
bool ComputeSceneDescriptors(const std::vector<double>& values, const int dims[3],
  const std::vector<std::array<double, 2>>& opacity, int bits, SceneDescriptors* out, std::string* error);

// A descriptor model: for each predicted octave parameter (c0, m2, k3, k4,
// m3) an intercept and slopes over up to two descriptors, and the base
// parameters the others keep (the octave mean model's).
struct DescriptorModel
{
  struct Term
  {
    std::vector<std::string> Descriptors;
    double Intercept = 0.0;
    std::vector<double> Slopes;
  };
  std::map<std::string, Term> Terms;
  std::map<std::string, double> Base;
};

// Parses precisiondvr-descriptor-model-1 JSON (as descriptors.save writes
// it); "" or what is wrong.
std::string ParseDescriptorModel(const std::string& text, DescriptorModel* model);
// The model the project ships (Data/descriptor-model.json, compiled in).
const DescriptorModel& ShippedDescriptorModel();
// The octave parameters of a scene: the base with the predicted ones.
std::map<std::string, double> PredictParameters(const DescriptorModel& model, const SceneDescriptors& d);

} // namespace pdvr
