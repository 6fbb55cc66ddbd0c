#include "viLoftedSurface.h"

#include "viBranchLoft.h"
#include "viSurfaceMesh.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>

namespace vi
{
namespace
{
namespace PMP = CGAL::Polygon_mesh_processing;
using EdgeIndex = SurfaceMesh::Edge_index;
using SeamMap = SurfaceMesh::Property_map<EdgeIndex, bool>;

// The union rebuilt with its vertices in lexicographic order and its faces
// sorted: corefinement reports intersections in an order that depends on
// where its boxes lie in memory, so the same union can come out ordered
// otherwise, and the remeshing after it would differ. Ordered by the
// geometry alone, the phantom is reproducible bit for bit.
void Canonicalize(SurfaceMesh& mesh, SeamMap& seam)
{
  auto coordinates = [&mesh](VertexIndex v) {
    const Kernel::Point_3& p = mesh.point(v);
    return std::make_tuple(p.x(), p.y(), p.z());
  };
  std::vector<VertexIndex> order(mesh.vertices().begin(), mesh.vertices().end());
  std::sort(order.begin(), order.end(),
    [&coordinates](VertexIndex a, VertexIndex b) { return coordinates(a) < coordinates(b); });
  std::vector<std::size_t> rank(mesh.num_vertices());
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    rank[order[k].idx()] = k;
  }
  std::vector<std::array<std::size_t, 3>> faces;
  for (FaceIndex f : mesh.faces())
  {
    std::array<std::size_t, 3> face{};
    int k = 0;
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      face[k++] = rank[v.idx()];
    }
    // The same cycle, starting at its smallest vertex.
    std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
    faces.push_back(face);
  }
  std::sort(faces.begin(), faces.end());
  std::set<std::pair<std::size_t, std::size_t>> seamEdges;
  for (EdgeIndex e : mesh.edges())
  {
    if (seam[e])
    {
      seamEdges.insert(std::minmax(rank[mesh.vertex(e, 0).idx()], rank[mesh.vertex(e, 1).idx()]));
    }
  }

  SurfaceMesh ordered;
  ordered.reserve(order.size(), mesh.number_of_edges(), faces.size());
  for (VertexIndex v : order)
  {
    ordered.add_vertex(mesh.point(v));
  }
  for (const auto& face : faces)
  {
    ordered.add_face(VertexIndex(static_cast<SurfaceMesh::size_type>(face[0])),
      VertexIndex(static_cast<SurfaceMesh::size_type>(face[1])),
      VertexIndex(static_cast<SurfaceMesh::size_type>(face[2])));
  }
  mesh = std::move(ordered);
  seam = mesh.add_property_map<EdgeIndex, bool>("e:vi_seam", false).first;
  for (EdgeIndex e : mesh.edges())
  {
    seam[e] = seamEdges.count(std::minmax(mesh.vertex(e, 0).idx(), mesh.vertex(e, 1).idx())) > 0;
  }
}

// The faces within two edges of the seams the unions made: the junction
// triangles corefinement leaves irregular, and a band of loft around them
// so that the remeshed triangles grade into the rings.
std::vector<FaceIndex> SeamPatch(const SurfaceMesh& mesh, const SeamMap& seam)
{
  std::vector<char> near(mesh.num_vertices(), 0);
  std::vector<VertexIndex> front;
  for (EdgeIndex e : mesh.edges())
  {
    if (seam[e])
    {
      for (VertexIndex v : { mesh.vertex(e, 0), mesh.vertex(e, 1) })
      {
        if (!near[v.idx()])
        {
          near[v.idx()] = 1;
          front.push_back(v);
        }
      }
    }
  }
  for (int ring = 0; ring < 2; ++ring)
  {
    std::vector<VertexIndex> next;
    for (VertexIndex v : front)
    {
      for (VertexIndex w : CGAL::vertices_around_target(mesh.halfedge(v), mesh))
      {
        if (!near[w.idx()])
        {
          near[w.idx()] = 1;
          next.push_back(w);
        }
      }
    }
    front = std::move(next);
  }
  std::vector<FaceIndex> patch;
  for (FaceIndex f : mesh.faces())
  {
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      if (near[v.idx()])
      {
        patch.push_back(f);
        break;
      }
    }
  }
  return patch;
}

// Whether a point lies in an opening's plane, on its disc: the caps the
// tubes were closed with there, which no union touches.
bool OnOpeningDisc(const PhantomOpening& opening, const Point3& p)
{
  const Point3 offset = p - opening.Center;
  return std::abs(opening.InwardNormal.dot(offset)) <= 1e-9 * opening.Radius &&
    offset.norm() <= 1.5 * opening.Radius;
}

// The mesh as a surface without the triangles on an opening's disc, with
// only the points its triangles use.
TriangleSurface OpenAtOpenings(const SurfaceMesh& mesh, const std::vector<PhantomOpening>& openings)
{
  TriangleSurface surface;
  std::vector<vtkIdType> id(mesh.num_vertices(), -1);
  for (FaceIndex f : mesh.faces())
  {
    std::array<VertexIndex, 3> corners;
    std::array<Point3, 3> points;
    int k = 0;
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      const Kernel::Point_3& p = mesh.point(v);
      corners[k] = v;
      points[k++] = Point3(p.x(), p.y(), p.z());
    }
    const bool cap = std::any_of(openings.begin(), openings.end(), [&points](const PhantomOpening& o) {
      return OnOpeningDisc(o, points[0]) && OnOpeningDisc(o, points[1]) && OnOpeningDisc(o, points[2]);
    });
    if (cap)
    {
      continue;
    }
    Triangle triangle{};
    for (int c = 0; c < 3; ++c)
    {
      vtkIdType& i = id[corners[c].idx()];
      if (i < 0)
      {
        i = static_cast<vtkIdType>(surface.Points.size());
        surface.Points.push_back(points[c]);
      }
      triangle[c] = i;
    }
    surface.Triangles.push_back(triangle);
  }
  return surface;
}

} // namespace

TriangleSurface LoftPhantomSurface(const PhantomDescription& description, double spacing, double aspect,
  std::string& error, const ProgressCallback& progress)
{
  SurfaceMesh united;
  SeamMap seam;
  double seamSpacing = std::numeric_limits<double>::infinity();
  const std::size_t count = description.Branches.size();
  for (std::size_t b = 0; b < count; ++b)
  {
    const PhantomBranch& branch = description.Branches[b];
    seamSpacing = std::min(seamSpacing, LoftCircumferentialSpacing(branch, spacing));
    SurfaceMesh tube;
    if (!ToSurfaceMesh(LoftBranch(branch, spacing, aspect), b == 0 ? united : tube, error))
    {
      error = "Branch " + std::to_string(b) + " could not be lofted (" + error + "); use a smaller VoxelSize.";
      return TriangleSurface{};
    }
    if (b == 0)
    {
      seam = united.add_property_map<EdgeIndex, bool>("e:vi_seam", false).first;
      continue;
    }
    // A child starts inside its parent, so every union has a seam.
    if (!PMP::corefine_and_compute_union(united, tube, united, CGAL::parameters::default_values(),
          CGAL::parameters::default_values(), CGAL::parameters::edge_is_constrained_map(seam)))
    {
      error = "The lofted branch " + std::to_string(b) +
        " could not be united with its parent (the tubes do not bound volumes); use a smaller VoxelSize.";
      return TriangleSurface{};
    }
    Canonicalize(united, seam);
    if (progress)
    {
      progress(0.8 * b / count);
    }
  }
  if (count > 1)
  {
    // The seams keep their crease (constrained edges are split and
    // collapsed along it, never flipped or smoothed off it).
    PMP::isotropic_remeshing(SeamPatch(united, seam), seamSpacing, united,
      CGAL::parameters::number_of_iterations(3).edge_is_constrained_map(seam).protect_constraints(false));
  }
  return OpenAtOpenings(united, description.Openings);
}

} // namespace vi
