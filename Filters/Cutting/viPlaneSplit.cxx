#include "viPlaneSplit.h"

#include "viConjugateGradient.h"

#include "viCgalKernel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace vi
{
namespace
{

constexpr double Infinity = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------
// The triangles near p_Pi that the cut may read or edit: every triangle with
// a vertex inside a ball. A vertex inside the ball has its whole star here;
// one outside may not, and the tracing stops ("left the patch") rather than
// guess across an edge whose stars are both partial. Edits go through an
// undo log, so that a cut attempt that fails its checks can be taken back.
class Patch
{
public:
  Patch(std::vector<Point3>& points, const std::vector<Triangle>& triangles, const Point3& center, double radius)
    : Points(points)
    , SlotOf(points.size(), -1)
  {
    const double radius2 = radius * radius;
    auto inside = [&](vtkIdType v) { return (points[v] - center).squaredNorm() <= radius2; };
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      const Triangle& tri = triangles[t];
      if (inside(tri[0]) || inside(tri[1]) || inside(tri[2]))
      {
        this->Tris.push_back(tri);
        this->Source.push_back(static_cast<vtkIdType>(t));
      }
    }
    // Stars sized before they are filled: one allocation per vertex.
    std::vector<int> starSize;
    for (const Triangle& tri : this->Tris)
    {
      for (vtkIdType v : tri)
      {
        if (this->SlotOf[v] < 0)
        {
          this->SlotOf[v] = static_cast<int>(starSize.size());
          this->Vertices.push_back(v);
          starSize.push_back(0);
        }
        ++starSize[this->SlotOf[v]];
      }
    }
    this->Stars.resize(starSize.size());
    this->Complete.resize(starSize.size());
    for (std::size_t slot = 0; slot < starSize.size(); ++slot)
    {
      this->Stars[slot].reserve(starSize[slot]);
      this->Complete[slot] = inside(this->Vertices[slot]);
    }
    for (std::size_t t = 0; t < this->Tris.size(); ++t)
    {
      for (vtkIdType v : this->Tris[t])
      {
        this->Stars[this->SlotOf[v]].push_back(static_cast<int>(t));
      }
    }
  }

  // Every vertex of a patch triangle, in the order first met.
  const std::vector<vtkIdType>& PatchVertices() const { return this->Vertices; }

  bool Known(vtkIdType v) const { return v < static_cast<vtkIdType>(this->SlotOf.size()) && this->SlotOf[v] >= 0; }
  bool HasCompleteStar(vtkIdType v) const { return this->Known(v) && this->Complete[this->SlotOf[v]]; }
  const std::vector<int>& Star(vtkIdType v) const
  {
    static const std::vector<int> none;
    return this->Known(v) ? this->Stars[this->SlotOf[v]] : none;
  }

  int AddTriangle(const Triangle& tri, vtkIdType source)
  {
    const int t = static_cast<int>(this->Tris.size());
    this->Tris.push_back(tri);
    this->Source.push_back(source);
    for (vtkIdType v : tri)
    {
      this->StarOf(v).push_back(t);
    }
    this->Log.push_back({ Edit::AddedTriangle, t, {} });
    return t;
  }

  void ReplaceTriangle(int t, const Triangle& tri)
  {
    this->Log.push_back({ Edit::ReplacedTriangle, t, this->Tris[t] });
    this->Relink(t, this->Tris[t], tri);
  }

  vtkIdType AddVertex(const Point3& position)
  {
    const vtkIdType v = static_cast<vtkIdType>(this->Points.size());
    this->Points.push_back(position);
    this->SlotOf.push_back(-1);
    this->StarOf(v);
    this->Complete[this->SlotOf[v]] = 1; // its triangles are all made here
    this->Log.push_back({ Edit::AddedVertex, static_cast<int>(v), {} });
    return v;
  }

  void MoveVertex(vtkIdType v, const Point3& position)
  {
    this->Moves.emplace_back(v, this->Points[v]);
    this->Log.push_back({ Edit::MovedVertex, static_cast<int>(this->Moves.size() - 1), {} });
    this->Points[v] = position;
  }

  std::size_t Checkpoint() const { return this->Log.size(); }

  void Undo(std::size_t checkpoint)
  {
    while (this->Log.size() > checkpoint)
    {
      const Edit edit = this->Log.back();
      this->Log.pop_back();
      switch (edit.Kind)
      {
        case Edit::AddedTriangle:
          for (vtkIdType v : this->Tris[edit.Index])
          {
            std::vector<int>& star = this->StarOf(v);
            star.erase(std::remove(star.begin(), star.end(), edit.Index), star.end());
          }
          this->Tris.pop_back();
          this->Source.pop_back();
          break;
        case Edit::ReplacedTriangle:
          this->Relink(edit.Index, this->Tris[edit.Index], edit.Old);
          break;
        case Edit::AddedVertex:
          this->Points.pop_back();
          this->SlotOf.pop_back();
          this->Stars.pop_back();
          this->Complete.pop_back();
          this->Vertices.pop_back();
          break;
        case Edit::MovedVertex:
          this->Points[this->Moves[edit.Index].first] = this->Moves[edit.Index].second;
          this->Moves.pop_back();
          break;
      }
    }
  }

  // The triangle other than t on edge (a, b).
  enum class Across
  {
    Found,
    Opening,
    LeftPatch,
    NonManifold
  };
  Across Neighbour(int t, vtkIdType a, vtkIdType b, int& neighbour) const
  {
    if (!this->HasCompleteStar(a))
    {
      if (!this->HasCompleteStar(b))
      {
        return Across::LeftPatch;
      }
      std::swap(a, b);
    }
    int found = 0;
    for (int s : this->Star(a))
    {
      const Triangle& tri = this->Tris[s];
      if (s != t && (tri[0] == b || tri[1] == b || tri[2] == b))
      {
        neighbour = s;
        ++found;
      }
    }
    return found == 0 ? Across::Opening : (found == 1 ? Across::Found : Across::NonManifold);
  }

  bool HasEdge(vtkIdType a, vtkIdType b) const
  {
    for (int s : this->Star(a))
    {
      const Triangle& tri = this->Tris[s];
      if (tri[0] == b || tri[1] == b || tri[2] == b)
      {
        return true;
      }
    }
    return false;
  }

  std::vector<Point3>& Points;
  std::vector<Triangle> Tris;
  std::vector<vtkIdType> Source; // the input triangle each patch triangle is (part of)

private:
  struct Edit
  {
    enum Type
    {
      AddedTriangle,
      ReplacedTriangle,
      AddedVertex,
      MovedVertex
    } Kind;
    int Index;
    Triangle Old;
  };

  std::vector<int>& StarOf(vtkIdType v)
  {
    if (this->SlotOf[v] < 0)
    {
      this->SlotOf[v] = static_cast<int>(this->Stars.size());
      this->Stars.emplace_back();
      this->Complete.push_back(0);
      this->Vertices.push_back(v);
    }
    return this->Stars[this->SlotOf[v]];
  }

  void Relink(int t, const Triangle& from, const Triangle& to)
  {
    for (vtkIdType v : from)
    {
      std::vector<int>& star = this->StarOf(v);
      star.erase(std::remove(star.begin(), star.end(), t), star.end());
    }
    for (vtkIdType v : to)
    {
      this->StarOf(v).push_back(t);
    }
    this->Tris[t] = to;
  }

  std::vector<int> SlotOf;
  std::vector<vtkIdType> Vertices; // slot -> vertex id
  std::vector<std::vector<int>> Stars;
  std::vector<char> Complete;
  std::vector<Edit> Log;
  std::vector<std::pair<vtkIdType, Point3>> Moves;
};

// ---------------------------------------------------------------------------
// The section: the cyclic sequence of cut edges met when walking around the
// plane's intersection from p_Pi, and the triangle between consecutive ones.
// Every vertex is on one side or the other: one exactly on the plane counts
// as in front (a symbolic perturbation), so that every triangle the plane
// meets has exactly two cut edges and the walk is well defined. p_Pi itself
// is such a vertex; its cut edges have their intersection at p_Pi.
struct CutEdge
{
  vtkIdType Behind = -1;
  vtkIdType Front = -1;
  bool operator==(const CutEdge& other) const { return this->Behind == other.Behind && this->Front == other.Front; }
};

struct Section
{
  std::vector<CutEdge> Edges;
  std::vector<int> Triangles; // Triangles[i] holds Edges[i] and Edges[i + 1]
};

enum class TraceStatus
{
  Closed,
  Tangent, // the plane only touches the surface at p_Pi
  Opening, // the section runs into the surface's boundary
  LeftPatch,
  NonManifold
};

template <class SideOf>
TraceStatus TraceSection(const Patch& patch, vtkIdType planePoint, const SideOf& inFront, Section& section)
{
  section.Edges.clear();
  section.Triangles.clear();
  int start = -1;
  CutEdge entry;
  for (int t : patch.Star(planePoint))
  {
    for (vtkIdType v : patch.Tris[t])
    {
      if (v != planePoint && !inFront(v))
      {
        start = t;
        entry = { v, planePoint };
        break;
      }
    }
    if (start >= 0)
    {
      break;
    }
  }
  if (start < 0)
  {
    return TraceStatus::Tangent;
  }
  const CutEdge first = entry;
  int t = start;
  const std::size_t limit = patch.Tris.size() + 1;
  while (section.Edges.size() <= limit)
  {
    const Triangle& tri = patch.Tris[t];
    const bool side[3] = { inFront(tri[0]), inFront(tri[1]), inFront(tri[2]) };
    CutEdge exit;
    for (int i = 0; i < 3; ++i)
    {
      const int j = (i + 1) % 3;
      if (side[i] == side[j])
      {
        continue;
      }
      const CutEdge edge = side[i] ? CutEdge{ tri[j], tri[i] } : CutEdge{ tri[i], tri[j] };
      if (!(edge == entry))
      {
        exit = edge;
      }
    }
    section.Edges.push_back(entry);
    section.Triangles.push_back(t);
    if (exit == first)
    {
      return TraceStatus::Closed;
    }
    int next = -1;
    switch (patch.Neighbour(t, exit.Behind, exit.Front, next))
    {
      case Patch::Across::Found:
        break;
      case Patch::Across::Opening:
        return TraceStatus::Opening;
      case Patch::Across::LeftPatch:
        return TraceStatus::LeftPatch;
      case Patch::Across::NonManifold:
        return TraceStatus::NonManifold;
    }
    t = next;
    entry = exit;
  }
  return TraceStatus::NonManifold; // a walk longer than the patch: the mesh is not a manifold here
}

// Where the plane (through planePoint, normal n) meets a cut edge, as the
// parameter from its Behind end, clamped because the exact side test and
// this rounded one may disagree by an ulp.
double CutParameter(const std::vector<Point3>& points, const CutEdge& edge, const Point3& planePoint, const Point3& n)
{
  const double behind = n.dot(points[edge.Behind] - planePoint);
  const double front = n.dot(points[edge.Front] - planePoint);
  const double denominator = behind - front;
  if (!(std::abs(denominator) > 0.0))
  {
    return 0.0;
  }
  return std::clamp(behind / denominator, 0.0, 1.0);
}

Point3 CutPoint(const std::vector<Point3>& points, const CutEdge& edge, double t)
{
  return points[edge.Behind] + t * (points[edge.Front] - points[edge.Behind]);
}

// A section is taken for one across the vessel when its isoperimetric ratio
// (1 for a circle, 0.97 for a 40-degree oblique cut of a tube) is at least
// this, and when the plane's normal and the wall's are on average further
// apart than acos(MaximumWallAlignment) = 37 degrees (a 60-degree oblique cut
// of a tube averages 0.55; a plane tangent to the wall, near 1).
constexpr double MinimumSectionRoundness = 0.15;
constexpr double MaximumWallAlignment = 0.8;

// ---------------------------------------------------------------------------
// The section's area as a function of the normal, with its gradient, for the
// conjugate gradient method: the plane through p_Pi with normal
// n(u) = normalize(n0 + u0 e0 + u1 e1), so that the two parameters are tilts.
class SectionAreaFunction
{
public:
  SectionAreaFunction(const Patch& patch, vtkIdType planePoint, const Point3& n0, double maximumTilt = 1.5707963267948966)
    : ThePatch(patch)
    , PlanePoint(planePoint)
    , N0(n0.normalized())
    , MaximumTiltTangent(maximumTilt < 1.5707963267948966 ? std::tan(maximumTilt) : Infinity)
  {
    this->E0 = this->N0.unitOrthogonal();
    this->E1 = this->N0.cross(this->E0);
  }

  Point3 NormalAt(const Eigen::VectorXd& u) const { return (this->N0 + u[0] * this->E0 + u[1] * this->E1).normalized(); }

  double operator()(const Eigen::VectorXd& u, Eigen::VectorXd& gradient) const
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

  // The area |A . n| of the section polygon, and its derivative in n with
  // the cut edges held fixed (the area is smooth between changes of them).
  double Evaluate(const Point3& n, Point3* dAreaDn) const
  {
    const std::vector<Point3>& points = this->ThePatch.Points;
    const Point3& origin = points[this->PlanePoint];
    auto inFront = [&](vtkIdType v) { return n.dot(points[v] - origin) >= 0.0; };
    if (TraceSection(this->ThePatch, this->PlanePoint, inFront, this->Cut) != TraceStatus::Closed)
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

private:
  // Least area has a false minimum: a plane that turns tangent to the wall
  // at p_Pi, whose section is a sliver around p_Pi. A section across the
  // vessel is round enough (isoperimetric ratio) and meets the wall at a
  // steep angle on average; a sliver is neither.
  bool CrossesVessel(const Point3& n, double area, double perimeter) const
  {
    const double roundness = 4.0 * 3.14159265358979323846 * area / std::max(1e-300, perimeter * perimeter);
    if (!(roundness >= MinimumSectionRoundness))
    {
      return false;
    }
    const std::vector<Point3>& points = this->ThePatch.Points;
    double alignment = 0.0;
    for (int t : this->Cut.Triangles)
    {
      const Triangle& tri = this->ThePatch.Tris[t];
      const Point3 normal = TriangleNormal(points[tri[0]], points[tri[1]], points[tri[2]]);
      const double length = normal.norm();
      alignment += length > 0.0 ? std::abs(normal.dot(n)) / length : 1.0;
    }
    return alignment <= MaximumWallAlignment * static_cast<double>(this->Cut.Triangles.size());
  }

  const Patch& ThePatch;
  vtkIdType PlanePoint;
  Point3 N0, E0, E1;
  double MaximumTiltTangent;
  mutable Section Cut;
  mutable std::vector<Point3> Offsets;
};

SectionNormal OptimizeSectionNormal(
  const Patch& patch, vtkIdType planePoint, const Point3& start, double maximumTilt = 1.5707963267948966)
{
  SectionAreaFunction area(patch, planePoint, start, maximumTilt);
  ConjugateGradientOptions options;
  options.InitialStep = 0.05; // radians of tilt
  options.GradientTolerance = 1e-9;
  const ConjugateGradientResult minimum = MinimizeHagerZhang(
    [&](const Eigen::VectorXd& u, Eigen::VectorXd& gradient) { return area(u, gradient); }, Eigen::VectorXd::Zero(2),
    options);
  SectionNormal result;
  result.Normal = area.NormalAt(minimum.X);
  result.InitialArea = minimum.InitialValue;
  result.Area = minimum.Value;
  result.Iterations = minimum.Iterations;
  return result;
}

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

// The closest point is looked for around the vertex nearest to Origin, in
// the triangles of its two rings: on a surface whose triangles are small
// against the vessel, it lies there.
vtkIdType PlacePlanePoint(Patch& patch, vtkIdType nearestVertex, const Point3& origin,
  std::vector<InsertedPoint>& inserted, Point3& closest)
{
  std::vector<int> candidates;
  for (int t : patch.Star(nearestVertex))
  {
    for (vtkIdType v : patch.Tris[t])
    {
      candidates.insert(candidates.end(), patch.Star(v).begin(), patch.Star(v).end());
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());

  double best = Infinity;
  int bestTriangle = -1;
  Point3 bestWeights;
  for (int t : candidates)
  {
    const Triangle& tri = patch.Tris[t];
    Point3 weights;
    const Point3 q = ClosestPointOnTriangle(origin, patch.Points[tri[0]], patch.Points[tri[1]], patch.Points[tri[2]], weights);
    const double distance = (q - origin).squaredNorm();
    if (distance < best)
    {
      best = distance;
      bestTriangle = t;
      bestWeights = weights;
      closest = q;
    }
  }
  if (bestTriangle < 0)
  {
    return -1;
  }
  const Triangle tri = patch.Tris[bestTriangle];
  const Point3 a = patch.Points[tri[0]], b = patch.Points[tri[1]], c = patch.Points[tri[2]];
  const double meanEdge = ((b - a).norm() + (c - b).norm() + (a - c).norm()) / 3.0;
  int nearest = 0;
  for (int k = 1; k < 3; ++k)
  {
    if ((patch.Points[tri[k]] - closest).squaredNorm() < (patch.Points[tri[nearest]] - closest).squaredNorm())
    {
      nearest = k;
    }
  }
  if ((patch.Points[tri[nearest]] - closest).norm() <= NearVertexFraction * meanEdge)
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
    if (bestWeights[k] < bestWeights[smallest])
    {
      smallest = k;
    }
  }
  const vtkIdType point = patch.AddVertex(closest);
  InsertedPoint origins;
  if (bestWeights[smallest] < OnEdgeWeight)
  {
    // On the edge opposite `smallest`: split it and the triangle beyond it.
    const vtkIdType e0 = tri[(smallest + 1) % 3], e1 = tri[(smallest + 2) % 3];
    const double w0 = bestWeights[(smallest + 1) % 3], w1 = bestWeights[(smallest + 2) % 3];
    const Point3 onEdge = (w0 * patch.Points[e0] + w1 * patch.Points[e1]) / (w0 + w1);
    patch.Points[point] = onEdge;
    closest = onEdge;
    origins.From = { e0, e1 };
    origins.Weights = { w0 / (w0 + w1), w1 / (w0 + w1) };
    std::vector<int> sharing;
    for (int s : patch.Star(e0))
    {
      const Triangle& other = patch.Tris[s];
      if (other[0] == e1 || other[1] == e1 || other[2] == e1)
      {
        sharing.push_back(s);
      }
    }
    for (int s : sharing)
    {
      const Triangle whole = patch.Tris[s];
      Triangle first = whole, second = whole;
      for (int k = 0; k < 3; ++k)
      {
        // The directed edge between e0 and e1: its head becomes the new
        // point in one half, its tail in the other, keeping orientation.
        const vtkIdType from = whole[k], to = whole[(k + 1) % 3];
        if ((from == e0 && to == e1) || (from == e1 && to == e0))
        {
          first[(k + 1) % 3] = point;
          second[k] = point;
        }
      }
      patch.ReplaceTriangle(s, first);
      patch.AddTriangle(second, patch.Source[s]);
    }
  }
  else
  {
    patch.Points[point] = closest;
    origins.From = { tri[0], tri[1], tri[2] };
    origins.Weights = { bestWeights[0], bestWeights[1], bestWeights[2] };
    const vtkIdType source = patch.Source[bestTriangle];
    patch.ReplaceTriangle(bestTriangle, { tri[0], tri[1], point });
    patch.AddTriangle({ tri[1], tri[2], point }, source);
    patch.AddTriangle({ tri[2], tri[0], point }, source);
  }
  inserted.push_back(origins);
  return point;
}

// ---------------------------------------------------------------------------
// Turning the section into a path of mesh edges (section 5.1). Each cut edge
// gets a decision: move its Behind or its Front vertex onto the plane, or be
// split at the plane. The nearer vertex is moved, as in the paper; the checks
// below turn a decision into a split only where a move would fold a
// triangle, reuse a vertex the path already left, or leave a triangle flat
// in the plane that no edge flip can repair.
enum class Decision : unsigned char
{
  MoveBehind,
  MoveFront,
  Split
};

struct CutPlane
{
  Point3 Origin;
  Point3 Normal;
  Kernel::Point_3 Q0, Q1, Q2; // spans the plane, for CGAL's exact orientation test
  bool InFront(const Point3& p) const
  {
    return CGAL::orientation(this->Q0, this->Q1, this->Q2, ToCgal(p)) != CGAL::NEGATIVE;
  }
};

CutPlane MakeCutPlane(const Point3& origin, const Point3& normal, double size)
{
  CutPlane plane;
  plane.Origin = origin;
  plane.Normal = normal.normalized();
  const Point3 e0 = plane.Normal.unitOrthogonal() * size;
  const Point3 e1 = plane.Normal.cross(e0);
  plane.Q0 = ToCgal(origin);
  plane.Q1 = ToCgal(origin + e0);
  plane.Q2 = ToCgal(origin + e1);
  return plane;
}

// Where the nearer end of a cut edge cannot be moved for a reason other than
// a fold (the path would visit it twice, or it leaves a flat triangle no flip
// repairs), the other end is moved instead if it moves at most this fraction
// of the edge (so that it does not land on the first); otherwise the edge is
// split.
constexpr double MaximumFarMove = 0.9;

// Retries of a cut whose section pinches at a vertex, each tilting the
// plane by this many radians more.
constexpr int CutAttempts = 4;
constexpr double PinchTilt = 1e-7;

struct CutCounters
{
  std::size_t Moved = 0, Split = 0, Flipped = 0;
  std::size_t SplitForFolds = 0; // of Split: where a move would fold or flatten a triangle
};

// Why an edge ended up split instead of having a vertex moved.
enum class SplitCause : unsigned char
{
  None,
  Fold,    // a move would turn a neighbouring triangle over, or flatten it
  Revisit, // both ends of the edge were already on the path elsewhere
  Other    // a flat triangle no flip repairs, or a contour edge with one side
};

class SectionCutter
{
public:
  SectionCutter(Patch& patch, const CutPlane& plane, vtkIdType planePoint, const std::vector<char>& frontOfOriginal,
    std::vector<InsertedPoint>& inserted)
    : ThePatch(patch)
    , Plane(plane)
    , PlanePoint(planePoint)
    , FrontOfOriginal(frontOfOriginal)
    , Inserted(inserted)
  {
  }

  // Set when a cut failed for want of triangles outside the patch.
  bool NeedsLargerPatch = false;

  // The contour as vertex ids, or empty when no valid cut was found.
  std::vector<vtkIdType> Cut(const Section& section, CutCounters& counters)
  {
    this->Edges = section.Edges;
    this->Triangles = section.Triangles;
    const std::size_t count = this->Edges.size();
    this->T.resize(count);
    this->Decisions.resize(count);
    this->Switched.assign(count, 0);
    this->Causes.assign(count, SplitCause::None);
    for (std::size_t i = 0; i < count; ++i)
    {
      this->T[i] = CutParameter(this->ThePatch.Points, this->Edges[i], this->Plane.Origin, this->Plane.Normal);
      const CutEdge& edge = this->Edges[i];
      // p_Pi stays where it is; otherwise the nearer end moves.
      if (edge.Behind == this->PlanePoint || edge.Front == this->PlanePoint)
      {
        this->Decisions[i] = edge.Behind == this->PlanePoint ? Decision::MoveBehind : Decision::MoveFront;
      }
      else
      {
        this->Decisions[i] = this->T[i] <= 0.5 ? Decision::MoveBehind : Decision::MoveFront;
      }
    }

    const std::size_t checkpoint = this->ThePatch.Checkpoint();
    const std::size_t insertedBefore = this->Inserted.size();
    for (std::size_t round = 0; round <= 2 * count + 2; ++round)
    {
      if (this->SeparateRuns())
      {
        continue;
      }
      std::vector<vtkIdType> blamed;
      std::vector<vtkIdType> contour = this->Apply(blamed, counters);
      if (blamed.empty() && !contour.empty())
      {
        for (std::size_t i = 0; i < count; ++i)
        {
          counters.SplitForFolds += this->Decisions[i] == Decision::Split && this->Causes[i] == SplitCause::Fold;
        }
        return contour;
      }
      if (this->NeedsLargerPatch)
      {
        break;
      }
      this->ThePatch.Undo(checkpoint);
      this->Inserted.resize(insertedBefore);
      counters = CutCounters{};
      bool changed = false;
      for (std::size_t i = 0; i < count; ++i)
      {
        const vtkIdType chosen = this->Chosen(i);
        if (chosen < 0 || std::find(blamed.begin(), blamed.end(), chosen) == blamed.end())
        {
          continue;
        }
        // A fold is what the split is for; anything else first tries the
        // edge's other end, which is still a move.
        if (this->BlameCause != SplitCause::Fold && this->TrySwitch(i))
        {
          changed = true;
        }
        else if (this->CanSplit(i))
        {
          this->Decisions[i] = Decision::Split;
          this->Causes[i] = this->BlameCause;
          changed = true;
        }
      }
      if (!changed)
      {
        break;
      }
    }
    this->ThePatch.Undo(checkpoint);
    this->Inserted.resize(insertedBefore);
    return {};
  }

private:
  // Moves the edge's other end instead, once, unless it would land almost
  // on the near one.
  bool TrySwitch(std::size_t i)
  {
    if (this->Switched[i] || this->Decisions[i] == Decision::Split)
    {
      return false;
    }
    const bool behind = this->Decisions[i] == Decision::MoveBehind;
    const CutEdge& edge = this->Edges[i];
    if ((behind ? edge.Front : edge.Behind) == this->PlanePoint || edge.Behind == this->PlanePoint ||
      edge.Front == this->PlanePoint)
    {
      return false; // p_Pi stays on the contour
    }
    const double farMove = behind ? 1.0 - this->T[i] : this->T[i];
    if (farMove > MaximumFarMove)
    {
      return false;
    }
    this->Switched[i] = 1;
    this->Decisions[i] = behind ? Decision::MoveFront : Decision::MoveBehind;
    return true;
  }

  // A split point must differ from both ends of its edge.
  bool CanSplit(std::size_t i) const
  {
    const Point3 cut = CutPoint(this->ThePatch.Points, this->Edges[i], this->T[i]);
    return cut != this->ThePatch.Points[this->Edges[i].Behind] && cut != this->ThePatch.Points[this->Edges[i].Front];
  }

  vtkIdType Chosen(std::size_t i) const
  {
    switch (this->Decisions[i])
    {
      case Decision::MoveBehind:
        return this->Edges[i].Behind;
      case Decision::MoveFront:
        return this->Edges[i].Front;
      default:
        return -1;
    }
  }

  // The path may pass a vertex once: a vertex chosen by two runs of cut
  // edges that are not consecutive would be visited twice. Later runs take
  // the other end of their edges once, then split. True if anything changed.
  bool SeparateRuns()
  {
    const std::size_t count = this->Edges.size();
    std::unordered_map<vtkIdType, int> runs;
    std::size_t start = 0; // begin at a run boundary so that no run wraps
    while (start < count && this->Chosen(start) >= 0 && this->Chosen(start) == this->Chosen((start + count - 1) % count))
    {
      ++start;
    }
    if (start == count)
    {
      return false; // a single vertex chosen throughout: caught as a tangent plane later
    }
    bool changed = false;
    vtkIdType previous = -2;
    for (std::size_t k = 0; k < count; ++k)
    {
      const std::size_t i = (start + k) % count;
      const vtkIdType chosen = this->Chosen(i);
      if (chosen < 0)
      {
        previous = -2;
        continue;
      }
      if (chosen != previous)
      {
        ++runs[chosen];
      }
      previous = chosen;
      if (runs[chosen] > 1 && chosen != this->PlanePoint)
      {
        if (this->TrySwitch(i))
        {
          changed = true;
        }
        else if (this->CanSplit(i))
        {
          this->Decisions[i] = Decision::Split;
          this->Causes[i] = SplitCause::Revisit;
          changed = true;
        }
      }
    }
    // p_Pi visited twice means the section passes its star twice: split
    // those edges so that the path keeps it once.
    if (!changed)
    {
      int planePointRuns = 0;
      previous = -2;
      for (std::size_t k = 0; k < count; ++k)
      {
        const vtkIdType chosen = this->Chosen((start + k) % count);
        if (chosen == this->PlanePoint && previous != this->PlanePoint && ++planePointRuns > 1)
        {
          return false; // left for the checks after the edit, which report it
        }
        previous = chosen;
      }
    }
    return changed;
  }

  // Makes the edit the decisions describe; on a failed check, lists the
  // moved vertices to blame and leaves the edit for the caller to undo.
  std::vector<vtkIdType> Apply(std::vector<vtkIdType>& blamed, CutCounters& counters)
  {
    Patch& patch = this->ThePatch;
    const std::size_t count = this->Edges.size();

    // Reference normals before anything moves: a triangle next to the cut
    // may turn, but not by 90 degrees or more.
    std::unordered_map<vtkIdType, Point3> referenceNormal;
    auto rememberStar = [&](vtkIdType v) {
      for (int t : patch.Star(v))
      {
        const Triangle& tri = patch.Tris[t];
        referenceNormal.emplace(patch.Source[t], TriangleNormal(patch.Points[tri[0]], patch.Points[tri[1]], patch.Points[tri[2]]));
      }
    };

    // Moves: each chosen vertex goes to the nearest of its edges' cut points.
    std::unordered_map<vtkIdType, Point3> target;
    for (std::size_t i = 0; i < count; ++i)
    {
      const vtkIdType chosen = this->Chosen(i);
      if (chosen < 0 || chosen == this->PlanePoint)
      {
        continue;
      }
      if (!patch.HasCompleteStar(chosen))
      {
        this->NeedsLargerPatch = true;
        return {};
      }
      const Point3 cut = CutPoint(patch.Points, this->Edges[i], this->T[i]);
      auto found = target.find(chosen);
      if (found == target.end() || (cut - patch.Points[chosen]).squaredNorm() < (found->second - patch.Points[chosen]).squaredNorm())
      {
        target[chosen] = cut;
      }
    }
    if (!blamed.empty())
    {
      return {};
    }
    for (const auto& move : target)
    {
      rememberStar(move.first);
    }
    for (std::size_t i = 0; i < count; ++i)
    {
      rememberStar(this->Edges[i].Behind);
      rememberStar(this->Edges[i].Front);
    }

    // Splits: one new vertex per split edge, then each crossed triangle is
    // re-triangulated around the split points on its two cut edges.
    std::vector<vtkIdType> contourPoint(count, -1);
    for (std::size_t i = 0; i < count; ++i)
    {
      contourPoint[i] = this->Chosen(i);
      if (this->Decisions[i] == Decision::Split)
      {
        const CutEdge& edge = this->Edges[i];
        contourPoint[i] = patch.AddVertex(CutPoint(patch.Points, edge, this->T[i]));
        InsertedPoint origins;
        origins.From = { edge.Behind, edge.Front };
        origins.Weights = { 1.0 - this->T[i], this->T[i] };
        this->Inserted.push_back(origins);
        ++counters.Split;
      }
    }
    for (std::size_t i = 0; i < count; ++i)
    {
      const std::size_t next = (i + 1) % count;
      const vtkIdType first = this->Decisions[i] == Decision::Split ? contourPoint[i] : -1;
      const vtkIdType second = this->Decisions[next] == Decision::Split ? contourPoint[next] : -1;
      if (first >= 0 || second >= 0)
      {
        this->Retriangulate(this->Triangles[i], this->Edges[i], first, this->Edges[next], second);
      }
    }
    // A vertex already on the plane is chosen but not moved, and, like
    // p_Pi, never blamed.
    std::unordered_map<vtkIdType, char> displaced;
    for (const auto& move : target)
    {
      if (move.second != patch.Points[move.first])
      {
        displaced[move.first] = 1;
        patch.MoveVertex(move.first, move.second);
        ++counters.Moved;
      }
    }

    // The path, without repeats of a vertex chosen by consecutive edges.
    std::vector<vtkIdType> contour;
    for (std::size_t i = 0; i < count; ++i)
    {
      if (contour.empty() || contour.back() != contourPoint[i])
      {
        contour.push_back(contourPoint[i]);
      }
    }
    while (contour.size() > 1 && contour.back() == contour.front())
    {
      contour.pop_back();
    }
    if (contour.size() < 3)
    {
      return {}; // the plane only touches the surface
    }
    std::unordered_map<vtkIdType, std::size_t> position;
    for (std::size_t k = 0; k < contour.size(); ++k)
    {
      if (!position.emplace(contour[k], k).second)
      {
        blamed.push_back(contour[k]);
        this->BlameCause = SplitCause::Revisit;
      }
    }
    if (!blamed.empty())
    {
      return {};
    }
    auto onContour = [&](vtkIdType v) { return position.count(v) > 0; };
    auto moved = [&](vtkIdType v) { return displaced.count(v) > 0; };
    auto blameMovedOf = [&](const Triangle& tri) {
      for (vtkIdType v : tri)
      {
        if (moved(v))
        {
          blamed.push_back(v);
        }
      }
    };

    // Triangles lying flat in the plane: three consecutive contour vertices
    // (Fig. 3(b), and 3(c) where the path closes at p_Pi) are repaired by
    // flipping their third edge; anything else is blamed on its moves.
    std::vector<int> touched;
    for (vtkIdType v : contour)
    {
      for (int t : patch.Star(v))
      {
        touched.push_back(t);
      }
    }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (int t : touched)
    {
      const Triangle tri = patch.Tris[t];
      if (!(onContour(tri[0]) && onContour(tri[1]) && onContour(tri[2])))
      {
        continue;
      }
      if (!this->FlipFlatTriangle(t, position, contour.size(), referenceNormal))
      {
        this->BlameCause = SplitCause::Other;
        const std::size_t before = blamed.size();
        blameMovedOf(tri);
        if (blamed.size() == before)
        {
          return {}; // a triangle of the input lies in the plane: nothing to split
        }
      }
      else
      {
        ++counters.Flipped;
      }
    }
    if (!blamed.empty())
    {
      return {};
    }

    // Folds: every triangle around a moved vertex keeps its orientation and
    // some area.
    for (int t : touched)
    {
      const Triangle& tri = patch.Tris[t];
      const Point3 a = patch.Points[tri[0]], b = patch.Points[tri[1]], c = patch.Points[tri[2]];
      const Point3 normal = TriangleNormal(a, b, c);
      const double longest2 = std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
      const Point3& reference = referenceNormal.at(patch.Source[t]);
      if (!(normal.dot(reference) > 0.0) || !(normal.norm() > 1e-12 * longest2))
      {
        this->BlameCause = SplitCause::Fold;
        const std::size_t before = blamed.size();
        blameMovedOf(tri);
        if (blamed.size() == before)
        {
          return {}; // degenerate without any move: the input's, or beyond repair here
        }
      }
    }
    if (!blamed.empty())
    {
      return {};
    }

    // Every contour edge has one triangle on each side of the plane.
    for (std::size_t k = 0; k < contour.size(); ++k)
    {
      const vtkIdType a = contour[k], b = contour[(k + 1) % contour.size()];
      int sides[2] = { 0, 0 };
      int triangles = 0;
      for (int t : patch.Star(a))
      {
        const Triangle& tri = patch.Tris[t];
        for (int j = 0; j < 3; ++j)
        {
          if (tri[j] == b)
          {
            ++triangles;
            const vtkIdType third = tri[0] != a && tri[0] != b ? tri[0] : (tri[1] != a && tri[1] != b ? tri[1] : tri[2]);
            if (!onContour(third))
            {
              ++sides[this->FrontOfOriginal[third] ? 1 : 0];
            }
          }
        }
      }
      if (triangles != 2 || sides[0] != 1 || sides[1] != 1)
      {
        this->BlameCause = SplitCause::Other;
        blameMovedOf({ a, b, b });
        if (blamed.empty())
        {
          return {}; // nothing left to split: no valid cut here
        }
      }
    }
    if (!blamed.empty())
    {
      return {};
    }
    return contour;
  }

  // Re-triangulates the crossed triangle t around split points on its cut
  // edges (-1: that edge is not split), keeping its orientation.
  void Retriangulate(int t, const CutEdge& entry, vtkIdType onEntry, const CutEdge& exit, vtkIdType onExit)
  {
    Patch& patch = this->ThePatch;
    Triangle tri = patch.Tris[t];
    // The apex is the vertex the two cut edges share.
    const vtkIdType apex =
      (entry.Behind == exit.Behind || entry.Behind == exit.Front) ? entry.Behind : entry.Front;
    while (tri[0] != apex)
    {
      std::rotate(tri.begin(), tri.begin() + 1, tri.end());
    }
    const vtkIdType p = tri[1], q = tri[2];
    auto isEdge = [](const CutEdge& edge, vtkIdType a, vtkIdType b) {
      return (edge.Behind == a && edge.Front == b) || (edge.Behind == b && edge.Front == a);
    };
    // Split points on (apex, p) and (apex, q).
    const vtkIdType xp = isEdge(entry, apex, p) ? onEntry : onExit;
    const vtkIdType xq = isEdge(entry, apex, q) ? onEntry : onExit;
    const vtkIdType source = patch.Source[t];
    if (xp >= 0 && xq >= 0)
    {
      patch.ReplaceTriangle(t, { apex, xp, xq });
      // The quad (xp, p, q, xq): the diagonal that makes the better triangles.
      const std::vector<Point3>& points = patch.Points;
      auto quality = [&](vtkIdType a, vtkIdType b, vtkIdType c) {
        const Point3 u = points[b] - points[a], v = points[c] - points[a], w = points[c] - points[b];
        return u.cross(v).norm() / std::max(1e-300, u.squaredNorm() + v.squaredNorm() + w.squaredNorm());
      };
      if (std::min(quality(xp, p, q), quality(xp, q, xq)) >= std::min(quality(xp, p, xq), quality(p, q, xq)))
      {
        patch.AddTriangle({ xp, p, q }, source);
        patch.AddTriangle({ xp, q, xq }, source);
      }
      else
      {
        patch.AddTriangle({ xp, p, xq }, source);
        patch.AddTriangle({ p, q, xq }, source);
      }
    }
    else if (xp >= 0)
    {
      patch.ReplaceTriangle(t, { apex, xp, q });
      patch.AddTriangle({ xp, p, q }, source);
    }
    else
    {
      patch.ReplaceTriangle(t, { apex, p, xq });
      patch.AddTriangle({ p, q, xq }, source);
    }
  }

  // Triangle t has all three vertices on the contour. If they are three
  // consecutive contour vertices A, B, C, flip the edge A-C (not on the
  // contour) into B-D, where D is across it.
  bool FlipFlatTriangle(int t, const std::unordered_map<vtkIdType, std::size_t>& position, std::size_t length,
    const std::unordered_map<vtkIdType, Point3>& referenceNormal)
  {
    Patch& patch = this->ThePatch;
    const Triangle tri = patch.Tris[t];
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType b = tri[k];
      const std::size_t pb = position.at(b);
      const vtkIdType before = tri[(k + 2) % 3], after = tri[(k + 1) % 3];
      const std::size_t p0 = position.at(before), p1 = position.at(after);
      const bool consecutive = ((p0 + 1) % length == pb && (pb + 1) % length == p1) ||
        ((p1 + 1) % length == pb && (pb + 1) % length == p0);
      if (!consecutive)
      {
        continue;
      }
      // In tri's orientation the triangle reads (b, after, before): the edge
      // to flip is after->before, and across it runs before->after.
      int other = -1;
      if (patch.Neighbour(t, after, before, other) != Patch::Across::Found)
      {
        return false;
      }
      const Triangle& across = patch.Tris[other];
      vtkIdType d = -1;
      for (vtkIdType v : across)
      {
        if (v != after && v != before)
        {
          d = v;
        }
      }
      if (position.count(d) || patch.HasEdge(b, d))
      {
        return false;
      }
      const Triangle first = { b, after, d }, second = { b, d, before };
      const std::vector<Point3>& points = patch.Points;
      for (const Triangle& candidate : { first, second })
      {
        const Point3 normal = TriangleNormal(points[candidate[0]], points[candidate[1]], points[candidate[2]]);
        if (!(normal.dot(referenceNormal.at(patch.Source[t])) > 0.0) ||
          !(normal.dot(referenceNormal.at(patch.Source[other])) > 0.0))
        {
          return false;
        }
      }
      patch.ReplaceTriangle(t, first);
      patch.ReplaceTriangle(other, second);
      return true;
    }
    return false;
  }

  Patch& ThePatch;
  const CutPlane& Plane;
  vtkIdType PlanePoint;
  const std::vector<char>& FrontOfOriginal;
  std::vector<InsertedPoint>& Inserted;
  std::vector<CutEdge> Edges;
  std::vector<int> Triangles;
  std::vector<double> T;
  std::vector<Decision> Decisions;
  std::vector<char> Switched;
  std::vector<SplitCause> Causes;
  SplitCause BlameCause = SplitCause::Other; // of the last failed check
};

// ---------------------------------------------------------------------------
// Union-find over vertices, for the sides: two vertices off the contour that
// share an edge are on the same side.
class DisjointSets
{
public:
  explicit DisjointSets(std::size_t size)
    : Parent(size)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0u);
  }
  vtkIdType Find(vtkIdType v) { return this->Root(static_cast<std::uint32_t>(v)); }
  void Join(vtkIdType a, vtkIdType b)
  {
    const std::uint32_t ra = this->Root(static_cast<std::uint32_t>(a));
    const std::uint32_t rb = this->Root(static_cast<std::uint32_t>(b));
    if (ra != rb)
    {
      this->Parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  }

private:
  std::uint32_t Root(std::uint32_t v)
  {
    while (this->Parent[v] != v)
    {
      this->Parent[v] = this->Parent[this->Parent[v]];
      v = this->Parent[v];
    }
    return v;
  }
  // 32-bit: half the memory traffic of vtkIdType on meshes of any size
  // this runs on (the split refuses more than 2^32 points).
  std::vector<std::uint32_t> Parent;
};

double SampledMeanEdge(const std::vector<Point3>& points, const std::vector<Triangle>& triangles)
{
  const std::size_t step = std::max<std::size_t>(1, triangles.size() / 2000);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t t = 0; t < triangles.size(); t += step)
  {
    const Triangle& tri = triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      sum += (points[tri[k]] - points[tri[(k + 1) % 3]]).norm();
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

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

} // namespace

// The optimizer's patch reaches this many times the farthest point of the
// starting section from p_Pi: room for a tube's section to tilt from 20 to 43
// degrees, or from 40 to 54. Trial planes whose section leaves the patch
// count as infinitely large, so the search stays inside.
constexpr double TiltRoom = 1.3;

// ---------------------------------------------------------------------------
PlaneSplitResult SplitByPlane(const TriangleSurface& surface, const PlaneSplitParameters& parameters)
{
  auto progress = [&](double value) {
    if (parameters.Progress)
    {
      parameters.Progress(value);
    }
  };
  if (surface.Points.empty() || surface.Triangles.empty())
  {
    return Failure("The surface is empty; connect a triangle surface.");
  }
  if (surface.Points.size() >= std::numeric_limits<std::uint32_t>::max() / 2)
  {
    return Failure("The surface has more than two billion points; split it into smaller pieces first.");
  }
  if (!parameters.Origin.allFinite() || !parameters.Normal.allFinite() || !(parameters.Normal.norm() > 0.0))
  {
    return Failure("Normal is zero or not finite; give the plane a direction, for example along the vessel.");
  }
  const Point3 startNormal = parameters.Normal.normalized();

  // One pass over the points: the plane through Origin must meet the
  // surface, and the nearest vertex seeds the search.
  double lowest = Infinity, highest = -Infinity, nearest2 = Infinity;
  vtkIdType nearest = 0;
  // Points no triangle uses (left by an earlier edit of the same index
  // space) take no part.
  std::vector<char> used(surface.Points.size(), 0);
  for (const Triangle& tri : surface.Triangles)
  {
    used[tri[0]] = used[tri[1]] = used[tri[2]] = 1;
  }
  Point3 boxMin = Point3::Constant(Infinity), boxMax = Point3::Constant(-Infinity);
  for (std::size_t v = 0; v < surface.Points.size(); ++v)
  {
    if (!used[v])
    {
      continue;
    }
    const Point3& p = surface.Points[v];
    const double side = startNormal.dot(p - parameters.Origin);
    lowest = std::min(lowest, side);
    highest = std::max(highest, side);
    const double distance2 = (p - parameters.Origin).squaredNorm();
    if (distance2 < nearest2)
    {
      nearest2 = distance2;
      nearest = static_cast<vtkIdType>(v);
    }
    boxMin = boxMin.cwiseMin(p);
    boxMax = boxMax.cwiseMax(p);
  }
  if (lowest > 0.0 || highest < 0.0)
  {
    return Failure("The plane through Origin misses the surface; move Origin onto the vessel or turn Normal.");
  }
  const double diagonal = (boxMax - boxMin).norm();
  progress(0.1);

  double radius =
    std::max({ 3.5 * std::sqrt(nearest2), 3.0 * parameters.RadiusHint, 15.0 * SampledMeanEdge(surface.Points, surface.Triangles) });
  for (;;)
  {
    const bool wholeSurface = radius >= 2.0 * diagonal;
    PlaneSplitResult result;
    result.Points = surface.Points;
    Patch patch(result.Points, surface.Triangles, surface.Points[nearest], wholeSurface ? Infinity : radius);
    auto grow = [&]() { radius *= 2.0; };

    Point3 closest;
    const vtkIdType planePoint = PlacePlanePoint(patch, nearest, parameters.Origin, result.Inserted, closest);
    if (planePoint < 0)
    {
      grow();
      continue;
    }
    const Point3 origin = patch.Points[planePoint];

    // The section with the starting normal: its size tells whether the patch
    // is large enough for the optimizer and whether Origin is near the vessel.
    Section section;
    const TraceStatus traced = TraceSection(
      patch, planePoint, [&](vtkIdType v) { return startNormal.dot(patch.Points[v] - origin) >= 0.0; }, section);
    if (traced == TraceStatus::LeftPatch && !wholeSurface)
    {
      grow();
      continue;
    }
    if (traced != TraceStatus::Closed)
    {
      return Failure(TraceError(traced));
    }
    std::vector<Point3> cuts;
    Point3 centroid = Point3::Zero();
    double extent = 0.0;
    for (const CutEdge& edge : section.Edges)
    {
      cuts.push_back(CutPoint(patch.Points, edge, CutParameter(patch.Points, edge, origin, startNormal)));
      centroid += cuts.back();
      extent = std::max(extent, (cuts.back() - origin).norm());
    }
    centroid /= static_cast<double>(cuts.size());
    if (parameters.OptimizeNormal && TiltRoom * extent > radius && !wholeSurface)
    {
      radius = TiltRoom * extent;
      continue;
    }
    double sectionRadius = 0.0;
    for (const Point3& x : cuts)
    {
      sectionRadius += (x - centroid).norm();
    }
    sectionRadius /= static_cast<double>(cuts.size());
    const double offSurface = (parameters.Origin - closest).norm();
    if (offSurface > 2.0 * sectionRadius)
    {
      std::ostringstream message;
      message << "Origin is " << offSurface << " from the surface, more than twice the radius of the vessel section "
              << "there (" << sectionRadius << "); place it on or inside the vessel.";
      return Failure(message.str());
    }
    progress(0.2);

    Point3 normal = startNormal;
    result.InitialArea = SectionAreaFunction(patch, planePoint, startNormal).Evaluate(startNormal, nullptr);
    if (!std::isfinite(result.InitialArea))
    {
      return Failure("The plane at Origin runs along the wall instead of across the vessel (its section is a sliver); "
                     "turn Normal along the vessel, or connect a centerline.");
    }
    result.Area = result.InitialArea;
    if (parameters.OptimizeNormal)
    {
      const SectionNormal optimum = OptimizeSectionNormal(patch, planePoint, startNormal, parameters.MaximumTilt);
      if (optimum.Area <= result.InitialArea)
      {
        normal = optimum.Normal;
        result.Area = optimum.Area;
      }
      result.OptimizerIterations = optimum.Iterations;
    }
    progress(0.5);

    // The cut itself, with exact side tests. A plane through a vertex
    // where the wall is saddle-shaped pinches the section there (it touches
    // itself), and no choice of moves separates it; a tilt far below any
    // tolerance takes the plane off that vertex.
    CutCounters counters;
    std::vector<char> inFront(patch.Points.size());
    bool needsLargerPatch = false;
    const Point3 tiltAxes[2] = { normal.unitOrthogonal(), normal.cross(normal.unitOrthogonal()) };
    for (int attempt = 0; attempt < CutAttempts && result.Contour.empty() && !needsLargerPatch; ++attempt)
    {
      if (attempt > 0)
      {
        normal = (normal + PinchTilt * attempt * tiltAxes[attempt % 2]).normalized();
      }
      const CutPlane plane = MakeCutPlane(origin, normal, std::max(extent, 1e-300));
      inFront.resize(patch.Points.size());
      for (vtkIdType v : patch.PatchVertices())
      {
        inFront[v] = plane.InFront(patch.Points[v]);
      }
      const TraceStatus exact =
        TraceSection(patch, planePoint, [&](vtkIdType v) { return inFront[v] != 0; }, section);
      if (exact == TraceStatus::LeftPatch)
      {
        needsLargerPatch = true;
        break;
      }
      if (exact != TraceStatus::Closed)
      {
        return Failure(TraceError(exact));
      }
      counters = CutCounters{};
      SectionCutter cutter(patch, plane, planePoint, inFront, result.Inserted);
      result.Contour = cutter.Cut(section, counters);
      needsLargerPatch = result.Contour.empty() && cutter.NeedsLargerPatch;
    }
    if (needsLargerPatch && !wholeSurface)
    {
      grow();
      continue;
    }
    if (result.Contour.empty())
    {
      return Failure("The plane only touches the surface near Origin, or cuts it where no clean contour exists; "
                     "tilt Normal or move Origin.");
    }
    progress(0.7);

    // The edited surface: untouched input triangles, then the patch's.
    std::vector<char> inPatch(surface.Triangles.size(), 0);
    for (vtkIdType source : patch.Source)
    {
      inPatch[source] = 1;
    }
    result.Triangles.reserve(surface.Triangles.size() + result.Inserted.size() * 2 + 8);
    for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
    {
      if (!inPatch[t])
      {
        result.Triangles.push_back(surface.Triangles[t]);
        result.SourceTriangle.push_back(static_cast<vtkIdType>(t));
      }
    }
    result.Triangles.insert(result.Triangles.end(), patch.Tris.begin(), patch.Tris.end());
    result.SourceTriangle.insert(result.SourceTriangle.end(), patch.Source.begin(), patch.Source.end());

    // Sides: the contour cuts the vertex graph; each piece takes the side of
    // the triangles along the contour that reach it.
    const std::size_t pointCount = result.Points.size();
    std::vector<char> onContour(pointCount, 0);
    for (vtkIdType v : result.Contour)
    {
      onContour[v] = 1;
    }
    DisjointSets pieces(pointCount);
    for (const Triangle& tri : result.Triangles)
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
    std::vector<signed char> sideOfPiece(pointCount, -1);
    bool handle = false;
    // Seeds: the third vertices of the two triangles on each contour edge,
    // which the cut checked to lie on opposite sides.
    for (std::size_t k = 0; k < result.Contour.size(); ++k)
    {
      const vtkIdType a = result.Contour[k], b = result.Contour[(k + 1) % result.Contour.size()];
      for (int t : patch.Star(a))
      {
        const Triangle& tri = patch.Tris[t];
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
    if (handle)
    {
      return Failure("The contour through the point nearest to Origin does not separate the surface (it runs around "
                     "a handle or a loop of vessels); move Origin or tilt Normal so that the cut crosses a single "
                     "vessel.");
    }
    result.Side.resize(result.Triangles.size());
    for (std::size_t t = 0; t < result.Triangles.size(); ++t)
    {
      const Triangle& tri = result.Triangles[t];
      const vtkIdType free = !onContour[tri[0]] ? tri[0] : (!onContour[tri[1]] ? tri[1] : tri[2]);
      const signed char side = sideOfPiece[pieces.Find(free)];
      // A piece the contour does not reach (another part of the input) goes
      // by the side of the plane it starts on.
      result.Side[t] = side >= 0 ? static_cast<unsigned char>(side)
                                 : static_cast<unsigned char>(normal.dot(result.Points[free] - origin) >= 0.0);
    }
    result.PlanePoint = origin;
    result.Normal = normal;
    result.MovedVertices = counters.Moved;
    result.SplitEdges = counters.Split;
    result.SplitEdgesForFolds = counters.SplitForFolds;
    result.FlippedEdges = counters.Flipped;
    progress(0.9);
    return result;
  }
}

// ---------------------------------------------------------------------------
namespace
{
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
  for (double radius = 15.0 * SampledMeanEdge(points, triangles);; radius *= 2.0)
  {
    const bool whole = radius >= 2.0 * diagonal;
    Patch patch(working, triangles, points[planePoint], whole ? Infinity : radius);
    bool leftPatch = false;
    auto result = use(patch, leftPatch);
    if (!leftPatch || whole)
    {
      return result;
    }
  }
}
} // namespace

double SectionArea(const TriangleSurface& surface, vtkIdType planePoint, const Point3& normal)
{
  if (planePoint < 0 || planePoint >= static_cast<vtkIdType>(surface.Points.size()) || !(normal.norm() > 0.0))
  {
    return Infinity;
  }
  return WithPatchAround(surface.Points, surface.Triangles, planePoint, [&](const Patch& patch, bool& leftPatch) {
    const Point3 n = normal.normalized();
    const Point3& origin = patch.Points[planePoint];
    Section section;
    const TraceStatus status =
      TraceSection(patch, planePoint, [&](vtkIdType v) { return n.dot(patch.Points[v] - origin) >= 0.0; }, section);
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
  return WithPatchAround(points, triangles, planePoint, [&](const Patch& patch, bool& leftPatch) {
    // The patch must hold the starting section with room to tilt.
    const SectionNormal optimum = OptimizeSectionNormal(patch, planePoint, normal, maximumTilt);
    leftPatch = !std::isfinite(optimum.InitialArea);
    return optimum;
  });
}

} // namespace vi
