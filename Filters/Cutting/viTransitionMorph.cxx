#include "viTransitionMorph.h"

#include "viConventions.h"
#include "viCenterlineGeometry.h"

#include "viPlaneSplit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace vi
{
namespace
{

// On the boundary: some edge at v belongs to one triangle only.
bool OnBoundary(vtkIdType v, const VertexStars& stars, const std::vector<Triangle>& triangles)
{
  std::vector<vtkIdType> neighbours;
  for (vtkIdType k = stars.Offsets[v]; k < stars.Offsets[v + 1]; ++k)
  {
    for (vtkIdType w : triangles[stars.Triangles[k]])
    {
      if (w != v)
      {
        neighbours.push_back(w);
      }
    }
  }
  std::sort(neighbours.begin(), neighbours.end());
  for (std::size_t k = 0; k < neighbours.size();)
  {
    std::size_t same = k;
    while (same < neighbours.size() && neighbours[same] == neighbours[k])
    {
      ++same;
    }
    if (same - k == 1)
    {
      return true;
    }
    k = same;
  }
  return false;
}

// Plane 2 may tilt this far from square to the centerline (radians).
constexpr double MaximumSecondPlaneTilt = 20.0 * Pi / 180.0;

TransitionResult Failure(const std::string& error)
{
  TransitionResult result;
  result.Error = error;
  return result;
}


// An angle in (-pi, pi].
double Wrapped(double angle)
{
  return std::remainder(angle, 2.0 * Pi);
}

// How far each angle about plane 1's axis turns so that the contour comes
// out evenly spaced on its circle: the contour's vertices by their own
// turns, angles between them by the turn interpolated between theirs, so
// that the wall next to the contour turns with it.
class EvenSpacing
{
public:
  // `angles` of the contour's vertices in its order; `sense` +1 where they
  // increase along it, -1 where they decrease.
  EvenSpacing(const std::vector<double>& angles, double sense)
  {
    const std::size_t n = angles.size();
    // Even targets s 2 pi k / n, offset by the mean of the differences so
    // that the contour as a whole does not turn.
    double sine = 0.0, cosine = 0.0;
    for (std::size_t k = 0; k < n; ++k)
    {
      const double offset = angles[k] - sense * 2.0 * Pi * static_cast<double>(k) / static_cast<double>(n);
      sine += std::sin(offset);
      cosine += std::cos(offset);
    }
    const double offset = std::atan2(sine, cosine);
    for (std::size_t k = 0; k < n; ++k)
    {
      const double target = offset + sense * 2.0 * Pi * static_cast<double>(k) / static_cast<double>(n);
      this->Turns.push_back(Wrapped(target - angles[k]));
      this->Knots.emplace_back(Wrapped(angles[k]), this->Turns.back());
    }
    std::sort(this->Knots.begin(), this->Knots.end());
  }

  // The turn of contour vertex k.
  double OfVertex(std::size_t k) const { return this->Turns[k]; }

  // The turn at an angle, linear between the nearest contour vertices on
  // either side (around the circle).
  double At(double angle) const
  {
    angle = Wrapped(angle);
    const auto above = std::lower_bound(this->Knots.begin(), this->Knots.end(), std::make_pair(angle, -1e300));
    const std::pair<double, double> next =
      above == this->Knots.end() ? std::make_pair(this->Knots.front().first + 2.0 * Pi, this->Knots.front().second)
                                 : *above;
    const std::pair<double, double> previous = above == this->Knots.begin()
      ? std::make_pair(this->Knots.back().first - 2.0 * Pi, this->Knots.back().second)
      : *(above - 1);
    const double span = next.first - previous.first;
    const double t = span > 0.0 ? (angle - previous.first) / span : 0.0;
    return (1.0 - t) * previous.second + t * next.second;
  }

private:
  std::vector<double> Turns;                     // per contour vertex, in its order
  std::vector<std::pair<double, double>> Knots; // (angle, turn), by angle
};

// `v` turned by `angle` about the unit `axis`.
Point3 Turned(const Point3& v, const Point3& axis, double angle)
{
  return std::cos(angle) * v + std::sin(angle) * axis.cross(v) + (1.0 - std::cos(angle)) * axis.dot(v) * axis;
}

} // namespace

TransitionResult MorphTransition(
  std::vector<Point3>& points, const std::vector<Triangle>& triangles, const TransitionParameters& parameters)
{
  const std::vector<vtkIdType>& contour = parameters.Contour;
  if (contour.size() < 3)
  {
    return Failure("The cut contour has fewer than three vertices; split the surface first (vtkSplitByPlane).");
  }
  if (parameters.Centerline.size() < 2)
  {
    return Failure("The centerline into the part has fewer than two points; connect a centerline.");
  }
  if (!std::isfinite(parameters.TransitionLength) || !std::isfinite(parameters.Radius))
  {
    return Failure("TransitionLength and Radius must be finite (0 for their defaults).");
  }
  TransitionResult result;
  Point3 center = Point3::Zero();
  for (vtkIdType v : contour)
  {
    center += points[v];
  }
  center /= static_cast<double>(contour.size());
  Point3 newell = Point3::Zero();
  for (std::size_t k = 0; k < contour.size(); ++k)
  {
    newell += (points[contour[k]] - center).cross(points[contour[(k + 1) % contour.size()]] - center);
  }
  Point3 normal = newell.normalized();
  double contourRadius = 0.0;
  for (vtkIdType v : contour)
  {
    contourRadius += (points[v] - center).norm();
  }
  contourRadius /= static_cast<double>(contour.size());
  const double radius = parameters.Radius > 0.0 ? parameters.Radius : contourRadius;
  const double length = parameters.TransitionLength > 0.0 ? parameters.TransitionLength : 2.0 * contourRadius;

  // c2, TransitionLength along the centerline from c1.
  const std::vector<Point3>& line = parameters.Centerline;
  const std::vector<double> arc = ArcLengths(line);
  const PolylineLocation atCut = ClosestPointOnPolyline(line, center);
  const double end = atCut.Abscissa + length;
  if (end >= arc.back())
  {
    std::ostringstream message;
    message << "The transition of length " << length
            << " reaches an opening of the vessel from this cut (only " << arc.back() - atCut.Abscissa
            << " of centerline is left); shorten TransitionLength or move the cut.";
    return Failure(message.str());
  }
  const PolylineLocation atSecond = LocateAbscissa(line, arc, end);
  if (normal.dot(atSecond.Point - center) < 0.0)
  {
    normal = -normal;
  }

  // Plane 2: least section area through a wall vertex of the section at
  // c2 square to the centerline: of the vertices within an edge of that
  // plane, the nearest to c2 (the vertex nearest to c2 outright may sit on
  // a side branch's ostium).
  const VertexStars stars = BuildVertexStars(points.size(), triangles);
  const std::size_t segment = std::min(atSecond.Segment, line.size() - 2);
  const Point3 tangent = (line[segment + 1] - line[segment]).normalized();
  double meanEdge = 0.0;
  for (std::size_t k = 0; k < contour.size(); ++k)
  {
    meanEdge += (points[contour[k]] - points[contour[(k + 1) % contour.size()]]).norm();
  }
  meanEdge /= static_cast<double>(contour.size());
  vtkIdType nearest = -1;
  double nearest2 = 1e300;
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    if (stars.Offsets[v + 1] > stars.Offsets[v] && std::abs(tangent.dot(points[v] - atSecond.Point)) <= meanEdge)
    {
      const double d2 = (points[v] - atSecond.Point).squaredNorm();
      if (d2 < nearest2)
      {
        nearest2 = d2;
        nearest = static_cast<vtkIdType>(v);
      }
    }
  }
  SectionNormal second;
  second.Area = std::numeric_limits<double>::infinity();
  if (nearest >= 0)
  {
    second = MinimizeSectionArea(points, triangles, nearest, tangent, MaximumSecondPlaneTilt);
  }
  // A lofted mesh (rings of vertices along the vessel, several contour
  // edges apart) may have no vertex that close to the plane, or only the
  // cut contour's, through which no section crosses the vessel: the plane
  // at c2 crosses only the long edges between two rings. Then the search
  // starts from a vertex of a crossed triangle off the boundary, the one
  // nearest to c2, and the plane it finds is moved back along its normal to
  // pass through c2: the morph needs a plane, not a vertex on it.
  const bool throughSection = !std::isfinite(second.Area);
  if (throughSection)
  {
    nearest = -1;
    nearest2 = std::numeric_limits<double>::infinity();
    for (const Triangle& tri : triangles)
    {
      double below = std::numeric_limits<double>::infinity(), above = -below;
      for (vtkIdType v : tri)
      {
        const double height = tangent.dot(points[v] - atSecond.Point);
        below = std::min(below, height);
        above = std::max(above, height);
      }
      if (!(below < 0.0 && above >= 0.0))
      {
        continue;
      }
      for (vtkIdType v : tri)
      {
        const double d2 = (points[v] - atSecond.Point).squaredNorm();
        if (d2 < nearest2 && !OnBoundary(v, stars, triangles))
        {
          nearest2 = d2;
          nearest = v;
        }
      }
    }
    if (nearest < 0)
    {
      std::ostringstream message;
      message << "The plane where the transition should end (" << length
              << " along the centerline from the cut) misses the part's wall; shorten TransitionLength or move "
                 "the cut away from the opening.";
      return Failure(message.str());
    }
    second = MinimizeSectionArea(points, triangles, nearest, tangent, MaximumSecondPlaneTilt);
  }
  if (!std::isfinite(second.Area))
  {
    std::ostringstream message;
    message << "No plane across the vessel was found where the transition ends (" << length
            << " along the centerline from the cut: its section there is not one loop around the vessel, as "
               "near a branch or an opening); shorten TransitionLength or move the cut away from the branch or "
               "opening.";
    return Failure(message.str());
  }
  Point3 secondNormal = second.Normal;
  if (secondNormal.dot(tangent) < 0.0)
  {
    secondNormal = -secondNormal;
  }
  Point3 secondPoint = throughSection ? atSecond.Point : points[nearest];
  if (parameters.PointsBeforeCut)
  {
    const std::vector<Point3>& before = *parameters.PointsBeforeCut;
    double farthest = -std::numeric_limits<double>::infinity();
    for (vtkIdType v : contour)
    {
      if (v < static_cast<vtkIdType>(before.size()))
      {
        farthest = std::max(farthest, secondNormal.dot(before[v] - secondPoint));
      }
    }
    if (farthest >= 0.0)
    {
      // A margin far below any edge, so that the vertex is strictly before.
      secondPoint += (farthest + 1e-9 * contourRadius) * secondNormal;
    }
  }

  // The transition: every vertex reached from the contour before plane 2.
  std::vector<char> state(points.size(), 0); // 1 contour, 2 transition
  std::vector<vtkIdType> front;
  for (vtkIdType v : contour)
  {
    state[v] = 1;
    front.push_back(v);
  }
  std::vector<vtkIdType> transition;
  while (!front.empty())
  {
    const vtkIdType v = front.back();
    front.pop_back();
    for (vtkIdType k = stars.Offsets[v]; k < stars.Offsets[v + 1]; ++k)
    {
      for (vtkIdType w : triangles[stars.Triangles[k]])
      {
        if (state[w] == 0 && secondNormal.dot(points[w] - secondPoint) < 0.0)
        {
          if (OnBoundary(w, stars, triangles))
          {
            return Failure("The transition reaches an opening of the surface (or a side branch's end) before its "
                           "second plane; shorten TransitionLength or move the cut.");
          }
          state[w] = 2;
          transition.push_back(w);
          front.push_back(w);
        }
      }
    }
  }

  // The contour onto its circle, exactly in plane 1 and evenly spaced
  // around it (the device's first ring, viBridgeTube). Evening a contour
  // turns its vertices by up to a few edges; the wall beyond turns with
  // them, by the same turn fading to none at plane 2, or the triangles
  // between the contour and the next vertices would fold over.
  Point3 ex = points[contour[0]] - center;
  ex = (ex - normal * normal.dot(ex)).normalized();
  const Point3 ey = normal.cross(ex);
  auto angleOf = [&](const Point3& p) { return std::atan2((p - center).dot(ey), (p - center).dot(ex)); };
  std::vector<double> contourAngles;
  for (vtkIdType v : contour)
  {
    contourAngles.push_back(angleOf(points[v]));
  }
  const EvenSpacing spacing(contourAngles, newell.dot(normal) > 0.0 ? 1.0 : -1.0);
  for (std::size_t k = 0; k < contour.size(); ++k)
  {
    const double angle = contourAngles[k] + spacing.OfVertex(k);
    points[contour[k]] = center + radius * (std::cos(angle) * ex + std::sin(angle) * ey);
  }
  // Blend: w = 0 on plane 1 (the tube), 1 on plane 2 (the patient), linear
  // in the distances to the two planes so that both ends hold exactly. The
  // distance from the centerline goes linearly from the device's radius to
  // the vertex's own, and the vertex turns about the centerline by (1 - w)
  // of the contour's turn at its angle.
  const double lo = std::max(0.0, atCut.Abscissa - 2.0 * radius), hi = end + 2.0 * radius;
  std::vector<Point3> nearby;
  for (std::size_t k = 0; k < line.size(); ++k)
  {
    if (arc[k] >= lo && arc[k] <= hi)
    {
      nearby.push_back(line[k]);
    }
  }
  if (nearby.size() < 2)
  {
    nearby = line;
  }
  std::vector<Point3> blended(transition.size());
  for (std::size_t k = 0; k < transition.size(); ++k)
  {
    const Point3& p = points[transition[k]];
    const double d1 = std::max(0.0, normal.dot(p - center));
    const double d2 = std::max(0.0, -secondNormal.dot(p - secondPoint));
    const double w = d1 + d2 > 0.0 ? d1 / (d1 + d2) : 1.0;
    const PolylineLocation at = ClosestPointOnPolyline(nearby, p, 1e-9 * radius);
    const Point3 out = p - at.Point;
    if (!(out.norm() > 0.0))
    {
      blended[k] = p;
      continue;
    }
    const std::size_t s = std::min(at.Segment, nearby.size() - 2);
    Point3 along = (nearby[s + 1] - nearby[s]).normalized();
    along = along.dot(normal) < 0.0 ? Point3(-along) : along; // angles run about plane 1's normal
    const Point3 ray = Turned(out.normalized(), along, (1.0 - w) * spacing.At(angleOf(p)));
    blended[k] = at.Point + (w * out.norm() + (1.0 - w) * radius) * ray;
  }
  for (std::size_t k = 0; k < transition.size(); ++k)
  {
    points[transition[k]] = blended[k];
  }

  result.FirstCenter = center;
  result.FirstNormal = normal;
  result.Radius = radius;
  result.TransitionLength = length;
  result.SecondPoint = secondPoint;
  result.SecondNormal = secondNormal;
  result.Moved = contour;
  result.Moved.insert(result.Moved.end(), transition.begin(), transition.end());
  return result;
}

std::size_t NearestContour(
  const std::vector<Point3>& points, const std::vector<std::vector<vtkIdType>>& contours, const Point3& point)
{
  std::size_t best = 0;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < contours.size(); ++c)
  {
    for (vtkIdType v : contours[c])
    {
      const double distance = (points[v] - point).norm();
      if (distance < bestDistance)
      {
        bestDistance = distance;
        best = c;
      }
    }
  }
  return best;
}

std::vector<Point3> CenterlineIntoPart(
  const std::vector<CenterlinePath>& paths, const TriangleSurface& part, const std::vector<vtkIdType>& contour)
{
  Point3 center = Point3::Zero();
  for (vtkIdType v : contour)
  {
    center += part.Points[v];
  }
  center /= static_cast<double>(contour.size());
  const CenterlineLocation at = ProjectOntoCenterlines(paths, center);
  const std::vector<Point3>& points = paths[at.Path].Points;
  // The part's side: where the vertices next to the contour are.
  std::vector<char> onContour(part.Points.size(), 0);
  for (vtkIdType v : contour)
  {
    onContour[v] = 1;
  }
  Point3 beside = Point3::Zero();
  int count = 0;
  for (const Triangle& tri : part.Triangles)
  {
    if (onContour[tri[0]] || onContour[tri[1]] || onContour[tri[2]])
    {
      for (vtkIdType v : tri)
      {
        if (!onContour[v])
        {
          beside += part.Points[v];
          ++count;
        }
      }
    }
  }
  beside /= std::max(1, count);
  const std::size_t s = std::min(at.Location.Segment, points.size() - 2);
  const Point3 tangent = points[s + 1] - points[s];
  return PathFrom(points, at.Location.Abscissa, tangent.dot(beside - center) > 0.0);
}

MorphedPart MorphCutContour(const TriangleSurface& part, const std::vector<CenterlinePath>& paths,
  const std::vector<vtkIdType>& contour, double radius, double transitionLength)
{
  TransitionParameters parameters;
  parameters.Contour = contour;
  parameters.Centerline = CenterlineIntoPart(paths, part, contour);
  parameters.Radius = radius;
  parameters.TransitionLength = transitionLength;
  MorphedPart result;
  result.Points = part.Points;
  result.Triangles = part.Triangles;
  result.Transition = MorphTransition(result.Points, result.Triangles, parameters);
  if (!result.Transition.Error.empty())
  {
    MorphedPart failure;
    failure.Error = result.Transition.Error;
    return failure;
  }
  std::vector<char> moved(result.Points.size(), 0);
  for (vtkIdType v : result.Transition.Moved)
  {
    moved[v] = 1;
  }
  result.Region.resize(result.Triangles.size());
  for (std::size_t t = 0; t < result.Triangles.size(); ++t)
  {
    const Triangle& tri = result.Triangles[t];
    result.Region[t] = moved[tri[0]] || moved[tri[1]] || moved[tri[2]] ? RegionValue(Region::Transition)
                                                                       : RegionValue(Region::Untouched);
  }
  return result;
}

} // namespace vi
