// The corefinement union of vtkJoinBranch: both local meshes corefined in
// exact arithmetic (so that the intersection polylines are exact and each
// intersection point is one point of both meshes), split into pieces along
// the polylines, and each piece kept or dropped by which side of the other
// surface it leaves the polyline on.
#include "viLocalUnion.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <unordered_map>

namespace vi
{
namespace
{

namespace PMP = CGAL::Polygon_mesh_processing;
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactPoint = ExactKernel::Point_3;
using ExactMesh = CGAL::Surface_mesh<ExactPoint>;
using VertexIndex = ExactMesh::Vertex_index;
using FaceIndex = ExactMesh::Face_index;
using HalfedgeIndex = ExactMesh::Halfedge_index;
using EdgeIndex = ExactMesh::Edge_index;
constexpr std::size_t NoNode = std::numeric_limits<std::size_t>::max();

// One local mesh in exact arithmetic, with where each element came from.
struct ExactLocal
{
  ExactMesh Mesh;
  ExactMesh::Property_map<VertexIndex, vtkIdType> PointId;    // -1: an intersection point
  ExactMesh::Property_map<VertexIndex, std::size_t> Node;     // the intersection point it is
  ExactMesh::Property_map<FaceIndex, vtkIdType> TriangleId;   // the input triangle it lies in
  ExactMesh::Property_map<FaceIndex, bool> Cut;               // made by the corefinement
  ExactMesh::Property_map<EdgeIndex, bool> OnIntersection;    // on an intersection polyline
  std::unordered_map<std::size_t, VertexIndex> VertexOfNode;
};

bool BuildExact(const LocalMesh& local, ExactLocal& exact)
{
  ExactMesh& mesh = exact.Mesh;
  exact.PointId = mesh.add_property_map<VertexIndex, vtkIdType>("v:vi_point", -1).first;
  exact.Node = mesh.add_property_map<VertexIndex, std::size_t>("v:vi_node", NoNode).first;
  exact.TriangleId = mesh.add_property_map<FaceIndex, vtkIdType>("f:vi_triangle", -1).first;
  exact.Cut = mesh.add_property_map<FaceIndex, bool>("f:vi_cut", false).first;
  exact.OnIntersection = mesh.add_property_map<EdgeIndex, bool>("e:vi_intersection", false).first;
  std::vector<VertexIndex> vertices(local.Points.size());
  for (std::size_t i = 0; i < local.Points.size(); ++i)
  {
    const Point3& p = local.Points[i];
    vertices[i] = mesh.add_vertex(ExactPoint(p.x(), p.y(), p.z()));
    exact.PointId[vertices[i]] = local.PointIds[i];
  }
  for (std::size_t t = 0; t < local.Triangles.size(); ++t)
  {
    const Triangle& tri = local.Triangles[t];
    const FaceIndex f = mesh.add_face(vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]);
    if (f == ExactMesh::null_face())
    {
      return false;
    }
    exact.TriangleId[f] = local.TriangleIds[t];
  }
  return true;
}

// Carries each input triangle's id to the triangles corefinement splits it
// into, records the intersection points, and notices degenerate contact:
// an intersection point that is a vertex of either mesh or lies on an edge
// of both, and coplanar triangles.
struct CorefinementState
{
  ExactLocal* Locals[2] = { nullptr, nullptr };
  vtkIdType SplitTriangle = -1;
  bool Degenerate = false;
  ExactLocal& Of(const ExactMesh& mesh) const { return &mesh == &this->Locals[0]->Mesh ? *this->Locals[0] : *this->Locals[1]; }
};

struct ProvenanceVisitor : PMP::Corefinement::Default_visitor<ExactMesh>
{
  CorefinementState* State = nullptr;

  void before_subface_creations(FaceIndex split, ExactMesh& mesh)
  {
    ExactLocal& local = this->State->Of(mesh);
    this->State->SplitTriangle = local.TriangleId[split];
    local.Cut[split] = true;
  }
  void after_subface_created(FaceIndex created, ExactMesh& mesh)
  {
    ExactLocal& local = this->State->Of(mesh);
    local.TriangleId[created] = this->State->SplitTriangle;
    local.Cut[created] = true;
  }
  void new_vertex_added(std::size_t node, VertexIndex v, const ExactMesh& mesh)
  {
    ExactLocal& local = this->State->Of(mesh);
    local.Node[v] = node;
    local.VertexOfNode[node] = v;
  }
  void intersection_point_detected(std::size_t, int type, HalfedgeIndex, HalfedgeIndex, const ExactMesh&,
    const ExactMesh&, bool targetOnPlane, bool sourceOnPlane)
  {
    // type: 0 on a vertex, 1 on an edge, 2 inside a face of the other mesh.
    if (type != 2 || targetOnPlane || sourceOnPlane)
    {
      this->State->Degenerate = true;
    }
  }
  void start_handling_intersection_of_coplanar_faces(std::size_t count) const
  {
    if (count > 0)
    {
      this->State->Degenerate = true;
    }
  }
};

enum class Side
{
  Outside,
  Inside,
  Undecided,     // on the other surface's plane there: degenerate contact
  OtherBoundary  // the intersection reaches the other surface's boundary
};

// Which side of `other` the triangle `face` of `mesh` leaves the
// intersection edge `h` (a halfedge of `face`) on. The other mesh holds the
// same edge between the same intersection points, with one triangle on
// each side: locally its solid is the wedge between their planes, convex
// (the intersection of the two inner half-spaces) or reflex (their union).
Side SideAtIntersection(const ExactLocal& local, HalfedgeIndex h, const ExactLocal& other)
{
  const ExactMesh& mesh = local.Mesh;
  const ExactMesh& otherMesh = other.Mesh;
  const auto u = other.VertexOfNode.find(local.Node[mesh.source(h)]);
  const auto v = other.VertexOfNode.find(local.Node[mesh.target(h)]);
  if (u == other.VertexOfNode.end() || v == other.VertexOfNode.end())
  {
    return Side::Undecided;
  }
  const auto found = CGAL::halfedge(u->second, v->second, otherMesh);
  if (!found.second)
  {
    return Side::Undecided;
  }
  const HalfedgeIndex g = found.first;
  const FaceIndex f1 = otherMesh.face(g);
  const FaceIndex f2 = otherMesh.face(otherMesh.opposite(g));
  const ExactPoint& p = mesh.point(mesh.target(mesh.next(h)));
  auto sideOfFace = [&](HalfedgeIndex e, const ExactPoint& q) {
    return CGAL::orientation(otherMesh.point(otherMesh.source(e)), otherMesh.point(otherMesh.target(e)),
      otherMesh.point(otherMesh.target(otherMesh.next(e))), q);
  };
  if (f1 == ExactMesh::null_face() || f2 == ExactMesh::null_face())
  {
    return Side::OtherBoundary;
  }
  const CGAL::Orientation s1 = sideOfFace(g, p);
  const CGAL::Orientation s2 = sideOfFace(otherMesh.opposite(g), p);
  if (s1 == CGAL::COPLANAR || s2 == CGAL::COPLANAR)
  {
    return Side::Undecided;
  }
  // Two pieces of one input triangle lie in one plane, exactly; the
  // predicate would say so only after falling back to exact arithmetic on
  // constructed points, the costliest call of the union.
  const bool onePlane = other.TriangleId[f1] >= 0 && other.TriangleId[f1] == other.TriangleId[f2];
  const CGAL::Orientation bend = onePlane
    ? CGAL::COPLANAR
    : sideOfFace(g, otherMesh.point(otherMesh.target(otherMesh.next(otherMesh.opposite(g)))));
  bool outside = false;
  if (bend == CGAL::NEGATIVE)
  {
    outside = s1 == CGAL::POSITIVE || s2 == CGAL::POSITIVE; // convex edge
  }
  else if (bend == CGAL::POSITIVE)
  {
    outside = s1 == CGAL::POSITIVE && s2 == CGAL::POSITIVE; // reflex edge
  }
  else
  {
    outside = s1 == CGAL::POSITIVE; // flat: both planes are one
  }
  return outside ? Side::Outside : Side::Inside;
}

// The other mesh closed by a fan at each boundary loop, for the pieces that
// meet no intersection polyline.
ExactMesh ClosedCopy(const ExactMesh& mesh)
{
  ExactMesh closed = mesh;
  std::vector<HalfedgeIndex> borders;
  PMP::extract_boundary_cycles(closed, std::back_inserter(borders));
  for (HalfedgeIndex start : borders)
  {
    std::vector<VertexIndex> loop;
    HalfedgeIndex h = start;
    do
    {
      loop.push_back(closed.target(h));
      h = closed.next(h);
    } while (h != start);
    ExactKernel::Vector_3 sum(0, 0, 0);
    for (VertexIndex v : loop)
    {
      sum = sum + (closed.point(v) - CGAL::ORIGIN);
    }
    const VertexIndex centre = closed.add_vertex(CGAL::ORIGIN + sum / static_cast<double>(loop.size()));
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      // A border halfedge runs the way a triangle on its side must.
      closed.add_face(loop[k], loop[(k + 1) % loop.size()], centre);
    }
  }
  return closed;
}

enum class Verdict
{
  Classified,
  Degenerate,
  OtherBoundary
};

// For each piece (faces joined across edges off the polylines) whether it
// lies outside the other surface.
Verdict ClassifyPieces(ExactLocal& local, const ExactLocal& other, std::vector<char>& keep)
{
  ExactMesh& mesh = local.Mesh;
  auto pieceOf = mesh.add_property_map<FaceIndex, std::size_t>("f:vi_piece", 0).first;
  const std::size_t pieces =
    PMP::connected_components(mesh, pieceOf, CGAL::parameters::edge_is_constrained_map(local.OnIntersection));
  std::vector<int> vote(pieces, 0); // +1 outside, -1 inside, 2 conflicting
  for (EdgeIndex e : mesh.edges())
  {
    if (!local.OnIntersection[e])
    {
      continue;
    }
    for (HalfedgeIndex h : { mesh.halfedge(e), mesh.opposite(mesh.halfedge(e)) })
    {
      if (mesh.is_border(h))
      {
        continue;
      }
      const Side side = SideAtIntersection(local, h, other);
      if (side == Side::Undecided || side == Side::OtherBoundary)
      {
        return side == Side::Undecided ? Verdict::Degenerate : Verdict::OtherBoundary;
      }
      const int v = side == Side::Outside ? 1 : -1;
      int& piece = vote[pieceOf[mesh.face(h)]];
      piece = piece == 0 || piece == v ? v : 2;
    }
  }
  keep.assign(pieces, 1);

  std::unique_ptr<ExactMesh> closedOther;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<ExactMesh, ExactKernel>> inside;
  for (std::size_t c = 0; c < pieces; ++c)
  {
    if (vote[c] == 2)
    {
      return Verdict::Degenerate;
    }
    if (vote[c] != 0)
    {
      keep[c] = vote[c] > 0;
      continue;
    }
    // A piece the other surface does not cross: wholly on one side.
    if (!inside)
    {
      closedOther = std::make_unique<ExactMesh>(ClosedCopy(other.Mesh));
      inside = std::make_unique<CGAL::Side_of_triangle_mesh<ExactMesh, ExactKernel>>(*closedOther);
    }
    for (FaceIndex f : mesh.faces())
    {
      if (pieceOf[f] == c)
      {
        const HalfedgeIndex h = mesh.halfedge(f);
        const ExactPoint centroid = CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
          mesh.point(mesh.target(mesh.next(h))));
        const CGAL::Bounded_side where = (*inside)(centroid);
        if (where == CGAL::ON_BOUNDARY)
        {
          return Verdict::Degenerate;
        }
        keep[c] = where == CGAL::ON_UNBOUNDED_SIDE;
        break;
      }
    }
  }
  return Verdict::Classified;
}

// An intersection point's coordinate as a double: the middle of its
// interval where that is narrower than a millionth of a millionth of the
// value (nearly always, and far cheaper), else its exact value rounded.
// Making each exact (a rational evaluation of its construction) took a
// sixth of the union.
double Rounded(const ExactKernel::FT& x)
{
  const std::pair<double, double> interval = CGAL::to_interval(x);
  const double width = interval.second - interval.first;
  if (width <= 1e-12 * (std::abs(interval.first) + std::abs(interval.second)))
  {
    return 0.5 * (interval.first + interval.second);
  }
  return CGAL::to_double(CGAL::exact(x));
}

} // namespace

LocalUnion CorefineUnion(const LocalMesh& patch, const LocalMesh& branch)
{
  LocalUnion result;
  ExactLocal locals[2];
  if (!BuildExact(patch, locals[0]) || !BuildExact(branch, locals[1]))
  {
    result.Error = "The surfaces are not 2-manifold where they meet (an edge of more than two triangles or a pinched "
                   "vertex); repair them first.";
    return result;
  }
  CorefinementState state;
  state.Locals[0] = &locals[0];
  state.Locals[1] = &locals[1];
  ProvenanceVisitor visitor;
  visitor.State = &state;
  try
  {
    PMP::corefine(locals[0].Mesh, locals[1].Mesh,
      CGAL::parameters::visitor(visitor).edge_is_constrained_map(locals[0].OnIntersection).throw_on_self_intersection(true),
      CGAL::parameters::edge_is_constrained_map(locals[1].OnIntersection));
  }
  catch (const PMP::Corefinement::Self_intersection_exception&)
  {
    result.Error = "The main surface or the branch intersects itself where they meet; repair it first.";
    return result;
  }
  if (state.Degenerate)
  {
    result.Degenerate = true;
    return result;
  }
  if (locals[1].VertexOfNode.empty())
  {
    result.Error = "The branch does not cross the main surface; place it so that its closed end lies inside the main "
                   "vessel and its open end outside.";
    return result;
  }

  std::vector<char> keepPiece[2];
  for (int m = 0; m < 2; ++m)
  {
    const Verdict verdict = ClassifyPieces(locals[m], locals[1 - m], keepPiece[m]);
    if (verdict == Verdict::Degenerate)
    {
      result.Degenerate = true;
      return result;
    }
    if (verdict == Verdict::OtherBoundary)
    {
      result.Error = "The branch's open end crosses the main surface; lengthen the branch so that its open end lies "
                     "wholly outside the main vessel.";
      return result;
    }
  }
  // The patch's rim joins the untouched main surface and the branch's
  // openings are to be kept: pieces holding either must stay.
  const char* rimError[2] = { "The branch encloses part of the main surface beyond the junction; shorten the branch or "
                              "narrow it.",
    "The branch's open end lies inside the main surface; lengthen the branch so that its open end lies outside the "
    "main vessel." };
  for (int m = 0; m < 2; ++m)
  {
    const ExactMesh& mesh = locals[m].Mesh;
    const auto pieceOf = mesh.property_map<FaceIndex, std::size_t>("f:vi_piece").first;
    for (HalfedgeIndex h : mesh.halfedges())
    {
      if (mesh.is_border(h) && !keepPiece[m][pieceOf[mesh.face(mesh.opposite(h))]])
      {
        result.Error = rimError[m];
        return result;
      }
    }
  }

  // Each intersection point once, shared by both meshes' triangles.
  std::map<std::size_t, vtkIdType> newPointOfNode;
  auto cornerId = [&](const ExactLocal& local, VertexIndex v) -> vtkIdType {
    if (local.PointId[v] >= 0)
    {
      return local.PointId[v];
    }
    const std::size_t node = local.Node[v];
    auto found = newPointOfNode.find(node);
    if (found == newPointOfNode.end())
    {
      const ExactPoint& p = local.Mesh.point(v);
      result.NewPoints.emplace_back(Rounded(p.x()), Rounded(p.y()), Rounded(p.z()));
      // The patch triangle it lies in carries the main surface's data.
      const ExactLocal& onPatch = locals[0];
      const auto inPatch = onPatch.VertexOfNode.find(node);
      vtkIdType triangle = -1;
      if (inPatch != onPatch.VertexOfNode.end())
      {
        for (FaceIndex f : CGAL::faces_around_target(onPatch.Mesh.halfedge(inPatch->second), onPatch.Mesh))
        {
          if (f != ExactMesh::null_face())
          {
            triangle = onPatch.TriangleId[f];
            break;
          }
        }
      }
      result.NewPointTriangle.push_back(triangle);
      found = newPointOfNode.emplace(node, -static_cast<vtkIdType>(result.NewPoints.size())).first;
    }
    return found->second;
  };
  for (int m = 0; m < 2; ++m)
  {
    const ExactLocal& local = locals[m];
    const ExactMesh& mesh = local.Mesh;
    const auto pieceOf = mesh.property_map<FaceIndex, std::size_t>("f:vi_piece").first;
    for (FaceIndex f : mesh.faces())
    {
      if (!keepPiece[m][pieceOf[f]])
      {
        continue;
      }
      Triangle tri{};
      int k = 0;
      for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      {
        tri[k++] = cornerId(local, v);
      }
      result.Triangles.push_back(tri);
      result.Source.push_back(local.TriangleId[f]);
      result.New.push_back(local.Cut[f] ? 1 : 0);
    }
  }
  return result;
}

} // namespace vi
