// The junction cleanup of vtkJoinBranch: the slivers that an exact
// intersection leaves where it passes close to a vertex or an edge are
// collapsed away, shortest edge first, each collapsed vertex placed by
// Garland-Heckbert quadrics (which keep the crease between main vessel and
// branch); the junction is then remeshed to the surfaces' edge length with
// the crease held (the collapse alone leaves flat caps: three vertices
// nearly in line, no short edge), its thin pairs of triangles flipped,
// and optionally smoothed. Only the junction moves: its new triangles and
// two rings around them; every vertex of another triangle, of either
// surface's boundary, stays bit for bit.
#include "viLocalUnion.h"

#include "viTriangleSurface.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace vi
{
namespace
{

namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = Mesh::Vertex_index;
using FaceIndex = Mesh::Face_index;
using Quadrics = SMS::GarlandHeckbert_plane_policies<Mesh, Kernel>;

// What the collapse may do to a vertex.
struct VertexRoles
{
  Mesh::Property_map<VertexIndex, vtkIdType> Corner; // the union's corner id (>= 0 input point, < 0 new)
  Mesh::Property_map<VertexIndex, bool> Fixed;       // on a triangle outside the junction, or a boundary
  Mesh::Property_map<VertexIndex, bool> OnCrease;    // on the intersection of the two surfaces
};

// How short an edge must be to go: 0.6 of its side's edge length (main or
// branch; the remeshing after it would collapse below 0.8, but cannot move
// the crease's vertices nor the fixed ones, so an edge between the two
// must go here), and on the crease half the coarser side's, so that the
// coarser side's triangles on the crease are not needles.
struct CollapseLength
{
  Mesh::Property_map<FaceIndex, vtkIdType> Source;
  vtkIdType MainTriangles = 0;
  double Edge[2] = { 0.0, 0.0 }; // main, branch

  int SideOf(FaceIndex f) const { return this->Source[f] < this->MainTriangles ? 0 : 1; }
  // The side of both faces of the profile's edge, or 2 where it parts them.
  template <typename Profile>
  int SideOf(const Profile& profile) const
  {
    const Mesh& mesh = profile.surface_mesh();
    const FaceIndex left = mesh.face(profile.v0_v1());
    const FaceIndex right = mesh.face(profile.v1_v0());
    const int a = left != Mesh::null_face() ? this->SideOf(left) : this->SideOf(right);
    const int b = right != Mesh::null_face() ? this->SideOf(right) : a;
    return a != b ? 2 : a;
  }

  template <typename Profile>
  double operator()(const Profile& profile) const
  {
    const int side = this->SideOf(profile);
    return side == 2 ? 0.5 * std::max(this->Edge[0], this->Edge[1]) : 0.6 * this->Edge[side];
  }
};

// Shortest edge first (in its collapse length), so that the stop at 1
// means every edge that could go has gone; the quadrics are carried along
// for the placement.
struct ShortestEdgeFirst
{
  using Update_tag = CGAL::Tag_true;
  const Quadrics* Policy = nullptr;
  CollapseLength Length;

  template <typename VertexPointMap, typename GeomTraits>
  void initialize(const Mesh& mesh, const VertexPointMap points, const GeomTraits& traits) const
  {
    this->Policy->initialize(mesh, points, traits);
  }
  template <typename Profile, typename Vertex>
  void update_after_collapse(const Profile& profile, const Vertex kept) const
  {
    this->Policy->update_after_collapse(profile, kept);
  }
  template <typename Profile>
  boost::optional<typename Profile::FT> operator()(
    const Profile& profile, const boost::optional<typename Profile::Point>& placement) const
  {
    if (!placement)
    {
      return boost::none;
    }
    const double length = this->Length(profile);
    return CGAL::squared_distance(profile.p0(), profile.p1()) / (length * length);
  }
};

struct StopAtCollapseLength
{
  template <typename Profile>
  bool operator()(const double& cost, const Profile&, std::size_t, std::size_t) const
  {
    return cost > 1.0;
  }
};

// No collapse may turn a triangle over, except around an edge so short
// (the remains of a perturbed contact) that nothing it moves is visible:
// there the tiny triangles' normals mean nothing, and refusing would keep
// the sliver.
struct KeepOrientation
{
  CollapseLength Length;

  template <typename Profile>
  boost::optional<typename Profile::Point> operator()(
    const Profile& profile, boost::optional<typename Profile::Point> placement) const
  {
    const double tiny = 0.05 * this->Length(profile);
    if (!placement || CGAL::squared_distance(profile.p0(), profile.p1()) < tiny * tiny)
    {
      return placement;
    }
    return SMS::Bounded_normal_change_filter<>()(profile, placement);
  }
};

// A fixed end stays where it is, a crease end keeps the crease; otherwise
// the quadrics' optimum.
struct JunctionPlacement
{
  const Quadrics* Policy = nullptr;
  VertexRoles Roles;

  template <typename Profile>
  boost::optional<typename Profile::Point> operator()(const Profile& profile) const
  {
    const bool fixed0 = this->Roles.Fixed[profile.v0()];
    const bool fixed1 = this->Roles.Fixed[profile.v1()];
    if (fixed0 && fixed1)
    {
      return boost::none;
    }
    if (fixed0 || fixed1)
    {
      return fixed0 ? profile.p0() : profile.p1();
    }
    const bool crease0 = this->Roles.OnCrease[profile.v0()];
    const bool crease1 = this->Roles.OnCrease[profile.v1()];
    if (crease0 != crease1)
    {
      return crease0 ? profile.p0() : profile.p1();
    }
    if (crease0)
    {
      // Both on the crease, where the quadrics' planes meet along a line
      // and their optimum is poorly posed (it turned the thin triangles
      // beside short crease edges, which then stayed): the middle of the
      // edge, on the crease where the edge is one, and in the plane of
      // the triangles it bounds.
      return CGAL::midpoint(profile.p0(), profile.p1());
    }
    return (*this->Policy)(profile);
  }
};

// The vertex a collapse keeps takes the identity and roles of the one it
// replaced where that one was fixed, or on the crease while the kept one
// was neither: it now stands where that one stood. (A fixed vertex keeps
// its own identity against a crease vertex: the placement kept it where
// it was, and the triangles outside the junction still use it.)
struct CarryRoles : SMS::Edge_collapse_visitor_base<Mesh>
{
  VertexRoles Roles;

  template <typename Profile>
  void OnCollapsed(const Profile& profile, const VertexIndex kept)
  {
    const VertexIndex gone = profile.v0() == kept ? profile.v1() : profile.v0();
    if (this->Roles.Fixed[gone] ||
      (!this->Roles.Fixed[kept] && this->Roles.OnCrease[gone] && !this->Roles.OnCrease[kept]))
    {
      this->Roles.Corner[kept] = this->Roles.Corner[gone];
    }
    this->Roles.Fixed[kept] = this->Roles.Fixed[kept] || this->Roles.Fixed[gone];
    this->Roles.OnCrease[kept] = this->Roles.OnCrease[kept] || this->Roles.OnCrease[gone];
  }
};

// Main and branch meet at a crease, except where the two lie in one
// plane (a coplanar contact, which Nef unites as it is, or one that the
// perturbation left a hair apart): there which input a triangle was drawn
// from is an accident of the boolean's triangulation, and holding that
// seam would freeze the coplanar facet's fan of needles. Two degrees is
// far flatter than any crease a branch makes with the wall, and far
// steeper than the tilt a perturbation of a thousandth of an edge gives.
const double FlatSeamCosine = std::cos(2.0 * Pi / 180.0);

bool IsFlat(const Mesh& mesh, Mesh::Halfedge_index h)
{
  auto normal = [&mesh](Mesh::Halfedge_index g) {
    return CGAL::normal(mesh.point(mesh.source(g)), mesh.point(mesh.target(g)),
      mesh.point(mesh.target(mesh.next(g))));
  };
  const Kernel::Vector_3 a = normal(h);
  const Kernel::Vector_3 b = normal(mesh.opposite(h));
  const double lengths = std::sqrt(a.squared_length() * b.squared_length());
  return lengths > 0.0 && a * b > FlatSeamCosine * lengths;
}

// The smallest angle's cosine in the triangle (a, b, c): larger is worse.
double WorstCosine(const Kernel::Point_3& a, const Kernel::Point_3& b, const Kernel::Point_3& c)
{
  auto cosine = [](const Kernel::Point_3& p, const Kernel::Point_3& q, const Kernel::Point_3& r) {
    const Kernel::Vector_3 u = q - p, v = r - p;
    const double lengths = std::sqrt(u.squared_length() * v.squared_length());
    return lengths > 0.0 ? (u * v) / lengths : 1.0;
  };
  return std::max({ cosine(a, b, c), cosine(b, c, a), cosine(c, a, b) });
}

// The remeshing flips edges for valence, not for angles, and cannot move
// the junction's fixed vertices nor its crease's: between them it leaves
// triangles thinner than a flip would make them. Each edge inside one
// patch of the junction is flipped where that widens the smallest angle of
// its two triangles and the two lie nearly in one plane (so that the flip
// moves the surface by a small fraction of the edge), until none is.
template <typename JunctionMap, typename PatchMap, typename IsCrease>
void FlipToWidenAngles(Mesh& mesh, const JunctionMap& junction, const PatchMap& patch, const IsCrease& isCrease)
{
  const double flatEnough = std::cos(15.0 * Pi / 180.0);
  const double nearlyInLine = std::cos(2.0 * Pi / 180.0);
  for (int round = 0; round < 8; ++round)
  {
    bool flipped = false;
    for (Mesh::Edge_index e : mesh.edges())
    {
      const Mesh::Halfedge_index h = mesh.halfedge(e);
      const Mesh::Halfedge_index o = mesh.opposite(h);
      if (mesh.is_border(e) || !junction[mesh.face(h)] || !junction[mesh.face(o)] ||
        patch[mesh.face(h)] != patch[mesh.face(o)] || isCrease(e))
      {
        continue;
      }
      const VertexIndex a = mesh.source(h), b = mesh.target(h);
      const VertexIndex c = mesh.target(mesh.next(h)), d = mesh.target(mesh.next(o));
      if (c == d || CGAL::halfedge(c, d, mesh).second || mesh.degree(a) <= 3 || mesh.degree(b) <= 3)
      {
        continue;
      }
      const Kernel::Point_3 &pa = mesh.point(a), &pb = mesh.point(b), &pc = mesh.point(c), &pd = mesh.point(d);
      const Kernel::Vector_3 n1 = CGAL::normal(pa, pb, pc), n2 = CGAL::normal(pb, pa, pd);
      const Kernel::Vector_3 m1 = CGAL::normal(pa, pd, pc), m2 = CGAL::normal(pb, pc, pd);
      auto agree = [](const Kernel::Vector_3& u, const Kernel::Vector_3& v, double cosine) {
        const double lengths = std::sqrt(u.squared_length() * v.squared_length());
        return lengths > 0.0 && u * v > cosine * lengths;
      };
      // A triangle with its corners in line, or one that fills the bend of
      // the crease between two of its edges, has no plane of its own (the
      // remeshing may move none of its corners, and leaves it thin where
      // the crease turns): the quad is its neighbour's triangle, whose
      // plane both new ones must keep.
      auto creasedTwice = [&](Mesh::Halfedge_index g) {
        return isCrease(mesh.edge(mesh.next(g))) && isCrease(mesh.edge(mesh.prev(g)));
      };
      const bool flat1 = WorstCosine(pa, pb, pc) > nearlyInLine || creasedTwice(h);
      const bool flat2 = WorstCosine(pb, pa, pd) > nearlyInLine || creasedTwice(o);
      if (flat1 != flat2)
      {
        const Kernel::Vector_3& plane = flat1 ? n2 : n1;
        if (!agree(m1, plane, flatEnough) || !agree(m2, plane, flatEnough))
        {
          continue;
        }
      }
      else if (!agree(n1, n2, flatEnough) || !agree(m1, n1, 0.0) || !agree(m1, n2, 0.0) || !agree(m2, n1, 0.0) ||
        !agree(m2, n2, 0.0))
      {
        continue;
      }
      const double before = std::max(WorstCosine(pa, pb, pc), WorstCosine(pb, pa, pd));
      const double after = std::max(WorstCosine(pa, pd, pc), WorstCosine(pb, pc, pd));
      if (after < before - 1e-3)
      {
        CGAL::Euler::flip_edge(h, mesh);
        flipped = true;
      }
    }
    if (!flipped)
    {
      break;
    }
  }
}

} // namespace

std::string CleanJunction(std::vector<Point3>& points, vtkIdType mainTriangles, LocalUnion& united, bool collapse,
  bool smooth)
{
  auto position = [&](vtkIdType corner) -> const Point3& {
    return corner >= 0 ? points[corner] : united.NewPoints[-corner - 1];
  };
  // The union's corners numbered densely (the join's points, then the new
  // ones), for the stars.
  const vtkIdType pointCount = static_cast<vtkIdType>(points.size());
  const std::size_t cornerCount = points.size() + united.NewPoints.size();
  const std::size_t triangleCount = united.Triangles.size();
  std::vector<Triangle> dense(triangleCount);
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType corner = united.Triangles[t][k];
      dense[t][k] = corner >= 0 ? corner : pointCount + (-corner - 1);
    }
  }
  const VertexStars stars = BuildVertexStars(cornerCount, dense);

  // The junction: the new triangles and two rings of triangles around
  // them (those sharing a vertex with one, and those sharing a vertex with
  // these). The rest of the union, and both surfaces' boundaries, stay.
  // With one ring, the surfaces' own short edges on its rim (a lofted
  // wall's, or the marching cubes') sat a triangle away from the crease,
  // both ends held: 7-13 degrees. One more ring, fixed, completes the
  // stars of the junction's vertices; the cleanup works on a copy of
  // these alone (CGAL's remeshing and smoothing do work over the whole
  // mesh they are given at every step, and the union holds the graft's
  // ends or the vessel's patch, many times the junction).
  const int junctionRings = 2;
  const int contextRing = junctionRings + 1;
  const int outside = contextRing + 1;
  std::vector<int> ringOf(triangleCount, outside);
  std::vector<vtkIdType> front, next;
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    if (united.New[t])
    {
      ringOf[t] = 0;
      front.push_back(static_cast<vtkIdType>(t));
    }
  }
  for (int ring = 1; ring <= contextRing; ++ring)
  {
    next.clear();
    for (vtkIdType t : front)
    {
      for (vtkIdType v : dense[t])
      {
        for (vtkIdType i = stars.Offsets[v]; i < stars.Offsets[v + 1]; ++i)
        {
          const vtkIdType g = stars.Triangles[i];
          if (ringOf[g] == outside)
          {
            ringOf[g] = ring;
            next.push_back(g);
          }
        }
      }
    }
    front.swap(next);
  }

  // The surfaces' own edges, away from the junction (an edge of a
  // triangle outside it, between two of one side): the size the
  // junction's triangles should have. Over the whole union, not the copy.
  double edgeSum[2] = { 0.0, 0.0 };
  std::size_t edgeCount[2] = { 0, 0 };
  {
    struct EdgeRecord
    {
      vtkIdType Low, High, Face;
      bool operator<(const EdgeRecord& other) const
      {
        return Low != other.Low ? Low < other.Low : High < other.High;
      }
    };
    std::vector<EdgeRecord> records;
    records.reserve(3 * triangleCount);
    for (std::size_t t = 0; t < triangleCount; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = dense[t][k], b = dense[t][(k + 1) % 3];
        records.push_back({ std::min(a, b), std::max(a, b), static_cast<vtkIdType>(t) });
      }
    }
    std::sort(records.begin(), records.end());
    for (std::size_t i = 0; i + 1 < records.size(); ++i)
    {
      const EdgeRecord& e = records[i];
      const EdgeRecord& o = records[i + 1];
      if (e.Low != o.Low || e.High != o.High)
      {
        continue; // a boundary edge
      }
      ++i;
      const bool onMain = united.Source[e.Face] < mainTriangles;
      if (onMain != (united.Source[o.Face] < mainTriangles) ||
        (ringOf[e.Face] <= junctionRings && ringOf[o.Face] <= junctionRings))
      {
        continue;
      }
      auto at = [&](vtkIdType d) -> const Point3& {
        return d < pointCount ? points[d] : united.NewPoints[d - pointCount];
      };
      edgeSum[onMain ? 0 : 1] += (at(e.Low) - at(e.High)).norm();
      ++edgeCount[onMain ? 0 : 1];
    }
  }

  // The copy: the junction and its context ring, in the union's order.
  Mesh mesh;
  VertexRoles roles;
  // Vertices the remeshing adds have no corner yet.
  constexpr vtkIdType noCorner = std::numeric_limits<vtkIdType>::min();
  roles.Corner = mesh.add_property_map<VertexIndex, vtkIdType>("v:vi_corner", noCorner).first;
  roles.Fixed = mesh.add_property_map<VertexIndex, bool>("v:vi_fixed", false).first;
  roles.OnCrease = mesh.add_property_map<VertexIndex, bool>("v:vi_crease", false).first;
  auto source = mesh.add_property_map<FaceIndex, vtkIdType>("f:vi_source", -1).first;
  auto isNew = mesh.add_property_map<FaceIndex, bool>("f:vi_new", false).first;
  auto junction = mesh.add_property_map<FaceIndex, bool>("f:vi_junction", false).first;
  auto corners = mesh.add_property_map<FaceIndex, Triangle>("f:vi_corners").first;
  std::vector<VertexIndex> vertexOf(cornerCount);
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    if (ringOf[t] > contextRing)
    {
      continue;
    }
    const Triangle& tri = united.Triangles[t];
    std::array<VertexIndex, 3> corner;
    for (int k = 0; k < 3; ++k)
    {
      VertexIndex& v = vertexOf[dense[t][k]];
      if (v == Mesh::null_vertex())
      {
        const Point3& p = position(tri[k]);
        v = mesh.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z()));
        roles.Corner[v] = tri[k];
      }
      corner[k] = v;
    }
    const FaceIndex f = mesh.add_face(corner[0], corner[1], corner[2]);
    if (f == Mesh::null_face())
    {
      return "The union is not 2-manifold at the junction; move the branch by a fraction of its radius.";
    }
    source[f] = united.Source[t];
    isNew[f] = united.New[t] != 0;
    junction[f] = ringOf[t] <= junctionRings;
    corners[f] = tri;
  }
  for (VertexIndex v : mesh.vertices())
  {
    bool fixed = mesh.is_border(v, false);
    for (FaceIndex g : CGAL::faces_around_target(mesh.halfedge(v), mesh))
    {
      fixed = fixed || (g != Mesh::null_face() && !junction[g]);
    }
    roles.Fixed[v] = fixed;
  }
  // The crease, where main and branch triangles meet out of one plane;
  // the collapse, which keeps no edge ids, leaves it to be found again.
  auto isCrease = [&](Mesh::Edge_index e) {
    const auto h = mesh.halfedge(e);
    return !mesh.is_border(e) &&
      (source[mesh.face(h)] < mainTriangles) != (source[mesh.face(mesh.opposite(h))] < mainTriangles) && !IsFlat(mesh, h);
  };
  for (Mesh::Edge_index e : mesh.edges())
  {
    if (isCrease(e))
    {
      const auto h = mesh.halfedge(e);
      roles.OnCrease[mesh.source(h)] = roles.OnCrease[mesh.target(h)] = true;
    }
  }
  CollapseLength collapseLength;
  collapseLength.Source = source;
  collapseLength.MainTriangles = mainTriangles;
  for (int side = 0; side < 2; ++side)
  {
    // A side with no edges of its own in the union takes the other's.
    const int from = edgeCount[side] > 0 ? side : 1 - side;
    if (edgeCount[from] == 0)
    {
      return {};
    }
    collapseLength.Edge[side] = edgeSum[from] / static_cast<double>(edgeCount[from]);
  }

  if (collapse)
  {
    Quadrics quadrics(mesh);
    ShortestEdgeFirst cost;
    cost.Policy = &quadrics;
    cost.Length = collapseLength;
    JunctionPlacement placement;
    placement.Policy = &quadrics;
    placement.Roles = roles;
    CarryRoles visitor;
    visitor.Roles = roles;
    KeepOrientation filter;
    filter.Length = collapseLength;
    SMS::edge_collapse(mesh, StopAtCollapseLength(),
      CGAL::parameters::get_cost(cost).get_placement(placement).filter(filter).visitor(visitor));
  }
  auto junctionFaces = [&]() {
    std::vector<FaceIndex> faces;
    for (FaceIndex f : mesh.faces())
    {
      if (junction[f])
      {
        faces.push_back(f);
      }
    }
    return faces;
  };
  // The remeshing keeps the crease by its held edges (their ends stay, and
  // an edge to one collapses onto it); the fixed vertices stay outright.
  auto constrained = mesh.add_property_map<VertexIndex, bool>("v:vi_constrained", false).first;
  for (VertexIndex v : mesh.vertices())
  {
    constrained[v] = roles.Fixed[v];
  }
  if (collapse)
  {
    // The crease and the junction's rim held. Each patch they bound (one
    // side's, or both sides' where they meet in a plane) is remeshed to
    // its side's edge length, the finer one's where it holds both; a new
    // face takes the patch of the face it split.
    auto held = mesh.add_property_map<Mesh::Edge_index, bool>("e:vi_held", false).first;
    for (Mesh::Edge_index e : mesh.edges())
    {
      const auto h = mesh.halfedge(e);
      const FaceIndex f = mesh.face(h);
      const FaceIndex g = mesh.face(mesh.opposite(h));
      held[e] = f == Mesh::null_face() || g == Mesh::null_face() || !junction[f] || !junction[g] || isCrease(e);
    }
    auto patch = mesh.add_property_map<FaceIndex, int>("f:vi_patch", -1).first;
    std::vector<std::vector<FaceIndex>> patches;
    std::vector<double> patchEdge;
    for (FaceIndex seed : junctionFaces())
    {
      if (patch[seed] >= 0)
      {
        continue;
      }
      const int id = static_cast<int>(patches.size());
      patches.emplace_back(1, seed);
      patchEdge.push_back(std::numeric_limits<double>::infinity());
      patch[seed] = id;
      for (std::size_t k = 0; k < patches[id].size(); ++k)
      {
        const FaceIndex f = patches[id][k];
        patchEdge[id] = std::min(patchEdge[id], collapseLength.Edge[collapseLength.SideOf(f)]);
        for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
        {
          const FaceIndex g = mesh.face(mesh.opposite(h));
          if (!held[mesh.edge(h)] && patch[g] < 0)
          {
            patch[g] = id;
            patches[id].push_back(g);
          }
        }
      }
    }
    // Four rounds of two relaxation steps each: three of one left fans of
    // 13-15 degrees around crease vertices, which the remeshing may not
    // move (a cap coplanar with the wall, perturbed).
    // One remeshing for every patch whose edge length is within a tenth
    // of the finest's left: each call relaxes and re-normals the whole
    // copy at every step, and a branch made to the main surface's edge
    // (the devices' grafts and stents) gives patches of all but equal
    // lengths.
    std::vector<std::size_t> byLength(patches.size());
    std::iota(byLength.begin(), byLength.end(), std::size_t{ 0 });
    std::sort(byLength.begin(), byLength.end(), [&](std::size_t a, std::size_t b) { return patchEdge[a] < patchEdge[b]; });
    for (std::size_t first = 0; first < byLength.size();)
    {
      const double length = patchEdge[byLength[first]];
      std::vector<FaceIndex> faces;
      std::size_t next = first;
      for (; next < byLength.size() && patchEdge[byLength[next]] <= 1.1 * length; ++next)
      {
        faces.insert(faces.end(), patches[byLength[next]].begin(), patches[byLength[next]].end());
      }
      first = next;
      PMP::isotropic_remeshing(faces, length, mesh,
        CGAL::parameters::number_of_iterations(4)
          .number_of_relaxation_steps(2)
          .edge_is_constrained_map(held)
          .vertex_is_constrained_map(constrained)
          .protect_constraints(true)
          .face_patch_map(patch));
    }
    // A face the remeshing made is junction; its data come from a
    // neighbour in its patch.
    for (bool filled = false; !filled;)
    {
      filled = true;
      for (FaceIndex f : mesh.faces())
      {
        if (source[f] >= 0)
        {
          continue;
        }
        junction[f] = true;
        isNew[f] = true;
        for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
        {
          const FaceIndex g = mesh.face(mesh.opposite(h));
          if (g != Mesh::null_face() && source[g] >= 0 && patch[g] == patch[f])
          {
            source[f] = source[g];
            break;
          }
        }
        filled = filled && source[f] >= 0;
      }
    }
    FlipToWidenAngles(mesh, junction, patch, isCrease);
  }
  if (smooth)
  {
    const std::vector<FaceIndex> faces = junctionFaces();
    auto crease = mesh.add_property_map<Mesh::Edge_index, bool>("e:vi_crease", false).first;
    for (VertexIndex v : mesh.vertices())
    {
      constrained[v] = roles.Fixed[v];
    }
    for (Mesh::Edge_index e : mesh.edges())
    {
      crease[e] = isCrease(e);
      if (crease[e])
      {
        constrained[mesh.vertex(e, 0)] = constrained[mesh.vertex(e, 1)] = true;
      }
    }
    // The smoothing's own projection back onto the junction checks the
    // whole copy for self-intersections first, at every iteration (half
    // its time); the moved vertices go back onto the junction as it was
    // once, after the last (they had left it by up to 7 % of an edge
    // beside the crease), and the check below stays.
    std::vector<Kernel::Triangle_3> unsmoothed;
    for (FaceIndex f : faces)
    {
      const auto h = mesh.halfedge(f);
      unsmoothed.emplace_back(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h))));
    }
    auto before = mesh.add_property_map<VertexIndex, Kernel::Point_3>("v:vi_unsmoothed").first;
    for (VertexIndex v : mesh.vertices())
    {
      before[v] = mesh.point(v);
    }
    PMP::angle_and_area_smoothing(faces, mesh,
      CGAL::parameters::number_of_iterations(3)
        .use_area_smoothing(false)
        .use_safety_constraints(true)
        .do_project(false)
        .vertex_is_constrained_map(constrained)
        .edge_is_constrained_map(crease));
    using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Kernel::Triangle_3>::const_iterator>;
    const CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> onJunction(unsmoothed.cbegin(), unsmoothed.cend());
    for (VertexIndex v : mesh.vertices())
    {
      if (!constrained[v] && mesh.point(v) != before[v])
      {
        mesh.point(v) = onJunction.closest_point(mesh.point(v));
      }
    }
  }
  // Only the junction's triangles moved: any intersection the cleanup
  // made is one of them against the copy (which holds every triangle that
  // shares a vertex with one) or against the rest of the union, which
  // shares none with them.
  auto meetsTheRest = [&]() {
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
    std::vector<Box> moving, rest;
    for (FaceIndex f : mesh.faces())
    {
      if (junction[f])
      {
        moving.emplace_back(PMP::face_bbox(f, mesh), static_cast<std::size_t>(f));
      }
    }
    auto triangleOf = [&](std::size_t t) {
      const Triangle& tri = united.Triangles[t];
      auto at = [&](int k) {
        const Point3& p = position(tri[k]);
        return Kernel::Point_3(p.x(), p.y(), p.z());
      };
      return Kernel::Triangle_3(at(0), at(1), at(2));
    };
    for (std::size_t t = 0; t < triangleCount; ++t)
    {
      if (ringOf[t] > contextRing)
      {
        rest.emplace_back(triangleOf(t).bbox(), t);
      }
    }
    bool meets = false;
    CGAL::box_intersection_d(moving.begin(), moving.end(), rest.begin(), rest.end(), [&](const Box& a, const Box& b) {
      if (meets)
      {
        return;
      }
      const auto h = mesh.halfedge(FaceIndex(static_cast<Mesh::size_type>(a.info())));
      const Kernel::Triangle_3 moved(
        mesh.point(mesh.source(h)), mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h))));
      meets = CGAL::do_intersect(moved, triangleOf(b.info()));
    });
    return meets;
  };
  if (PMP::does_self_intersect(mesh) || meetsTheRest())
  {
    return {}; // the union as the boolean left it: valid, if not pretty
  }

  // Back to the union's corners; vertices the cleanup moved take their new
  // places (a fixed vertex has not moved).
  LocalUnion cleaned;
  cleaned.NewPoints = united.NewPoints;
  cleaned.NewPointTriangle = united.NewPointTriangle;
  for (std::size_t t = 0; t < triangleCount; ++t)
  {
    if (ringOf[t] > contextRing)
    {
      cleaned.Triangles.push_back(united.Triangles[t]);
      cleaned.Source.push_back(united.Source[t]);
      cleaned.New.push_back(united.New[t]);
    }
  }
  auto moved = mesh.add_property_map<VertexIndex, bool>("v:vi_moved", false).first;
  for (VertexIndex v : mesh.vertices())
  {
    if (roles.Corner[v] == noCorner)
    {
      // Made by the remeshing: a new point in the triangle of one of its
      // faces, the main surface's where it has one.
      vtkIdType in = -1;
      for (FaceIndex f : CGAL::faces_around_target(mesh.halfedge(v), mesh))
      {
        if (f != Mesh::null_face() && (in < 0 || (source[f] < mainTriangles && in >= mainTriangles)))
        {
          in = source[f];
        }
      }
      const Kernel::Point_3& p = mesh.point(v);
      cleaned.NewPoints.emplace_back(p.x(), p.y(), p.z());
      cleaned.NewPointTriangle.push_back(in);
      roles.Corner[v] = -static_cast<vtkIdType>(cleaned.NewPoints.size());
      moved[v] = true;
      continue;
    }
    const vtkIdType corner = roles.Corner[v];
    const Kernel::Point_3& p = mesh.point(v);
    Point3& target = corner >= 0 ? points[corner] : cleaned.NewPoints[-corner - 1];
    const Point3 now(p.x(), p.y(), p.z());
    if (!roles.Fixed[v] && now != target)
    {
      target = now;
      moved[v] = true;
    }
  }
  for (FaceIndex f : mesh.faces())
  {
    Triangle tri{};
    int k = 0;
    bool changed = false;
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      tri[k++] = roles.Corner[v];
      changed = changed || moved[v];
    }
    cleaned.Triangles.push_back(tri);
    cleaned.Source.push_back(source[f]);
    // Junction: what the boolean made and what the cleanup changed.
    cleaned.New.push_back(isNew[f] || changed || tri != corners[f] ? 1 : 0);
  }
  united = std::move(cleaned);
  return {};
}

} // namespace vi
