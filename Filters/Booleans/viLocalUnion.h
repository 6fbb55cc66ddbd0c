// The exact boolean of vtkJoinBranch on the two local meshes (the main
// surface's patch and the branch), one translation unit per method, and
// the junction cleanup: everything that includes heavy CGAL headers, kept
// behind a plain interface of doubles and ids.
#ifndef viLocalUnion_h
#define viLocalUnion_h

#include "viTypes.h"

#include <string>
#include <vector>

namespace vi
{

// A piece of one input in the join's index space (main points, then
// branch points; main triangles, then branch triangles).
struct LocalMesh
{
  std::vector<Point3> Points;
  std::vector<vtkIdType> PointIds; // the join's id of each local point
  std::vector<Triangle> Triangles; // local point ids, outward oriented
  std::vector<vtkIdType> TriangleIds;
};

// The union of patch and branch. A triangle's corner k >= 0 is the join's
// point k (bit for bit as the input had it); k < 0 is NewPoints[-k - 1],
// an intersection point rounded from its exact value.
struct LocalUnion
{
  std::vector<Point3> NewPoints;
  std::vector<vtkIdType> NewPointTriangle; // the patch triangle (join id) each new point lies in
  std::vector<Triangle> Triangles;
  std::vector<vtkIdType> Source; // join id of the triangle each lies in
  std::vector<char> New;         // cut by the other surface
  // The two surfaces meet in a vertex, along an edge or in a plane: the
  // caller perturbs the branch and tries again.
  bool Degenerate = false;
  std::string Error; // one sentence; the rest is empty when set
};

// The exact union of `patch` (open, part of a closed or open main surface)
// and `branch`, keeping each patch triangle outside the branch and each
// branch triangle outside the main surface. `patch`'s boundary must not
// meet `branch`.
LocalUnion CorefineUnion(const LocalMesh& patch, const LocalMesh& branch);
LocalUnion NefUnion(const LocalMesh& patch, const LocalMesh& branch);

// Improves the junction of `united` in place: with `collapse`, edge
// collapse, shortest first, of its edges shorter than 0.6 of their side's
// (placed by Garland-Heckbert quadrics, a crease end or a fixed end kept),
// then isotropic remeshing of each side to its edge length, the crease
// held (a seam where main and branch lie in one plane, as at a coplanar
// contact, is no crease), then flips of the edges whose two triangles,
// nearly in one plane, the flip widens; with `smooth`, angle-based
// smoothing. The junction is the new triangles and two rings of triangles
// around them; vertices of other triangles and of the boundaries stay bit
// for bit. `points` holds the join's points (those the
// cleanup moves are updated); triangles with a source below
// `mainTriangles` are the main surface's. Where the cleanup would make the
// union intersect itself, it leaves the union as it was. Returns an error
// sentence, or nothing.
std::string CleanJunction(std::vector<Point3>& points, vtkIdType mainTriangles, LocalUnion& united, bool collapse,
  bool smooth);

} // namespace vi

#endif
