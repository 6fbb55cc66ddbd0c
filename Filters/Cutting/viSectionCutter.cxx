#include "viSectionCutter.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace vi
{
namespace
{

// Where the nearer end of a cut edge cannot be moved for a reason other than
// a fold (the path would visit it twice, or it leaves a flat triangle no flip
// repairs), the other end is moved instead if it moves at most this fraction
// of the edge (so that it does not land on the first); otherwise the edge is
// split.
constexpr double MaximumFarMove = 0.9;

} // namespace

// What one Apply builds, step by step.
struct SectionCutter::Attempt
{
  // Each chosen vertex (but p_Pi) and where it goes.
  std::unordered_map<vtkIdType, Point3> Target;
  // By source triangle, its normal before anything moved: a triangle next
  // to the cut may turn, but not by 90 degrees or more.
  std::unordered_map<vtkIdType, Point3> ReferenceNormal;
  std::vector<vtkIdType> ContourPoint; // per cut edge: its chosen or inserted vertex
  // Moved vertices; a vertex already on the plane is chosen but not moved,
  // and, like p_Pi, never blamed.
  std::unordered_set<vtkIdType> Displaced;
  std::vector<vtkIdType> Contour; // the path, each vertex once
  std::unordered_map<vtkIdType, std::size_t> Position; // in Contour
  std::vector<int> Touched; // the triangles around the contour, sorted

  bool OnContour(vtkIdType v) const { return this->Position.count(v) > 0; }
};

SectionCutter::SectionCutter(SurfacePatch& patch, const ExactPlane& plane, vtkIdType planePoint,
  const std::vector<char>& frontOfOriginal, std::vector<InsertedPoint>& inserted)
  : Patch(patch)
  , Plane(plane)
  , PlanePoint(planePoint)
  , FrontOfOriginal(frontOfOriginal)
  , Inserted(inserted)
{
}

std::vector<vtkIdType> SectionCutter::Cut(const Section& section, CutCounters& counters)
{
  this->Edges = section.Edges;
  this->Triangles = section.Triangles;
  this->ChooseNearerEnds();
  const std::size_t count = this->Edges.size();
  const std::size_t checkpoint = this->Patch.Checkpoint();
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
    if (this->LargerPatchNeeded)
    {
      break;
    }
    this->TakeBack(checkpoint, insertedBefore);
    counters = CutCounters{};
    if (!this->ReconsiderBlamed(blamed))
    {
      break;
    }
  }
  this->TakeBack(checkpoint, insertedBefore);
  return {};
}

// ---------------------------------------------------------------------------
// Deciding.

// The nearer end of every cut edge moves, as in the paper; p_Pi stays where
// it is.
void SectionCutter::ChooseNearerEnds()
{
  const std::size_t count = this->Edges.size();
  this->T.resize(count);
  this->Decisions.resize(count);
  this->Switched.assign(count, 0);
  this->Causes.assign(count, SplitCause::None);
  for (std::size_t i = 0; i < count; ++i)
  {
    this->T[i] = CutParameter(this->Patch.Points(), this->Edges[i], this->Plane.Origin(), this->Plane.Normal());
    const CutEdge& edge = this->Edges[i];
    if (edge.Behind == this->PlanePoint || edge.Front == this->PlanePoint)
    {
      this->Decisions[i] = edge.Behind == this->PlanePoint ? Decision::MoveBehind : Decision::MoveFront;
    }
    else
    {
      this->Decisions[i] = this->T[i] <= 0.5 ? Decision::MoveBehind : Decision::MoveFront;
    }
  }
}

vtkIdType SectionCutter::Chosen(std::size_t i) const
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

// Moves the edge's other end instead, once, unless it would land almost on
// the near one.
bool SectionCutter::TrySwitch(std::size_t i)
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
bool SectionCutter::CanSplit(std::size_t i) const
{
  const std::vector<Point3>& points = this->Patch.Points();
  const Point3 cut = CutPoint(points, this->Edges[i], this->T[i]);
  return cut != points[this->Edges[i].Behind] && cut != points[this->Edges[i].Front];
}

// A fold is what the split is for; anything else first tries the edge's
// other end, which is still a move. True if the decision changed.
bool SectionCutter::SwitchOrSplit(std::size_t i, SplitCause cause)
{
  if (cause != SplitCause::Fold && this->TrySwitch(i))
  {
    return true;
  }
  if (this->CanSplit(i))
  {
    this->Decisions[i] = Decision::Split;
    this->Causes[i] = cause;
    return true;
  }
  return false;
}

// The first edge that begins a run of edges choosing the same vertex, so
// that no run wraps around the end; the edge count if a single vertex is
// chosen throughout.
std::size_t SectionCutter::FirstRunStart() const
{
  const std::size_t count = this->Edges.size();
  std::size_t start = 0;
  while (start < count && this->Chosen(start) >= 0 && this->Chosen(start) == this->Chosen((start + count - 1) % count))
  {
    ++start;
  }
  return start;
}

// The path may pass a vertex once: a vertex chosen by two runs of cut edges
// that are not consecutive would be visited twice. Later runs take the other
// end of their edges once, then split. True if anything changed. p_Pi
// visited twice (the section passes its star twice) is left for the checks
// after the edit, which report it.
bool SectionCutter::SeparateRuns()
{
  const std::size_t count = this->Edges.size();
  const std::size_t start = this->FirstRunStart();
  if (start == count)
  {
    return false; // a single vertex chosen throughout: caught as a tangent plane later
  }
  std::unordered_map<vtkIdType, int> runs;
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
    if (runs[chosen] > 1 && chosen != this->PlanePoint && this->SwitchOrSplit(i, SplitCause::Revisit))
    {
      changed = true;
    }
  }
  return changed;
}

// After a failed check: every edge whose chosen vertex was blamed changes
// its decision. False if none could.
bool SectionCutter::ReconsiderBlamed(const std::vector<vtkIdType>& blamed)
{
  bool changed = false;
  for (std::size_t i = 0; i < this->Edges.size(); ++i)
  {
    const vtkIdType chosen = this->Chosen(i);
    if (chosen >= 0 && std::find(blamed.begin(), blamed.end(), chosen) != blamed.end() &&
      this->SwitchOrSplit(i, this->BlameCause))
    {
      changed = true;
    }
  }
  return changed;
}

void SectionCutter::TakeBack(std::size_t checkpoint, std::size_t insertedBefore)
{
  this->Patch.Undo(checkpoint);
  this->Inserted.resize(insertedBefore);
}

// ---------------------------------------------------------------------------
// Editing. On a failed check Apply lists the moved vertices to blame and
// leaves the edit for Cut to undo.
std::vector<vtkIdType> SectionCutter::Apply(std::vector<vtkIdType>& blamed, CutCounters& counters)
{
  Attempt attempt;
  if (!this->ChooseMoveTargets(attempt))
  {
    return {};
  }
  this->RememberReferenceNormals(attempt);
  this->InsertSplitPoints(attempt, counters);
  this->RetriangulateCrossedTriangles(attempt);
  this->MoveChosenVertices(attempt, counters);
  if (!this->TraceContour(attempt))
  {
    return {}; // the plane only touches the surface
  }
  if (!this->CheckSimplePath(attempt, blamed) || !this->RepairFlatTriangles(attempt, blamed, counters) ||
    !this->CheckFolds(attempt, blamed) || !this->CheckContourSides(attempt, blamed))
  {
    return {};
  }
  return attempt.Contour;
}

// Each chosen vertex goes to the nearest of its edges' cut points. False
// (and LargerPatchNeeded) when one of them has triangles outside the patch.
bool SectionCutter::ChooseMoveTargets(Attempt& attempt)
{
  const std::vector<Point3>& points = this->Patch.Points();
  for (std::size_t i = 0; i < this->Edges.size(); ++i)
  {
    const vtkIdType chosen = this->Chosen(i);
    if (chosen < 0 || chosen == this->PlanePoint)
    {
      continue;
    }
    if (!this->Patch.HasCompleteStar(chosen))
    {
      this->LargerPatchNeeded = true;
      return false;
    }
    const Point3 cut = CutPoint(points, this->Edges[i], this->T[i]);
    auto found = attempt.Target.find(chosen);
    if (found == attempt.Target.end() ||
      (cut - points[chosen]).squaredNorm() < (found->second - points[chosen]).squaredNorm())
    {
      attempt.Target[chosen] = cut;
    }
  }
  return true;
}

// The normals, before anything moves, of the triangles around every vertex
// that may move or be split next to; where several patch triangles share a
// source, the first one met stands for it.
void SectionCutter::RememberReferenceNormals(Attempt& attempt) const
{
  const std::vector<Point3>& points = this->Patch.Points();
  const std::vector<Triangle>& triangles = this->Patch.Triangles();
  auto rememberStar = [&](vtkIdType v) {
    for (int t : this->Patch.Star(v))
    {
      const Triangle& tri = triangles[t];
      attempt.ReferenceNormal.emplace(
        this->Patch.Sources()[t], TriangleNormal(points[tri[0]], points[tri[1]], points[tri[2]]));
    }
  };
  for (const auto& move : attempt.Target)
  {
    rememberStar(move.first);
  }
  for (const CutEdge& edge : this->Edges)
  {
    rememberStar(edge.Behind);
    rememberStar(edge.Front);
  }
}

// One new vertex per split edge, with the weights of its edge's ends.
void SectionCutter::InsertSplitPoints(Attempt& attempt, CutCounters& counters)
{
  const std::size_t count = this->Edges.size();
  attempt.ContourPoint.assign(count, -1);
  for (std::size_t i = 0; i < count; ++i)
  {
    attempt.ContourPoint[i] = this->Chosen(i);
    if (this->Decisions[i] == Decision::Split)
    {
      const CutEdge& edge = this->Edges[i];
      attempt.ContourPoint[i] = this->Patch.AddVertex(CutPoint(this->Patch.Points(), edge, this->T[i]));
      InsertedPoint origins;
      origins.From = { edge.Behind, edge.Front };
      origins.Weights = { 1.0 - this->T[i], this->T[i] };
      this->Inserted.push_back(origins);
      ++counters.Split;
    }
  }
}

// Each crossed triangle with a split point on one of its two cut edges is
// re-triangulated around them.
void SectionCutter::RetriangulateCrossedTriangles(const Attempt& attempt)
{
  const std::size_t count = this->Edges.size();
  for (std::size_t i = 0; i < count; ++i)
  {
    const std::size_t next = (i + 1) % count;
    const vtkIdType first = this->Decisions[i] == Decision::Split ? attempt.ContourPoint[i] : -1;
    const vtkIdType second = this->Decisions[next] == Decision::Split ? attempt.ContourPoint[next] : -1;
    if (first >= 0 || second >= 0)
    {
      this->Retriangulate(this->Triangles[i], this->Edges[i], first, this->Edges[next], second);
    }
  }
}

// Re-triangulates the crossed triangle t around split points on its cut
// edges (-1: that edge is not split), keeping its orientation.
void SectionCutter::Retriangulate(int t, const CutEdge& entry, vtkIdType onEntry, const CutEdge& exit, vtkIdType onExit)
{
  SurfacePatch& patch = this->Patch;
  Triangle tri = patch.Triangles()[t];
  // The apex is the vertex the two cut edges share.
  const vtkIdType apex = (entry.Behind == exit.Behind || entry.Behind == exit.Front) ? entry.Behind : entry.Front;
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
  const vtkIdType source = patch.Sources()[t];
  if (xp >= 0 && xq >= 0)
  {
    patch.ReplaceTriangle(t, { apex, xp, xq });
    // The quad (xp, p, q, xq): the diagonal that makes the better triangles.
    const std::vector<Point3>& points = patch.Points();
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

void SectionCutter::MoveChosenVertices(Attempt& attempt, CutCounters& counters)
{
  for (const auto& move : attempt.Target)
  {
    if (move.second != this->Patch.Points()[move.first])
    {
      attempt.Displaced.insert(move.first);
      this->Patch.MoveVertex(move.first, move.second);
      ++counters.Moved;
    }
  }
}

// The path, without repeats of a vertex chosen by consecutive edges. False
// when fewer than three vertices remain.
bool SectionCutter::TraceContour(Attempt& attempt) const
{
  std::vector<vtkIdType>& contour = attempt.Contour;
  for (vtkIdType v : attempt.ContourPoint)
  {
    if (contour.empty() || contour.back() != v)
    {
      contour.push_back(v);
    }
  }
  while (contour.size() > 1 && contour.back() == contour.front())
  {
    contour.pop_back();
  }
  return contour.size() >= 3;
}

// ---------------------------------------------------------------------------
// Checking.

// The path visits each vertex once; a second visit blames the vertex (it
// was chosen twice, or it is p_Pi).
bool SectionCutter::CheckSimplePath(Attempt& attempt, std::vector<vtkIdType>& blamed)
{
  for (std::size_t k = 0; k < attempt.Contour.size(); ++k)
  {
    if (!attempt.Position.emplace(attempt.Contour[k], k).second)
    {
      blamed.push_back(attempt.Contour[k]);
      this->BlameCause = SplitCause::Revisit;
    }
  }
  if (!blamed.empty())
  {
    return false;
  }
  const SurfacePatch& patch = this->Patch;
  for (vtkIdType v : attempt.Contour)
  {
    for (int t : patch.Star(v))
    {
      attempt.Touched.push_back(t);
    }
  }
  std::sort(attempt.Touched.begin(), attempt.Touched.end());
  attempt.Touched.erase(std::unique(attempt.Touched.begin(), attempt.Touched.end()), attempt.Touched.end());
  return true;
}

void SectionCutter::BlameMovedOf(const Attempt& attempt, const Triangle& triangle, std::vector<vtkIdType>& blamed) const
{
  for (vtkIdType v : triangle)
  {
    if (attempt.Displaced.count(v) > 0)
    {
      blamed.push_back(v);
    }
  }
}

// Triangles lying flat in the plane: three consecutive contour vertices
// (Fig. 3(b), and 3(c) where the path closes at p_Pi) are repaired by
// flipping their third edge; anything else is blamed on its moves.
bool SectionCutter::RepairFlatTriangles(const Attempt& attempt, std::vector<vtkIdType>& blamed, CutCounters& counters)
{
  for (int t : attempt.Touched)
  {
    const Triangle tri = this->Patch.Triangles()[t];
    if (!(attempt.OnContour(tri[0]) && attempt.OnContour(tri[1]) && attempt.OnContour(tri[2])))
    {
      continue;
    }
    if (this->FlipFlatTriangle(t, attempt))
    {
      ++counters.Flipped;
      continue;
    }
    this->BlameCause = SplitCause::Other;
    const std::size_t before = blamed.size();
    this->BlameMovedOf(attempt, tri, blamed);
    if (blamed.size() == before)
    {
      return false; // a triangle of the input lies in the plane: nothing to split
    }
  }
  return blamed.empty();
}

// Triangle t has all three vertices on the contour. If they are three
// consecutive contour vertices A, B, C, flip the edge A-C (not on the
// contour) into B-D, where D is across it.
bool SectionCutter::FlipFlatTriangle(int t, const Attempt& attempt)
{
  SurfacePatch& patch = this->Patch;
  const std::size_t length = attempt.Contour.size();
  const Triangle tri = patch.Triangles()[t];
  for (int k = 0; k < 3; ++k)
  {
    const vtkIdType b = tri[k];
    const std::size_t pb = attempt.Position.at(b);
    const vtkIdType before = tri[(k + 2) % 3], after = tri[(k + 1) % 3];
    const std::size_t p0 = attempt.Position.at(before), p1 = attempt.Position.at(after);
    const bool consecutive = ((p0 + 1) % length == pb && (pb + 1) % length == p1) ||
      ((p1 + 1) % length == pb && (pb + 1) % length == p0);
    if (!consecutive)
    {
      continue;
    }
    // In tri's orientation the triangle reads (b, after, before): the edge
    // to flip is after->before, and across it runs before->after.
    int other = -1;
    if (patch.Neighbour(t, after, before, other) != SurfacePatch::Across::Found)
    {
      return false;
    }
    vtkIdType d = -1;
    for (vtkIdType v : patch.Triangles()[other])
    {
      if (v != after && v != before)
      {
        d = v;
      }
    }
    if (attempt.OnContour(d) || patch.HasEdge(b, d))
    {
      return false;
    }
    const Triangle first = { b, after, d }, second = { b, d, before };
    const std::vector<Point3>& points = patch.Points();
    for (const Triangle& candidate : { first, second })
    {
      const Point3 normal = TriangleNormal(points[candidate[0]], points[candidate[1]], points[candidate[2]]);
      if (!(normal.dot(attempt.ReferenceNormal.at(patch.Sources()[t])) > 0.0) ||
        !(normal.dot(attempt.ReferenceNormal.at(patch.Sources()[other])) > 0.0))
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

// Folds: every triangle around the contour keeps its orientation and some
// area.
bool SectionCutter::CheckFolds(const Attempt& attempt, std::vector<vtkIdType>& blamed)
{
  const std::vector<Point3>& points = this->Patch.Points();
  for (int t : attempt.Touched)
  {
    const Triangle& tri = this->Patch.Triangles()[t];
    const Point3 a = points[tri[0]], b = points[tri[1]], c = points[tri[2]];
    const Point3 normal = TriangleNormal(a, b, c);
    const double longest2 = std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
    const Point3& reference = attempt.ReferenceNormal.at(this->Patch.Sources()[t]);
    if (!(normal.dot(reference) > 0.0) || !(normal.norm() > 1e-12 * longest2))
    {
      this->BlameCause = SplitCause::Fold;
      const std::size_t before = blamed.size();
      this->BlameMovedOf(attempt, tri, blamed);
      if (blamed.size() == before)
      {
        return false; // degenerate without any move: the input's, or beyond repair here
      }
    }
  }
  return blamed.empty();
}

// Every contour edge has one triangle on each side of the plane.
bool SectionCutter::CheckContourSides(const Attempt& attempt, std::vector<vtkIdType>& blamed)
{
  const std::vector<vtkIdType>& contour = attempt.Contour;
  for (std::size_t k = 0; k < contour.size(); ++k)
  {
    const vtkIdType a = contour[k], b = contour[(k + 1) % contour.size()];
    int sides[2] = { 0, 0 };
    int triangles = 0;
    for (int t : this->Patch.Star(a))
    {
      const Triangle& tri = this->Patch.Triangles()[t];
      for (int j = 0; j < 3; ++j)
      {
        if (tri[j] == b)
        {
          ++triangles;
          const vtkIdType third = tri[0] != a && tri[0] != b ? tri[0] : (tri[1] != a && tri[1] != b ? tri[1] : tri[2]);
          if (!attempt.OnContour(third))
          {
            ++sides[this->FrontOfOriginal[third] ? 1 : 0];
          }
        }
      }
    }
    if (triangles != 2 || sides[0] != 1 || sides[1] != 1)
    {
      this->BlameCause = SplitCause::Other;
      this->BlameMovedOf(attempt, { a, b, b }, blamed);
      if (blamed.empty())
      {
        return false; // nothing left to split: no valid cut here
      }
    }
  }
  return blamed.empty();
}

} // namespace vi
