#include "viStrutPattern.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vi
{

namespace
{
using Point2 = Eigen::Vector2d;

struct Segment
{
  Point2 A, B;
};

long long Wrap(long long i, int n)
{
  const long long r = i % n;
  return r < 0 ? r + n : r;
}

double DistanceToSegment(const Point2& p, const Segment& s)
{
  const Point2 d = s.B - s.A;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - s.A).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (p - (s.A + t * d)).norm();
}

// The strut centrelines of one cell, [0, w) x [0, h), in pixels; the
// pattern is this cell repeated, so segments may reach into neighbours.
std::vector<Segment> CellStruts(StrutPatternKind kind, double w, double h)
{
  switch (kind)
  {
    case StrutPatternKind::ZigzagRings:
    {
      // A ring of two zigzags from y0 to y1; its first crown bridged to
      // the trough of the next ring, its second crown free (open cell).
      const double y0 = 0.05 * h, y1 = 0.6 * h;
      return { { { 0.0, y0 }, { 0.25 * w, y1 } }, { { 0.25 * w, y1 }, { 0.5 * w, y0 } },
        { { 0.5 * w, y0 }, { 0.75 * w, y1 } }, { { 0.75 * w, y1 }, { w, y0 } },
        { { 0.25 * w, y1 }, { 0.5 * w, h + y0 } } };
    }
    case StrutPatternKind::Helix:
      return { { { 0.0, 0.0 }, { w, h } } };
    case StrutPatternKind::Diamond:
    default:
      return { { { 0.0, 0.5 * h }, { 0.5 * w, 0.0 } }, { { 0.5 * w, 0.0 }, { w, 0.5 * h } },
        { { w, 0.5 * h }, { 0.5 * w, h } }, { { 0.5 * w, h }, { 0.0, 0.5 * h } } };
  }
}

} // namespace

double StrutPattern::At(long long i, long long j) const
{
  return this->Intensity[static_cast<std::size_t>(Wrap(j, this->Height) * this->Width + Wrap(i, this->Width))];
}

double StrutPattern::Interpolate(double x, double y) const
{
  const double u = x - 0.5, v = y - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const double s = u - fu, t = v - fv;
  const long long i = static_cast<long long>(fu), j = static_cast<long long>(fv);
  return (1.0 - t) * ((1.0 - s) * this->At(i, j) + s * this->At(i + 1, j)) +
    t * ((1.0 - s) * this->At(i, j + 1) + s * this->At(i + 1, j + 1));
}

double StrutPattern::StrutShare() const
{
  if (this->Intensity.empty())
  {
    return 0.0;
  }
  const auto struts = std::count_if(this->Intensity.begin(), this->Intensity.end(), [](double v) { return v != 0.0; });
  return static_cast<double>(struts) / static_cast<double>(this->Intensity.size());
}

StrutPatternResult MakeStrutPattern(const StrutPatternParameters& parameters)
{
  StrutPatternResult result;
  std::ostringstream error;
  if (parameters.Width < 2 || parameters.Height < 2)
  {
    error << "The pattern image is " << parameters.Width << " x " << parameters.Height
          << " pixels; set Dimensions to at least 2 x 2 (a few hundred each way resolves struts of 10 pixels).";
  }
  else if (parameters.CellsAround < 1 || parameters.CellsAlong < 1)
  {
    error << "CellsAround is " << parameters.CellsAround << " and CellsAlong " << parameters.CellsAlong
          << "; set both to 1 or more.";
  }
  else if (!(parameters.StrutWidth > 0.0) || !std::isfinite(parameters.StrutWidth))
  {
    error << "StrutWidth is " << parameters.StrutWidth << "; set it to a positive number of pixels (10 or more).";
  }
  result.Error = error.str();
  if (!result.Error.empty())
  {
    return result;
  }

  const double cellWidth = static_cast<double>(parameters.Width) / parameters.CellsAround;
  const double cellHeight = static_cast<double>(parameters.Height) / parameters.CellsAlong;
  const std::vector<Segment> struts = CellStruts(parameters.Kind, cellWidth, cellHeight);
  const double halfWidth = 0.5 * parameters.StrutWidth;
  StrutPattern& pattern = result.Pattern;
  pattern.Width = parameters.Width;
  pattern.Height = parameters.Height;
  pattern.Intensity.assign(static_cast<std::size_t>(pattern.Width) * pattern.Height, 0.0);
  for (int j = 0; j < pattern.Height; ++j)
  {
    for (int i = 0; i < pattern.Width; ++i)
    {
      // The centre in its cell, and the struts of the eight neighbouring
      // cells too: a strut near a cell's edge may belong to the next one.
      const double x = i + 0.5, y = j + 0.5;
      const Point2 local(x - cellWidth * std::floor(x / cellWidth), y - cellHeight * std::floor(y / cellHeight));
      bool onStrut = false;
      for (int a = -1; a <= 1 && !onStrut; ++a)
      {
        for (int b = -1; b <= 1 && !onStrut; ++b)
        {
          const Point2 shift(a * cellWidth, b * cellHeight);
          for (const Segment& s : struts)
          {
            if (DistanceToSegment(local, { s.A + shift, s.B + shift }) <= halfWidth)
            {
              onStrut = true;
              break;
            }
          }
        }
      }
      pattern.Intensity[static_cast<std::size_t>(j) * pattern.Width + i] = onStrut ? 1.0 : 0.0;
    }
  }
  if (pattern.StrutShare() > 0.9)
  {
    std::ostringstream full;
    full << "Struts " << parameters.StrutWidth << " pixels wide cover " << static_cast<int>(100 * pattern.StrutShare())
         << " % of cells of " << cellWidth << " x " << cellHeight
         << " pixels; decrease StrutWidth, CellsAround or CellsAlong, or increase Dimensions.";
    result.Error = full.str();
    result.Pattern = StrutPattern();
    return result;
  }
  if (parameters.StrutWidth < 10.0)
  {
    std::ostringstream coarse;
    coarse << "StrutWidth is " << parameters.StrutWidth
           << " pixels, fewer than the 10 that keep the mapped struts from toothing; increase it and Dimensions.";
    result.Warning = coarse.str();
  }
  return result;
}

} // namespace vi
