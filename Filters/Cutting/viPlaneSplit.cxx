#include "viPlaneSplit.h"

#include "viDisjointSets.h"
#include "viExactPlane.h"
#include "viSectionArea.h"
#include "viSectionCutter.h"
#include "viSectionTrace.h"
#include "viSurfacePatch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace vi
{
namespace
{

constexpr double Infinity = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------
// p_Pi: the vertex nearest to the point of the surface closest to Origin, or
// a new vertex there when every vertex of its triangle is far from it.
Point3 ClosestPointOnTriangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c, Point3& weights)
{
  // Ericson's region tests, in barycentric form.
  const Point3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    weights = { 1, 0, 0 };
    return a;
  }
  const Point3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    weights = { 0, 1, 0 };
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double v = d1 / (d1 - d3);
    weights = { 1 - v, v, 0 };
    return a + v * ab;
  }
  const Point3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    weights = { 0, 0, 1 };
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double w = d2 / (d2 - d6);
    weights = { 1 - w, 0, w };
    return a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    weights = { 0, 1 - w, w };
    return b + w * (c - b);
  }
  const double denominator = va + vb + vc;
  if (!(std::abs(denominator) > 0.0))
  {
    weights = { 1, 0, 0 };
    return a;
  }
  const double v = vb / denominator, w = vc / denominator;
  weights = { 1 - v - w, v, w };
  return a + v * ab + w * ac;
}

// A vertex within this fraction of its triangle's mean edge from the closest
// point is p_Pi as it is; farther, a vertex is inserted.
constexpr double NearVertexFraction = 0.3;
// Barycentric weight under which the closest point counts as on an edge.
constexpr double OnEdgeWeight = 0.1;

struct SurfacePoint
{
  int Triangle = -1; // in the patch; -1: none found
  Point3 Weights;    // barycentric, in the triangle's vertex order
  Point3 Position;
};

// The closest point is looked for around the vertex nearest to Origin, in
// the triangles of its two rings: on a surface whose triangles are small
// against the vessel, it lies there.
SurfacePoint ClosestPointNear(const SurfacePatch& patch, vtkIdType nearestVertex, const Point3& origin)
{
  std::vector<int> candidates;
  for (int t : patch.Star(nearestVertex))
  {
    for (vtkIdType v : patch.Triangles()[t])
    {
      candidates.insert(candidates.end(), patch.Star(v).begin(), patch.Star(v).end());
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());

  const std::vector<Point3>& points = patch.Points();
  SurfacePoint closest;
  double best = Infinity;
  for (int t : candidates)
  {
    const Triangle& tri = patch.Triangles()[t];
    Point3 weights;
    const Point3 q = ClosestPointOnTriangle(origin, points[tri[0]], points[tri[1]], points[tri[2]], weights);
    const double distance = (q - origin).squaredNorm();
    if (distance < best)
    {
      best = distance;
      closest.Triangle = t;
      closest.Weights = weights;
      closest.Position = q;
    }
  }
  return closest;
}

// A new vertex on the edge of triangle `tri` opposite its vertex `opposite`,
// splitting every triangle on that edge in two. Returns its id; `closest`
// becomes its position.
vtkIdType InsertOnEdge(SurfacePatch& patch, const Triangle& tri, const Point3& weights, int opposite,
  std::vector<InsertedPoint>& inserted, Point3& closest)
{
  const vtkIdType e0 = tri[(opposite + 1) % 3], e1 = tri[(opposite + 2) % 3];
  const double w0 = weights[(opposite + 1) % 3], w1 = weights[(opposite + 2) % 3];
  const Point3 onEdge = (w0 * patch.Points()[e0] + w1 * patch.Points()[e1]) / (w0 + w1);
  const vtkIdType point = patch.AddVertex(onEdge);
  closest = onEdge;
  InsertedPoint origins;
  origins.From = { e0, e1 };
  origins.Weights = { w0 / (w0 + w1), w1 / (w0 + w1) };
  inserted.push_back(origins);
  std::vector<int> sharing;
  for (int s : patch.Star(e0))
  {
    const Triangle& other = patch.Triangles()[s];
    if (other[0] == e1 || other[1] == e1 || other[2] == e1)
    {
      sharing.push_back(s);
    }
  }
  for (int s : sharing)
  {
    const Triangle whole = patch.Triangles()[s];
    Triangle first = whole, second = whole;
    for (int k = 0; k < 3; ++k)
    {
      // The directed edge between e0 and e1: its head becomes the new point
      // in one half, its tail in the other, keeping orientation.
      const vtkIdType from = whole[k], to = whole[(k + 1) % 3];
      if ((from == e0 && to == e1) || (from == e1 && to == e0))
      {
        first[(k + 1) % 3] = point;
        second[k] = point;
      }
    }
    patch.ReplaceTriangle(s, first);
    patch.AddTriangle(second, patch.Sources()[s]);
  }
  return point;
}

// A new vertex inside a triangle, splitting it in three.
vtkIdType InsertInTriangle(SurfacePatch& patch, const SurfacePoint& at, std::vector<InsertedPoint>& inserted)
{
  const Triangle tri = patch.Triangles()[at.Triangle];
  const vtkIdType point = patch.AddVertex(at.Position);
  InsertedPoint origins;
  origins.From = { tri[0], tri[1], tri[2] };
  origins.Weights = { at.Weights[0], at.Weights[1], at.Weights[2] };
  inserted.push_back(origins);
  const vtkIdType source = patch.Sources()[at.Triangle];
  patch.ReplaceTriangle(at.Triangle, { tri[0], tri[1], point });
  patch.AddTriangle({ tri[1], tri[2], point }, source);
  patch.AddTriangle({ tri[2], tri[0], point }, source);
  return point;
}

// p_Pi as a patch vertex, and in `closest` the surface point closest to
// Origin; -1 when the patch must grow first.
vtkIdType PlacePlanePoint(SurfacePatch& patch, vtkIdType nearestVertex, const Point3& origin,
  std::vector<InsertedPoint>& inserted, Point3& closest)
{
  const SurfacePoint at = ClosestPointNear(patch, nearestVertex, origin);
  if (at.Triangle < 0)
  {
    return -1;
  }
  closest = at.Position;
  const Triangle tri = patch.Triangles()[at.Triangle];
  const std::vector<Point3>& points = patch.Points();
  const Point3 a = points[tri[0]], b = points[tri[1]], c = points[tri[2]];
  const double meanEdge = ((b - a).norm() + (c - b).norm() + (a - c).norm()) / 3.0;
  int nearest = 0;
  for (int k = 1; k < 3; ++k)
  {
    if ((points[tri[k]] - closest).squaredNorm() < (points[tri[nearest]] - closest).squaredNorm())
    {
      nearest = k;
    }
  }
  if ((points[tri[nearest]] - closest).norm() <= NearVertexFraction * meanEdge)
  {
    return tri[nearest];
  }
  for (vtkIdType v : tri)
  {
    if (!patch.HasCompleteStar(v))
    {
      return -1; // the caller grows the patch
    }
  }
  int smallest = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (at.Weights[k] < at.Weights[smallest])
    {
      smallest = k;
    }
  }
  if (at.Weights[smallest] < OnEdgeWeight)
  {
    return InsertOnEdge(patch, tri, at.Weights, smallest, inserted, closest);
  }
  return InsertInTriangle(patch, at, inserted);
}

// ---------------------------------------------------------------------------
// The optimizer's patch reaches this many times the farthest point of the
// starting section from p_Pi: room for a tube's section to tilt from 20 to 43
// degrees, or from 40 to 54. Trial planes whose section leaves the patch
// count as infinitely large, so the search stays inside.
constexpr double TiltRoom = 1.3;

// Retries of a cut whose section pinches at a vertex, each tilting the
// plane by this many radians more.
constexpr int CutAttempts = 4;
constexpr double PinchTilt = 1e-7;

PlaneSplitResult Failure(const std::string& error)
{
  PlaneSplitResult result;
  result.Error = error;
  return result;
}

std::string TraceError(TraceStatus status)
{
  switch (status)
  {
    case TraceStatus::Tangent:
      return "The plane only touches the surface at the point nearest to Origin; tilt Normal so that it cuts "
             "across the vessel.";
    case TraceStatus::Opening:
      return "The plane section through the point nearest to Origin runs into an opening of the surface; move "
             "Origin away from the opening or tilt Normal.";
    case TraceStatus::NonManifold:
      return "The plane section crosses a non-manifold edge; repair the surface (for example with "
             "vtkCleanPolyData and a manifold check) before splitting it.";
    default:
      return "The plane section could not be traced; check the surface with vtkSurfaceIntegrity.";
  }
}

// Empty if the split can start, otherwise what to change.
std::string CheckInput(const TriangleSurface& surface, const PlaneSplitParameters& parameters)
{
  if (surface.Points.empty() || surface.Triangles.empty())
  {
    return "The surface is empty; connect a triangle surface.";
  }
  if (surface.Points.size() >= std::numeric_limits<std::uint32_t>::max() / 2)
  {
    return "The surface has more than two billion points; split it into smaller pieces first.";
  }
  if (!parameters.Origin.allFinite() || !parameters.Normal.allFinite() || !(parameters.Normal.norm() > 0.0))
  {
    return "Normal is zero or not finite; give the plane a direction, for example along the vessel.";
  }
  return {};
}

// One pass over the points a triangle uses (points no triangle uses, left
// by an earlier edit of the same index space, take no part): whether the
// plane through Origin meets the surface, the vertex nearest to Origin that
// seeds the search, and the surface's size.
struct SurfaceScan
{
  bool PlaneMeetsSurface = false;
  vtkIdType Nearest = 0;
  double NearestDistance2 = Infinity;
  double Diagonal = 0.0; // of the bounding box
};

SurfaceScan ScanSurface(const TriangleSurface& surface, const Point3& origin, const Point3& normal)
{
  std::vector<char> used(surface.Points.size(), 0);
  for (const Triangle& tri : surface.Triangles)
  {
    used[tri[0]] = used[tri[1]] = used[tri[2]] = 1;
  }
  SurfaceScan scan;
  double lowest = Infinity, highest = -Infinity;
  Point3 boxMin = Point3::Constant(Infinity), boxMax = Point3::Constant(-Infinity);
  for (std::size_t v = 0; v < surface.Points.size(); ++v)
  {
    if (!used[v])
    {
      continue;
    }
    const Point3& p = surface.Points[v];
    const double side = normal.dot(p - origin);
    lowest = std::min(lowest, side);
    highest = std::max(highest, side);
    const double distance2 = (p - origin).squaredNorm();
    if (distance2 < scan.NearestDistance2)
    {
      scan.NearestDistance2 = distance2;
      scan.Nearest = static_cast<vtkIdType>(v);
    }
    boxMin = boxMin.cwiseMin(p);
    boxMax = boxMax.cwiseMax(p);
  }
  scan.PlaneMeetsSurface = !(lowest > 0.0 || highest < 0.0);
  scan.Diagonal = (boxMax - boxMin).norm();
  return scan;
}

// Everything one try in a patch of a given radius works on. The result owns
// the point array the patch edits.
struct PatchTry
{
  PatchTry(const TriangleSurface& surface, vtkIdType center, double radius, bool wholeSurface)
    : Result(WithPointsOf(surface))
    , Patch(this->Result.Points, surface.Triangles, surface.Points[center], wholeSurface ? Infinity : radius)
    , WholeSurface(wholeSurface)
  {
  }
  static PlaneSplitResult WithPointsOf(const TriangleSurface& surface)
  {
    PlaneSplitResult result;
    result.Points = surface.Points;
    return result;
  }

  PlaneSplitResult Result;
  SurfacePatch Patch;
  bool WholeSurface;
  vtkIdType PlanePoint = -1;
  Point3 Origin = Point3::Zero(); // p_Pi's position
  Point3 Closest = Point3::Zero(); // the surface point closest to Origin
  Section Trace;
  double Extent = 0.0; // of the starting section, from p_Pi
  Point3 Normal = Point3::UnitZ();
  CutCounters Counters;
  std::vector<char> InFront; // per point, by the cut plane's exact test
};

// SplitByPlane's steps, each on one PatchTry. A step that needs a larger
// patch sets the next radius and says Retry; one that fails replaces the
// result by the failure and says Stop.
class PlaneSplitter
{
public:
  PlaneSplitter(const TriangleSurface& surface, const PlaneSplitParameters& parameters, const SurfaceScan& scan,
    const ProgressCallback& progress)
    : Surface(surface)
    , Parameters(parameters)
    , ProgressReport(progress)
    , StartNormal(parameters.Normal.normalized())
    , Scan(scan)
    , Radius(std::max({ 3.5 * std::sqrt(scan.NearestDistance2), 3.0 * parameters.RadiusHint,
        15.0 * SampledMeanEdgeLength(surface.Points, surface.Triangles) }))
  {
  }

  // Grows the patch (from a few vessel radii) until the split fits in it.
  PlaneSplitResult Run()
  {
    for (;;)
    {
      PatchTry attempt(this->Surface, this->Scan.Nearest, this->Radius, this->Radius >= 2.0 * this->Scan.Diagonal);
      Next next = this->LocatePlanePoint(attempt);
      if (next == Next::Proceed)
      {
        next = this->MeasureStartingSection(attempt);
      }
      if (next == Next::Proceed)
      {
        next = this->ChooseNormal(attempt);
      }
      if (next == Next::Proceed)
      {
        next = this->CutAlongSection(attempt);
      }
      if (next == Next::Proceed)
      {
        this->AssembleEditedSurface(attempt);
        next = this->AssignSides(attempt);
      }
      if (next != Next::Retry)
      {
        return std::move(attempt.Result);
      }
    }
  }

private:
  enum class Next
  {
    Proceed,
    Retry,
    Stop
  };

  void Progress(double value) const { ReportProgress(this->ProgressReport, value); }
  Next Grow()
  {
    this->Radius *= 2.0;
    return Next::Retry;
  }
  static Next Fail(PatchTry& attempt, const std::string& error)
  {
    attempt.Result = Failure(error);
    return Next::Stop;
  }

  Next LocatePlanePoint(PatchTry& attempt);
  Next MeasureStartingSection(PatchTry& attempt);
  Next ChooseNormal(PatchTry& attempt);
  Next CutAlongSection(PatchTry& attempt);
  void AssembleEditedSurface(PatchTry& attempt) const;
  Next AssignSides(PatchTry& attempt) const;

  const TriangleSurface& Surface;
  const PlaneSplitParameters& Parameters;
  const ProgressCallback& ProgressReport;
  const Point3 StartNormal;
  const SurfaceScan Scan;
  double Radius; // of the patch
};

PlaneSplitter::Next PlaneSplitter::LocatePlanePoint(PatchTry& attempt)
{
  attempt.PlanePoint = PlacePlanePoint(
    attempt.Patch, this->Scan.Nearest, this->Parameters.Origin, attempt.Result.Inserted, attempt.Closest);
  if (attempt.PlanePoint < 0)
  {
    return this->Grow();
  }
  attempt.Origin = attempt.Patch.Points()[attempt.PlanePoint];
  return Next::Proceed;
}

// The section with the starting normal: its size tells whether the patch is
// large enough for the optimizer and whether Origin is near the vessel.
PlaneSplitter::Next PlaneSplitter::MeasureStartingSection(PatchTry& attempt)
{
  const SurfacePatch& patch = attempt.Patch;
  const TraceStatus traced = TracePlaneSection(patch, attempt.PlanePoint, this->StartNormal, attempt.Trace);
  if (traced == TraceStatus::LeftPatch && !attempt.WholeSurface)
  {
    return this->Grow();
  }
  if (traced != TraceStatus::Closed)
  {
    return Fail(attempt, TraceError(traced));
  }
  std::vector<Point3> cuts;
  Point3 centroid = Point3::Zero();
  double extent = 0.0;
  for (const CutEdge& edge : attempt.Trace.Edges)
  {
    cuts.push_back(
      CutPoint(patch.Points(), edge, CutParameter(patch.Points(), edge, attempt.Origin, this->StartNormal)));
    centroid += cuts.back();
    extent = std::max(extent, (cuts.back() - attempt.Origin).norm());
  }
  centroid /= static_cast<double>(cuts.size());
  attempt.Extent = extent;
  if (this->Parameters.OptimizeNormal && TiltRoom * extent > this->Radius && !attempt.WholeSurface)
  {
    this->Radius = TiltRoom * extent;
    return Next::Retry;
  }
  double sectionRadius = 0.0;
  for (const Point3& x : cuts)
  {
    sectionRadius += (x - centroid).norm();
  }
  sectionRadius /= static_cast<double>(cuts.size());
  const double offSurface = (this->Parameters.Origin - attempt.Closest).norm();
  if (offSurface > 2.0 * sectionRadius)
  {
    std::ostringstream message;
    message << "Origin is " << offSurface << " from the surface, more than twice the radius of the vessel section "
            << "there (" << sectionRadius << "); place it on or inside the vessel.";
    return Fail(attempt, message.str());
  }
  this->Progress(0.2);
  return Next::Proceed;
}

// The starting normal, or the optimizer's if it found a smaller section.
PlaneSplitter::Next PlaneSplitter::ChooseNormal(PatchTry& attempt)
{
  PlaneSplitResult& result = attempt.Result;
  attempt.Normal = this->StartNormal;
  result.InitialArea =
    SectionAreaFunction(attempt.Patch, attempt.PlanePoint, this->StartNormal).Evaluate(this->StartNormal, nullptr);
  if (!std::isfinite(result.InitialArea))
  {
    return Fail(attempt, "The plane at Origin runs along the wall instead of across the vessel (its section is a "
                         "sliver); turn Normal along the vessel, or connect a centerline.");
  }
  result.Area = result.InitialArea;
  if (this->Parameters.OptimizeNormal)
  {
    const SectionNormal optimum =
      OptimizeSectionNormal(attempt.Patch, attempt.PlanePoint, this->StartNormal, this->Parameters.MaximumTilt);
    if (optimum.Area <= result.InitialArea)
    {
      attempt.Normal = optimum.Normal;
      result.Area = optimum.Area;
    }
    result.OptimizerIterations = optimum.Iterations;
  }
  this->Progress(0.5);
  return Next::Proceed;
}

// The cut itself, with exact side tests. A plane through a vertex where the
// wall is saddle-shaped pinches the section there (it touches itself), and
// no choice of moves separates it; a tilt far below any tolerance takes the
// plane off that vertex.
PlaneSplitter::Next PlaneSplitter::CutAlongSection(PatchTry& attempt)
{
  SurfacePatch& patch = attempt.Patch;
  PlaneSplitResult& result = attempt.Result;
  Point3& normal = attempt.Normal;
  attempt.InFront.assign(patch.Points().size(), 0);
  bool needsLargerPatch = false;
  const Point3 tiltAxes[2] = { normal.unitOrthogonal(), normal.cross(normal.unitOrthogonal()) };
  for (int cut = 0; cut < CutAttempts && result.Contour.empty() && !needsLargerPatch; ++cut)
  {
    if (cut > 0)
    {
      normal = (normal + PinchTilt * cut * tiltAxes[cut % 2]).normalized();
    }
    const ExactPlane plane(attempt.Origin, normal, std::max(attempt.Extent, 1e-300));
    attempt.InFront.resize(patch.Points().size());
    for (vtkIdType v : patch.PatchVertices())
    {
      attempt.InFront[v] = plane.InFront(patch.Points()[v]);
    }
    const TraceStatus exact = TraceSection(
      patch, attempt.PlanePoint, [&](vtkIdType v) { return attempt.InFront[v] != 0; }, attempt.Trace);
    if (exact == TraceStatus::LeftPatch)
    {
      needsLargerPatch = true;
      break;
    }
    if (exact != TraceStatus::Closed)
    {
      return Fail(attempt, TraceError(exact));
    }
    attempt.Counters = CutCounters{};
    SectionCutter cutter(patch, plane, attempt.PlanePoint, attempt.InFront, result.Inserted);
    result.Contour = cutter.Cut(attempt.Trace, attempt.Counters);
    needsLargerPatch = result.Contour.empty() && cutter.NeedsLargerPatch();
  }
  if (needsLargerPatch && !attempt.WholeSurface)
  {
    return this->Grow();
  }
  if (result.Contour.empty())
  {
    return Fail(attempt, "The plane only touches the surface near Origin, or cuts it where no clean contour "
                         "exists; tilt Normal or move Origin.");
  }
  this->Progress(0.7);
  return Next::Proceed;
}

// The edited surface: untouched input triangles, then the patch's.
void PlaneSplitter::AssembleEditedSurface(PatchTry& attempt) const
{
  const std::vector<Triangle>& input = this->Surface.Triangles;
  const SurfacePatch& patch = attempt.Patch;
  PlaneSplitResult& result = attempt.Result;
  std::vector<char> inPatch(input.size(), 0);
  for (vtkIdType source : patch.Sources())
  {
    inPatch[source] = 1;
  }
  result.Triangles.reserve(input.size() + result.Inserted.size() * 2 + 8);
  for (std::size_t t = 0; t < input.size(); ++t)
  {
    if (!inPatch[t])
    {
      result.Triangles.push_back(input[t]);
      result.SourceTriangle.push_back(static_cast<vtkIdType>(t));
    }
  }
  result.Triangles.insert(result.Triangles.end(), patch.Triangles().begin(), patch.Triangles().end());
  result.SourceTriangle.insert(result.SourceTriangle.end(), patch.Sources().begin(), patch.Sources().end());
}

// Two vertices off the contour that share an edge are on the same side:
// the pieces of the vertex graph that the contour cuts.
DisjointSets PiecesOffContour(const std::vector<Triangle>& triangles, const std::vector<char>& onContour)
{
  DisjointSets pieces(onContour.size());
  for (const Triangle& tri : triangles)
  {
    // Two edges join a triangle's vertices; the third adds nothing, unless
    // the vertex they share is on the contour.
    const bool on[3] = { onContour[tri[0]] != 0, onContour[tri[1]] != 0, onContour[tri[2]] != 0 };
    if (!on[0] && !on[1] && !on[2])
    {
      pieces.Join(tri[0], tri[1]);
      pieces.Join(tri[1], tri[2]);
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (!on[k] && !on[(k + 1) % 3])
      {
        pieces.Join(tri[k], tri[(k + 1) % 3]);
      }
    }
  }
  return pieces;
}

// Each piece the contour reaches takes the side of the third vertices of the
// two triangles on each contour edge, which the cut checked to lie on
// opposite sides (indexed by the piece's root; -1: not reached). False when
// a piece is reached from both sides.
bool SeedSides(const SurfacePatch& patch, const std::vector<vtkIdType>& contour, const std::vector<char>& onContour,
  const std::vector<char>& inFront, DisjointSets& pieces, std::vector<signed char>& sideOfPiece)
{
  bool handle = false;
  for (std::size_t k = 0; k < contour.size(); ++k)
  {
    const vtkIdType a = contour[k], b = contour[(k + 1) % contour.size()];
    for (int t : patch.Star(a))
    {
      const Triangle& tri = patch.Triangles()[t];
      if (tri[0] != b && tri[1] != b && tri[2] != b)
      {
        continue;
      }
      for (vtkIdType v : tri)
      {
        if (onContour[v])
        {
          continue;
        }
        const vtkIdType piece = pieces.Find(v);
        const signed char side = inFront[v] ? 1 : 0;
        if (sideOfPiece[piece] >= 0 && sideOfPiece[piece] != side)
        {
          handle = true;
        }
        sideOfPiece[piece] = side;
      }
    }
  }
  return !handle;
}

// Sides: the contour cuts the vertex graph; each piece takes the side of the
// triangles along the contour that reach it. Then the result's last fields.
PlaneSplitter::Next PlaneSplitter::AssignSides(PatchTry& attempt) const
{
  PlaneSplitResult& result = attempt.Result;
  const std::size_t pointCount = result.Points.size();
  std::vector<char> onContour(pointCount, 0);
  for (vtkIdType v : result.Contour)
  {
    onContour[v] = 1;
  }
  DisjointSets pieces = PiecesOffContour(result.Triangles, onContour);
  std::vector<signed char> sideOfPiece(pointCount, -1);
  if (!SeedSides(attempt.Patch, result.Contour, onContour, attempt.InFront, pieces, sideOfPiece))
  {
    return Fail(attempt, "The contour through the point nearest to Origin does not separate the surface (it runs "
                         "around a handle or a loop of vessels); move Origin or tilt Normal so that the cut crosses "
                         "a single vessel.");
  }
  result.Side.resize(result.Triangles.size());
  for (std::size_t t = 0; t < result.Triangles.size(); ++t)
  {
    const Triangle& tri = result.Triangles[t];
    const vtkIdType free = !onContour[tri[0]] ? tri[0] : (!onContour[tri[1]] ? tri[1] : tri[2]);
    const signed char side = sideOfPiece[pieces.Find(free)];
    // A piece the contour does not reach (another part of the input) goes
    // by the side of the plane it starts on.
    result.Side[t] = side >= 0
      ? static_cast<unsigned char>(side)
      : static_cast<unsigned char>(attempt.Normal.dot(result.Points[free] - attempt.Origin) >= 0.0);
  }
  result.PlanePoint = attempt.Origin;
  result.Normal = attempt.Normal;
  result.MovedVertices = attempt.Counters.Moved;
  result.SplitEdges = attempt.Counters.Split;
  result.SplitEdgesForFolds = attempt.Counters.SplitForFolds;
  result.FlippedEdges = attempt.Counters.Flipped;
  this->Progress(0.9);
  return Next::Proceed;
}

} // namespace

PlaneSplitResult SplitByPlane(
  const TriangleSurface& surface, const PlaneSplitParameters& parameters, const ProgressCallback& progress)
{
  const std::string error = CheckInput(surface, parameters);
  if (!error.empty())
  {
    return Failure(error);
  }
  const SurfaceScan scan = ScanSurface(surface, parameters.Origin, parameters.Normal.normalized());
  if (!scan.PlaneMeetsSurface)
  {
    return Failure("The plane through Origin misses the surface; move Origin onto the vessel or turn Normal.");
  }
  ReportProgress(progress, 0.1);
  return PlaneSplitter(surface, parameters, scan, progress).Run();
}

} // namespace vi
