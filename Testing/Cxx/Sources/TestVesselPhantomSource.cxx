// vtkVesselPhantomSource: every model at three sizes and in both
// triangulations is one clean open 2-manifold, and its centerline is the
// true one; the lofted one really is lofted; capped, each is watertight with
// the open surface's points untouched.
#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viMeshIntegrity.h"
#include "viOpenings.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkVesselPhantomSource.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace
{
struct ModelFacts
{
  int Openings;
  std::vector<std::string> Landmarks;
};

// Indexed by vtkVesselPhantomSource::Models.
const ModelFacts& Facts(int model)
{
  static const std::vector<ModelFacts> facts = {
    { 2, { "ProximalPoint", "DistalPoint" } }, // Tube
    { 2, { "ProximalPoint", "DistalPoint", "LesionPoint" } }, // ThoracicAneurysm
    { 2, { "ProximalPoint", "DistalPoint", "LesionPoint" } }, // Coarctation
    { 3, { "ProximalPoint", "DistalPoint1", "DistalPoint2", "LesionPoint", "BifurcationPoint" } }, // AbdominalAneurysm
    { 3, { "ProximalPoint", "DistalPoint", "SideBranchPoint", "LesionPoint", "BifurcationPoint" } }, // CoronaryStenosis
    { 7, { "ProximalPoint", "DistalPoint", "SideBranchPoint", "LesionPoint", "BifurcationPoint" } }, // CoronaryTree
  };
  return facts[model];
}

double ModelSize(vtkPolyData* surface)
{
  return surface->GetLength(); // bounding-box diagonal
}

} // namespace

class PhantomAtSize : public ::testing::TestWithParam<std::tuple<int, double, int>>
{
};

TEST_P(PhantomAtSize, IsOneConsistentOpenManifoldWithoutSelfIntersections)
{
  const auto [model, factor, triangulation] = GetParam();
  const vitest::Phantom phantom = vitest::MakePhantom(model, factor, 0, 1.0, { triangulation });
  const vi::IntegrityReport report = vi::CheckSurfaceIntegrity(vi::ToTriangleSurface(phantom.Surface));
  // Segmentation: 5k coarse, 80k fine. Lofted: a third, its triangles being
  // three times as long.
  const double fewest = triangulation == vtkVesselPhantomSource::LOFTED ? 4000.0 : 20000.0;
  EXPECT_GT(report.NumberOfTriangles, fewest / (factor * factor));
  EXPECT_EQ(report.NumberOfConnectedComponents, 1);
  EXPECT_EQ(report.NumberOfNonManifoldEdges, 0);
  EXPECT_EQ(report.NumberOfBoundaryLoops, Facts(model).Openings);
  EXPECT_TRUE(report.IsConsistentlyOriented());
  EXPECT_EQ(report.NumberOfSelfIntersections, 0);
  EXPECT_EQ(report.NumberOfDegenerateTriangles, 0);
  EXPECT_GT(report.MinimumAngle, 0.0);
}

TEST_P(PhantomAtSize, CenterlineIsInsideTheLumenWithTheWallDistanceAsRadius)
{
  const auto [model, factor, triangulation] = GetParam();
  const vitest::Phantom phantom = vitest::MakePhantom(model, factor, 0, 1.0, { triangulation });
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(phantom.Surface);
  locator->BuildLocator();
  vtkDataArray* radius = phantom.Centerlines->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  ASSERT_NE(radius, nullptr);
  ASSERT_NE(phantom.Centerlines->GetPointData()->GetArray("Abscissa"), nullptr);
  ASSERT_GT(phantom.Centerlines->GetNumberOfPoints(), 10);
  // The paths' ends lie in the openings' planes, where inside and outside
  // meet (the closest wall point is on the rim); the next test places them.
  vtkDataArray* abscissa = phantom.Centerlines->GetPointData()->GetArray("Abscissa");
  auto isPathEnd = [&](vtkIdType i) {
    return abscissa->GetTuple1(i) == 0.0 || i + 1 == phantom.Centerlines->GetNumberOfPoints() ||
      abscissa->GetTuple1(i + 1) == 0.0;
  };
  int outside = 0;
  int wrongRadius = 0;
  double worst = 0.0;
  for (vtkIdType i = 0; i < phantom.Centerlines->GetNumberOfPoints(); ++i)
  {
    double p[3];
    phantom.Centerlines->GetPoint(i, p);
    const auto [distance, inside] = vitest::ProbeWall(locator, phantom.Surface, p);
    const double r = radius->GetTuple1(i);
    const double tolerance = std::max(0.1 * r, 0.5 * phantom.VoxelSize);
    outside += inside || isPathEnd(i) ? 0 : 1;
    wrongRadius += std::abs(r - distance) <= tolerance ? 0 : 1;
    worst = std::max(worst, std::abs(r - distance) / tolerance);
  }
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(wrongRadius, 0) << "worst radius error " << worst << " of the tolerance";
}

TEST_P(PhantomAtSize, CenterlinePathsRunFromTheInletToEachOutletCentroid)
{
  const auto [model, factor, triangulation] = GetParam();
  const vitest::Phantom phantom = vitest::MakePhantom(model, factor, 0, 1.0, { triangulation });
  const std::vector<vi::BoundaryLoop> loops = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(phantom.Surface));
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(phantom.Centerlines);
  ASSERT_EQ(paths.size(), static_cast<std::size_t>(Facts(model).Openings - 1));
  const double size = ModelSize(phantom.Surface);
  auto distanceToNearestCentroid = [&loops](const vi::Point3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& loop : loops)
    {
      best = std::min(best, (loop.Centroid - p).norm());
    }
    return best;
  };
  std::vector<vi::Point3> outlets;
  for (const auto& path : paths)
  {
    EXPECT_LT(distanceToNearestCentroid(path.Points.front()), 1e-9 * size);
    EXPECT_LT(distanceToNearestCentroid(path.Points.back()), 1e-9 * size);
    EXPECT_EQ(path.Points.front(), paths.front().Points.front()) << "every path starts at the inlet";
    for (const auto& other : outlets)
    {
      EXPECT_GT((other - path.Points.back()).norm(), 0.0) << "two paths end at one outlet";
    }
    outlets.push_back(path.Points.back());
  }
  // Abscissa is the arc length along each path.
  vtkDataArray* abscissa = phantom.Centerlines->GetPointData()->GetArray("Abscissa");
  vtkIdType offset = 0;
  for (const auto& path : paths)
  {
    const std::vector<double> s = vi::ArcLengths(path.Points);
    for (std::size_t i = 0; i < s.size(); ++i)
    {
      EXPECT_NEAR(abscissa->GetTuple1(offset + static_cast<vtkIdType>(i)), s[i], 1e-9 * size);
    }
    offset += static_cast<vtkIdType>(s.size());
  }
}

std::string SizeName(const ::testing::TestParamInfo<std::tuple<int, double, int>>& info)
{
  const double factor = std::get<1>(info.param);
  return vitest::ModelName(std::get<0>(info.param)) + (factor > 1.5 ? "Coarse" : factor > 0.75 ? "Default" : "Fine") +
    vitest::TriangulationName(std::get<2>(info.param));
}

INSTANTIATE_TEST_SUITE_P(AllModels, PhantomAtSize,
  ::testing::Combine(::testing::Range(0, static_cast<int>(vtkVesselPhantomSource::CORONARY_TREE)),
    ::testing::Values(2.0, 1.0, 0.5), ::testing::Range(0, vitest::NumberOfPhantomTriangulations)),
  SizeName);
// The tree's default voxel is already as large as its smallest outlet.
INSTANTIATE_TEST_SUITE_P(CoronaryTree, PhantomAtSize,
  ::testing::Combine(::testing::Values(static_cast<int>(vtkVesselPhantomSource::CORONARY_TREE)),
    ::testing::Values(1.0, 0.5), ::testing::Range(0, vitest::NumberOfPhantomTriangulations)),
  SizeName);

TEST(VesselPhantomSource, RefusesAVoxelLargerThanTheSmallestOutletAllows)
{
  vtkNew<vtkVesselPhantomSource> source;
  source->SetModelToCoronaryTree();
  source->Update();
  const double fine = source->GetVoxelSizeUsed();
  source->SetVoxelSize(2.0 * fine);
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(source);
  source->Update();
  EXPECT_EQ(source->GetOutput()->GetNumberOfCells(), 0);
  ASSERT_EQ(messages->Errors.size(), 1u);
  EXPECT_NE(messages->Errors.front().find("use a smaller VoxelSize"), std::string::npos) << messages->Errors.front();
}

class PhantomModel : public ::testing::TestWithParam<std::tuple<int, int>>
{
};

TEST_P(PhantomModel, LandmarksLieOnTheCenterlineInsideTheLumen)
{
  const auto [model, triangulation] = GetParam();
  const vitest::Phantom phantom = vitest::MakePhantom(model, 1.0, 0, 1.0, { triangulation });
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(phantom.Centerlines);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(phantom.Surface);
  locator->BuildLocator();
  for (const std::string& name : Facts(model).Landmarks)
  {
    for (vtkPolyData* output : { phantom.Surface.Get(), phantom.Centerlines.Get() })
    {
      vtkDataArray* array = output->GetFieldData()->GetArray(name.c_str());
      ASSERT_NE(array, nullptr) << name;
      ASSERT_EQ(array->GetNumberOfComponents(), 3);
      ASSERT_EQ(array->GetNumberOfTuples(), 1);
    }
    double p[3];
    phantom.Surface->GetFieldData()->GetArray(name.c_str())->GetTuple(0, p);
    const vi::CenterlineLocation at = vi::ProjectOntoCenterlines(paths, vi::Point3(p[0], p[1], p[2]));
    EXPECT_LT(at.Location.Distance, 1e-9 * ModelSize(phantom.Surface)) << name;
    EXPECT_TRUE(vitest::ProbeWall(locator, phantom.Surface, p).Inside) << name << " is outside the lumen";
  }
}

TEST_P(PhantomModel, SeedPerturbsReproduciblyAndStaysClean)
{
  const auto [model, triangulation] = GetParam();
  const vitest::PhantomMesh mesh{ triangulation };
  const vitest::Phantom a = vitest::MakePhantom(model, 1.0, 7, 1.0, mesh);
  const vitest::Phantom b = vitest::MakePhantom(model, 1.0, 7, 1.0, mesh);
  const vitest::Phantom nominal = vitest::MakePhantom(model, 1.0, 0, 1.0, mesh);
  ASSERT_EQ(a.Surface->GetNumberOfPoints(), b.Surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < a.Surface->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a.Surface->GetPoint(i, p);
    b.Surface->GetPoint(i, q);
    ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << "point " << i;
  }
  const std::vector<vi::CenterlinePath> perturbedPaths = vi::ReadCenterlinePaths(a.Centerlines);
  double difference = 0.0;
  for (const vi::CenterlinePath& path : vi::ReadCenterlinePaths(nominal.Centerlines))
  {
    for (const vi::Point3& p : path.Points)
    {
      difference = std::max(difference, vi::ProjectOntoCenterlines(perturbedPaths, p).Location.Distance);
    }
  }
  EXPECT_GT(difference, 2.0 * a.VoxelSize) << "seed 7 should move the centerline";
  for (int seed : { 1, 2, 3 })
  {
    const vitest::Phantom perturbed = vitest::MakePhantom(model, 1.0, seed, 1.0, mesh);
    const vi::IntegrityReport report = vi::CheckSurfaceIntegrity(vi::ToTriangleSurface(perturbed.Surface));
    EXPECT_EQ(report.NumberOfConnectedComponents, 1) << "seed " << seed;
    EXPECT_EQ(report.NumberOfNonManifoldEdges, 0) << "seed " << seed;
    EXPECT_EQ(report.NumberOfBoundaryLoops, Facts(model).Openings) << "seed " << seed;
    EXPECT_EQ(report.NumberOfSelfIntersections, 0) << "seed " << seed;
    EXPECT_TRUE(report.IsConsistentlyOriented()) << "seed " << seed;
  }
}

TEST_P(PhantomModel, UnitScaleScalesTheWholeModel)
{
  const auto [model, triangulation] = GetParam();
  const vitest::Phantom mm = vitest::MakePhantom(model, 1.0, 0, 1.0, { triangulation });
  const vitest::Phantom m = vitest::MakePhantom(model, 1.0, 0, 0.001, { triangulation });
  EXPECT_NEAR(m.VoxelSize, 0.001 * mm.VoxelSize, 1e-12 * mm.VoxelSize);
  const double ratio = m.Surface->GetLength() / mm.Surface->GetLength();
  EXPECT_NEAR(ratio, 0.001, 1e-6);
  const double cellRatio = static_cast<double>(m.Surface->GetNumberOfCells()) / mm.Surface->GetNumberOfCells();
  EXPECT_NEAR(cellRatio, 1.0, 0.01);
  EXPECT_EQ(vi::ExtractBoundaryLoops(vi::ToTriangleSurface(m.Surface)).size(), static_cast<std::size_t>(Facts(model).Openings));
}

// Lofted: the edges along the axis (nearer the centerline's tangent than
// half the angle of a ring quad's diagonal, atan(1 / LoftAspect)) are
// LoftAspect times as long as those around it (within 11 degrees of square
// to it), in the median, where the wall is as far from the centerline as
// its radius (not at a junction).
void ExpectEdgeRatio(int model, const vitest::PhantomMesh& mesh)
{
  SCOPED_TRACE("LoftAspect " + std::to_string(mesh.LoftAspect));
  const int triangulation = mesh.Triangulation;
  const vitest::Phantom phantom = vitest::MakePhantom(model, 1.0, 0, 1.0, mesh);
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(phantom.Centerlines);
  const vi::TriangleSurface surface = vi::ToTriangleSurface(phantom.Surface);
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  for (const vi::Triangle& t : surface.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
    }
  }
  // Each axial edge against the circumferential edges at its ends, so that
  // branches with different spacings do not mix.
  std::vector<std::pair<vtkIdType, vtkIdType>> along;
  std::vector<double> around;
  std::vector<double> aroundSum(surface.Points.size(), 0.0);
  std::vector<int> aroundCount(surface.Points.size(), 0);
  for (const auto& [a, b] : edges)
  {
    const vi::Point3 edge = surface.Points[b] - surface.Points[a];
    const vi::CenterlineLocation at =
      vi::ProjectOntoCenterlines(paths, 0.5 * (surface.Points[a] + surface.Points[b]));
    const double radius = vi::InterpolateAt(paths[at.Path].Radii, at.Location);
    if (std::abs(at.Location.Distance - radius) > 0.1 * radius)
    {
      continue;
    }
    const double cosine = std::abs(edge.normalized().dot(vi::TangentAt(paths[at.Path].Points, at.Location)));
    if (cosine > std::cos(0.5 * std::atan(1.0 / mesh.LoftAspect)))
    {
      along.emplace_back(a, b);
    }
    else if (cosine < std::sin(11.0 * vi::Pi / 180.0))
    {
      around.push_back(edge.norm());
      for (vtkIdType v : { a, b })
      {
        aroundSum[v] += edge.norm();
        ++aroundCount[v];
      }
    }
  }
  std::vector<double> ratios;
  for (const auto& [a, b] : along)
  {
    const int count = aroundCount[a] + aroundCount[b];
    if (count > 0)
    {
      ratios.push_back((surface.Points[b] - surface.Points[a]).norm() * count / (aroundSum[a] + aroundSum[b]));
    }
  }
  ASSERT_GT(ratios.size(), 100u);
  ASSERT_GT(around.size(), 100u);
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double ratio = median(ratios);
  if (triangulation == vtkVesselPhantomSource::LOFTED)
  {
    EXPECT_NEAR(ratio, mesh.LoftAspect, 0.2 * mesh.LoftAspect);
    // About a voxel around, as the segmentation's triangles are.
    EXPECT_NEAR(median(around), phantom.VoxelSize, 0.3 * phantom.VoxelSize);
  }
  else
  {
    EXPECT_LT(ratio, 1.5) << "a segmentation's triangles have no preferred direction";
  }
}

TEST_P(PhantomModel, LoftedEdgesAlongTheAxisAreLoftAspectTimesThoseAround)
{
  const auto [model, triangulation] = GetParam();
  ExpectEdgeRatio(model, { triangulation });
  if (triangulation == vtkVesselPhantomSource::LOFTED)
  {
    ExpectEdgeRatio(model, { triangulation, false, 6.0 });
  }
}

// Capped: watertight, consistent, without self-intersections; the open
// surface's points bit for bit and its triangles first, then one flat cap
// per opening (a fan around an added centre, or the rim's points alone),
// labelled by ModelFaceID.
TEST_P(PhantomModel, CappedIsTheOpenSurfaceWithAFlatCapOnEachOpening)
{
  const auto [model, triangulation] = GetParam();
  const vitest::Phantom open = vitest::MakePhantom(model, 1.0, 0, 1.0, { triangulation, false });
  const vitest::Phantom capped = vitest::MakePhantom(model, 1.0, 0, 1.0, { triangulation, true });
  const vi::TriangleSurface surface = vi::ToTriangleSurface(capped.Surface);
  const vi::IntegrityReport report = vi::CheckSurfaceIntegrity(surface);
  EXPECT_EQ(report.NumberOfBoundaryLoops, 0);
  EXPECT_EQ(report.NumberOfConnectedComponents, 1);
  EXPECT_EQ(report.NumberOfNonManifoldEdges, 0);
  EXPECT_TRUE(report.IsConsistentlyOriented());
  EXPECT_EQ(report.NumberOfSelfIntersections, 0);
  EXPECT_EQ(report.NumberOfDegenerateTriangles, 0);
  EXPECT_GT(vi::SignedVolume(surface), 0.0) << "outward normals";

  const int openings = Facts(model).Openings;
  const vtkIdType wallPoints = open.Surface->GetNumberOfPoints();
  ASSERT_GE(capped.Surface->GetNumberOfPoints(), wallPoints);
  ASSERT_LE(capped.Surface->GetNumberOfPoints(), wallPoints + openings);
  if (triangulation == vtkVesselPhantomSource::LOFTED)
  {
    EXPECT_EQ(capped.Surface->GetNumberOfPoints(), wallPoints + openings) << "a lofted rim takes a centre fan";
  }
  for (vtkIdType i = 0; i < wallPoints; ++i)
  {
    ASSERT_TRUE(vitest::SameBits(vitest::PointOf(capped.Surface, i), vitest::PointOf(open.Surface, i))) << "point " << i;
  }
  const vtkIdType wallCells = open.Surface->GetNumberOfCells();
  for (vtkIdType c = 0; c < wallCells; ++c)
  {
    ASSERT_EQ(vitest::CellPoints(capped.Surface, c), vitest::CellPoints(open.Surface, c)) << "cell " << c;
  }

  vtkDataArray* faceIds = capped.Surface->GetCellData()->GetArray("ModelFaceID");
  ASSERT_NE(faceIds, nullptr);
  ASSERT_EQ(faceIds->GetNumberOfTuples(), capped.Surface->GetNumberOfCells());
  EXPECT_EQ(open.Surface->GetCellData()->GetArray("ModelFaceID"), nullptr);
  std::map<int, std::vector<vtkIdType>> caps;
  for (vtkIdType c = 0; c < capped.Surface->GetNumberOfCells(); ++c)
  {
    const int id = static_cast<int>(faceIds->GetTuple1(c));
    if (c < wallCells)
    {
      ASSERT_EQ(id, 1) << "cell " << c;
    }
    else
    {
      caps[id].push_back(c);
    }
  }
  ASSERT_EQ(caps.size(), static_cast<std::size_t>(openings));
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(capped.Centerlines);
  for (const auto& [id, cells] : caps)
  {
    EXPECT_GE(id, 2);
    EXPECT_LE(id, openings + 1);
    // Flat: every cap vertex in the plane of its first triangle.
    const std::array<vtkIdType, 3> first = vitest::CellPoints(capped.Surface, cells.front());
    const vi::Point3 origin = vitest::PointOf(capped.Surface, first[0]);
    const vi::Point3 normal = (vitest::PointOf(capped.Surface, first[1]) - origin)
                                .cross(vitest::PointOf(capped.Surface, first[2]) - origin)
                                .normalized();
    double deviation = 0.0;
    for (vtkIdType c : cells)
    {
      for (vtkIdType v : vitest::CellPoints(capped.Surface, c))
      {
        deviation = std::max(deviation, std::abs(normal.dot(vitest::PointOf(capped.Surface, v) - origin)));
      }
    }
    EXPECT_LT(deviation, 1e-3 * capped.VoxelSize) << "cap " << id;
  }
  // The inlet's cap is 2: its area centroid is where every path starts.
  vi::Point3 weighted = vi::Point3::Zero();
  double area = 0.0;
  for (vtkIdType c : caps[2])
  {
    const std::array<vtkIdType, 3> t = vitest::CellPoints(capped.Surface, c);
    const vi::Point3 a = vitest::PointOf(capped.Surface, t[0]), b = vitest::PointOf(capped.Surface, t[1]),
                     d = vitest::PointOf(capped.Surface, t[2]);
    const double triangleArea = 0.5 * (b - a).cross(d - a).norm();
    weighted += triangleArea * (a + b + d) / 3.0;
    area += triangleArea;
  }
  EXPECT_LT((weighted / area - paths.front().Points.front()).norm(), 0.1 * capped.VoxelSize);
}

INSTANTIATE_TEST_SUITE_P(AllModels, PhantomModel,
  ::testing::Combine(
    ::testing::Range(0, vitest::NumberOfPhantomModels), ::testing::Range(0, vitest::NumberOfPhantomTriangulations)),
  [](const ::testing::TestParamInfo<std::tuple<int, int>>& info) {
    return vitest::ModelName(std::get<0>(info.param)) + vitest::TriangulationName(std::get<1>(info.param));
  });

TEST(VesselPhantomSource, ReachesAQuarterMillionTriangles)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::THORACIC_ANEURYSM, 0.3);
  EXPECT_GE(phantom.Surface->GetNumberOfCells(), 250000);
  const vi::IntegrityReport report = vi::CheckSurfaceIntegrity(vi::ToTriangleSurface(phantom.Surface));
  EXPECT_EQ(report.NumberOfBoundaryLoops, 2);
  EXPECT_EQ(report.NumberOfSelfIntersections, 0);
  EXPECT_EQ(report.NumberOfNonManifoldEdges, 0);
}

TEST(VesselPhantomSource, CoarctationNarrowsToFortyPercentOfTheDiameter)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::COARCTATION);
  vtkDataArray* radius = phantom.Centerlines->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  double range[2];
  radius->GetRange(range);
  EXPECT_NEAR(range[0] / range[1], 0.4, 0.05);
}

TEST(VesselPhantomSource, BadParametersGiveAnErrorAndEmptyOutputs)
{
  struct Case
  {
    double UnitScale;
    double VoxelSize;
  };
  for (const Case& c : { Case{ -1.0, 0.0 }, Case{ 0.0, 0.0 }, Case{ 1.0, -0.5 }, Case{ 1.0, 100.0 },
         Case{ 1.0, std::nan("") } })
  {
    vtkNew<vtkVesselPhantomSource> source;
    vtkNew<vitest::MessageCapture> messages;
    messages->Watch(source);
    source->SetUnitScale(c.UnitScale);
    source->SetVoxelSize(c.VoxelSize);
    source->Update();
    EXPECT_EQ(messages->Errors.size(), 1u) << c.UnitScale << " " << c.VoxelSize;
    EXPECT_EQ(source->GetOutput(0)->GetNumberOfPoints(), 0);
    EXPECT_EQ(source->GetOutput(1)->GetNumberOfPoints(), 0);
  }
  for (double aspect : { 0.0, -3.0, std::nan("") })
  {
    vtkNew<vtkVesselPhantomSource> source;
    vtkNew<vitest::MessageCapture> messages;
    messages->Watch(source);
    source->SetTriangulationToLofted();
    source->SetLoftAspect(aspect);
    source->Update();
    ASSERT_EQ(messages->Errors.size(), 1u) << "LoftAspect " << aspect;
    EXPECT_NE(messages->Errors.front().find("LoftAspect"), std::string::npos) << messages->Errors.front();
    EXPECT_EQ(source->GetOutput(0)->GetNumberOfPoints(), 0);
    EXPECT_EQ(source->GetOutput(1)->GetNumberOfPoints(), 0);
  }
}
