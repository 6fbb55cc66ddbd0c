#include "viCubicBSpline.h"

#include <algorithm>

namespace vi
{

std::vector<Point3> SampleCubicBSpline(const std::vector<Point3>& control, std::size_t samples)
{
  const std::size_t n = control.size();
  std::vector<Point3> curve;
  if (n < 4)
  {
    // Too few for a cubic: the control polygon itself.
    return control;
  }
  // Clamped knots 0,0,0,0,1,...,n-4,n-3,n-3,n-3,n-3.
  std::vector<double> knots(n + 4);
  for (std::size_t i = 0; i < knots.size(); ++i)
  {
    knots[i] = static_cast<double>(std::clamp<long>(static_cast<long>(i) - 3, 0, static_cast<long>(n) - 3));
  }
  const double end = static_cast<double>(n - 3);
  samples = std::max<std::size_t>(samples, 2);
  for (std::size_t s = 0; s < samples; ++s)
  {
    const double u = end * s / (samples - 1);
    std::size_t k = std::min<std::size_t>(3 + static_cast<std::size_t>(u), n - 1);
    Point3 d[4];
    for (int j = 0; j < 4; ++j)
    {
      d[j] = control[k - 3 + j];
    }
    // de Boor's recursion.
    for (int r = 1; r <= 3; ++r)
    {
      for (int j = 3; j >= r; --j)
      {
        const std::size_t i = k - 3 + j;
        const double denominator = knots[i + 4 - r] - knots[i];
        const double alpha = denominator > 0.0 ? (u - knots[i]) / denominator : 0.0;
        d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
      }
    }
    curve.push_back(d[3]);
  }
  curve.front() = control.front();
  curve.back() = control.back();
  return curve;
}

} // namespace vi
