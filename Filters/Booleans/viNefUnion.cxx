// The Nef union of vtkJoinBranch, as the paper does it: CGAL's
// Nef_polyhedron_3 unites closed solids only, so the open patch is closed
// into a thin slab (its copy moved a little into the lumen, and walls
// along its rim) and the branch's openings by fans; after the union, the
// faces that lie in a closing part go, and so do the branch's pieces that
// only the slab's underside reached (they are inside the main vessel).
// Nef output has no provenance: each face is found again in the input
// triangle it lies in, each vertex among the inputs' by its exact value.
#include "viLocalUnion.h"

#include <CGAL/Bbox_3.h>
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>
#include <CGAL/box_intersection_d.h>

#include <array>
#include <map>
#include <tuple>

namespace vi
{
namespace
{

using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactPoint = ExactKernel::Point_3;
using ExactMesh = CGAL::Surface_mesh<ExactPoint>;
using Nef = CGAL::Nef_polyhedron_3<ExactKernel>;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

// What an input triangle of the union is.
enum class Part
{
  Patch,
  Branch,
  Closing // the slab's underside and walls, the branch's fans
};

struct InputTriangle
{
  std::array<ExactPoint, 3> Corners;
  Part From = Part::Closing;
  vtkIdType Id = -1; // the join's triangle id (patch, branch)
};

ExactPoint Exact(const Point3& p)
{
  return ExactPoint(p.x(), p.y(), p.z());
}

// A closed mesh from triangles over points; false where they do not close.
bool ClosedMesh(const std::vector<ExactPoint>& points, const std::vector<Triangle>& triangles, ExactMesh& mesh)
{
  std::vector<ExactMesh::Vertex_index> vertices;
  for (const ExactPoint& p : points)
  {
    vertices.push_back(mesh.add_vertex(p));
  }
  for (const Triangle& tri : triangles)
  {
    if (mesh.add_face(vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]) == ExactMesh::null_face())
    {
      return false;
    }
  }
  return CGAL::is_closed(mesh);
}

// The directed rim edges of a local mesh: those no other triangle uses
// the other way.
std::vector<std::array<vtkIdType, 2>> RimEdges(const std::vector<Triangle>& triangles)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  for (const Triangle& tri : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++uses[{ tri[k], tri[(k + 1) % 3] }];
    }
  }
  std::vector<std::array<vtkIdType, 2>> rim;
  for (const auto& use : uses)
  {
    if (uses.find({ use.first.second, use.first.first }) == uses.end())
    {
      rim.push_back({ use.first.first, use.first.second });
    }
  }
  return rim;
}

// The patch closed into a slab of thickness `depth` under it, each part's
// triangles recorded.
bool Slab(const LocalMesh& patch, double depth, ExactMesh& mesh, std::vector<InputTriangle>& parts)
{
  const std::size_t n = patch.Points.size();
  std::vector<Point3> normals(n, Point3::Zero());
  for (const Triangle& tri : patch.Triangles)
  {
    const Point3 normal = TriangleNormal(patch.Points[tri[0]], patch.Points[tri[1]], patch.Points[tri[2]]);
    for (vtkIdType v : tri)
    {
      normals[v] += normal;
    }
  }
  std::vector<ExactPoint> points;
  for (std::size_t v = 0; v < n; ++v)
  {
    points.push_back(Exact(patch.Points[v]));
  }
  for (std::size_t v = 0; v < n; ++v)
  {
    points.push_back(Exact(patch.Points[v] - depth * normals[v].normalized()));
  }
  std::vector<Triangle> triangles;
  auto add = [&](const Triangle& tri, Part from, vtkIdType id) {
    triangles.push_back(tri);
    parts.push_back({ { points[tri[0]], points[tri[1]], points[tri[2]] }, from, id });
  };
  const vtkIdType under = static_cast<vtkIdType>(n);
  for (std::size_t t = 0; t < patch.Triangles.size(); ++t)
  {
    const Triangle& tri = patch.Triangles[t];
    add(tri, Part::Patch, patch.TriangleIds[t]);
    add({ tri[0] + under, tri[2] + under, tri[1] + under }, Part::Closing, -1);
  }
  for (const auto& edge : RimEdges(patch.Triangles))
  {
    const vtkIdType a = edge[0], b = edge[1];
    add({ b, a, a + under }, Part::Closing, -1);
    add({ b, a + under, b + under }, Part::Closing, -1);
  }
  return ClosedMesh(points, triangles, mesh);
}

// The branch closed by a fan at each opening.
bool ClosedBranch(const LocalMesh& branch, ExactMesh& mesh, std::vector<InputTriangle>& parts)
{
  std::vector<ExactPoint> points;
  for (const Point3& p : branch.Points)
  {
    points.push_back(Exact(p));
  }
  std::vector<Triangle> triangles = branch.Triangles;
  for (std::size_t t = 0; t < branch.Triangles.size(); ++t)
  {
    const Triangle& tri = branch.Triangles[t];
    parts.push_back({ { points[tri[0]], points[tri[1]], points[tri[2]] }, Part::Branch, branch.TriangleIds[t] });
  }
  // Rim edges chained into loops, each closed around its centroid.
  std::map<vtkIdType, vtkIdType> next;
  for (const auto& edge : RimEdges(branch.Triangles))
  {
    next[edge[1]] = edge[0]; // the fan runs against the loop's triangles
  }
  while (!next.empty())
  {
    std::vector<vtkIdType> loop;
    vtkIdType v = next.begin()->first;
    while (next.count(v))
    {
      loop.push_back(v);
      const vtkIdType w = next[v];
      next.erase(v);
      v = w;
    }
    Point3 centre = Point3::Zero();
    for (vtkIdType u : loop)
    {
      centre += branch.Points[u];
    }
    const vtkIdType c = static_cast<vtkIdType>(points.size());
    points.push_back(Exact(centre / static_cast<double>(loop.size())));
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      const Triangle tri = { loop[k], loop[(k + 1) % loop.size()], c };
      triangles.push_back(tri);
      parts.push_back({ { points[tri[0]], points[tri[1]], points[tri[2]] }, Part::Closing, -1 });
    }
  }
  return ClosedMesh(points, triangles, mesh);
}

CGAL::Bbox_3 BoxOf(const ExactPoint& a, const ExactPoint& b, const ExactPoint& c)
{
  return a.bbox() + b.bbox() + c.bbox();
}

// Whether the triangle (p, q, r) lies in `in`: coplanar with it and its
// centroid inside it (or on its edge, where two input triangles share it).
bool LiesIn(const ExactPoint& p, const ExactPoint& q, const ExactPoint& r, const InputTriangle& in)
{
  const auto& [a, b, c] = in.Corners;
  if (!CGAL::coplanar(a, b, c, p) || !CGAL::coplanar(a, b, c, q) || !CGAL::coplanar(a, b, c, r))
  {
    return false;
  }
  const ExactPoint m = CGAL::centroid(p, q, r);
  const CGAL::Orientation o = CGAL::coplanar_orientation(a, b, c);
  return CGAL::coplanar_orientation(a, b, m) != -o && CGAL::coplanar_orientation(b, c, m) != -o &&
    CGAL::coplanar_orientation(c, a, m) != -o;
}

double Rounded(const ExactKernel::FT& x)
{
  return CGAL::to_double(CGAL::exact(x));
}

} // namespace

LocalUnion NefUnion(const LocalMesh& patch, const LocalMesh& branch)
{
  LocalUnion result;
  double edge = 0.0;
  for (const Triangle& tri : patch.Triangles)
  {
    edge += (patch.Points[tri[1]] - patch.Points[tri[0]]).norm();
  }
  edge /= static_cast<double>(patch.Triangles.size());
  ExactMesh slab, closedBranch;
  std::vector<InputTriangle> parts;
  // A tenth of an edge: thin beside the vessel, thick beside rounding.
  if (!Slab(patch, 0.1 * edge, slab, parts) || !ClosedBranch(branch, closedBranch, parts))
  {
    result.Error = "The surfaces are not 2-manifold where they meet (an edge of more than two triangles or a pinched "
                   "vertex); repair them first.";
    return result;
  }
  const Nef united = Nef(slab) + Nef(closedBranch);
  ExactMesh mesh;
  CGAL::convert_nef_polyhedron_to_polygon_mesh(united, mesh, true);

  // Each output triangle found in the input triangle it lies in.
  std::vector<Box> inputBoxes, outputBoxes;
  for (std::size_t t = 0; t < parts.size(); ++t)
  {
    inputBoxes.emplace_back(BoxOf(parts[t].Corners[0], parts[t].Corners[1], parts[t].Corners[2]), t);
  }
  std::vector<std::array<ExactMesh::Vertex_index, 3>> faces;
  for (ExactMesh::Face_index f : mesh.faces())
  {
    std::array<ExactMesh::Vertex_index, 3> tri;
    int k = 0;
    for (ExactMesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      tri[k++] = v;
    }
    outputBoxes.emplace_back(BoxOf(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2])), faces.size());
    faces.push_back(tri);
  }
  std::vector<long> inputOf(faces.size(), -1);
  CGAL::box_intersection_d(outputBoxes.begin(), outputBoxes.end(), inputBoxes.begin(), inputBoxes.end(),
    [&](const Box& out, const Box& in) {
      long& found = inputOf[out.info()];
      const auto& tri = faces[out.info()];
      // A closing part wins a tie (a patch face on the slab's wall edge
      // cannot be both).
      if ((found < 0 || parts[in.info()].From == Part::Closing) &&
        LiesIn(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2]), parts[in.info()]))
      {
        found = static_cast<long>(in.info());
      }
    });

  // Branch pieces (joined across branch edges) that meet a patch face.
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> facesOfEdge;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (inputOf[f] < 0)
    {
      result.Degenerate = true; // a face in no input triangle: only at degenerate contact
      return result;
    }
    for (int k = 0; k < 3; ++k)
    {
      std::size_t a = faces[f][k].idx(), b = faces[f][(k + 1) % 3].idx();
      facesOfEdge[{ std::min(a, b), std::max(a, b) }].push_back(f);
    }
  }
  auto partOf = [&](std::size_t f) { return parts[inputOf[f]].From; };
  std::vector<long> piece(faces.size(), -1);
  std::vector<char> pieceMeetsPatch;
  for (std::size_t seed = 0; seed < faces.size(); ++seed)
  {
    if (partOf(seed) != Part::Branch || piece[seed] >= 0)
    {
      continue;
    }
    const long id = static_cast<long>(pieceMeetsPatch.size());
    pieceMeetsPatch.push_back(0);
    std::vector<std::size_t> stack{ seed };
    piece[seed] = id;
    while (!stack.empty())
    {
      const std::size_t f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        std::size_t a = faces[f][k].idx(), b = faces[f][(k + 1) % 3].idx();
        for (std::size_t g : facesOfEdge[{ std::min(a, b), std::max(a, b) }])
        {
          if (partOf(g) == Part::Patch)
          {
            pieceMeetsPatch[id] = 1;
          }
          else if (partOf(g) == Part::Branch && piece[g] < 0)
          {
            piece[g] = id;
            stack.push_back(g);
          }
        }
      }
    }
  }

  // The input points by their exact coordinates (a main point where a
  // branch point coincides with it); other vertices are new.
  std::map<std::tuple<double, double, double>, vtkIdType> inputPoint;
  for (const LocalMesh* local : { &branch, &patch })
  {
    for (std::size_t v = 0; v < local->Points.size(); ++v)
    {
      const Point3& p = local->Points[v];
      inputPoint[{ p.x(), p.y(), p.z() }] = local->PointIds[v];
    }
  }
  std::map<std::size_t, vtkIdType> cornerOf;
  auto corner = [&](ExactMesh::Vertex_index v, vtkIdType inTriangle) {
    auto found = cornerOf.find(v.idx());
    if (found != cornerOf.end())
    {
      return found->second;
    }
    const ExactPoint& p = mesh.point(v);
    const Point3 rounded(Rounded(p.x()), Rounded(p.y()), Rounded(p.z()));
    const auto input = inputPoint.find({ rounded.x(), rounded.y(), rounded.z() });
    vtkIdType id;
    if (input != inputPoint.end() && p == Exact(rounded))
    {
      id = input->second;
    }
    else
    {
      result.NewPoints.push_back(rounded);
      result.NewPointTriangle.push_back(inTriangle);
      id = -static_cast<vtkIdType>(result.NewPoints.size());
    }
    cornerOf.emplace(v.idx(), id);
    return id;
  };
  // New points take the data of a patch triangle they lie on: corners of
  // patch faces first.
  for (int pass = 0; pass < 2; ++pass)
  {
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      const Part from = partOf(f);
      const bool kept = from == Part::Patch || (from == Part::Branch && pieceMeetsPatch[piece[f]]);
      if (!kept || (pass == 0) != (from == Part::Patch))
      {
        continue;
      }
      const InputTriangle& in = parts[inputOf[f]];
      Triangle tri{};
      for (int k = 0; k < 3; ++k)
      {
        tri[k] = corner(faces[f][k], in.Id);
      }
      result.Triangles.push_back(tri);
      result.Source.push_back(in.Id);
      // Unchanged when its corners are the input triangle's own.
      bool same = true;
      for (int k = 0; k < 3; ++k)
      {
        const ExactPoint& p = mesh.point(faces[f][k]);
        same = same && (p == in.Corners[0] || p == in.Corners[1] || p == in.Corners[2]);
      }
      result.New.push_back(same ? 0 : 1);
    }
  }
  if (result.NewPoints.empty())
  {
    result = LocalUnion();
    result.Error = "The branch does not cross the main surface; place it so that its closed end lies inside the main "
                   "vessel and its open end outside.";
  }
  return result;
}

} // namespace vi
