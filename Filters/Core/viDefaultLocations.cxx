#include "viDefaultLocations.h"

#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkFieldData.h>

#include <algorithm>
#include <cmath>

namespace vi
{

namespace
{

// The longest path, its arc lengths, and the abscissas where it ends or
// another path parts from (or joins) it, sorted.
struct PathBranches
{
  std::size_t Path = 0;
  std::vector<double> Arc;
  std::vector<double> Breaks;
};

// How far a point may be from `path` to count as on it.
double Tolerance(const CenterlinePath& path, const PolylineLocation& location, double length)
{
  const double radius = path.Radii.size() == path.Points.size() ? InterpolateAt(path.Radii, location) : 0.0;
  return radius > 0.0 ? radius : 0.01 * length;
}

std::optional<PathBranches> AnalyzeBranches(const std::vector<CenterlinePath>& paths)
{
  std::optional<PathBranches> result;
  double longest = -1.0;
  for (std::size_t p = 0; p < paths.size(); ++p)
  {
    if (paths[p].Points.size() < 2)
    {
      continue;
    }
    std::vector<double> arc = ArcLengths(paths[p].Points);
    if (arc.back() > longest && arc.back() > 0.0)
    {
      longest = arc.back();
      result = PathBranches{ p, std::move(arc), {} };
    }
  }
  if (result)
  {
    result->Breaks = BranchAbscissas(paths, result->Path);
  }
  return result;
}

} // namespace

std::vector<double> BranchAbscissas(const std::vector<CenterlinePath>& paths, std::size_t path)
{
  const CenterlinePath& main = paths[path];
  const double length = ArcLengths(main.Points).back();
  std::vector<double> breaks{ 0.0, length };
  for (std::size_t p = 0; p < paths.size(); ++p)
  {
    if (p == path)
    {
      continue;
    }
    // Where the path goes from near this one to far from it, or back: the
    // near point's projection is a break.
    std::optional<PolylineLocation> previous;
    bool previousNear = false;
    for (const Point3& point : paths[p].Points)
    {
      const PolylineLocation location = ClosestPointOnPolyline(main.Points, point);
      const bool near = location.Distance <= Tolerance(main, location, length);
      if (previous && near != previousNear)
      {
        breaks.push_back(near ? location.Abscissa : previous->Abscissa);
      }
      previous = location;
      previousNear = near;
    }
  }
  std::sort(breaks.begin(), breaks.end());
  return breaks;
}

std::optional<double> PartingAbscissa(
  const CenterlinePath& path, const CenterlinePath& other, double clearanceFactor)
{
  const std::vector<double> arc = ArcLengths(path.Points);
  const double otherLength = ArcLengths(other.Points).back();
  for (std::size_t k = 0; k < path.Points.size(); ++k)
  {
    const PolylineLocation location = ClosestPointOnPolyline(other.Points, path.Points[k]);
    if (location.Distance > clearanceFactor * Tolerance(other, location, otherLength))
    {
      return arc[k];
    }
  }
  return std::nullopt;
}

std::optional<Point3> ReadLandmark(vtkDataObject* data, const char* name)
{
  vtkFieldData* field = data ? data->GetFieldData() : nullptr;
  vtkDataArray* array = field ? field->GetArray(name) : nullptr;
  if (!array || array->GetNumberOfTuples() != 1 || array->GetNumberOfComponents() != 3)
  {
    return std::nullopt;
  }
  double p[3];
  array->GetTuple(0, p);
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
  {
    return std::nullopt;
  }
  return Point3(p[0], p[1], p[2]);
}

std::optional<Point3> FindLandmark(std::initializer_list<vtkDataObject*> sources, const char* name)
{
  for (vtkDataObject* source : sources)
  {
    if (std::optional<Point3> landmark = ReadLandmark(source, name))
    {
      return landmark;
    }
  }
  return std::nullopt;
}

std::optional<PathStretch> LongestBranchFreeStretch(const std::vector<CenterlinePath>& paths)
{
  const std::optional<PathBranches> branches = AnalyzeBranches(paths);
  if (!branches)
  {
    return std::nullopt;
  }
  PathStretch best{ branches->Path, 0.0, 0.0 };
  for (std::size_t k = 0; k + 1 < branches->Breaks.size(); ++k)
  {
    if (branches->Breaks[k + 1] - branches->Breaks[k] > best.To - best.From)
    {
      best.From = branches->Breaks[k];
      best.To = branches->Breaks[k + 1];
    }
  }
  return best;
}

PathPoint PointAlongStretch(const std::vector<CenterlinePath>& paths, const PathStretch& stretch, double fraction)
{
  const std::vector<Point3>& points = paths[stretch.Path].Points;
  const PolylineLocation location =
    LocateAbscissa(points, ArcLengths(points), stretch.From + fraction * (stretch.To - stretch.From));
  return { location.Point, TangentAt(points, location) };
}

bool NoBranchBetween(const std::vector<CenterlinePath>& paths, const Point3& a, const Point3& b)
{
  const std::optional<PathBranches> branches = AnalyzeBranches(paths);
  if (!branches)
  {
    return false;
  }
  const CenterlinePath& main = paths[branches->Path];
  const PolylineLocation la = ClosestPointOnPolyline(main.Points, a);
  const PolylineLocation lb = ClosestPointOnPolyline(main.Points, b);
  const double length = branches->Arc.back();
  if (la.Distance > Tolerance(main, la, length) || lb.Distance > Tolerance(main, lb, length))
  {
    return false; // on another path
  }
  const double from = std::min(la.Abscissa, lb.Abscissa);
  const double to = std::max(la.Abscissa, lb.Abscissa);
  return std::none_of(branches->Breaks.begin() + 1, branches->Breaks.end() - 1,
    [&](double abscissa) { return abscissa >= from && abscissa <= to; });
}

std::optional<std::pair<Point3, Point3>> DefaultDeviceEnds(
  std::initializer_list<vtkDataObject*> sources, const std::vector<CenterlinePath>& paths)
{
  const std::optional<Point3> proximal = FindLandmark(sources, "ProximalPoint");
  const std::optional<Point3> distal = FindLandmark(sources, "DistalPoint");
  if (proximal && distal && (paths.empty() || NoBranchBetween(paths, *proximal, *distal)))
  {
    return std::make_pair(*proximal, *distal);
  }
  const std::optional<PathStretch> stretch = LongestBranchFreeStretch(paths);
  if (!stretch)
  {
    return std::nullopt;
  }
  return std::make_pair(
    PointAlongStretch(paths, *stretch, 1.0 / 3.0).Point, PointAlongStretch(paths, *stretch, 2.0 / 3.0).Point);
}

namespace
{
double RadiusAt(const CenterlinePath& path, const std::vector<double>& arc, double abscissa)
{
  return Tolerance(path, LocateAbscissa(path.Points, arc, abscissa), arc.back());
}
} // namespace

std::optional<std::array<Point3, 3>> DefaultBifurcationPoints(
  std::initializer_list<vtkDataObject*> sources, const std::vector<CenterlinePath>& paths)
{
  const std::optional<Point3> landmarks[3] = { FindLandmark(sources, "ProximalPoint"),
    FindLandmark(sources, "DistalPoint1"), FindLandmark(sources, "DistalPoint2") };
  if (landmarks[0] && landmarks[1] && landmarks[2])
  {
    return std::array<Point3, 3>{ *landmarks[0], *landmarks[1], *landmarks[2] };
  }
  // A distal point lies where its child is three of the other child's
  // radii away from it: clear of the other child, as the device needs.
  constexpr double ChildClearance = 3.0;
  std::optional<std::array<Point3, 3>> best;
  double widest = 0.0;
  for (std::size_t a = 0; a < paths.size(); ++a)
  {
    for (std::size_t b = a + 1; b < paths.size(); ++b)
    {
      if (paths[a].Points.size() < 2 || paths[b].Points.size() < 2)
      {
        continue;
      }
      const std::optional<double> parting = PartingAbscissa(paths[a], paths[b], 1.0);
      const std::optional<double> intoA = PartingAbscissa(paths[a], paths[b], ChildClearance);
      const std::optional<double> intoB = PartingAbscissa(paths[b], paths[a], ChildClearance);
      if (!parting || !intoA || !intoB)
      {
        continue;
      }
      const std::vector<double> arcA = ArcLengths(paths[a].Points), arcB = ArcLengths(paths[b].Points);
      const double radius = RadiusAt(paths[a], arcA, *parting);
      if (!(*intoA < arcA.back() - radius && *intoB < arcB.back() - radius && *parting > 2.0 * radius))
      {
        continue;
      }
      const double narrower = std::min(RadiusAt(paths[a], arcA, *intoA), RadiusAt(paths[b], arcB, *intoB));
      if (narrower > widest)
      {
        widest = narrower;
        const double above = std::max(*parting - 6.0 * radius, 0.5 * *parting);
        best = std::array<Point3, 3>{ LocateAbscissa(paths[a].Points, arcA, above).Point,
          LocateAbscissa(paths[a].Points, arcA, *intoA).Point, LocateAbscissa(paths[b].Points, arcB, *intoB).Point };
      }
    }
  }
  return best;
}

std::optional<CutPlace> DefaultCutPlace(
  std::initializer_list<vtkDataObject*> sources, const std::vector<CenterlinePath>& paths)
{
  if (const std::optional<Point3> lesion = FindLandmark(sources, "LesionPoint"))
  {
    CutPlace place{ *lesion, std::nullopt };
    if (HasDirectedPath(paths))
    {
      const CenterlineLocation location = ProjectOntoCenterlines(paths, *lesion);
      if (paths[location.Path].Points.size() >= 2)
      {
        place.Normal = TangentAt(paths[location.Path].Points, location.Location);
      }
    }
    return place;
  }
  const std::optional<PathStretch> stretch = LongestBranchFreeStretch(paths);
  if (!stretch)
  {
    return std::nullopt;
  }
  const PathPoint middle = PointAlongStretch(paths, *stretch, 0.5);
  return CutPlace{ middle.Point, middle.Tangent };
}

std::optional<SideBranchExit> WhereSideBranchLeaves(const CenterlinePath& main, const CenterlinePath& side)
{
  const std::optional<double> onSide = PartingAbscissa(side, main, 1.0);
  if (!onSide || *onSide <= 0.0)
  {
    return std::nullopt;
  }
  const std::vector<double> arcSide = ArcLengths(side.Points), arcMain = ArcLengths(main.Points);
  const PolylineLocation onMain = ClosestPointOnPolyline(main.Points, LocateAbscissa(side.Points, arcSide, *onSide).Point);
  return SideBranchExit{ *onSide, onMain.Abscissa, Tolerance(main, onMain, arcMain.back()) };
}

std::vector<std::array<Point3, 3>> DefaultSideBranchPlacements(
  std::initializer_list<vtkDataObject*> sources, const std::vector<CenterlinePath>& paths)
{
  const std::optional<Point3> landmarks[3] = { FindLandmark(sources, "ProximalPoint"),
    FindLandmark(sources, "DistalPoint"), FindLandmark(sources, "SideBranchPoint") };
  for (std::size_t a = 0; landmarks[0] && landmarks[1] && landmarks[2] && a < paths.size(); ++a)
  {
    for (std::size_t b = 0; b < paths.size(); ++b)
    {
      if (a == b || paths[a].Points.size() < 2 || paths[b].Points.size() < 2)
      {
        continue;
      }
      const double length = ArcLengths(paths[a].Points).back();
      const PolylineLocation p = ClosestPointOnPolyline(paths[a].Points, *landmarks[0]);
      const PolylineLocation d = ClosestPointOnPolyline(paths[a].Points, *landmarks[1]);
      const PolylineLocation s = ClosestPointOnPolyline(paths[b].Points, *landmarks[2]);
      const std::optional<SideBranchExit> exit = WhereSideBranchLeaves(paths[a], paths[b]);
      if (exit && p.Distance <= 2.0 * Tolerance(paths[a], p, length) &&
        d.Distance <= 2.0 * Tolerance(paths[a], d, length) && s.Abscissa > exit->OnSide &&
        exit->OnMain > std::min(p.Abscissa, d.Abscissa) && exit->OnMain < std::max(p.Abscissa, d.Abscissa))
      {
        return { std::array<Point3, 3>{ *landmarks[0], *landmarks[1], *landmarks[2] } };
      }
    }
  }
  // Every side branch at each margin, widest first within a margin, roomier
  // margins first.
  struct Candidate
  {
    // The side device must end inside the main one with a tenth of the main
    // radius to spare beside the offset of its end, and the main device is
    // no narrower there than at its narrower end: a side branch wider than
    // 0.85 of that (a bifurcation's other child) fits only where its axis
    // meets the main one almost exactly, and comes after the others of its
    // margin.
    bool Crowded = false;
    int Margin = 0;
    double SideRadius = 0.0;
    std::array<Point3, 3> Points;
    double MainRadius = 0.0;
  };
  std::vector<Candidate> candidates;
  for (std::size_t a = 0; a < paths.size(); ++a)
  {
    if (paths[a].Points.size() < 2)
    {
      continue;
    }
    const std::vector<double> breaks = BranchAbscissas(paths, a);
    const std::vector<double> arcA = ArcLengths(paths[a].Points);
    for (std::size_t b = 0; b < paths.size(); ++b)
    {
      if (b == a || paths[b].Points.size() < 2)
      {
        continue;
      }
      const std::optional<SideBranchExit> exit = WhereSideBranchLeaves(paths[a], paths[b]);
      if (!exit)
      {
        continue;
      }
      const double radius = exit->MainRadius;
      // The nearest other breaks up and down the main path, beyond the
      // exit's own (within a radius of it).
      double before = 0.0, after = arcA.back();
      for (double s : breaks)
      {
        if (s < exit->OnMain - radius)
        {
          before = std::max(before, s);
        }
        if (s > exit->OnMain + radius)
        {
          after = std::min(after, s);
        }
      }
      const std::vector<double> arcB = ArcLengths(paths[b].Points);
      std::optional<double> sideAt;
      double sideRadius = 0.0;
      for (std::size_t k = 0; k < paths[b].Points.size(); ++k)
      {
        if (arcB[k] <= exit->OnSide)
        {
          continue;
        }
        const PolylineLocation onMain = ClosestPointOnPolyline(paths[a].Points, paths[b].Points[k]);
        const double r = Tolerance(paths[b], LocateAbscissa(paths[b].Points, arcB, arcB[k]), arcB.back());
        if (onMain.Distance >= Tolerance(paths[a], onMain, arcA.back()) + 3.0 * r)
        {
          sideAt = arcB[k];
          sideRadius = r;
          break;
        }
      }
      // The side branch's transition needs room before its next break.
      const std::vector<double> sideBreaks = BranchAbscissas(paths, b);
      const auto nextBreak = std::upper_bound(sideBreaks.begin(), sideBreaks.end(), sideAt.value_or(0.0));
      if (!sideAt || nextBreak == sideBreaks.end() || *nextBreak - *sideAt < 3.0 * sideRadius)
      {
        continue;
      }
      if (!(sideRadius < radius))
      {
        continue;
      }
      // Each cut three radii from the ostium, or, where the next branch is
      // nearer, short of where that one leaves by a margin for the
      // transition: 1.5 radii, else 1.2, else 0.9 (supra-aortic branches
      // leave an arch about two radii apart); and at least 0.75 radii from
      // the side branch's own ostium.
      const double margins[3] = { 1.5, 1.2, 0.9 };
      for (int m = 0; m < 3; ++m)
      {
        const double up = std::min(3.0 * radius, exit->OnMain - before - margins[m] * radius);
        const double down = std::min(3.0 * radius, after - exit->OnMain - margins[m] * radius);
        if (up < 0.75 * radius || down < 0.75 * radius || (m == 0 && std::min(up, down) < 1.5 * radius))
        {
          continue;
        }
        const PolylineLocation proximal = LocateAbscissa(paths[a].Points, arcA, exit->OnMain - up);
        const PolylineLocation distal = LocateAbscissa(paths[a].Points, arcA, exit->OnMain + down);
        const double narrowerEnd =
          std::min(Tolerance(paths[a], proximal, arcA.back()), Tolerance(paths[a], distal, arcA.back()));
        candidates.push_back({ sideRadius > 0.85 * narrowerEnd, m, sideRadius,
          { proximal.Point, distal.Point, LocateAbscissa(paths[b].Points, arcB, *sideAt).Point }, radius });
        if (up >= 3.0 * radius && down >= 3.0 * radius)
        {
          break; // the margin did not limit them
        }
      }
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    if (x.Margin != y.Margin)
    {
      return x.Margin < y.Margin;
    }
    return x.Crowded != y.Crowded ? y.Crowded : x.SideRadius > y.SideRadius;
  });
  // Paths that share their trunk give the same placement once per pair;
  // each is tried once.
  std::vector<const Candidate*> kept;
  for (const Candidate& candidate : candidates)
  {
    auto same = [&](const Candidate* other) {
      const double near = 0.25 * std::min(other->MainRadius, candidate.MainRadius);
      for (int k = 0; k < 3; ++k)
      {
        if (!((other->Points[k] - candidate.Points[k]).norm() < near))
        {
          return false;
        }
      }
      return true;
    };
    if (std::none_of(kept.begin(), kept.end(), same))
    {
      kept.push_back(&candidate);
    }
  }
  std::vector<std::array<Point3, 3>> placements;
  for (const Candidate* candidate : kept)
  {
    placements.push_back(candidate->Points);
  }
  return placements;
}
} // namespace vi
