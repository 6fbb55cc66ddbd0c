#include "viCenterlinePaths.h"

#include "viCubicBSpline.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>

namespace vi
{
namespace
{
// The voxel offsets of the 26-neighbourhood.
const std::vector<Voxel>& Neighbourhood26()
{
  static const std::vector<Voxel> offsets = [] {
    std::vector<Voxel> o;
    for (int k = -1; k <= 1; ++k)
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i)
          if (i || j || k)
            o.push_back({ i, j, k });
    return o;
  }();
  return offsets;
}

// The reached voxel nearest to a point just inside the outlet, within
// three voxels of it; false when there is none.
bool StartVoxel(const VoxelModel& model, const GridOpening& outlet, Voxel& start)
{
  const Point3 probe = outlet.Centroid - outlet.OutwardNormal;
  const Voxel near = model.Nearest(probe);
  start = near;
  bool reached = false;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int dk = -3; dk <= 3; ++dk)
    for (int dj = -3; dj <= 3; ++dj)
      for (int di = -3; di <= 3; ++di)
      {
        const Voxel v = Add(near, { di, dj, dk });
        if (!model.InGrid(v))
        {
          continue;
        }
        const double d = (Centre(v) - probe).norm();
        if (model.ArrivalAt(v) != std::numeric_limits<float>::infinity() && d < bestDistance)
        {
          bestDistance = d;
          start = v;
          reached = true;
        }
      }
  return reached;
}

// Steepest descent of the arrival time from `start` to the inlet: the
// minimal path, which keeps to the middle of the lumen.
std::vector<Voxel> DescendToInlet(const VoxelModel& model, const Voxel& start)
{
  std::vector<Voxel> voxels{ start };
  Voxel current = start;
  float arrival = model.ArrivalAt(current);
  while (arrival > 0.0f)
  {
    Voxel next = current;
    for (const Voxel& o : Neighbourhood26())
    {
      const Voxel n = Add(current, o);
      const float time = model.ArrivalAt(n);
      if (time < arrival)
      {
        next = n;
        arrival = time;
      }
    }
    if (next == current)
    {
      break; // cannot happen on a fast-marching field without minima
    }
    current = next;
    voxels.push_back(current);
  }
  return voxels;
}

// Control points more than two voxels apart along the minimal path, from
// the inlet's centroid to the outlet's.
std::vector<Point3> ControlPoints(const std::vector<Voxel>& descent, const GridOpening& inlet, const GridOpening& outlet)
{
  std::vector<Point3> control{ inlet.Centroid };
  for (std::size_t i = descent.size(); i-- > 0;)
  {
    const Point3 p = Centre(descent[i]);
    if ((p - control.back()).norm() > 2.0 && (p - outlet.Centroid).norm() >= 2.0)
    {
      control.push_back(p);
    }
  }
  control.push_back(outlet.Centroid);
  return control;
}

// The buffers of one thread: which walk last tested each stored voxel
// (so that they need no clearing between walks), and the walk's stack.
struct WalkScratch
{
  std::vector<std::uint32_t> VisitedBy;
  std::uint32_t Walk = 0;
  std::vector<std::pair<Voxel, std::size_t>> Stack;
};

// What a walk over a cross-section gathers.
struct SectionSums
{
  Point3 Sum = Point3::Zero();
  double Weights = 0.0;
  std::size_t Slab = 0;
  float Deepest2 = 0.0f;
};

// Walks the lumen's cross-section through `p` perpendicular to `tangent`
// (the piece connected to p's voxel `start`, stored at `first`). The voxels
// within a voxel of the plane are weighted by 1 - distance: the weights add
// up to about one per voxel column through the plane at any tilt, whereas a
// plain slab of voxels takes in part of a neighbouring layer on one side
// when tilted, which pulled the centroid by up to a voxel. The slab counts
// the voxels within 0.75 voxels of the plane, as the disc test was tuned to.
SectionSums WalkSection(const VoxelModel& model, const Point3& p, const Point3& tangent, double reach,
  const Voxel& start, std::size_t first, WalkScratch& scratch)
{
  std::vector<std::uint32_t>& visitedBy = scratch.VisitedBy;
  if (visitedBy.size() != model.Stored())
  {
    visitedBy.assign(model.Stored(), 0);
  }
  const std::uint32_t walk = ++scratch.Walk;
  const double reach2 = reach * reach;
  visitedBy[first] = walk;
  std::vector<std::pair<Voxel, std::size_t>>& stack = scratch.Stack;
  stack.assign(1, { start, first });
  SectionSums sums;
  // A voxel belongs when in the lumen, within a voxel of the plane and
  // within reach: tested from its own centre, so the same whichever
  // neighbour comes to it, and geometry first, before the lookup.
  const double level = p.dot(tangent);
  auto height = [&](const Voxel& v) { return v[0] * tangent[0] + v[1] * tangent[1] + v[2] * tangent[2] - level; };
  while (!stack.empty())
  {
    const auto [voxel, stored] = stack.back();
    stack.pop_back();
    const double h = std::abs(height(voxel));
    const double weight = std::max(0.0, 1.0 - h);
    sums.Sum += weight * Centre(voxel);
    sums.Weights += weight;
    sums.Slab += h <= 0.75 ? 1 : 0;
    sums.Deepest2 = std::max(sums.Deepest2, model.Wall2[stored]);
    for (const Voxel& o : Neighbourhood26())
    {
      const Voxel n = Add(voxel, o);
      if (!(std::abs(height(n)) < 1.0) || (Centre(n) - p).squaredNorm() > reach2)
      {
        continue;
      }
      const std::size_t s = model.Find(n);
      if (s == VoxelModel::NotStored || visitedBy[s] == walk)
      {
        continue;
      }
      visitedBy[s] = walk;
      if (model.Flags[s] & VoxelModel::Lumen)
      {
        stack.emplace_back(n, s);
      }
    }
  }
  return sums;
}

// The centroid of the lumen's cross-section through `p` perpendicular to
// `tangent`, projected onto that plane; p itself when the section is no
// disc: larger than the disc of its deepest point's wall distance, as where
// it takes in two branches.
Point3 CrossSectionCentre(
  const VoxelModel& model, const Point3& p, const Point3& tangent, double reach, WalkScratch& scratch)
{
  const Voxel start = model.Nearest(p);
  const std::size_t first = model.Find(start);
  if (!model.InLumen(first))
  {
    return p;
  }
  const SectionSums sums = WalkSection(model, p, tangent, reach, start, first, scratch);
  // The slab holds about 1.5 voxel layers.
  const double area = sums.Slab / 1.5;
  const double disc = Pi * sums.Deepest2;
  if (!(sums.Weights > 0.0) || area > 1.5 * disc)
  {
    return p;
  }
  const Point3 centroid = sums.Sum / sums.Weights;
  return centroid - (centroid - p).dot(tangent) * tangent;
}

// Centres every inner control point in its cross-section, three times
// (each pass with the tangents of the last), by at most a third of the
// local radius at a time.
void CentreControlPoints(const VoxelModel& model, std::vector<Point3>& control, WalkScratch& scratch)
{
  for (int pass = 0; pass < 3; ++pass)
  {
    std::vector<Point3> centred = control;
    for (std::size_t i = 1; i + 1 < control.size(); ++i)
    {
      const double radius = std::sqrt(model.Wall2At(model.Nearest(control[i])));
      // The tangent over a chord of about a radius, so that the voxel
      // steps of the path do not tilt the section.
      const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(radius / 4.0), 1, 10);
      const Point3 chord = control[std::min(i + k, control.size() - 1)] - control[i >= k ? i - k : 0];
      const Point3 c = CrossSectionCentre(model, control[i], chord.normalized(), 1.6 * radius + 2.0, scratch);
      const Point3 move = c - control[i];
      centred[i] = control[i] + std::min(1.0, radius / 3.0 / std::max(move.norm(), 1e-300)) * move;
    }
    control = std::move(centred);
  }
}

// The exact distance to the wall at every point of `path`. The wall voxels
// are outside the surface, so the nearest one bounds the search (with a
// voxel to spare for the point's offset from its voxel); so does the last
// point's distance plus the step, the distance changing no faster than
// the point moves.
void MeasureRadii(const VoxelModel& model, const ClosestTriangleSearch& wall, CenterlinePath& path)
{
  path.Radii.resize(path.Points.size());
  for (std::size_t i = 0; i < path.Points.size(); ++i)
  {
    double bound = std::sqrt(model.Wall2At(model.Nearest(path.Points[i]))) + 2.0;
    if (i > 0)
    {
      bound = std::min(bound, path.Radii[i - 1] + (path.Points[i] - path.Points[i - 1]).norm() + 1e-6);
    }
    path.Radii[i] = wall.Distance(path.Points[i], bound);
  }
}

bool TracePath(const VoxelModel& model, const GridOpening& inlet, const GridOpening& outlet,
  const ClosestTriangleSearch& wall, WalkScratch& scratch, CenterlinePath& path)
{
  Voxel start;
  if (!StartVoxel(model, outlet, start))
  {
    return false;
  }
  std::vector<Point3> control = ControlPoints(DescendToInlet(model, start), inlet, outlet);
  CentreControlPoints(model, control, scratch);
  CenterlinePath smooth;
  smooth.Points = SampleCubicBSpline(control, 8 * control.size());
  path = ResamplePath(smooth, 1.0);
  MeasureRadii(model, wall, path);
  return true;
}
} // namespace

void TraceCenterlinePaths(const VoxelModel& model, const std::vector<GridOpening>& openings, std::size_t inlet,
  const std::vector<std::size_t>& outlets, const ClosestTriangleSearch& wall, std::vector<CenterlinePath>& paths,
  std::vector<char>& reached)
{
  paths.assign(outlets.size(), CenterlinePath{});
  reached.assign(outlets.size(), 0);
  vtkSMPThreadLocal<WalkScratch> scratch;
  vtkSMPTools::For(0, static_cast<vtkIdType>(outlets.size()), 1, [&](vtkIdType begin, vtkIdType end) {
    WalkScratch& local = scratch.Local();
    for (vtkIdType item = begin; item < end; ++item)
    {
      reached[item] = TracePath(model, openings[inlet], openings[outlets[item]], wall, local, paths[item]) ? 1 : 0;
    }
  });
}

} // namespace vi
