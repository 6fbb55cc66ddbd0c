#include "viSideBranchStent.h"

#include "viBridgeTube.h"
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

SideBranchStentResult Failure(const std::string& error)
{
  SideBranchStentResult result;
  result.Error = error;
  return result;
}

// The main vessel's path (through both main points) and the side branch's
// (through SideBranchPoint, leaving the main one between them).
struct ChosenPaths
{
  int Main = -1, Side = -1;
  SideBranchExit Leaves;
};

ChosenPaths ChoosePaths(
  const std::vector<CenterlinePath>& paths, const SideBranchStentParameters& parameters, std::string& error)
{
  ChosenPaths best;
  bool sideNear = false, sideOffMain = false;
  double bestDistance = 1e300;
  for (std::size_t a = 0; a < paths.size(); ++a)
  {
    if (paths[a].Points.size() < 2)
    {
      continue;
    }
    const OnPath proximal = ProjectOntoPath(paths[a], parameters.ProximalPoint);
    const OnPath distal = ProjectOntoPath(paths[a], parameters.DistalPoint);
    const OnPath sideOnMain = ProjectOntoPath(paths[a], parameters.SideBranchPoint);
    if (!proximal.Near || !distal.Near)
    {
      continue;
    }
    const double from = std::min(proximal.Location.Abscissa, distal.Location.Abscissa);
    const double to = std::max(proximal.Location.Abscissa, distal.Location.Abscissa);
    for (std::size_t b = 0; b < paths.size(); ++b)
    {
      if (b == a || paths[b].Points.size() < 2)
      {
        continue;
      }
      const OnPath side = ProjectOntoPath(paths[b], parameters.SideBranchPoint);
      sideNear = sideNear || side.Near;
      if (!side.Near || sideOnMain.Near)
      {
        continue;
      }
      sideOffMain = true;
      const std::optional<SideBranchExit> leaves = WhereSideBranchLeaves(paths[a], paths[b]);
      const double distance = proximal.Location.Distance + distal.Location.Distance + side.Location.Distance;
      if (leaves && leaves->OnMain > from && leaves->OnMain < to && side.Location.Abscissa > leaves->OnSide &&
        distance < bestDistance)
      {
        bestDistance = distance;
        best = { static_cast<int>(a), static_cast<int>(b), *leaves };
      }
    }
  }
  if (best.Main >= 0)
  {
    return best;
  }
  if (PathThroughBoth(paths, parameters.ProximalPoint, parameters.DistalPoint, error) < 0)
  {
    return best; // the sentence that names the point off the vessel
  }
  error = !sideNear ? "SideBranchPoint is more than two vessel radii from every centerline path; place it in the "
                      "side branch."
    : !sideOffMain
    ? "SideBranchPoint lies in the main vessel; move it into the side branch, past where the branch leaves."
    : "The side branch through SideBranchPoint does not leave the main vessel between ProximalPoint and DistalPoint; "
      "move ProximalPoint upstream and DistalPoint downstream of the side branch's ostium.";
  return best;
}

// The side device's axis: back along the side branch's centerline from
// its cut to where it enters the main device (within its radius of the
// main device's axis), then straight on, along the branch's direction
// there, to where that line comes nearest to the main device's axis
// (section 7.1: Π4), run from that end to the cut.
struct BranchAxis
{
  std::vector<Point3> Points; // from Π4 to the side cut's circle
  Point3 End = Point3::Zero(), EndNormal = Point3::UnitZ(); // Π4, its normal into the main device
  double EndOffset = 0.0;     // Π4's distance from the main device's axis
  double MainRadius = 0.0;    // the main device's radius there
  double CutOffset = 0.0;     // the side cut's centre's distance from the main device's wall
};

BranchAxis SideDeviceAxis(const std::vector<Point3>& sidePath, double cutAbscissa, const Point3& cutCenter,
  const std::vector<Point3>& mainAxis, const std::vector<double>& mainRadii)
{
  auto offset = [&](const Point3& p, double* radius) {
    const PolylineLocation location = ClosestPointOnPolyline(mainAxis, p);
    *radius = InterpolateAt(mainRadii, location);
    return location.Distance;
  };
  BranchAxis axis;
  double radius = 0.0;
  axis.CutOffset = offset(cutCenter, &radius) - radius;
  const std::vector<double> arc = ArcLengths(sidePath);
  std::vector<Point3> back{ cutCenter };
  Point3 entry = cutCenter;
  Point3 direction = Point3::Zero();
  // The centerline's points from the cut back towards the main vessel.
  for (std::size_t k = sidePath.size(); k-- > 0;)
  {
    if (arc[k] >= cutAbscissa)
    {
      continue;
    }
    const Point3& p = sidePath[k];
    if (offset(p, &radius) <= radius)
    {
      const Point3& outside = back.back();
      double outsideRadius = 0.0;
      const double outsideOffset = offset(outside, &outsideRadius) - outsideRadius;
      const double insideOffset = offset(p, &radius) - radius;
      const double t = outsideOffset / std::max(outsideOffset - insideOffset, 1e-300);
      entry = outside + std::clamp(t, 0.0, 1.0) * (p - outside);
      direction = (p - outside).normalized();
      break;
    }
    back.push_back(p);
  }
  if (!(direction.norm() > 0.0))
  {
    return axis; // never enters: no Points
  }
  back.push_back(entry);
  // On along the branch's direction to the nearest approach, sampled finely
  // enough for the bridge's smoothing.
  const double mainRadius = [&] {
    double r = 0.0;
    offset(entry, &r);
    return r;
  }();
  const double step = mainRadius / 16.0;
  Point3 end = entry;
  double nearest = offset(entry, &radius);
  for (int k = 1; k <= 64; ++k)
  {
    const Point3 p = entry + (step * k) * direction;
    const double d = offset(p, &radius);
    if (d >= nearest)
    {
      break;
    }
    nearest = d;
    end = p;
    back.push_back(p);
  }
  axis.End = end;
  axis.EndNormal = direction;
  axis.EndOffset = nearest;
  offset(end, &axis.MainRadius);
  axis.Points.assign(back.rbegin(), back.rend());
  return axis;
}

// Whether the contour runs clockwise about `normal` (about its centroid).
bool RunsClockwise(const std::vector<Point3>& points, const std::vector<vtkIdType>& contour, const Point3& normal)
{
  const Point3 center = Centroid(points, contour);
  double turn = 0.0;
  for (std::size_t k = 0; k < contour.size(); ++k)
  {
    turn += (points[contour[k]] - center).cross(points[contour[(k + 1) % contour.size()]] - center).dot(normal);
  }
  return turn < 0.0;
}

} // namespace

SideBranchStentResult PlaceSideBranchStent(const TriangleSurface& surface,
  const std::vector<CenterlinePath>& centerlinesAsGiven, const SideBranchStentParameters& parameters,
  const ProgressCallback& progressReport)
{
  auto progress = [&](double value) { ReportProgress(progressReport, value); };
  if (!parameters.ProximalPoint.allFinite() || !parameters.DistalPoint.allFinite() ||
    !parameters.SideBranchPoint.allFinite() || !std::isfinite(parameters.StentRadius) ||
    !std::isfinite(parameters.SideBranchRadius) || !std::isfinite(parameters.TransitionLength))
  {
    return Failure("ProximalPoint, DistalPoint, SideBranchPoint, StentRadius, SideBranchRadius and TransitionLength "
                   "must be finite.");
  }
  const std::vector<CenterlinePath> centerlines = PathsFromInlet(centerlinesAsGiven);
  std::string error;
  const ChosenPaths chosen = ChoosePaths(centerlines, parameters, error);
  if (chosen.Main < 0)
  {
    return Failure(error);
  }
  const CenterlinePath& mainPath = centerlines[chosen.Main];
  const CenterlinePath& sidePath = centerlines[chosen.Side];
  OnPath proximal = ProjectOntoPath(mainPath, parameters.ProximalPoint);
  OnPath distal = ProjectOntoPath(mainPath, parameters.DistalPoint);
  if (proximal.Location.Abscissa > distal.Location.Abscissa)
  {
    std::swap(proximal, distal); // the centerline's direction decides which end is upstream
  }
  const OnPath side = ProjectOntoPath(sidePath, parameters.SideBranchPoint);
  // Every other branch between the main cuts would be closed by the stent.
  const std::vector<double> breaks = BranchAbscissas(centerlines, static_cast<std::size_t>(chosen.Main));
  for (double s : breaks)
  {
    if (s > proximal.Location.Abscissa && s < distal.Location.Abscissa &&
      std::abs(s - chosen.Leaves.OnMain) > proximal.Radius)
    {
      return Failure("Another branch leaves the main vessel between ProximalPoint and DistalPoint besides the side "
                     "branch; the stent would close it: move the points closer to the side branch's ostium.");
    }
  }

  // Three cuts: the main vessel's upstream part, its downstream part, then
  // the side branch's part; what is left between them is the diseased part.
  std::array<EndCut, 3> cuts;
  cuts[0] = { &mainPath.Points, proximal.Location, proximal.Radius, "ProximalPoint", "StentRadius",
    parameters.StentRadius, breaks };
  cuts[1] = { &mainPath.Points, distal.Location, distal.Radius, "DistalPoint", "StentRadius", parameters.StentRadius,
    breaks };
  cuts[2] = { &sidePath.Points, side.Location, side.Radius, "SideBranchPoint", "SideBranchRadius",
    parameters.SideBranchRadius, BranchAbscissas(centerlines, static_cast<std::size_t>(chosen.Side)) };
  const ThreeWaySplit split = SplitThreeWays(surface, cuts,
    "The part between ProximalPoint, DistalPoint and SideBranchPoint has another opening (another branch, or an end "
    "of the vessel), or a cut crosses the side branch's ostium; move the points nearer the ostium, each onto a "
    "stretch of its own vessel clear of it.",
    [&](double value) { progress(0.2 * value); });
  if (!split.Error.empty())
  {
    return Failure(split.Error);
  }
  const std::vector<Point3>& splitPoints = split.Surface.Points;
  if (ContourCrossesSection(splitPoints, split.Contours[1], split.Contours[0], split.PlanePoints[0],
        split.PlaneNormals[0]) ||
    ContourCrossesSection(splitPoints, split.Contours[0], split.Contours[1], split.PlanePoints[1],
      split.PlaneNormals[1]))
  {
    return Failure("The cuts at ProximalPoint and DistalPoint cross each other; move the points further apart.");
  }
  const SplitSide& upstream = split.Parts[0];
  const SplitSide& downstream = split.Parts[1];
  const SplitSide& branch = split.Parts[2];

  SideBranchStentResult result;
  static_cast<TriangleSurface&>(result) = split.Surface;
  std::vector<Point3>& points = result.Points;
  // The three ends, each morphed into its own part, away from the gap.
  const ThreeEnds ends = MorphThreeEnds(points, split, cuts, parameters.TransitionLength, surface.Points);
  if (!ends.Error.empty())
  {
    return Failure(ends.Error);
  }
  const std::array<TransitionResult, 3>& morphs = ends.Morphs;
  const std::array<const SplitSide*, 3> parts{ &upstream, &downstream, &branch };
  const char* where[3] = { "At ProximalPoint: ", "At DistalPoint: ", "At SideBranchPoint: " };
  progress(0.3);

  // The main device, as the tubular stent's.
  const std::vector<vtkIdType> upstreamContour = OrientedLike(split.Contours[0], upstream.Triangles);
  const std::vector<vtkIdType> downstreamContour = OrientedLike(split.Contours[1], downstream.Triangles);
  const BridgeResult mainTube = BuildBridgeTube(
    result, BridgeBetweenEnds(mainPath.Points, upstreamContour, morphs[0], downstreamContour, morphs[1]));
  if (!mainTube.Error.empty())
  {
    return Failure(mainTube.Error);
  }
  progress(0.4);

  // The side device: from a closed end inside the main device out to the
  // side branch's circle.
  const std::vector<vtkIdType> sideContour = OrientedLike(split.Contours[2], branch.Triangles);
  const double sideRadius = morphs[2].Radius;
  const BranchAxis sideAxis =
    SideDeviceAxis(sidePath.Points, side.Location.Abscissa, morphs[2].FirstCenter, mainTube.Axis, mainTube.Radii);
  if (sideAxis.Points.size() < 2)
  {
    return Failure("The side branch's centerline never enters the main stent; move SideBranchPoint onto the side "
                   "branch, nearer its ostium.");
  }
  if (sideAxis.CutOffset < sideRadius)
  {
    std::ostringstream message;
    message << "SideBranchPoint is too close to the main vessel: its cut is " << sideAxis.CutOffset
            << " from the main stent's wall, less than the side branch's radius " << sideRadius
            << "; move SideBranchPoint farther into the side branch.";
    return Failure(message.str());
  }
  if (sideAxis.EndOffset + sideRadius > 0.9 * sideAxis.MainRadius)
  {
    std::ostringstream message;
    message << "The side branch's stent (radius " << sideRadius << ") does not fit inside the main stent (radius "
            << sideAxis.MainRadius << ") where it ends; make SideBranchRadius smaller or StentRadius larger.";
    return Failure(message.str());
  }
  const bool clockwise = RunsClockwise(points, sideContour, morphs[2].FirstNormal);
  const ClosedEnd closedEnd = AddClosedEnd(
    result, sideAxis.End, sideAxis.EndNormal, sideRadius, sideContour.size(), clockwise, sideContour[0]);
  BridgeParameters sideBridge;
  sideBridge.First = closedEnd.Ring;
  sideBridge.Second = sideContour;
  sideBridge.Axis = sideAxis.Points;
  sideBridge.FirstRadius = sideBridge.SecondRadius = sideRadius;
  sideBridge.FirstCenter = sideAxis.End;
  sideBridge.FirstNormal = sideAxis.EndNormal;
  sideBridge.SecondCenter = morphs[2].FirstCenter;
  sideBridge.SecondNormal = morphs[2].FirstNormal;
  const BridgeResult sideTube = BuildBridgeTube(result, sideBridge);
  if (!sideTube.Error.empty())
  {
    return Failure("The side branch's stent: " + sideTube.Error);
  }
  progress(0.5);

  // The main surface: both main parts and the main device. The branch: the
  // side device with its closed end (the side branch's own part joins it
  // after the union, along the side cut's circle, which the union keeps as
  // an opening of the branch).
  std::vector<char> moved(points.size(), 0);
  for (const TransitionResult& morph : morphs)
  {
    for (vtkIdType v : morph.Moved)
    {
      moved[v] = 1;
    }
  }
  AppendPart(result, result.Region, upstream, moved);
  AppendPart(result, result.Region, downstream, moved);
  const vtkIdType wallAtCut = upstream.Source.empty() ? -1 : upstream.Source[0];
  for (const Triangle& tri : mainTube.Triangles)
  {
    result.Triangles.push_back(tri);
    result.SourceTriangle.push_back(-1);
    result.CellDataFrom.push_back(wallAtCut);
    result.Region.push_back(RegionValue(Region::Device));
  }
  std::vector<Triangle> sideDevice = sideTube.Triangles;
  sideDevice.insert(sideDevice.end(), closedEnd.Disc.begin(), closedEnd.Disc.end());
  const JoinedInPlace joined = JoinIntoSurface(result, result.Region, sideDevice, RegionValue(Region::Device),
    branch.Source.empty() ? wallAtCut : branch.Source[0], parameters.Join,
    [&](double value) { progress(0.5 + 0.4 * value); });
  if (!joined.Error.empty())
  {
    return Failure("Joining the side branch's stent: " + joined.Error);
  }
  AppendPart(result, result.Region, branch, moved);
  progress(0.95);

  // Everything the edit made, in one pass; only when that meets itself,
  // each transition on its own, to say where.
  const unsigned char transition = RegionValue(Region::Transition);
  if (CountIntersectionsAmong(result, [&](std::size_t t) { return result.Region[t] != RegionValue(Region::Untouched); }) >
    0)
  {
    for (int c = 0; c < 3; ++c)
    {
      std::vector<char> inPart(points.size(), 0);
      for (const Triangle& tri : parts[c]->Triangles)
      {
        inPart[tri[0]] = inPart[tri[1]] = inPart[tri[2]] = 1;
      }
      // The parts share no vertex, so a transition triangle is in the part
      // whose vertices it has.
      if (CountIntersectionsAmong(result, [&](std::size_t t) {
            const Triangle& tri = result.Triangles[t];
            return result.Region[t] == transition && inPart[tri[0]] && inPart[tri[1]] && inPart[tri[2]];
          }) > 0)
      {
        return Failure(std::string(where[c]) + "the transition folds the wall onto itself; lengthen "
                                               "TransitionLength, or move the point onto a rounder, straighter "
                                               "stretch of the vessel.");
      }
    }
    return Failure("The stents cut through a transition or through each other (the vessels bend or narrow too "
                   "sharply next to the cuts); move ProximalPoint, DistalPoint and SideBranchPoint farther from the "
                   "side branch's ostium, onto straighter stretches.");
  }

  for (vtkIdType v = 0; v < static_cast<vtkIdType>(moved.size()); ++v)
  {
    if (moved[v])
    {
      result.TransitionPoints.push_back(v);
    }
  }
  result.JunctionPoints = joined.JunctionPoints;
  result.MainAxis = mainTube.Axis;
  result.BranchAxis = sideTube.Axis;
  result.ProximalRadius = morphs[0].Radius;
  result.DistalRadius = morphs[1].Radius;
  result.SideBranchRadius = sideRadius;
  result.BranchEnd = sideAxis.End;
  result.BranchEndNormal = sideAxis.EndNormal;
  for (int c = 0; c < 3; ++c)
  {
    result.CutPoints[c] = morphs[c].FirstCenter;
    result.CutNormals[c] = -morphs[c].FirstNormal; // FirstNormal points into the part kept
    result.TransitionLengths[c] = morphs[c].TransitionLength;
  }
  result.JunctionTriangles = joined.JunctionTriangles;
  result.Perturbations = joined.Perturbations;
  progress(1.0);
  return result;
}

SideBranchStentResult PlaceSideBranchStentAtFirstOf(const TriangleSurface& surface,
  const std::vector<CenterlinePath>& centerlines, const std::vector<std::array<Point3, 3>>& placements,
  SideBranchStentParameters parameters, std::size_t tries, std::size_t* used, const ProgressCallback& progress)
{
  std::string firstError;
  const std::size_t count = std::min(tries, placements.size());
  for (std::size_t k = 0; k < count; ++k)
  {
    parameters.ProximalPoint = placements[k][0];
    parameters.DistalPoint = placements[k][1];
    parameters.SideBranchPoint = placements[k][2];
    SideBranchStentResult result = PlaceSideBranchStent(surface, centerlines, parameters, progress);
    if (result.Error.empty())
    {
      if (used)
      {
        *used = k;
      }
      return result;
    }
    if (k == 0)
    {
      firstError = result.Error;
    }
  }
  if (count == 0)
  {
    return Failure("There is no placement to try; set ProximalPoint, DistalPoint and SideBranchPoint.");
  }
  if (!firstError.empty() && firstError.back() == '.')
  {
    firstError.pop_back();
  }
  std::ostringstream message;
  message << "None of the " << count << " default placements gives a stent (the first: " << firstError
          << "); set ProximalPoint and DistalPoint on the main vessel on either side of the side branch's ostium, "
             "and SideBranchPoint in the side branch.";
  return Failure(message.str());
}

} // namespace vi
