#include "viSectionArea.h"

#include "viConjugateGradient.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vi
{
namespace
{

constexpr double Infinity = std::numeric_limits<double>::infinity();

// A section is taken for one across the vessel when its isoperimetric ratio
// (1 for a circle, 0.97 for a 40-degree oblique cut of a tube) is at least
// this, and when the plane's normal and the wall's are on average further
// apart than acos(MaximumWallAlignment) = 37 degrees (a 60-degree oblique cut
// of a tube averages 0.55; a plane tangent to the wall, near 1).
constexpr double MinimumSectionRoundness = 0.15;
constexpr double MaximumWallAlignment = 0.8;

// A patch around a vertex, grown until `use` no longer reports LeftPatch.
template <class Use>
auto WithPatchAround(
  const std::vector<Point3>& points, const std::vector<Triangle>& triangles, vtkIdType planePoint, const Use& use)
{
  Point3 boxMin = points[0], boxMax = points[0];
  for (const Point3& p : points)
  {
    boxMin = boxMin.cwiseMin(p);
    boxMax = boxMax.cwiseMax(p);
  }
  const double diagonal = (boxMax - boxMin).norm();
  // A patch works on a point array it may extend, so it gets its own.
  std::vector<Point3> working = points;
  for (double radius = 15.0 * SampledMeanEdgeLength(points, triangles);; radius *= 2.0)
  {
    const bool whole = radius >= 2.0 * diagonal;
    SurfacePatch patch(working, triangles, points[planePoint], whole ? Infinity : radius);
    bool leftPatch = false;
    auto result = use(patch, leftPatch);
    if (!leftPatch || whole)
    {
      return result;
    }
  }
}

} // namespace

SectionAreaFunction::SectionAreaFunction(
  const SurfacePatch& patch, vtkIdType planePoint, const Point3& n0, double maximumTilt)
  : Patch(patch)
  , PlanePoint(planePoint)
  , N0(n0.normalized())
  , MaximumTiltTangent(maximumTilt < 1.5707963267948966 ? std::tan(maximumTilt) : Infinity)
{
  this->E0 = this->N0.unitOrthogonal();
  this->E1 = this->N0.cross(this->E0);
}

Point3 SectionAreaFunction::NormalAt(const Eigen::VectorXd& u) const
{
  return (this->N0 + u[0] * this->E0 + u[1] * this->E1).normalized();
}

double SectionAreaFunction::operator()(const Eigen::VectorXd& u, Eigen::VectorXd& gradient) const
{
  gradient = Eigen::VectorXd::Zero(2);
  if (u.norm() > this->MaximumTiltTangent)
  {
    return Infinity;
  }
  const Point3 m = this->N0 + u[0] * this->E0 + u[1] * this->E1;
  const Point3 n = m.normalized();
  Point3 dAreaDn;
  const double area = this->Evaluate(n, &dAreaDn);
  if (!std::isfinite(area))
  {
    return Infinity;
  }
  // dn/du = (I - n n^T) / |m| [e0 e1]
  const Point3 tangential = (dAreaDn - n * n.dot(dAreaDn)) / m.norm();
  gradient[0] = tangential.dot(this->E0);
  gradient[1] = tangential.dot(this->E1);
  return area;
}

double SectionAreaFunction::Evaluate(const Point3& n, Point3* dAreaDn) const
{
  const std::vector<Point3>& points = this->Patch.Points();
  const Point3& origin = points[this->PlanePoint];
  if (TracePlaneSection(this->Patch, this->PlanePoint, n, this->Cut) != TraceStatus::Closed)
  {
    return Infinity;
  }
  const std::size_t count = this->Cut.Edges.size();
  this->Offsets.resize(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    const CutEdge& edge = this->Cut.Edges[i];
    this->Offsets[i] = CutPoint(points, edge, CutParameter(points, edge, origin, n)) - origin;
  }
  Point3 vectorArea = Point3::Zero();
  double perimeter = 0.0;
  for (std::size_t i = 0; i < count; ++i)
  {
    vectorArea += this->Offsets[i].cross(this->Offsets[(i + 1) % count]);
    perimeter += (this->Offsets[(i + 1) % count] - this->Offsets[i]).norm();
  }
  vectorArea *= 0.5;
  const double signedArea = vectorArea.dot(n);
  if (!this->CrossesVessel(n, std::abs(signedArea), perimeter))
  {
    return Infinity;
  }
  if (dAreaDn)
  {
    // d(A.n) = sum_i dy_i . ((y_{i+1} - y_{i-1}) x n) / 2, and each y_i
    // slides along its edge d_i with t_i = n.(p - a_i) / n.d_i.
    Point3 derivative = Point3::Zero();
    for (std::size_t i = 0; i < count; ++i)
    {
      const CutEdge& edge = this->Cut.Edges[i];
      const Point3 a = points[edge.Behind];
      const Point3 d = points[edge.Front] - a;
      const double nd = n.dot(d);
      if (!(std::abs(nd) > 0.0))
      {
        continue;
      }
      const Point3 pa = origin - a;
      const Point3 dtDn = (pa * nd - d * n.dot(pa)) / (nd * nd);
      const Point3 g = 0.5 * (this->Offsets[(i + 1) % count] - this->Offsets[(i + count - 1) % count]).cross(n);
      derivative += g.dot(d) * dtDn;
    }
    *dAreaDn = signedArea >= 0.0 ? derivative : Point3(-derivative);
  }
  return std::abs(signedArea);
}

// Least area has a false minimum: a plane that turns tangent to the wall
// at p_Pi, whose section is a sliver around p_Pi. A section across the
// vessel is round enough (isoperimetric ratio) and meets the wall at a
// steep angle on average; a sliver is neither.
bool SectionAreaFunction::CrossesVessel(const Point3& n, double area, double perimeter) const
{
  const double roundness = 4.0 * Pi * area / std::max(1e-300, perimeter * perimeter);
  if (!(roundness >= MinimumSectionRoundness))
  {
    return false;
  }
  const std::vector<Point3>& points = this->Patch.Points();
  const std::vector<Triangle>& triangles = this->Patch.Triangles();
  double alignment = 0.0;
  for (int t : this->Cut.Triangles)
  {
    const Triangle& tri = triangles[t];
    const Point3 normal = TriangleNormal(points[tri[0]], points[tri[1]], points[tri[2]]);
    const double length = normal.norm();
    alignment += length > 0.0 ? std::abs(normal.dot(n)) / length : 1.0;
  }
  return alignment <= MaximumWallAlignment * static_cast<double>(this->Cut.Triangles.size());
}

SectionNormal OptimizeSectionNormal(
  const SurfacePatch& patch, vtkIdType planePoint, const Point3& start, double maximumTilt)
{
  SectionAreaFunction area(patch, planePoint, start, maximumTilt);
  // The optimizer stops at |gradient| <= tolerance (1 + |area|), whose 1 is
  // absolute: on a model in metres (areas 1e-6 of mm^2 ones, and less) it
  // stopped at the start. Areas in units of the starting section's make the
  // test tolerance (start + |area|), the same in any unit; half the
  // tolerance keeps it where it was for sections of some mm^2 and more.
  Eigen::VectorXd startGradient;
  const double startArea = area(Eigen::VectorXd::Zero(2), startGradient);
  const double unit = std::isfinite(startArea) && startArea > 0.0 ? startArea : 1.0;
  ConjugateGradientOptions options;
  options.InitialStep = 0.05; // radians of tilt
  options.GradientTolerance = 0.5e-9;
  const ConjugateGradientResult minimum = MinimizeHagerZhang(
    [&](const Eigen::VectorXd& u, Eigen::VectorXd& gradient) {
      const double value = area(u, gradient) / unit;
      gradient /= unit;
      return value;
    },
    Eigen::VectorXd::Zero(2), options);
  SectionNormal result;
  result.Normal = area.NormalAt(minimum.X);
  result.InitialArea = minimum.InitialValue * unit;
  result.Area = minimum.Value * unit;
  result.Iterations = minimum.Iterations;
  return result;
}

double SectionArea(const TriangleSurface& surface, vtkIdType planePoint, const Point3& normal)
{
  if (planePoint < 0 || planePoint >= static_cast<vtkIdType>(surface.Points.size()) || !(normal.norm() > 0.0))
  {
    return Infinity;
  }
  return WithPatchAround(
    surface.Points, surface.Triangles, planePoint, [&](const SurfacePatch& patch, bool& leftPatch) {
      const Point3 n = normal.normalized();
      Section section;
      const TraceStatus status = TracePlaneSection(patch, planePoint, n, section);
      leftPatch = status == TraceStatus::LeftPatch;
      return status == TraceStatus::Closed ? SectionAreaFunction(patch, planePoint, n).Evaluate(n, nullptr) : Infinity;
    });
}

SectionNormal MinimizeSectionArea(const std::vector<Point3>& points, const std::vector<Triangle>& triangles,
  vtkIdType planePoint, const Point3& normal, double maximumTilt)
{
  SectionNormal none;
  none.Normal = normal;
  none.InitialArea = none.Area = Infinity;
  if (planePoint < 0 || planePoint >= static_cast<vtkIdType>(points.size()) || !(normal.norm() > 0.0))
  {
    return none;
  }
  return WithPatchAround(points, triangles, planePoint, [&](const SurfacePatch& patch, bool& leftPatch) {
    // The patch must hold the starting section with room to tilt.
    const SectionNormal optimum = OptimizeSectionNormal(patch, planePoint, normal, maximumTilt);
    leftPatch = !std::isfinite(optimum.InitialArea);
    return optimum;
  });
}

} // namespace vi
