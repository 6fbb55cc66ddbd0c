// vtkSplitByPlane: 300 random cuts on every phantom at two sizes and on both
// real meshes, each checked for what the split promises (manifold parts that
// share the contour, untouched cells and vertices bit for bit, contour
// vertices on the plane, no folds, no self-intersections, no larger area);
// the optimizer against the Tube's true tangent; bad input. (The Hager-Zhang
// core has its own test, Core/TestConjugateGradient.cxx.)
#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viMeshIntegrity.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkSplitByPlane.h>
#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricTorus.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace
{
using vitest::PointOf;
using vitest::CellPoints;


using vi::Pi;

vi::Point3 CellNormal(vtkPolyData* data, const std::array<vtkIdType, 3>& ids)
{
  const vi::Point3 a = PointOf(data, ids[0]), b = PointOf(data, ids[1]), c = PointOf(data, ids[2]);
  return (b - a).cross(c - a);
}

// What a mesh under test is, measured once.
struct Subject
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Surface;
  std::vector<vi::CenterlinePath> Paths;
  std::size_t Openings = 0;
  double Size = 0.0;                // bounding-box diagonal
  double MeanEdge = 0.0;
  std::vector<double> LongestEdgeAt; // per vertex
  vi::IntegrityReport Integrity;
};

Subject MakeSubject(const std::string& name, vtkSmartPointer<vtkPolyData> surface, vtkPolyData* centerlines)
{
  Subject subject;
  subject.Name = name;
  subject.Surface = surface;
  subject.Paths = vi::ReadCenterlinePaths(centerlines);
  subject.Openings = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(surface)).size();
  subject.Size = surface->GetLength();
  subject.MeanEdge = vi::MeanEdgeLength(vi::ToTriangleSurface(surface));
  subject.LongestEdgeAt.assign(surface->GetNumberOfPoints(), 0.0);
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    const auto ids = CellPoints(surface, c);
    for (int k = 0; k < 3; ++k)
    {
      const double length = (PointOf(surface, ids[k]) - PointOf(surface, ids[(k + 1) % 3])).norm();
      subject.LongestEdgeAt[ids[k]] = std::max(subject.LongestEdgeAt[ids[k]], length);
      subject.LongestEdgeAt[ids[(k + 1) % 3]] = std::max(subject.LongestEdgeAt[ids[(k + 1) % 3]], length);
    }
  }
  subject.Integrity = vi::CheckSurfaceIntegrity(vi::ToTriangleSurface(surface));
  return subject;
}

struct Cut
{
  vi::Point3 Origin;
  vi::Point3 Normal;
};

// A point along a random path, away from its ends by three radii, either on
// the centerline or out towards the wall; the tangent tilted by up to 40
// degrees about a random axis.
Cut RandomCut(const Subject& subject, std::mt19937& random)
{
  std::uniform_int_distribution<std::size_t> pickPath(0, subject.Paths.size() - 1);
  const vi::CenterlinePath& path = subject.Paths[pickPath(random)];
  const std::vector<double> arc = vi::ArcLengths(path.Points);
  // Clear of the openings by three radii, and by a few edges where an
  // outlet is only a few edges across (the CoronaryTree's).
  const double margin0 = 3.0 * path.Radii.front() + 3.0 * subject.MeanEdge;
  const double margin1 = 3.0 * path.Radii.back() + 3.0 * subject.MeanEdge;
  std::uniform_real_distribution<double> along(margin0, std::max(margin0, arc.back() - margin1));
  const vi::PolylineLocation at = vi::LocateAbscissa(path.Points, arc, along(random));
  const std::vector<vi::Point3> tangents = vi::Tangents(path.Points);
  const vi::Point3 tangent = tangents[at.Segment].normalized();
  const double radius = vi::InterpolateAt(path.Radii, at);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const vi::Point3 side = Eigen::AngleAxisd(2.0 * Pi * unit(random), tangent) * tangent.unitOrthogonal();
  Cut cut;
  cut.Origin = at.Point + (unit(random) < 0.5 ? 0.0 : 0.8 * radius) * side;
  const vi::Point3 axis = Eigen::AngleAxisd(2.0 * Pi * unit(random), tangent) * tangent.unitOrthogonal();
  cut.Normal = Eigen::AngleAxisd(40.0 * Pi / 180.0 * unit(random), axis) * tangent;
  return cut;
}

// Every promise of the split, for one cut. Returns false (with failures
// recorded) when something does not hold.
void CheckCut(const Subject& subject, vtkSplitByPlane* split)
{
  vtkPolyData* input = subject.Surface;
  vtkPolyData* parts[2] = { split->GetOutput(0), split->GetOutput(1) };
  vtkPolyData* contour = split->GetOutput(2);
  ASSERT_GT(parts[0]->GetNumberOfCells(), 0);
  ASSERT_GT(parts[1]->GetNumberOfCells(), 0);
  ASSERT_GE(contour->GetNumberOfPoints(), 3);
  const vi::Point3 normal(split->GetNormalUsed());
  const vi::Point3 planePoint(split->GetPlanePoint());
  ASSERT_NEAR(normal.norm(), 1.0, 1e-12);
  EXPECT_LE(split->GetCrossSectionArea(), split->GetInitialCrossSectionArea());

  std::set<vtkIdType> contourOriginals;
  vtkIdTypeArray* contourIds = vtkIdTypeArray::SafeDownCast(contour->GetPointData()->GetArray("vtkOriginalPointIds"));
  ASSERT_NE(contourIds, nullptr);
  for (vtkIdType k = 0; k < contour->GetNumberOfPoints(); ++k)
  {
    if (contourIds->GetValue(k) >= 0)
    {
      contourOriginals.insert(contourIds->GetValue(k));
    }
    EXPECT_LE(std::abs(normal.dot(PointOf(contour, k) - planePoint)), 1e-12 * subject.Size);
  }

  std::vector<int> unchangedCopies(input->GetNumberOfCells(), 0);
  std::vector<char> covered(input->GetNumberOfCells(), 0);
  std::vector<char> touches(input->GetNumberOfCells(), 0);
  std::size_t loops = 0;
  for (vtkPolyData* part : parts)
  {
    auto* pointIds = vtkIdTypeArray::SafeDownCast(part->GetPointData()->GetArray("vtkOriginalPointIds"));
    auto* cellIds = vtkIdTypeArray::SafeDownCast(part->GetCellData()->GetArray("vtkOriginalCellIds"));
    vtkDataArray* marks = part->GetPointData()->GetArray("CutContour");
    ASSERT_TRUE(pointIds && cellIds && marks);
    ASSERT_EQ(part->GetPoints()->GetDataType(), VTK_DOUBLE);

    // Vertices: off the contour bit-identical; on it, on the plane and
    // moved by at most an incident edge.
    for (vtkIdType v = 0; v < part->GetNumberOfPoints(); ++v)
    {
      const vtkIdType original = pointIds->GetValue(v);
      const bool onContour = marks->GetTuple1(v) != 0.0;
      const vi::Point3 p = PointOf(part, v);
      if (onContour)
      {
        EXPECT_LE(std::abs(normal.dot(p - planePoint)), 1e-12 * subject.Size);
        if (original >= 0)
        {
          EXPECT_LE((p - PointOf(input, original)).norm(), subject.LongestEdgeAt[original]);
        }
      }
      else
      {
        ASSERT_GE(original, 0) << "an inserted point off the contour";
        const vi::Point3 q = PointOf(input, original);
        EXPECT_TRUE(p.x() == q.x() && p.y() == q.y() && p.z() == q.z()) << "vertex " << original << " moved";
      }
    }

    // Cells: which input cell each is, whether it is that cell unchanged,
    // and no triangle by the contour turned by 90 degrees or more.
    for (vtkIdType c = 0; c < part->GetNumberOfCells(); ++c)
    {
      const vtkIdType source = cellIds->GetValue(c);
      ASSERT_GE(source, 0);
      covered[source] = 1;
      const auto ids = CellPoints(part, c);
      const auto inputIds = CellPoints(input, source);
      bool onContour = false, same = true;
      for (int k = 0; k < 3; ++k)
      {
        onContour = onContour || marks->GetTuple1(ids[k]) != 0.0;
        same = same && pointIds->GetValue(ids[k]) == inputIds[k];
      }
      if (onContour || !same)
      {
        touches[source] = 1;
      }
      if (same && !onContour)
      {
        ++unchangedCopies[source];
      }
      if (onContour)
      {
        EXPECT_GT(CellNormal(part, ids).dot(CellNormal(input, inputIds)), 0.0) << "a triangle by the contour folded";
      }
    }

    // The part: a manifold whose loops are its openings plus the contour.
    const vi::IntegrityReport report = vi::CheckSurfaceIntegrity(vi::ToTriangleSurface(part));
    EXPECT_EQ(report.NumberOfNonManifoldEdges, 0);
    EXPECT_LE(report.NumberOfDegenerateTriangles, subject.Integrity.NumberOfDegenerateTriangles);
    EXPECT_LE(report.NumberOfSelfIntersections, subject.Integrity.NumberOfSelfIntersections);
    int contourLoops = 0;
    for (const vi::BoundaryLoop& loop : vi::ExtractBoundaryLoops(vi::ToTriangleSurface(part)))
    {
      ++loops;
      bool all = true;
      for (vtkIdType v : loop.PointIds)
      {
        all = all && marks->GetTuple1(v) != 0.0;
      }
      if (all)
      {
        ++contourLoops;
        EXPECT_EQ(static_cast<vtkIdType>(loop.PointIds.size()), contour->GetNumberOfPoints());
      }
    }
    EXPECT_EQ(contourLoops, 1);
  }
  EXPECT_EQ(loops, subject.Openings + 2);
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    EXPECT_TRUE(covered[c]) << "input cell " << c << " is in neither part";
    if (!touches[c])
    {
      EXPECT_EQ(unchangedCopies[c], 1) << "input cell " << c;
    }
  }
}

std::vector<Subject> Subjects()
{
  std::vector<Subject> subjects;
  for (int model = 0; model < vitest::NumberOfPhantomModels; ++model)
  {
    // The tree's default voxel is already as coarse as its smallest outlet allows.
    for (double factor : { model == vtkVesselPhantomSource::CORONARY_TREE ? 0.75 : 2.0, 1.0 })
    {
      const vitest::Phantom phantom = vitest::MakePhantom(model, factor);
      subjects.push_back(MakeSubject(vitest::ModelName(model) + " x" + std::to_string(factor), phantom.Surface,
        phantom.Centerlines));
    }
    const vitest::Phantom lofted = vitest::MakePhantom(model, 1.0, 0, 1.0, { vtkVesselPhantomSource::LOFTED });
    subjects.push_back(MakeSubject(vitest::ModelName(model) + " lofted", lofted.Surface, lofted.Centerlines));
  }
  subjects.push_back(MakeSubject("thoracic_aorta_arch", vitest::ReadTestSurface("thoracic_aorta_arch.vtp"),
    vitest::ReadTestSurface("thoracic_aorta_arch_centerlines.vtp")));
  vtkSmartPointer<vtkPolyData> abdominal = vitest::ReadTestSurface("abdominal_aorta_open_ends.stl");
  vtkNew<vtkVesselCenterline> centerline;
  centerline->SetInputData(abdominal);
  centerline->Update();
  subjects.push_back(MakeSubject("abdominal_aorta_open_ends", abdominal, centerline->GetOutput()));
  return subjects;
}

} // namespace

TEST(SplitByPlane, FiveHundredRandomCutsKeepEveryPromise)
{
  std::mt19937 random(2026);
  int cuts = 0;
  vtkIdType moved = 0, splitEdges = 0, splitForFolds = 0, flips = 0;
  for (const Subject& subject : Subjects())
  {
    const vtkIdType splitBefore = splitEdges, foldsBefore = splitForFolds;
    for (int k = 0; k < 25; ++k)
    {
      const Cut cut = RandomCut(subject, random);
      SCOPED_TRACE(subject.Name + " cut " + std::to_string(k));
      vtkNew<vtkSplitByPlane> split;
      vtkNew<vitest::MessageCapture> messages;
      messages->Watch(split);
      split->SetInputData(subject.Surface);
      split->SetOrigin(cut.Origin.data());
      split->SetNormal(cut.Normal.data());
      split->Update();
      ASSERT_TRUE(messages->Errors.empty()) << messages->Errors.front();
      CheckCut(subject, split);
      moved += split->GetNumberOfMovedVertices();
      splitEdges += split->GetNumberOfSplitEdges();
      splitForFolds += split->GetNumberOfSplitEdgesForFolds();
      flips += split->GetNumberOfFlippedEdges();
      ++cuts;
    }
    std::cout << subject.Name << ": " << splitEdges - splitBefore << " edges split, "
              << splitForFolds - foldsBefore << " of them where a move would fold a triangle\n";
  }
  EXPECT_GE(cuts, 500);
  // Splits are the exception, for slivers only.
  EXPECT_LT(splitEdges, moved / 10);
  std::cout << cuts << " cuts: " << moved << " vertices moved, " << splitEdges << " edges split (" << splitForFolds
            << " for folds), " << flips << " edges flipped\n";
}

// The phantom cases on both triangulations: a segmentation's and a lofted
// model's (long axial edges).
class SplitOfPhantom : public ::testing::TestWithParam<int>
{
};

TEST_P(SplitOfPhantom, OptimizedNormalFindsTheTubeAxisFromThirtyDegrees)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE, 1.0, 0, 1.0, { GetParam() });
  const std::vector<vi::CenterlinePath> truth = vi::ReadCenterlinePaths(tube.Centerlines);
  const std::vector<double> arc = vi::ArcLengths(truth[0].Points);
  const std::vector<vi::Point3> tangents = vi::Tangents(truth[0].Points);
  for (double fraction : { 0.3, 0.5, 0.7 })
  {
    const vi::PolylineLocation at = vi::LocateAbscissa(truth[0].Points, arc, fraction * arc.back());
    const vi::Point3 tangent = tangents[at.Segment].normalized();
    const vi::Point3 start = Eigen::AngleAxisd(30.0 * Pi / 180.0, tangent.unitOrthogonal()) * tangent;
    vtkNew<vtkSplitByPlane> split;
    split->SetInputData(tube.Surface);
    split->SetOrigin(at.Point.data());
    split->SetNormal(start.data());
    split->Update();
    const vi::Point3 normal(split->GetNormalUsed());
    // The section's own centre decides which tangent it should be square to.
    vtkPolyData* contour = split->GetOutput(2);
    vi::Point3 centre = vi::Point3::Zero();
    for (vtkIdType k = 0; k < contour->GetNumberOfPoints(); ++k)
    {
      centre += PointOf(contour, k);
    }
    centre /= static_cast<double>(contour->GetNumberOfPoints());
    const vi::CenterlineLocation nearest = vi::ProjectOntoCenterlines(truth, centre);
    const vi::Point3 trueTangent = tangents[nearest.Location.Segment].normalized();
    const double angle = std::acos(std::min(1.0, std::abs(normal.dot(trueTangent)))) * 180.0 / Pi;
    EXPECT_LT(angle, 2.0) << "at " << fraction << " of the tube";
    EXPECT_LT(split->GetCrossSectionArea(), split->GetInitialCrossSectionArea());
  }
}

TEST_P(SplitOfPhantom, OptimizeNormalOffKeepsTheNormal)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE, 1.0, 0, 1.0, { GetParam() });
  const std::vector<vi::CenterlinePath> truth = vi::ReadCenterlinePaths(tube.Centerlines);
  const vi::Point3 middle = truth[0].Points[truth[0].Points.size() / 2];
  const vi::Point3 normal = vi::Point3(1.0, 0.3, 0.2).normalized();
  vtkNew<vtkSplitByPlane> split;
  split->SetInputData(tube.Surface);
  split->SetOrigin(middle.data());
  split->SetNormal(normal.data());
  split->OptimizeNormalOff();
  split->Update();
  EXPECT_NEAR((vi::Point3(split->GetNormalUsed()) - normal).norm(), 0.0, 1e-15);
  EXPECT_EQ(split->GetCrossSectionArea(), split->GetInitialCrossSectionArea());
}

TEST_P(SplitOfPhantom, CenterlineOnPortOneGivesTheStartingNormal)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::COARCTATION, 1.0, 0, 1.0, { GetParam() });
  const std::vector<vi::CenterlinePath> truth = vi::ReadCenterlinePaths(phantom.Centerlines);
  const vi::Point3 point = truth[0].Points[truth[0].Points.size() / 3];
  vtkNew<vtkSplitByPlane> split;
  split->SetInputData(phantom.Surface);
  split->SetCenterlineData(phantom.Centerlines);
  split->SetOrigin(point.data());
  split->SetNormal(1.0, 0.0, 0.0); // ignored: the centerline's tangent starts the search
  split->OptimizeNormalOff();
  split->Update();
  const vi::CenterlineLocation at = vi::ProjectOntoCenterlines(truth, point);
  const vi::Point3 tangent = vi::Tangents(truth[0].Points)[at.Location.Segment];
  EXPECT_GT(vi::Point3(split->GetNormalUsed()).dot(tangent.normalized()), std::cos(5.0 * Pi / 180.0));
  // Behind is upstream: the inlet (the path's first point) is in part 0.
  EXPECT_LT(vi::Point3(split->GetNormalUsed()).dot(truth[0].Points.front() - point), 0.0);
}

TEST_P(SplitOfPhantom, PartsCarryTheInputsPointAndCellData)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::THORACIC_ANEURYSM, 1.0, 0, 1.0, { GetParam() });
  vtkNew<vtkPolyData> surface;
  surface->DeepCopy(phantom.Surface);
  vtkNew<vtkDoubleArray> pointValues;
  pointValues->SetName("PointValue");
  for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
  {
    pointValues->InsertNextValue(0.5 * static_cast<double>(v));
  }
  surface->GetPointData()->AddArray(pointValues);
  vtkNew<vtkIdTypeArray> cellValues;
  cellValues->SetName("CellValue");
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    cellValues->InsertNextValue(7 * c);
  }
  surface->GetCellData()->AddArray(cellValues);

  const std::vector<vi::CenterlinePath> truth = vi::ReadCenterlinePaths(phantom.Centerlines);
  const vi::Point3 point = truth[0].Points[truth[0].Points.size() / 4];
  vtkNew<vtkSplitByPlane> split;
  split->SetInputData(surface);
  split->SetCenterlineData(phantom.Centerlines);
  split->SetOrigin(point.data());
  split->Update();
  for (int port = 0; port < 2; ++port)
  {
    vtkPolyData* part = split->GetOutput(port);
    vtkDataArray* values = part->GetPointData()->GetArray("PointValue");
    vtkDataArray* cells = part->GetCellData()->GetArray("CellValue");
    auto* pointIds = vtkIdTypeArray::SafeDownCast(part->GetPointData()->GetArray("vtkOriginalPointIds"));
    auto* cellIds = vtkIdTypeArray::SafeDownCast(part->GetCellData()->GetArray("vtkOriginalCellIds"));
    ASSERT_TRUE(values && cells && pointIds && cellIds);
    for (vtkIdType v = 0; v < part->GetNumberOfPoints(); ++v)
    {
      if (pointIds->GetValue(v) >= 0)
      {
        EXPECT_EQ(values->GetTuple1(v), 0.5 * static_cast<double>(pointIds->GetValue(v)));
      }
    }
    for (vtkIdType c = 0; c < part->GetNumberOfCells(); ++c)
    {
      EXPECT_EQ(cells->GetTuple1(c), 7.0 * static_cast<double>(cellIds->GetValue(c)));
    }
  }
}

namespace
{
// One error sentence and three empty outputs.
void ExpectOneErrorAndEmptyOutputs(vtkPolyData* surface, const vi::Point3& origin, const vi::Point3& normal,
  const std::string& mentions)
{
  vtkNew<vtkSplitByPlane> split;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(split);
  split->SetInputData(surface);
  split->SetOrigin(origin.data());
  split->SetNormal(normal.data());
  split->Update();
  ASSERT_EQ(messages->Errors.size(), 1u);
  EXPECT_NE(messages->Errors[0].find(mentions), std::string::npos) << messages->Errors[0];
  for (int port = 0; port < 3; ++port)
  {
    EXPECT_EQ(split->GetOutput(port)->GetNumberOfPoints(), 0);
  }
}
} // namespace

INSTANTIATE_TEST_SUITE_P(Triangulations, SplitOfPhantom, ::testing::Range(0, vitest::NumberOfPhantomTriangulations),
  [](const ::testing::TestParamInfo<int>& info) { return vitest::TriangulationName(info.param); });

TEST(SplitByPlane, BadInputGivesOneErrorAndEmptyOutputs)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  const std::vector<vi::CenterlinePath> truth = vi::ReadCenterlinePaths(tube.Centerlines);
  const vi::Point3 middle = truth[0].Points[truth[0].Points.size() / 2];
  const vi::Point3 tangent = vi::Tangents(truth[0].Points)[truth[0].Points.size() / 2];
  const double radius = truth[0].Radii[truth[0].Points.size() / 2];
  const double size = tube.Surface->GetLength();

  // A plane that misses the mesh: parallel to the tube's axis, far to the side.
  const vi::Point3 side = tangent.unitOrthogonal();
  ExpectOneErrorAndEmptyOutputs(tube.Surface, middle + 2.0 * size * side, side, "misses");
  // An Origin far from the surface, on a plane that still crosses the tube.
  ExpectOneErrorAndEmptyOutputs(tube.Surface, middle + 20.0 * radius * side, tangent, "from the surface");
  // A zero normal.
  ExpectOneErrorAndEmptyOutputs(tube.Surface, middle, vi::Point3::Zero(), "Normal");
  // A plane along the axis at an end of the tube runs into the opening.
  const vi::Point3 endTangent = vi::Tangents(truth[0].Points)[2];
  const vi::Point3 across = endTangent.unitOrthogonal();
  ExpectOneErrorAndEmptyOutputs(
    tube.Surface, truth[0].Points[2] + radius * across, endTangent.cross(across), "opening");
  // A plane tangent to the wall has no section across the vessel.
  ExpectOneErrorAndEmptyOutputs(tube.Surface, middle + radius * side, side, "along the wall");
  // An empty surface.
  ExpectOneErrorAndEmptyOutputs(vtkNew<vtkPolyData>(), middle, tangent, "empty");

  // A handle: a meridian section of a torus does not separate it.
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(10.0);
  torus->SetCrossSectionRadius(2.0);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(120);
  source->SetVResolution(30);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->SetTolerance(1e-6);
  clean->Update();
  ExpectOneErrorAndEmptyOutputs(clean->GetOutput(), vi::Point3(10.3, 0.1, 0.0), vi::Point3(0.0, 1.0, 0.0), "handle");
}
