#include "viBifurcatedStentGraft.h"

#include "viConventions.h"
#include "viDefaultLocations.h"
#include "viPlaneSplit.h"
#include "viTubularStent.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vi
{
namespace
{

BifurcatedStentGraftResult Failure(const std::string& error)
{
  BifurcatedStentGraftResult result;
  result.Error = error;
  return result;
}

// Where `along` parts from `other` (PartingAbscissa, as the defaults place
// the points); its length when they never do.
double PartingAbscissa(const CenterlinePath& along, const CenterlinePath& other)
{
  return vi::PartingAbscissa(along, other, 1.0).value_or(ArcLengths(along.Points).back());
}

// The two paths that lead through the bifurcation to the children: a to
// DistalPoint1's, b to DistalPoint2's.
struct ChildPaths
{
  int A = -1, B = -1;
  double PartingA = 0.0, PartingB = 0.0; // where each leaves the other
};

std::string FarFromEveryPath(const char* name)
{
  return std::string(name) + " is more than two vessel radii from every centerline path; place it in the vessel.";
}

ChildPaths ChoosePaths(const std::vector<CenterlinePath>& paths, const BifurcatedStentGraftParameters& parameters,
  std::string& error)
{
  ChildPaths best;
  double bestDistance = 1e300;
  bool near1 = false, near2 = false;
  for (std::size_t a = 0; a < paths.size(); ++a)
  {
    for (std::size_t b = 0; b < paths.size(); ++b)
    {
      if (a == b || paths[a].Points.size() < 2 || paths[b].Points.size() < 2)
      {
        continue;
      }
      const OnPath d1 = ProjectOntoPath(paths[a], parameters.DistalPoint1);
      const OnPath d2 = ProjectOntoPath(paths[b], parameters.DistalPoint2);
      near1 = near1 || d1.Near;
      near2 = near2 || d2.Near;
      const double partingA = PartingAbscissa(paths[a], paths[b]);
      const double partingB = PartingAbscissa(paths[b], paths[a]);
      // Each distal point on its own child: past the parting, and not on
      // the other path as well.
      const bool apart = d1.Near && d2.Near && d1.Location.Abscissa > partingA && d2.Location.Abscissa > partingB &&
        !ProjectOntoPath(paths[b], parameters.DistalPoint1).Near && !ProjectOntoPath(paths[a], parameters.DistalPoint2).Near;
      if (apart && d1.Location.Distance + d2.Location.Distance < bestDistance)
      {
        bestDistance = d1.Location.Distance + d2.Location.Distance;
        best = { static_cast<int>(a), static_cast<int>(b), partingA, partingB };
      }
    }
  }
  if (best.A < 0)
  {
    error = !near1 ? FarFromEveryPath("DistalPoint1")
      : !near2
      ? FarFromEveryPath("DistalPoint2")
      : "DistalPoint1 and DistalPoint2 are not on two different children past a bifurcation (both on the same child, "
        "one on the parent, or one within two radii of the other child's centerline); move one of them into the other "
        "child vessel, and both farther down their children.";
  }
  return best;
}

// Whether a break along a path (BranchAbscissas) lies strictly between two
// abscissas other than where the two children part (`own`: the breaks the
// pair alone makes on that path, within `tolerance`, since a third path may
// share the other child's first stretch and leave with it). The parting
// itself, measured along the path, would not do: BranchAbscissas places a
// branch where the branch's last near point projects, up to about a radius
// before it.
bool OtherBranchBetween(
  const std::vector<double>& breaks, double from, double to, const std::vector<double>& own, double tolerance)
{
  for (double s : breaks)
  {
    const bool parting =
      std::any_of(own.begin(), own.end(), [&](double t) { return std::abs(s - t) <= tolerance; });
    if (s > from && s < to && !parting)
    {
      return true;
    }
  }
  return false;
}

// The device centerline (section 6.2, step 4), from the parent's circle's
// centre `top` to each child's `ends[i]`: the computed centerline down the
// parent as the Y's trunk, from which bisection branches the limbs at the
// septum to the children's centres, from where the device's limbs start
// beside the septum where a child stands that close to it, so that the
// limbs part at the small angle the Y has (BisectionParameters::Trunk).
// Where the septum, at `position` of the way, would fall below the
// bifurcation the computed paths part by themselves and are taken as they
// are.
void SetDeviceCenterline(BisectionParameters& bisection, const CenterlinePath& pathA, const CenterlinePath& pathB,
  const ChildPaths& chosen, const Point3& top, const std::array<Point3, 2>& ends, double position)
{
  const std::array<const CenterlinePath*, 2> paths{ &pathA, &pathB };
  const std::array<double, 2> partings{ chosen.PartingA, chosen.PartingB };
  std::array<double, 2> from{}, to{};
  for (int i = 0; i < 2; ++i)
  {
    from[i] = ClosestPointOnPolyline(paths[i]->Points, top).Abscissa;
    to[i] = ClosestPointOnPolyline(paths[i]->Points, ends[i]).Abscissa;
  }
  const std::vector<double> arc = ArcLengths(pathA.Points);
  // The fraction of the Y's mean path length that a branch point `s` down
  // the parent leaves above it; it grows with s.
  auto fraction = [&](double s) {
    const Point3 branch = LocateAbscissa(pathA.Points, arc, from[0] + s).Point;
    return s / (s + 0.5 * ((ends[0] - branch).norm() + (ends[1] - branch).norm()));
  };
  const double trunk = std::max(0.0, std::min(partings[0] - from[0], partings[1] - from[1]));
  if (trunk <= 0.0 || fraction(trunk) <= position)
  {
    bisection.Paths = { PathBetween(pathA.Points, from[0], to[0]), PathBetween(pathB.Points, from[1], to[1]) };
    return;
  }
  bisection.Trunk = PathBetween(pathA.Points, from[0], from[0] + trunk);
}

} // namespace

BifurcatedStentGraftResult PlaceBifurcatedStentGraft(const TriangleSurface& surface,
  const std::vector<CenterlinePath>& centerlinesAsGiven, const BifurcatedStentGraftParameters& parameters,
  const ProgressCallback& progressReport)
{
  auto progress = [&](double value) { ReportProgress(progressReport, value); };
  if (!parameters.ProximalPoint.allFinite() || !parameters.DistalPoint1.allFinite() ||
    !parameters.DistalPoint2.allFinite() || !std::isfinite(parameters.MainRadius) ||
    !std::isfinite(parameters.LimbRadius1) || !std::isfinite(parameters.LimbRadius2) ||
    !std::isfinite(parameters.TransitionLength) || !std::isfinite(parameters.BisectionPosition))
  {
    return Failure("ProximalPoint, DistalPoint1, DistalPoint2, the radii, TransitionLength and BisectionPosition must "
                   "be finite.");
  }
  if (!(parameters.BisectionPosition > 0.0 && parameters.BisectionPosition < 1.0))
  {
    return Failure("BisectionPosition must lie between 0 and 1 (a fraction of the way from the parent's cut to the "
                   "children's); set it inside that range.");
  }
  const std::vector<CenterlinePath> centerlines = PathsFromInlet(centerlinesAsGiven);
  std::string error;
  const ChildPaths chosen = ChoosePaths(centerlines, parameters, error);
  if (chosen.A < 0)
  {
    return Failure(error);
  }
  const CenterlinePath& pathA = centerlines[chosen.A];
  const CenterlinePath& pathB = centerlines[chosen.B];
  const OnPath proximal = ProjectOntoPath(pathA, parameters.ProximalPoint);
  const OnPath distal1 = ProjectOntoPath(pathA, parameters.DistalPoint1);
  const OnPath distal2 = ProjectOntoPath(pathB, parameters.DistalPoint2);
  // On the second child, it is near the second path only.
  const OnPath proximalB = ProjectOntoPath(pathB, parameters.ProximalPoint);
  if (!proximal.Near && !proximalB.Near)
  {
    return Failure(FarFromEveryPath("ProximalPoint"));
  }
  // The parent's cut and its transition's plane must stay clear of the
  // crotch: a radius above the parting.
  const double belowBifurcation = proximal.Near ? proximal.Location.Abscissa - chosen.PartingA
                                                : proximalB.Location.Abscissa - chosen.PartingB;
  if (!proximal.Near || belowBifurcation > -proximal.Radius)
  {
    std::ostringstream message;
    message << "ProximalPoint lies below the bifurcation (" << belowBifurcation
            << " past where the children part, along the centerline); move it up the parent vessel, at least "
            << proximal.Radius << " above the bifurcation.";
    return Failure(message.str());
  }
  const Point3 limb1 = TangentAt(pathA.Points, distal1.Location);
  const Point3 limb2 = TangentAt(pathB.Points, distal2.Location);
  const double limbAngle = std::acos(std::clamp(limb1.dot(limb2), -1.0, 1.0));
  // Bisection's limit, checked here first, on the centerline, before
  // anything is cut.
  if (limbAngle > MaximumLimbAngle)
  {
    std::ostringstream message;
    message << "The children run " << limbAngle * 180.0 / Pi << " degrees apart at DistalPoint1 and DistalPoint2, "
            << "wider than bisection allows (" << MaximumLimbAngle * 180.0 / Pi
            << "): move DistalPoint1 and DistalPoint2 to where the children run closer together, or treat this "
               "bifurcation as the side-branch case of section 7 (vtkVirtualSideBranchStent, joining the branch with "
               "vtkJoinBranch).";
    return Failure(message.str());
  }
  const std::vector<double> breaksA = BranchAbscissas(centerlines, static_cast<std::size_t>(chosen.A));
  const std::vector<double> breaksB = BranchAbscissas(centerlines, static_cast<std::size_t>(chosen.B));
  const std::vector<CenterlinePath> pair{ pathA, pathB };
  const double partingRadius =
    InterpolateAt(pathA.Radii, LocateAbscissa(pathA.Points, ArcLengths(pathA.Points), chosen.PartingA));
  if (OtherBranchBetween(breaksA, proximal.Location.Abscissa, distal1.Location.Abscissa, BranchAbscissas(pair, 0),
        partingRadius) ||
    OtherBranchBetween(breaksB, proximal.Location.Abscissa, distal2.Location.Abscissa, BranchAbscissas(pair, 1),
      partingRadius))
  {
    return Failure("Another branch leaves between ProximalPoint and the distal points; the graft would close it: "
                   "move ProximalPoint below it, or DistalPoint1 and DistalPoint2 above it.");
  }

  // Three cuts: the parent's part above, then each child's part below; what
  // is left between them is the diseased part.
  std::array<EndCut, 3> cuts;
  cuts[0] = { &pathA.Points, proximal.Location, proximal.Radius, "ProximalPoint", "MainRadius", parameters.MainRadius,
    breaksA };
  cuts[1] = { &pathA.Points, distal1.Location, distal1.Radius, "DistalPoint1", "LimbRadius1", parameters.LimbRadius1,
    breaksA };
  cuts[2] = { &pathB.Points, distal2.Location, distal2.Radius, "DistalPoint2", "LimbRadius2", parameters.LimbRadius2,
    breaksB };
  const ThreeWaySplit split = SplitThreeWays(surface, cuts,
    "The part between ProximalPoint, DistalPoint1 and DistalPoint2 has another opening (a side branch, or an end of "
    "the vessel); move the points closer to the bifurcation, onto the stretches next to it.",
    [&](double value) { progress(0.4 * value); });
  if (!split.Error.empty())
  {
    return Failure(split.Error);
  }
  const SplitSide& upstream = split.Parts[0];
  const SplitSide& child1 = split.Parts[1];
  const SplitSide& child2 = split.Parts[2];

  BifurcatedStentGraftResult result;
  static_cast<TriangleSurface&>(result) = split.Surface;
  std::vector<Point3>& points = result.Points;

  // Limbs as wide as their cuts are apart would overlap at once.
  const double limbRadius1 =
    parameters.LimbRadius1 > 0.0 ? parameters.LimbRadius1 : MeanRadius(points, split.Contours[1]);
  const double limbRadius2 =
    parameters.LimbRadius2 > 0.0 ? parameters.LimbRadius2 : MeanRadius(points, split.Contours[2]);
  const double childGap = (Centroid(points, split.Contours[1]) - Centroid(points, split.Contours[2])).norm();
  if (limbRadius1 + limbRadius2 >= childGap)
  {
    std::ostringstream message;
    message << "LimbRadius1 and LimbRadius2 (" << limbRadius1 << " and " << limbRadius2
            << ") would make the limbs overlap: the children's cuts are only " << childGap
            << " apart; make them smaller.";
    return Failure(message.str());
  }
  // The three ends, each morphed into its own part, away from the gap.
  const ThreeEnds ends = MorphThreeEnds(points, split, cuts, parameters.TransitionLength, surface.Points);
  if (!ends.Error.empty())
  {
    return Failure(ends.Error);
  }
  const std::array<TransitionResult, 3>& morphs = ends.Morphs;
  const std::array<const SplitSide*, 3> parts{ &upstream, &child1, &child2 };
  const std::array<const std::vector<vtkIdType>*, 3> contours{ &split.Contours[0], &split.Contours[1],
    &split.Contours[2] };
  progress(0.6);

  BisectionParameters bisection;
  bisection.Parent = OrientedLike(split.Contours[0], upstream.Triangles);
  bisection.Children = { OrientedLike(split.Contours[1], child1.Triangles),
    OrientedLike(split.Contours[2], child2.Triangles) };
  SetDeviceCenterline(bisection, pathA, pathB, chosen, morphs[0].FirstCenter,
    { morphs[1].FirstCenter, morphs[2].FirstCenter }, parameters.BisectionPosition);
  bisection.BisectionPosition = parameters.BisectionPosition;
  bisection.MainRadius = morphs[0].Radius;
  bisection.LimbRadii = { morphs[1].Radius, morphs[2].Radius };
  // The three parts first: bisection measures the wall beside each contour
  // on them (and spaces the contours without folding them).
  for (const SplitSide* part : parts)
  {
    result.Triangles.insert(result.Triangles.end(), part->Triangles.begin(), part->Triangles.end());
  }
  result.Device = BuildBisection(result, bisection);
  if (!result.Device.Error.empty())
  {
    return Failure(result.Device.Error);
  }
  progress(0.8);

  // One surface: the three parts, then the device.
  std::vector<char> moved(points.size(), 0);
  for (const TransitionResult& morph : morphs)
  {
    for (vtkIdType v : morph.Moved)
    {
      moved[v] = 1;
    }
  }
  // Bisection spaces the contours' vertices evenly along them.
  for (const std::vector<vtkIdType>* contour : contours)
  {
    for (vtkIdType v : *contour)
    {
      moved[v] = 1;
    }
  }
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(moved.size()); ++v)
  {
    if (moved[v])
    {
      result.TransitionPoints.push_back(v);
    }
  }
  std::array<std::size_t, 3> partEnd{};
  for (int c = 0; c < 3; ++c)
  {
    const SplitSide& part = *parts[c];
    for (std::size_t t = 0; t < part.Triangles.size(); ++t)
    {
      const Triangle& tri = part.Triangles[t];
      result.SourceTriangle.push_back(part.Source[t]);
      result.CellDataFrom.push_back(part.Source[t]);
      result.Region.push_back(moved[tri[0]] || moved[tri[1]] || moved[tri[2]] ? RegionValue(Region::Transition)
                                                                              : RegionValue(Region::Untouched));
    }
    partEnd[c] = result.SourceTriangle.size();
  }
  // A device triangle takes the cell data of a wall triangle at the
  // parent's cut.
  const auto upstreamEnd = result.Region.begin() + static_cast<std::ptrdiff_t>(partEnd[0]);
  const auto atCut = std::find(result.Region.begin(), upstreamEnd, RegionValue(Region::Transition));
  const vtkIdType wallAtCut = atCut != upstreamEnd ? result.SourceTriangle[atCut - result.Region.begin()]
                                                   : (upstream.Source.empty() ? -1 : upstream.Source[0]);
  for (const Triangle& tri : result.Device.Triangles)
  {
    result.Triangles.push_back(tri);
    result.SourceTriangle.push_back(-1);
    result.CellDataFrom.push_back(wallAtCut);
    result.Region.push_back(RegionValue(Region::Device));
  }

  // Everything the edit made in one pass; only when that meets itself,
  // each transition on its own and the device, to say where.
  const unsigned char transition = RegionValue(Region::Transition);
  const char* points3[3] = { "ProximalPoint", "DistalPoint1", "DistalPoint2" };
  if (CountIntersectionsAmong(result, [&](std::size_t t) { return result.Region[t] != RegionValue(Region::Untouched); }) >
    0)
  {
    for (int c = 0; c < 3; ++c)
    {
      const std::size_t from = c == 0 ? 0 : partEnd[c - 1], to = partEnd[c];
      if (CountIntersectionsAmong(
            result, [&](std::size_t t) { return t >= from && t < to && result.Region[t] == transition; }) > 0)
      {
        return Failure(std::string("The transition at ") + points3[c] + " folds the wall onto itself; lengthen "
          "TransitionLength, or move " + points3[c] + " onto a rounder, straighter stretch of the vessel.");
      }
    }
    // The device on its own: its limbs fold where they turn sharply into
    // children that part wide (at some placements on the CoronaryStenosis
    // phantom's 60-degree side branch, though under bisection's limit).
    if (CountIntersectionsAmong(result, [&](std::size_t t) { return t >= partEnd[2]; }) > 0)
    {
      std::ostringstream message;
      message << "The device folds onto itself where its limbs turn into children that run "
              << limbAngle * 180.0 / Pi
              << " degrees apart; move DistalPoint1 and DistalPoint2 farther down the children, or treat this "
                 "bifurcation as the side-branch case of section 7 (vtkVirtualSideBranchStent, joining the branch "
                 "with vtkJoinBranch).";
      return Failure(message.str());
    }
    return Failure("The device cuts through a transition (the vessels bend or narrow too sharply next to the cuts); "
                   "move ProximalPoint, DistalPoint1 and DistalPoint2 farther from the bifurcation, onto straighter "
                   "stretches.");
  }

  result.Contours = { bisection.Parent, bisection.Children[0], bisection.Children[1] };
  result.MainRadius = morphs[0].Radius;
  result.LimbRadii = { morphs[1].Radius, morphs[2].Radius };
  for (int c = 0; c < 3; ++c)
  {
    result.CutPoints[c] = morphs[c].FirstCenter;
    result.CutNormals[c] = -morphs[c].FirstNormal; // FirstNormal points into the part kept
    result.TransitionLengths[c] = morphs[c].TransitionLength;
  }
  progress(1.0);
  return result;
}

} // namespace vi
