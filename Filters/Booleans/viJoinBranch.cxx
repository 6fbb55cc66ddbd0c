#include "viJoinBranch.h"

#include "viBoundaryLoops.h"
#include "viConventions.h"
#include "viDisjointSets.h"
#include "viLocalUnion.h"

#include <CGAL/Bbox_3.h>
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>

#include <vtkSMPTools.h>

namespace vi
{
namespace
{

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

CGAL::Bbox_3 TriangleBox(const std::vector<Point3>& points, const Triangle& tri)
{
  const Point3 lo = points[tri[0]].cwiseMin(points[tri[1]]).cwiseMin(points[tri[2]]);
  const Point3 hi = points[tri[0]].cwiseMax(points[tri[1]]).cwiseMax(points[tri[2]]);
  return CGAL::Bbox_3(lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z());
}

// Six times the volume of the cones from `apex` over the triangles: the
// enclosed volume when the surface is closed. On an open vessel the
// missing caps' cones are small beside the wall's, so the sign still says
// whether the triangles face outwards.
double ConeVolume(const std::vector<Point3>& points, const std::vector<Triangle>& triangles, const Point3& apex)
{
  double volume = 0.0;
  for (const Triangle& tri : triangles)
  {
    volume += (points[tri[0]] - apex).dot((points[tri[1]] - apex).cross(points[tri[2]] - apex));
  }
  return volume;
}

Point3 MeanPoint(const std::vector<Point3>& points)
{
  Point3 sum = Point3::Zero();
  for (const Point3& p : points)
  {
    sum += p;
  }
  return points.empty() ? sum : Point3(sum / static_cast<double>(points.size()));
}

void Flip(std::vector<Triangle>& triangles)
{
  for (Triangle& tri : triangles)
  {
    std::swap(tri[1], tri[2]);
  }
}

// The branch's volume with its openings closed by fans around their
// centroids: the branch is small, and a short tube's open ends would make
// the cone test unreliable.
double ClosedVolume(const TriangleSurface& surface)
{
  const Point3 apex = MeanPoint(surface.Points);
  double volume = ConeVolume(surface.Points, surface.Triangles, apex);
  for (const BoundaryLoop& loop : ExtractBoundaryLoops(surface))
  {
    const std::size_t n = loop.PointIds.size();
    for (std::size_t k = 0; k < n; ++k)
    {
      // The cap runs against the loop, which runs as its triangles do.
      const Point3& a = surface.Points[loop.PointIds[(k + 1) % n]];
      const Point3& b = surface.Points[loop.PointIds[k]];
      volume += (a - apex).dot((b - apex).cross(loop.Centroid - apex));
    }
  }
  return volume;
}

// The main triangles whose bounding boxes meet a branch triangle's: every
// main triangle that can touch the branch, so that the patch's rim cannot;
// `branchNear` marks the branch triangles they meet, and `meeting` (sets
// of points) joins a vertex of each such pair.
std::vector<vtkIdType> TrianglesNearBranch(const std::vector<Point3>& points, const std::vector<Triangle>& main,
  const std::vector<Triangle>& branch, std::vector<char>& branchNear, DisjointSets& meeting)
{
  std::vector<Box> branchBoxes;
  branchBoxes.reserve(branch.size());
  CGAL::Bbox_3 branchBox;
  double extentSum = 0.0;
  for (std::size_t t = 0; t < branch.size(); ++t)
  {
    branchBoxes.emplace_back(TriangleBox(points, branch[t]), t);
    const CGAL::Bbox_3& box = branchBoxes.back().bbox();
    branchBox += box;
    extentSum += std::max({ box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin() });
  }
  // A grid over the branch's box marks the cells its triangles' boxes
  // cover; a main triangle whose box covers no marked cell meets no branch
  // triangle's box. (A long oblique tube's box holds far more of the main
  // surface than the tube meets, and a bypass's two ends, far apart, hold
  // the vessel between them in their common box.) Cells of two triangles'
  // sizes, at most 128 along the longest side.
  const double lo[3] = { branchBox.xmin(), branchBox.ymin(), branchBox.zmin() };
  const double hi[3] = { branchBox.xmax(), branchBox.ymax(), branchBox.zmax() };
  const double longest = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  const double cell = std::max(2.0 * extentSum / static_cast<double>(std::max<std::size_t>(branch.size(), 1)),
    longest / 128.0);
  std::array<long, 3> cells{};
  for (int k = 0; k < 3; ++k)
  {
    cells[k] = cell > 0.0 ? static_cast<long>((hi[k] - lo[k]) / cell) + 1 : 1;
  }
  auto cellRange = [&](const CGAL::Bbox_3& box, std::array<long, 3>& first, std::array<long, 3>& last) {
    for (int k = 0; k < 3; ++k)
    {
      auto index = [&](double x) {
        const long i = cell > 0.0 ? static_cast<long>(std::floor((x - lo[k]) / cell)) : 0;
        return std::min(std::max(i, 0L), cells[k] - 1);
      };
      first[k] = index(box.min(k));
      last[k] = index(box.max(k));
    }
  };
  std::vector<char> marked(static_cast<std::size_t>(cells[0] * cells[1] * cells[2]), 0);
  auto visitCells = [&](const CGAL::Bbox_3& box, auto&& visit) {
    std::array<long, 3> first, last;
    cellRange(box, first, last);
    for (long i = first[0]; i <= last[0]; ++i)
    {
      for (long j = first[1]; j <= last[1]; ++j)
      {
        for (long k = first[2]; k <= last[2]; ++k)
        {
          if (visit((i * cells[1] + j) * cells[2] + k))
          {
            return true;
          }
        }
      }
    }
    return false;
  };
  for (const Box& box : branchBoxes)
  {
    visitCells(box.bbox(), [&](long c) {
      marked[c] = 1;
      return false;
    });
  }
  std::vector<Box> mainBoxes;
  for (std::size_t t = 0; t < main.size(); ++t)
  {
    const CGAL::Bbox_3 box = TriangleBox(points, main[t]);
    if (CGAL::do_overlap(box, branchBox) && visitCells(box, [&](long c) { return marked[c] != 0; }))
    {
      mainBoxes.emplace_back(box, t);
    }
  }
  // Likewise the branch triangles near those (most of a long branch is
  // far from the main surface), and the two short lists matched; a large
  // cutoff, as in CGAL's PMP, leaves small subproblems to the quadratic
  // scan, which is faster on boxes this small.
  std::fill(marked.begin(), marked.end(), 0);
  for (const Box& box : mainBoxes)
  {
    visitCells(box.bbox(), [&](long c) {
      marked[c] = 1;
      return false;
    });
  }
  std::vector<Box> nearBranchBoxes;
  for (const Box& box : branchBoxes)
  {
    if (visitCells(box.bbox(), [&](long c) { return marked[c] != 0; }))
    {
      nearBranchBoxes.push_back(box);
    }
  }
  std::vector<char> near(main.size(), 0);
  branchNear.assign(branch.size(), 0);
  CGAL::box_intersection_d(mainBoxes.begin(), mainBoxes.end(), nearBranchBoxes.begin(), nearBranchBoxes.end(),
    [&](const Box& a, const Box& b) {
      near[a.info()] = 1;
      branchNear[b.info()] = 1;
      meeting.Join(main[a.info()][0], branch[b.info()][0]);
    }, std::ptrdiff_t{ 2000 });
  std::vector<vtkIdType> result;
  for (const Box& box : mainBoxes)
  {
    if (near[box.info()])
    {
      result.push_back(static_cast<vtkIdType>(box.info()));
    }
  }
  return result;
}

// Adds to `patch` every region of the other triangles that it encloses: a
// flood from each triangle next to the patch that stops, as the rest of
// the surface, once it outgrows a few times the patch; what stops sooner
// is a hole.
void FillPatchHoles(
  std::vector<char>& inPatch, std::vector<vtkIdType>& patch, const std::vector<Triangle>& triangles, const VertexStars& stars)
{
  const std::size_t limit = std::max<std::size_t>(4 * patch.size(), 1000);
  // 0 unseen, 1 in the flood under way, 2 outside for good.
  std::vector<char> state(triangles.size(), 0);
  std::vector<vtkIdType> flood, seeds;
  for (vtkIdType t : patch)
  {
    for (vtkIdType v : triangles[t])
    {
      for (vtkIdType i = stars.Offsets[v]; i < stars.Offsets[v + 1]; ++i)
      {
        if (!inPatch[stars.Triangles[i]])
        {
          seeds.push_back(stars.Triangles[i]);
        }
      }
    }
  }
  for (vtkIdType seed : seeds)
  {
    if (state[seed] != 0 || inPatch[seed])
    {
      continue;
    }
    flood.assign(1, seed);
    state[seed] = 1;
    bool escaped = false;
    for (std::size_t k = 0; k < flood.size() && !escaped; ++k)
    {
      for (vtkIdType v : triangles[flood[k]])
      {
        for (vtkIdType i = stars.Offsets[v]; i < stars.Offsets[v + 1] && !escaped; ++i)
        {
          const vtkIdType t = stars.Triangles[i];
          if (inPatch[t] || state[t] == 1)
          {
            continue;
          }
          escaped = state[t] == 2 || flood.size() >= limit;
          state[t] = 1;
          flood.push_back(t);
        }
      }
    }
    for (vtkIdType t : flood)
    {
      state[t] = escaped ? 2 : 0;
      if (!escaped)
      {
        inPatch[t] = 1;
        patch.push_back(t);
      }
    }
  }
}

// `patch` grown by `rings` rings of neighbours (triangles sharing a vertex),
// then by the holes it leaves (a wide branch meets the wall in a ring of
// triangles, and the disc inside it, which the branch's triangles' boxes
// may miss, must go too), then by the whole star of every vertex where the
// patch would touch itself only at that vertex (a pinch, which no
// 2-manifold patch may have).
void GrowPatch(std::vector<char>& inPatch, std::vector<vtkIdType>& patch, const std::vector<Triangle>& triangles,
  const VertexStars& stars, int rings)
{
  auto addStar = [&](vtkIdType v) {
    for (vtkIdType i = stars.Offsets[v]; i < stars.Offsets[v + 1]; ++i)
    {
      const vtkIdType t = stars.Triangles[i];
      if (!inPatch[t])
      {
        inPatch[t] = 1;
        patch.push_back(t);
      }
    }
  };
  for (int ring = 0; ring < rings; ++ring)
  {
    const std::size_t count = patch.size();
    for (std::size_t k = 0; k < count; ++k)
    {
      for (vtkIdType v : triangles[patch[k]])
      {
        addStar(v);
      }
    }
  }
  FillPatchHoles(inPatch, patch, triangles, stars);
  std::vector<vtkIdType> neighbours;
  for (bool changed = true; changed;)
  {
    changed = false;
    const std::size_t count = patch.size();
    for (std::size_t k = 0; k < count; ++k)
    {
      for (vtkIdType v : triangles[patch[k]])
      {
        // Rim edges at v: neighbours that one patch triangle of v reaches.
        neighbours.clear();
        for (vtkIdType i = stars.Offsets[v]; i < stars.Offsets[v + 1]; ++i)
        {
          const vtkIdType t = stars.Triangles[i];
          if (inPatch[t])
          {
            for (vtkIdType w : triangles[t])
            {
              if (w != v)
              {
                neighbours.push_back(w);
              }
            }
          }
        }
        std::sort(neighbours.begin(), neighbours.end());
        int rimEdges = 0;
        for (std::size_t i = 0; i < neighbours.size();)
        {
          std::size_t j = i;
          while (j < neighbours.size() && neighbours[j] == neighbours[i])
          {
            ++j;
          }
          rimEdges += j - i == 1;
          i = j;
        }
        if (rimEdges > 2)
        {
          addStar(v);
          changed = true;
        }
      }
    }
  }
}

// Whether the patch has free edges (of one main triangle: a hole, or a seam
// of unmerged duplicate points, where the branch meets the wall) and no
// edge of more than two (a fin, which the union reports as such).
bool PatchIsOpen(const std::vector<vtkIdType>& patch, const std::vector<Triangle>& triangles, const VertexStars& stars)
{
  bool free = false;
  for (vtkIdType t : patch)
  {
    const Triangle& tri = triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = tri[k], b = tri[(k + 1) % 3];
      int sharing = 0;
      for (vtkIdType s = stars.Offsets[a]; s < stars.Offsets[a + 1]; ++s)
      {
        const Triangle& other = triangles[stars.Triangles[s]];
        sharing += other[0] == b || other[1] == b || other[2] == b;
      }
      if (sharing > 2)
      {
        return false;
      }
      free = free || sharing < 2;
    }
  }
  return free;
}

LocalMesh MakeLocalMesh(const std::vector<Point3>& points, const std::vector<Triangle>& triangles,
  const std::vector<vtkIdType>& which, std::vector<vtkIdType>& localOf)
{
  LocalMesh local;
  for (vtkIdType t : which)
  {
    Triangle tri{};
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType v = triangles[t][k];
      if (localOf[v] < 0)
      {
        localOf[v] = static_cast<vtkIdType>(local.Points.size());
        local.Points.push_back(points[v]);
        local.PointIds.push_back(v);
      }
      tri[k] = localOf[v];
    }
    local.Triangles.push_back(tri);
    local.TriangleIds.push_back(t);
  }
  for (vtkIdType v : local.PointIds)
  {
    localOf[v] = -1;
  }
  return local;
}

// The weights of `p` in the triangle (a, b, c), clamped to it.
std::array<double, 3> Barycentric(const Point3& p, const Point3& a, const Point3& b, const Point3& c)
{
  const Point3 n = (b - a).cross(c - a);
  const double area = n.squaredNorm();
  if (!(area > 0.0))
  {
    return { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 };
  }
  std::array<double, 3> w = { (c - b).cross(p - b).dot(n) / area, (a - c).cross(p - c).dot(n) / area,
    (b - a).cross(p - a).dot(n) / area };
  double sum = 0.0;
  for (double& x : w)
  {
    x = std::max(x, 0.0);
    sum += x;
  }
  for (double& x : w)
  {
    x = sum > 0.0 ? x / sum : 1.0 / 3.0;
  }
  return w;
}

// The patch and the branch split into junctions that meet nowhere else:
// the sets of patch and branch triangles that share vertices or whose
// boxes meet (`meeting`, over the points, holds the latter). One set when
// any branch part meets no patch, which the union must then see whole.
struct JunctionParts
{
  std::vector<vtkIdType> Patch;  // main triangle ids, in the patch's order
  std::vector<vtkIdType> Branch; // branch triangle ids (from 0), in order
};
std::vector<JunctionParts> SeparateJunctions(const std::vector<vtkIdType>& patch, const std::vector<Triangle>& main,
  const std::vector<Triangle>& branch, DisjointSets& meeting)
{
  for (vtkIdType t : patch)
  {
    meeting.Join(main[t][0], main[t][1]);
    meeting.Join(main[t][0], main[t][2]);
  }
  for (const Triangle& tri : branch)
  {
    meeting.Join(tri[0], tri[1]);
    meeting.Join(tri[0], tri[2]);
  }
  std::vector<JunctionParts> junctions;
  std::vector<std::pair<vtkIdType, std::size_t>> indexOfRoot; // few: a junction per anastomosis
  auto junctionOf = [&](vtkIdType point) -> JunctionParts& {
    const vtkIdType root = meeting.Find(point);
    for (const auto& known : indexOfRoot)
    {
      if (known.first == root)
      {
        return junctions[known.second];
      }
    }
    indexOfRoot.emplace_back(root, junctions.size());
    junctions.emplace_back();
    return junctions.back();
  };
  for (vtkIdType t : patch)
  {
    junctionOf(main[t][0]).Patch.push_back(t);
  }
  for (std::size_t t = 0; t < branch.size(); ++t)
  {
    junctionOf(branch[t][0]).Branch.push_back(static_cast<vtkIdType>(t));
  }
  for (const JunctionParts& junction : junctions)
  {
    if (junction.Patch.empty() || junction.Branch.empty())
    {
      JunctionParts whole;
      whole.Patch = patch;
      whole.Branch.resize(branch.size());
      std::iota(whole.Branch.begin(), whole.Branch.end(), vtkIdType{ 0 });
      return { whole };
    }
  }
  return junctions;
}

} // namespace

JoinedSurface JoinBranch(const TriangleSurface& mainSurface, const TriangleSurface& branch,
  const JoinParameters& parameters, const ProgressCallback& progress)
{
  JoinedSurface joined;
  if (mainSurface.Triangles.empty() || branch.Triangles.empty())
  {
    joined.Error = "The main surface or the branch has no triangles; connect a triangle surface to each input.";
    return joined;
  }
  const vtkIdType mainPoints = static_cast<vtkIdType>(mainSurface.Points.size());
  const vtkIdType mainTriangles = static_cast<vtkIdType>(mainSurface.Triangles.size());
  joined.MainPointCount = mainPoints;
  joined.MainTriangleCount = mainTriangles;

  // Both inputs in one index space, each facing outwards.
  std::vector<Triangle> mainTris = mainSurface.Triangles;
  if (ConeVolume(mainSurface.Points, mainTris, MeanPoint(mainSurface.Points)) < 0.0)
  {
    Flip(mainTris);
    joined.MainWasFlipped = true;
  }
  TriangleSurface outwardBranch;
  outwardBranch.Points = branch.Points;
  outwardBranch.Triangles = branch.Triangles;
  if (ClosedVolume(outwardBranch) < 0.0)
  {
    Flip(outwardBranch.Triangles);
    joined.BranchWasFlipped = true;
  }
  std::vector<Point3> points = mainSurface.Points;
  points.insert(points.end(), branch.Points.begin(), branch.Points.end());
  std::vector<Triangle> branchTris = outwardBranch.Triangles;
  for (Triangle& tri : branchTris)
  {
    for (vtkIdType& v : tri)
    {
      v += mainPoints;
    }
  }
  ReportProgress(progress, 0.05);

  std::vector<char> branchNear;
  DisjointSets meeting(points.size());
  std::vector<vtkIdType> patch = TrianglesNearBranch(points, mainTris, branchTris, branchNear, meeting);
  if (patch.empty())
  {
    joined.Error = "The branch does not cross the main surface; place it so that its closed end lies inside the main "
                   "vessel and its open end outside.";
    return joined;
  }
  std::vector<char> inPatch(mainTris.size(), 0);
  for (vtkIdType t : patch)
  {
    inPatch[t] = 1;
  }
  const VertexStars mainStars = BuildVertexStars(mainSurface.Points.size(), mainTris);
  GrowPatch(inPatch, patch, mainTris, mainStars, std::max(parameters.PatchRings, 0));
  std::sort(patch.begin(), patch.end());
  joined.PatchTriangles = static_cast<vtkIdType>(patch.size());
  ReportProgress(progress, 0.15);

  // Each junction (a bypass has two) is united and cleaned on its own,
  // concurrently: the exact union's work and the cleanup's grow faster
  // than what they are given.
  const std::vector<JunctionParts> junctions = SeparateJunctions(patch, mainTris, branchTris, meeting);
  const std::size_t junctionCount = junctions.size();
  std::vector<vtkIdType> localOf(points.size(), -1);
  std::vector<LocalMesh> patchMeshes(junctionCount), branchMeshes(junctionCount);
  for (std::size_t j = 0; j < junctionCount; ++j)
  {
    patchMeshes[j] = MakeLocalMesh(points, mainTris, junctions[j].Patch, localOf);
  }
  // The branch's local meshes over its points as perturbed.
  auto makeBranchMeshes = [&]() {
    for (std::size_t j = 0; j < junctionCount; ++j)
    {
      LocalMesh& local = branchMeshes[j];
      if (junctions[j].Branch.size() == branchTris.size())
      {
        // The whole branch: every point, in order (local point v is branch
        // point v).
        local.Points.assign(points.begin() + mainPoints, points.end());
        local.Triangles = outwardBranch.Triangles;
        local.PointIds.resize(branch.Points.size());
        std::iota(local.PointIds.begin(), local.PointIds.end(), mainPoints);
        local.TriangleIds.resize(branchTris.size());
        std::iota(local.TriangleIds.begin(), local.TriangleIds.end(), mainTriangles);
        continue;
      }
      local = MakeLocalMesh(points, branchTris, junctions[j].Branch, localOf);
      for (vtkIdType& t : local.TriangleIds)
      {
        t += mainTriangles;
      }
    }
  };

  // Degenerate contact is resolved by moving the branch's vertices that
  // can touch the main surface (off its openings, which stay) by a small
  // amount, larger at each try. A thousandth of an edge at first: the
  // slivers a smaller one leaves are too thin for the cleanup's collapse,
  // which refuses triangles 1e8 times smaller than their neighbours.
  std::vector<char> movable(branch.Points.size(), 0);
  for (std::size_t t = 0; t < branchNear.size(); ++t)
  {
    if (branchNear[t])
    {
      for (vtkIdType v : outwardBranch.Triangles[t])
      {
        movable[v] = 1;
      }
    }
  }
  for (const BoundaryLoop& loop : ExtractBoundaryLoops(outwardBranch))
  {
    for (vtkIdType v : loop.PointIds)
    {
      movable[v] = 0;
    }
  }
  const double branchEdge = MeanEdgeLength(outwardBranch);
  constexpr int tries = 4;
  std::vector<LocalUnion> unions(junctionCount);
  auto forEachJunction = [&](const std::function<void(std::size_t)>& work) {
    vtkSMPTools::For(0, static_cast<vtkIdType>(junctionCount), 1, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType j = begin; j < end; ++j)
      {
        work(static_cast<std::size_t>(j));
      }
    });
  };
  bool degenerate = true;
  for (int attempt = 0; attempt < tries && degenerate; ++attempt)
  {
    if (attempt > 0)
    {
      const double size = branchEdge * std::pow(10.0, attempt - 4);
      std::mt19937 random(12345u + static_cast<unsigned>(attempt));
      std::uniform_real_distribution<double> offset(-size, size);
      for (std::size_t v = 0; v < branch.Points.size(); ++v)
      {
        if (movable[v])
        {
          points[mainPoints + v] = outwardBranch.Points[v] + Point3(offset(random), offset(random), offset(random));
        }
      }
      joined.Perturbations = attempt;
      joined.PerturbationSize = std::sqrt(3.0) * size;
    }
    makeBranchMeshes();
    forEachJunction([&](std::size_t j) {
      unions[j] = parameters.Method == BooleanMethod::Nef ? NefUnion(patchMeshes[j], branchMeshes[j])
                                                          : CorefineUnion(patchMeshes[j], branchMeshes[j]);
    });
    degenerate = std::any_of(unions.begin(), unions.end(), [](const LocalUnion& u) { return u.Degenerate; });
  }
  if (degenerate)
  {
    joined.Error = "The branch only touches the main surface (tangent, coplanar or vertex-on-vertex contact) even "
                   "after perturbation; move the branch so that it crosses the wall by a fraction of its radius.";
    return joined;
  }
  for (const LocalUnion& united : unions)
  {
    if (!united.Error.empty())
    {
      // Where the wall is open at the junction, the union's own sentence
      // (an intersection, an enclosed part) names a consequence, not the
      // cause.
      joined.Error = PatchIsOpen(patch, mainTris, mainStars)
        ? "The main surface is open where the branch meets it (a hole, or duplicate points never merged); fill the "
          "hole or merge the points (vtkCleanPolyData) first, or move the branch away from the opening."
        : united.Error;
      return joined;
    }
  }
  ReportProgress(progress, 0.6);

  // (The perturbed branch points are the result's already; each cleanup
  // moves only its own junction's points.)
  if (parameters.CleanJunction || parameters.SmoothJunction)
  {
    std::vector<std::string> errors(junctionCount);
    forEachJunction([&](std::size_t j) {
      errors[j] = CleanJunction(points, mainTriangles, unions[j], parameters.CleanJunction, parameters.SmoothJunction);
    });
    for (const std::string& error : errors)
    {
      if (!error.empty())
      {
        joined.Error = error;
        return joined;
      }
    }
  }
  // The junctions' unions as one, their new points numbered on.
  LocalUnion united;
  for (const LocalUnion& part : unions)
  {
    const vtkIdType before = static_cast<vtkIdType>(united.NewPoints.size());
    united.NewPoints.insert(united.NewPoints.end(), part.NewPoints.begin(), part.NewPoints.end());
    united.NewPointTriangle.insert(united.NewPointTriangle.end(), part.NewPointTriangle.begin(), part.NewPointTriangle.end());
    for (Triangle tri : part.Triangles)
    {
      for (vtkIdType& v : tri)
      {
        v = v >= 0 ? v : v - before;
      }
      united.Triangles.push_back(tri);
    }
    united.Source.insert(united.Source.end(), part.Source.begin(), part.Source.end());
    united.New.insert(united.New.end(), part.New.begin(), part.New.end());
  }
  ReportProgress(progress, 0.9);
  const vtkIdType inputPoints = static_cast<vtkIdType>(points.size());
  joined.Points = std::move(points);
  for (std::size_t k = 0; k < united.NewPoints.size(); ++k)
  {
    joined.Points.push_back(united.NewPoints[k]);
    InsertedPoint inserted;
    const vtkIdType t = united.NewPointTriangle[k];
    if (t >= 0)
    {
      // A triangle as the input had it.
      const bool onMain = t < mainTriangles;
      const Triangle& tri = onMain ? mainTris[t] : branchTris[t - mainTriangles];
      auto corner = [&](int i) -> const Point3& {
        return onMain ? mainSurface.Points[tri[i]] : branch.Points[tri[i] - mainPoints];
      };
      const std::array<double, 3> w = Barycentric(united.NewPoints[k], corner(0), corner(1), corner(2));
      inserted.From.assign(tri.begin(), tri.end());
      inserted.Weights.assign(w.begin(), w.end());
    }
    joined.Inserted.push_back(std::move(inserted));
  }
  const std::size_t kept = mainTris.size() - patch.size();
  joined.Triangles.reserve(kept + united.Triangles.size());
  joined.SourceTriangle.reserve(kept + united.Triangles.size());
  for (std::size_t t = 0; t < mainTris.size(); ++t)
  {
    if (!inPatch[t])
    {
      joined.Triangles.push_back(mainTris[t]);
      joined.SourceTriangle.push_back(static_cast<vtkIdType>(t));
    }
  }
  joined.Region.assign(joined.Triangles.size(), RegionValue(Region::Untouched));
  for (std::size_t t = 0; t < united.Triangles.size(); ++t)
  {
    Triangle tri = united.Triangles[t];
    for (vtkIdType& v : tri)
    {
      v = v >= 0 ? v : inputPoints + (-v - 1);
    }
    joined.Triangles.push_back(tri);
    joined.SourceTriangle.push_back(united.Source[t]);
    joined.Region.push_back(united.New[t] ? RegionValue(Region::Junction) : RegionValue(Region::Untouched));
    joined.JunctionTriangles += united.New[t] ? 1 : 0;
  }
  if (joined.MainWasFlipped)
  {
    Flip(joined.Triangles); // the union faces as the main surface did
  }
  ReportProgress(progress, 1.0);
  return joined;
}

JoinedInPlace JoinIntoSurface(TriangleSurface& surface, std::vector<unsigned char>& region,
  const std::vector<Triangle>& branchTriangles, unsigned char branchRegion, vtkIdType branchCellData,
  const JoinParameters& parameters, const ProgressCallback& progress)
{
  JoinedInPlace outcome;
  std::vector<Point3>& points = surface.Points;
  // The branch on its own points; branchPointIds[k] is its point k here.
  TriangleSurface branch;
  std::vector<vtkIdType> branchPointIds;
  std::vector<vtkIdType> localOf(points.size(), -1);
  for (Triangle tri : branchTriangles)
  {
    for (vtkIdType& v : tri)
    {
      if (localOf[v] < 0)
      {
        localOf[v] = static_cast<vtkIdType>(branch.Points.size());
        branch.Points.push_back(points[v]);
        branchPointIds.push_back(v);
      }
      v = localOf[v];
    }
    branch.Triangles.push_back(tri);
  }
  TriangleSurface main;
  main.Points = points;
  main.Triangles = surface.Triangles;
  const JoinedSurface joined = JoinBranch(main, branch, parameters, progress);
  if (!joined.Error.empty())
  {
    outcome.Error = joined.Error;
    return outcome;
  }
  // (Each was turned outward for the union on its own, and the union
  // faces as the main surface did: the branch may have faced either way.)

  // The join's main points are ours, its branch points ours through
  // branchPointIds, and its inserted points follow ours.
  const vtkIdType ourCount = static_cast<vtkIdType>(points.size());
  const vtkIdType branchCount = static_cast<vtkIdType>(branchPointIds.size());
  auto ours = [&](vtkIdType v) {
    return v < joined.MainPointCount           ? v
      : v < joined.MainPointCount + branchCount ? branchPointIds[v - joined.MainPointCount]
                                                 : ourCount + (v - joined.MainPointCount - branchCount);
  };
  std::vector<char> junction(points.size(), 0);
  auto setPoint = [&](vtkIdType v, const Point3& p) {
    junction[v] = junction[v] || !(points[v] == p);
    points[v] = p;
  };
  for (vtkIdType v = 0; v < joined.MainPointCount; ++v)
  {
    setPoint(v, joined.Points[v]);
  }
  for (vtkIdType k = 0; k < branchCount; ++k)
  {
    setPoint(branchPointIds[k], joined.Points[joined.MainPointCount + k]);
  }
  for (std::size_t k = 0; k < joined.Inserted.size(); ++k)
  {
    points.push_back(joined.Points[joined.MainPointCount + branchCount + static_cast<vtkIdType>(k)]);
    InsertedPoint inserted = joined.Inserted[k];
    for (vtkIdType& from : inserted.From)
    {
      from = ours(from);
    }
    surface.Inserted.push_back(std::move(inserted));
    junction.push_back(1);
  }
  std::vector<Triangle> triangles;
  std::vector<vtkIdType> sources, cellData;
  std::vector<unsigned char> regions;
  for (std::size_t t = 0; t < joined.Triangles.size(); ++t)
  {
    Triangle tri = joined.Triangles[t];
    for (vtkIdType& v : tri)
    {
      v = ours(v);
    }
    triangles.push_back(tri);
    const vtkIdType from = joined.SourceTriangle[t];
    const bool isJunction = joined.Region[t] == RegionValue(Region::Junction);
    const bool fromMain = from >= 0 && from < joined.MainTriangleCount;
    sources.push_back(fromMain ? surface.SourceOf(static_cast<std::size_t>(from)) : -1);
    cellData.push_back(fromMain ? surface.CellDataSourceOf(static_cast<std::size_t>(from)) : branchCellData);
    regions.push_back(isJunction ? RegionValue(Region::Junction) : fromMain ? region[from] : branchRegion);
  }
  surface.Triangles = std::move(triangles);
  surface.SourceTriangle = std::move(sources);
  surface.CellDataFrom = std::move(cellData);
  region = std::move(regions);
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(junction.size()); ++v)
  {
    if (junction[v])
    {
      outcome.JunctionPoints.push_back(v);
    }
  }
  outcome.JunctionTriangles = joined.JunctionTriangles;
  outcome.Perturbations = joined.Perturbations;
  outcome.BranchTurned = joined.MainWasFlipped != joined.BranchWasFlipped;
  return outcome;
}

} // namespace vi
