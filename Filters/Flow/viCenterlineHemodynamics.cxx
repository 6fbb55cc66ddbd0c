#include "viCenterlineHemodynamics.h"

#include "viDefaultLocations.h"
#include "viOpenings.h"
#include "viSectionTrace.h"
#include "viSurfacePatch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace vi
{
namespace
{

constexpr double Infinity = std::numeric_limits<double>::infinity();

// The loss at a narrowing has two parts. The viscous one is Poiseuille's
// along the measured profile, 8 pi mu Q / A^2 per unit length: Young and
// Tsai's (J. Biomech. 1973) viscous term is the same loss for a throat of
// one area over an effective length fitted to their model lesions, and on
// a lesion that narrows gradually any one length counts the throat's
// loss several times over (three times on the CoronaryStenosis phantom).
// The other is the loss of the jet widening again past the throat,
//   Kt rho / 2 (A0 / As - 1)^2 U0 |U0|
// (A0 and U0 the healthy area and velocity, As the throat's area), with
// Borda and Carnot's Kt = 1 of a sudden expansion rather than Young and
// Tsai's 1.52, which made up for their viscous term's shortfall: against
// simpleFoam on the CoronaryStenosis phantom (see README) Kt = 1 is
// within 10 % from 0.25 to 1 ml/s, Kt = 1.52 some 30 % high.
constexpr double ExpansionCoefficient = 1.0;

// A narrowing is a local minimum of the area at most this fraction of the
// healthy vessel's on both sides (a quarter less area, about 13 % less
// diameter: milder ones lose next to nothing by expansion, and the
// Poiseuille loss already counts them).
constexpr double NarrowingAreaRatio = 0.75;
// Where the healthy vessel is looked for on each side of a throat, in
// diameters of the path's typical (median) section.
constexpr double ReferenceWindowDiameters = 3.0;
// A lesion ends on each side where the area is back to this fraction of
// the healthy area, or where it stops growing, to within the noise of a
// segmentation's sections.
constexpr double ShoulderAreaRatio = 0.95;
constexpr double GrowthTolerance = 0.005;

// Whole-surface scans: a vessel has some 10^4..10^5 vertices and a path a
// few hundred sections.
vtkIdType NearestVertex(const std::vector<Point3>& points, const std::vector<char>& onWall, const Point3& p)
{
  vtkIdType nearest = -1;
  double best = Infinity;
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    const double d = (points[v] - p).squaredNorm();
    if (onWall[v] && d < best)
    {
      best = d;
      nearest = static_cast<vtkIdType>(v);
    }
  }
  return nearest;
}

// The wall vertex near `p` (within a ball a little larger than the
// nearest wall distance, so on the loop around p) closest to the plane
// through p with normal n.
vtkIdType PlaneVertex(const std::vector<Point3>& points, const std::vector<char>& onWall, const Point3& p,
  const Point3& n, double edge)
{
  const vtkIdType nearest = NearestVertex(points, onWall, p);
  if (nearest < 0)
  {
    return -1;
  }
  const double ball = 1.5 * (points[nearest] - p).norm() + 2.0 * edge;
  vtkIdType chosen = nearest;
  double offset = std::abs(n.dot(points[nearest] - p));
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    if (!onWall[v] || (points[v] - p).squaredNorm() > ball * ball)
    {
      continue;
    }
    const double d = std::abs(n.dot(points[v] - p));
    if (d < offset)
    {
      offset = d;
      chosen = static_cast<vtkIdType>(v);
    }
  }
  return chosen;
}

// The area of the section loop through `planePoint`, if it goes around p.
double LoopAreaAround(const SurfacePatch& patch, vtkIdType planePoint, const Point3& n, const Point3& p)
{
  Section section;
  if (TracePlaneSection(patch, planePoint, n, section) != TraceStatus::Closed || section.Edges.size() < 3)
  {
    return Infinity;
  }
  const std::vector<Point3>& points = patch.Points();
  const Point3& origin = points[planePoint];
  std::vector<Point3> loop;
  loop.reserve(section.Edges.size());
  for (const CutEdge& edge : section.Edges)
  {
    loop.push_back(CutPoint(points, edge, CutParameter(points, edge, origin, n)));
  }
  Point3 vectorArea = Point3::Zero();
  Point3 centroid = Point3::Zero();
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    vectorArea += (loop[i] - origin).cross(loop[(i + 1) % loop.size()] - origin);
    centroid += loop[i];
  }
  const double area = 0.5 * std::abs(vectorArea.dot(n));
  centroid /= static_cast<double>(loop.size());
  // A loop beside p (the other branch at a bifurcation, a loop of both)
  // is not p's lumen.
  const Point3 offset = (centroid - p) - n * n.dot(centroid - p);
  return offset.norm() <= 0.5 * std::sqrt(area / Pi) ? area : Infinity;
}

// Gaps (+infinity) filled linearly from the nearest measured neighbours
// along the path, constant beyond the last one. False when none is measured.
bool FillGaps(const std::vector<double>& abscissa, std::vector<double>& values)
{
  std::vector<std::size_t> known;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    if (std::isfinite(values[i]))
    {
      known.push_back(i);
    }
  }
  if (known.empty())
  {
    return false;
  }
  std::size_t next = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    while (next < known.size() && known[next] < i)
    {
      ++next;
    }
    if (std::isfinite(values[i]))
    {
      continue;
    }
    if (next == 0)
    {
      values[i] = values[known.front()];
    }
    else if (next == known.size())
    {
      values[i] = values[known.back()];
    }
    else
    {
      const std::size_t a = known[next - 1], b = known[next];
      const double t = (abscissa[i] - abscissa[a]) / (abscissa[b] - abscissa[a]);
      values[i] = values[a] + t * (values[b] - values[a]);
    }
  }
  return true;
}

double Median(std::vector<double> values)
{
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

double MaximumBetween(const std::vector<double>& abscissa, const std::vector<double>& area, double from, double to)
{
  double largest = 0.0;
  for (std::size_t i = 0; i < area.size(); ++i)
  {
    if (abscissa[i] >= from && abscissa[i] <= to)
    {
      largest = std::max(largest, area[i]);
    }
  }
  return largest;
}

// The narrowings along one path, deepest first, none inside another:
// local minima of the area well below the healthy area on both sides.
// Abscissas and areas in surface units.
std::vector<Narrowing> FindNarrowings(const std::vector<double>& abscissa, const std::vector<double>& area)
{
  std::vector<Narrowing> found;
  const std::size_t n = area.size();
  if (n < 3)
  {
    return found;
  }
  const double window = ReferenceWindowDiameters * 2.0 * std::sqrt(Median(area) / Pi);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return area[a] < area[b]; });
  for (std::size_t i : order)
  {
    const double s = abscissa[i];
    const bool inside = std::any_of(
      found.begin(), found.end(), [&](const Narrowing& other) { return s >= other.Start && s <= other.End; });
    if (inside || i == 0 || i + 1 == n)
    {
      continue;
    }
    const double proximal = MaximumBetween(abscissa, area, s - window, s);
    const double distal = MaximumBetween(abscissa, area, s, s + window);
    const double reference = std::min(proximal, distal);
    if (!(area[i] < NarrowingAreaRatio * reference))
    {
      continue;
    }
    std::size_t a = i, b = i;
    // Each shoulder where the area is back near the healthy one, or stops
    // growing (a tapering vessel does not come back to the area it had
    // before the lesion).
    auto widens = [&](std::size_t from, std::size_t to) {
      return area[from] < ShoulderAreaRatio * reference && area[to] > (1.0 - GrowthTolerance) * area[from];
    };
    while (a > 0 && abscissa[a - 1] >= s - window && widens(a, a - 1))
    {
      --a;
    }
    while (b + 1 < n && abscissa[b + 1] <= s + window && widens(b, b + 1))
    {
      ++b;
    }
    Narrowing narrowing;
    narrowing.Start = abscissa[a];
    narrowing.Throat = s;
    narrowing.End = abscissa[b];
    narrowing.ThroatArea = area[i];
    narrowing.ReferenceArea = reference;
    found.push_back(narrowing);
  }
  return found;
}

// Each path's share of the inflow: the caller's weights, or the cube of
// its outlet's radius (the opening nearest its end, else its last section).
std::vector<double> OutletShares(const std::vector<PathHemodynamics>& paths, const OpeningsResult& openings,
  const HemodynamicsParameters& parameters, std::string& error)
{
  std::vector<double> weights;
  if (!parameters.OutletFlowFractions.empty())
  {
    if (parameters.OutletFlowFractions.size() != paths.size())
    {
      std::ostringstream message;
      message << "OutletFlowFractions has " << parameters.OutletFlowFractions.size() << " values for "
              << paths.size() << " centerline paths (outlets); give one per path, or none for Murray's law.";
      error = message.str();
      return {};
    }
    weights = parameters.OutletFlowFractions;
  }
  else
  {
    for (const PathHemodynamics& path : paths)
    {
      double radius = std::sqrt(path.Area.back() / Pi);
      double nearest = Infinity;
      for (const Opening& opening : openings.Openings)
      {
        const double d = (opening.Rim.Centroid - path.Path.Points.back()).norm();
        const double rimRadius = std::sqrt(opening.Rim.Area / Pi);
        if (d < nearest && d < 2.0 * rimRadius)
        {
          nearest = d;
          radius = rimRadius;
        }
      }
      weights.push_back(radius * radius * radius);
    }
  }
  double sum = 0.0;
  for (double w : weights)
  {
    if (!(w >= 0.0) || !std::isfinite(w))
    {
      error = "OutletFlowFractions has a negative or non-finite value; give each outlet a share of 0 or more.";
      return {};
    }
    sum += w;
  }
  if (!(sum > 0.0))
  {
    error = "OutletFlowFractions are all 0; give at least one outlet a share above 0.";
    return {};
  }
  for (double& w : weights)
  {
    w /= sum;
  }
  return weights;
}

std::string CheckParameters(const HemodynamicsParameters& parameters)
{
  auto positive = [](double value) { return std::isfinite(value) && value > 0.0; };
  if (!positive(parameters.InflowRate))
  {
    return "InflowRate is not above 0; set it to the flow into the inlet in m^3/s (1e-6 is 1 ml/s).";
  }
  if (!positive(parameters.AorticPressure))
  {
    return "AorticPressure is not above 0; set it to the inlet's pressure in Pa (13332 is 100 mmHg).";
  }
  if (!positive(parameters.Viscosity))
  {
    return "Viscosity is not above 0; set it in Pa s (blood: 0.0035).";
  }
  if (!positive(parameters.Density))
  {
    return "Density is not above 0; set it in kg/m^3 (blood: 1060).";
  }
  if (!positive(parameters.UnitScale))
  {
    return "UnitScale is not above 0; set it to the length of one millimetre in the surface's unit (1 for mm, "
           "0.001 for m).";
  }
  return {};
}

} // namespace

std::vector<double> LumenAreas(const TriangleSurface& wall, const std::vector<Point3>& path)
{
  std::vector<double> areas(path.size(), Infinity);
  if (wall.Triangles.empty() || path.size() < 2)
  {
    return areas;
  }
  std::vector<char> onWall(wall.Points.size(), 0);
  for (const Triangle& t : wall.Triangles)
  {
    onWall[t[0]] = onWall[t[1]] = onWall[t[2]] = 1;
  }
  std::vector<Point3> points = wall.Points; // the patch may edit its points; it does not here
  const SurfacePatch patch(points, wall.Triangles, Point3::Zero(), Infinity);
  const double edge = MeanEdgeLength(wall);
  const std::vector<Point3> tangents = Tangents(path);
  for (std::size_t i = 0; i < path.size(); ++i)
  {
    const vtkIdType v = PlaneVertex(points, onWall, path[i], tangents[i], edge);
    if (v >= 0)
    {
      areas[i] = LoopAreaAround(patch, v, tangents[i], path[i]);
    }
  }
  return areas;
}

HemodynamicsResult ComputeCenterlineHemodynamics(const TriangleSurface& surface,
  const std::vector<int>* modelFaceIds, const std::vector<CenterlinePath>& paths,
  const HemodynamicsParameters& parameters, const ProgressCallback& progress)
{
  HemodynamicsResult result;
  result.Error = CheckParameters(parameters);
  if (!result.Error.empty())
  {
    return result;
  }
  if (!HasDirectedPath(paths))
  {
    result.Error = "The centerline has no path of two or more points; connect one that runs from the inlet to "
                   "each outlet, or none to have it computed.";
    return result;
  }
  const OpeningsResult openings = FindOpenings(surface, modelFaceIds);
  // Sections are taken on the wall alone: a plane near a cap would close
  // its loop across the cap.
  TriangleSurface wall;
  wall.Points = surface.Points;
  std::vector<char> isCap(surface.Triangles.size(), 0);
  for (const Opening& opening : openings.Openings)
  {
    for (vtkIdType t : opening.CapCells)
    {
      isCap[t] = 1;
    }
  }
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    if (!isCap[t])
    {
      wall.Triangles.push_back(surface.Triangles[t]);
    }
  }
  const double metre = 1e-3 / parameters.UnitScale; // one surface unit, in m
  const double spacing = MeanEdgeLength(wall);

  for (std::size_t p = 0; p < paths.size(); ++p)
  {
    if (paths[p].Points.size() < 2)
    {
      continue; // a stray point of a centerline carries no flow
    }
    const double length = ArcLengths(paths[p].Points).back();
    PathHemodynamics path;
    path.Path = ResamplePath(paths[p], std::max(spacing, length / 2000.0));
    path.Abscissa = ArcLengths(path.Path.Points);
    path.Area = LumenAreas(wall, path.Path.Points);
    if (!FillGaps(path.Abscissa, path.Area))
    {
      std::ostringstream message;
      message << "Centerline path " << p << " crosses the lumen in no closed section; connect a centerline that "
              << "runs inside this surface, or none to have it computed.";
      result.Error = message.str();
      return result;
    }
    result.Paths.push_back(std::move(path));
    ReportProgress(progress, 0.8 * static_cast<double>(p + 1) / static_cast<double>(paths.size()));
  }

  const std::vector<double> shares = OutletShares(result.Paths, openings, parameters, result.Error);
  if (!result.Error.empty())
  {
    result.Paths.clear();
    return result;
  }
  // Where the paths part is judged by the lumen's radius, which every
  // path has here (a centerline may come without radii).
  std::vector<CenterlinePath> lumens;
  for (const PathHemodynamics& path : result.Paths)
  {
    CenterlinePath lumen{ path.Path.Points, {} };
    for (double area : path.Area)
    {
      lumen.Radii.push_back(std::sqrt(area / Pi));
    }
    lumens.push_back(std::move(lumen));
  }
  const double mu = parameters.Viscosity, rho = parameters.Density;
  for (std::size_t p = 0; p < result.Paths.size(); ++p)
  {
    PathHemodynamics& path = result.Paths[p];
    const std::size_t n = path.Path.Points.size();
    path.OutletFlowRate = shares[p] * parameters.InflowRate;
    // A point carries the flow of every path that has not parted from this
    // one there (the trunk carries all of them).
    path.Flow.assign(n, 0.0);
    for (std::size_t k = 0; k < result.Paths.size(); ++k)
    {
      const std::optional<double> parting =
        k == p ? std::nullopt : PartingAbscissa(lumens[p], lumens[k], 1.0);
      for (std::size_t i = 0; i < n; ++i)
      {
        if (k == p || !parting || path.Abscissa[i] < *parting)
        {
          path.Flow[i] += shares[k] * parameters.InflowRate;
        }
      }
    }
    // Poiseuille on each segment, 8 mu Q dL / (pi r^4) = 8 pi mu Q dL / A^2,
    // with 1 / A^2 averaged over its two ends.
    std::vector<double> loss(n - 1, 0.0);
    for (std::size_t i = 0; i + 1 < n; ++i)
    {
      const double dL = (path.Abscissa[i + 1] - path.Abscissa[i]) * metre;
      const double a0 = path.Area[i] * metre * metre, a1 = path.Area[i + 1] * metre * metre;
      const double q = 0.5 * (path.Flow[i] + path.Flow[i + 1]);
      loss[i] = 8.0 * Pi * mu * q * dL * 0.5 * (1.0 / (a0 * a0) + 1.0 / (a1 * a1));
    }
    // The expansion loss of each narrowing is taken where the jet widens
    // again, from the throat to the lesion's end; its viscous loss is the
    // Poiseuille loss already counted over the lesion.
    path.Narrowings = FindNarrowings(path.Abscissa, path.Area);
    for (Narrowing& narrowing : path.Narrowings)
    {
      std::size_t throat = 0;
      while (throat + 1 < n && path.Abscissa[throat] < narrowing.Throat)
      {
        ++throat;
      }
      const double q = path.Flow[throat];
      const double a0 = narrowing.ReferenceArea * metre * metre, as = narrowing.ThroatArea * metre * metre;
      const double u0 = q / a0;
      narrowing.ExpansionLoss = ExpansionCoefficient * 0.5 * rho * (a0 / as - 1.0) * (a0 / as - 1.0) * u0 * u0;
      double widening = 0.0;
      for (std::size_t i = 0; i + 1 < n; ++i)
      {
        const double mid = 0.5 * (path.Abscissa[i] + path.Abscissa[i + 1]);
        narrowing.ViscousLoss += mid >= narrowing.Start && mid <= narrowing.End ? loss[i] : 0.0;
        widening += mid >= narrowing.Throat && mid <= narrowing.End ? path.Abscissa[i + 1] - path.Abscissa[i] : 0.0;
      }
      for (std::size_t i = 0; i + 1 < n; ++i)
      {
        const double mid = 0.5 * (path.Abscissa[i] + path.Abscissa[i + 1]);
        if (mid >= narrowing.Throat && mid <= narrowing.End && widening > 0.0)
        {
          loss[i] += narrowing.ExpansionLoss * (path.Abscissa[i + 1] - path.Abscissa[i]) / widening;
        }
      }
      if (!(widening > 0.0)) // a throat at the lesion's last point
      {
        loss[std::min(throat, n - 2)] += narrowing.ExpansionLoss;
      }
    }
    path.Pressure.assign(n, parameters.AorticPressure);
    for (std::size_t i = 0; i + 1 < n; ++i)
    {
      path.Pressure[i + 1] = path.Pressure[i] - loss[i];
    }
    path.FFR.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      path.FFR[i] = path.Pressure[i] / parameters.AorticPressure;
    }
    path.PressureDrop = parameters.AorticPressure - path.Pressure.back();
    path.MinimumFFR = *std::min_element(path.FFR.begin(), path.FFR.end());
  }
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace vi
