#include "TransferFunction.h"
#include "NumberText.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pdvr
{

double PiecewiseLinear::Evaluate(double x) const
{
  if (x <= this->X.front())
  {
    return this->Y.front();
  }
  if (x >= this->X.back())
  {
    return this->Y.back();
  }
  const size_t j = static_cast<size_t>(
    std::upper_bound(this->X.begin(), this->X.end(), x) - this->X.begin() - 1);
  const double t = (x - this->X[j]) / (this->X[j + 1] - this->X[j]);
  return this->Y[j] + t * (this->Y[j + 1] - this->Y[j]);
}

std::string Validate(const PiecewiseLinear& f, const char* what)
{
  TextStream msg;
  if (f.X.empty() || f.X.size() != f.Y.size())
  {
    msg << what << " transfer function needs at least one node with one value each (got "
        << f.X.size() << " positions, " << f.Y.size() << " values)";
    return msg.str();
  }
  for (size_t i = 0; i < f.X.size(); ++i)
  {
    if (!std::isfinite(f.X[i]) || !std::isfinite(f.Y[i]))
    {
      msg << what << " transfer function node " << i << " is not finite (" << f.X[i] << ", "
          << f.Y[i] << ")";
      return msg.str();
    }
    if (f.Y[i] < 0.0 || f.Y[i] > 1.0)
    {
      msg << what << " transfer function node " << i << " has value " << f.Y[i]
          << " outside [0, 1]";
      return msg.str();
    }
    if (i > 0 && !(f.X[i] > f.X[i - 1]))
    {
      msg << what << " transfer function nodes must be strictly increasing: node " << i
          << " at " << f.X[i] << " follows " << f.X[i - 1];
      return msg.str();
    }
  }
  return std::string();
}

std::string Validate(const TransferFunctions& t)
{
  std::string e = Validate(t.Opacity, "opacity");
  if (!e.empty())
  {
    return e;
  }
  if (t.Colour.size() != 1 && t.Colour.size() != 3)
  {
    return "colour transfer function must have 1 (grey) or 3 (RGB) channels";
  }
  for (const auto& c : t.Colour)
  {
    e = Validate(c, "colour");
    if (!e.empty())
    {
      return e;
    }
  }
  return std::string();
}

} // namespace pdvr
