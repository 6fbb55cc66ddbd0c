// vtkJoinBranch: the core's union with both inputs' data carried through,
// the junction marked, progress reported, and one error sentence with an
// empty output for each kind of bad input.
#include "viBranchTube.h"
#include "JoinChecks.h"
#include "viTestUtilities.h"

#include "viConventions.h"
#include "vtkJoinBranch.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace
{

using namespace jointest;
using vi::Point3;

struct FilterRun
{
  std::vector<std::string> Errors;
  std::vector<double> Progress;
  vtkSmartPointer<vtkPolyData> Output;
  vtkIdType PatchTriangles = 0;
  vtkIdType JunctionTriangles = 0;
};

FilterRun RunFilter(vtkPolyData* main, vtkPolyData* branch, int method = vtkJoinBranch::COREFINEMENT)
{
  vtkNew<vtkJoinBranch> join;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(join);
  FilterRun run;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&run.Progress);
  progress->SetCallback([](vtkObject* caller, unsigned long, void* data, void*) {
    static_cast<std::vector<double>*>(data)->push_back(static_cast<vtkAlgorithm*>(caller)->GetProgress());
  });
  join->AddObserver(vtkCommand::ProgressEvent, progress);
  join->SetInputData(main);
  if (branch)
  {
    join->SetBranchData(branch);
  }
  join->SetBooleanMethod(method);
  join->Update();
  run.Errors = messages->Errors;
  run.Output = vitest::Copy(join->GetOutput());
  run.PatchTriangles = join->GetNumberOfPatchTriangles();
  run.JunctionTriangles = join->GetNumberOfJunctionTriangles();
  return run;
}

void ExpectOneErrorAndNothing(const FilterRun& run, const std::string& words)
{
  ASSERT_EQ(run.Errors.size(), 1u);
  EXPECT_NE(run.Errors[0].find(words), std::string::npos) << run.Errors[0];
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
  EXPECT_EQ(run.Output->GetNumberOfCells(), 0);
}

template <typename ArrayT>
vtkSmartPointer<ArrayT> Filled(const char* name, vtkIdType count, double value)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  array->SetNumberOfTuples(count);
  array->Fill(value);
  return array;
}

TEST(JoinBranchFilter, CarriesBothInputsDataAndMarksTheJunction)
{
  const JoinCase c = PhantomCase(0, true, 60.0);
  vtkNew<vtkPolyData> main;
  main->DeepCopy(c.Main);
  main->GetPointData()->AddArray(Filled<vtkDoubleArray>("Marker", main->GetNumberOfPoints(), 1.0));
  vtkSmartPointer<vtkPolyData> branch = BranchPolyData(c);
  branch->GetPointData()->AddArray(Filled<vtkDoubleArray>("Marker", branch->GetNumberOfPoints(), 2.0));
  branch->GetCellData()->AddArray(
    Filled<vtkUnsignedCharArray>(vi::InterventionRegionArray, branch->GetNumberOfCells(), vi::RegionValue(vi::Region::Device)));

  const FilterRun run = RunFilter(main, branch);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors[0];
  vitest::ExpectOneCleanManifold(run.Output);
  // The filter's union is the core's.
  const Joined core = Join(c);
  EXPECT_EQ(run.Output->GetNumberOfCells(), static_cast<vtkIdType>(core.Surface.Triangles.size()));
  EXPECT_EQ(run.JunctionTriangles, core.Surface.JunctionTriangles);
  EXPECT_GT(run.PatchTriangles, 0);

  vtkDataArray* region = run.Output->GetCellData()->GetArray(vi::InterventionRegionArray);
  vtkDataArray* cellIds = run.Output->GetCellData()->GetArray(vi::OriginalCellIdsArray);
  vtkDataArray* faces = run.Output->GetCellData()->GetArray(vi::ModelFaceIDArray);
  ASSERT_TRUE(region && cellIds && faces);
  const vtkIdType mainCells = main->GetNumberOfCells();
  vtkDataArray* inputFaces = main->GetCellData()->GetArray(vi::ModelFaceIDArray);
  std::map<int, vtkIdType> capCells, inputCapCells;
  for (vtkIdType t = 0; t < mainCells; ++t)
  {
    const int face = static_cast<int>(inputFaces->GetComponent(t, 0));
    inputCapCells[face] += face != 1;
  }
  vtkIdType junction = 0;
  for (vtkIdType t = 0; t < run.Output->GetNumberOfCells(); ++t)
  {
    const int value = static_cast<int>(region->GetComponent(t, 0));
    const vtkIdType source = static_cast<vtkIdType>(cellIds->GetComponent(t, 0));
    const int face = static_cast<int>(faces->GetComponent(t, 0));
    capCells[face] += face != 1;
    if (value == vi::RegionValue(vi::Region::Junction))
    {
      ++junction;
      continue;
    }
    ASSERT_GE(source, 0);
    // The branch's cells keep theirs (Device) and take the wall's label.
    EXPECT_EQ(value, source < mainCells ? 0 : vi::RegionValue(vi::Region::Device)) << "cell " << t;
    if (source >= mainCells)
    {
      EXPECT_EQ(face, 1);
    }
  }
  EXPECT_EQ(junction, run.JunctionTriangles);
  // The caps are far from the branch: all there with their labels.
  EXPECT_EQ(capCells, inputCapCells);

  vtkDataArray* marker = run.Output->GetPointData()->GetArray("Marker");
  vtkDataArray* pointIds = run.Output->GetPointData()->GetArray(vi::OriginalPointIdsArray);
  ASSERT_TRUE(marker && pointIds);
  for (vtkIdType v = 0; v < run.Output->GetNumberOfPoints(); ++v)
  {
    const vtkIdType original = static_cast<vtkIdType>(pointIds->GetComponent(v, 0));
    const double expected = original < 0 ? -1.0 : original < main->GetNumberOfPoints() ? 1.0 : 2.0;
    if (expected > 0.0)
    {
      EXPECT_EQ(marker->GetComponent(v, 0), expected);
    }
    else
    {
      // New points interpolate one side's data.
      const double value = marker->GetComponent(v, 0);
      EXPECT_TRUE(std::abs(value - 1.0) < 1e-12 || std::abs(value - 2.0) < 1e-12) << value;
    }
  }
  ASSERT_FALSE(run.Progress.empty());
  EXPECT_EQ(run.Progress.back(), 1.0);
  for (std::size_t k = 1; k < run.Progress.size(); ++k)
  {
    EXPECT_GE(run.Progress[k], run.Progress[k - 1]);
  }
}

TEST(JoinBranchFilter, RefusesAMissingBranch)
{
  const JoinCase c = PhantomCase(0, false, 90.0);
  ExpectOneErrorAndNothing(RunFilter(c.Main, nullptr), "connect the branch surface");
  vtkNew<vtkPolyData> empty;
  ExpectOneErrorAndNothing(RunFilter(c.Main, empty), "connect the branch surface");
}

TEST(JoinBranchFilter, RefusesAnEmptyMainSurface)
{
  const JoinCase c = PhantomCase(0, false, 90.0);
  vtkNew<vtkPolyData> empty;
  ExpectOneErrorAndNothing(RunFilter(empty, BranchPolyData(c)), "empty");
}

TEST(JoinBranchFilter, RefusesABranchThatMissesTheMainSurface)
{
  JoinCase c = PhantomCase(0, false, 90.0);
  for (Point3& p : c.Branch.Points)
  {
    p += Point3(0.0, 0.0, 40.0);
  }
  ExpectOneErrorAndNothing(RunFilter(c.Main, BranchPolyData(c)), "does not cross the main surface");
}

TEST(JoinBranchFilter, RefusesANonManifoldMainSurfaceWhereTheBranchMeetsIt)
{
  // A fin: a third triangle on an edge of a main triangle the branch
  // crosses.
  const JoinCase c = PhantomCase(0, false, 90.0);
  const Joined good = Join(c);
  ASSERT_TRUE(good.Surface.Error.empty());
  vtkNew<vtkPolyData> main;
  main->DeepCopy(c.Main);
  const Point3 crossing = good.Surface.Points.back(); // an intersection point
  vtkIdType nearest = 0;
  double best = 1e300;
  for (vtkIdType t = 0; t < main->GetNumberOfCells(); ++t)
  {
    const auto tri = vitest::CellPoints(main, t);
    const Point3 centre =
      (vitest::PointOf(main, tri[0]) + vitest::PointOf(main, tri[1]) + vitest::PointOf(main, tri[2])) / 3.0;
    if ((centre - crossing).norm() < best)
    {
      best = (centre - crossing).norm();
      nearest = t;
    }
  }
  const auto tri = vitest::CellPoints(main, nearest);
  const Point3 apex = (vitest::PointOf(main, tri[0]) + vitest::PointOf(main, tri[1])) / 2.0 + Point3(0.0, 0.0, 0.05);
  const vtkIdType apexId = main->GetPoints()->InsertNextPoint(apex.data());
  const vtkIdType fin[3] = { tri[0], tri[1], apexId };
  main->GetPolys()->InsertNextCell(3, fin);
  main->GetCellData()->Initialize();
  main->GetPointData()->Initialize();
  const FilterRun run = RunFilter(main, BranchPolyData(c));
  ASSERT_FALSE(run.Errors.empty());
  EXPECT_EQ(run.Errors.size(), 1u);
  EXPECT_NE(run.Errors[0].find("2-manifold"), std::string::npos) << run.Errors[0];
  EXPECT_EQ(run.Output->GetNumberOfCells(), 0);
}

// A surface whose triangles face inward (as some writers leave them) is
// joined facing outward, and the union is turned back: every main cell
// outside the patch runs as it did in the input.
TEST(JoinBranchFilter, KeepsAnInwardFacingMainSurfaceFacingInward)
{
  const JoinCase c = PhantomCase(0, true, 60.0);
  vtkNew<vtkPolyData> main;
  main->DeepCopy(c.Main);
  vtkNew<vtkCellArray> reversed;
  for (vtkIdType t = 0; t < main->GetNumberOfCells(); ++t)
  {
    const auto ids = vitest::CellPoints(main, t);
    const vtkIdType turned[3] = { ids[0], ids[2], ids[1] };
    reversed->InsertNextCell(3, turned);
  }
  main->SetPolys(reversed);
  vtkSmartPointer<vtkPolyData> branch = BranchPolyData(c);
  const FilterRun run = RunFilter(main, branch);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors[0];
  vitest::ExpectOneCleanManifold(run.Output);
  vtkDataArray* cellIds = run.Output->GetCellData()->GetArray(vi::OriginalCellIdsArray);
  vtkDataArray* pointIds = run.Output->GetPointData()->GetArray(vi::OriginalPointIdsArray);
  vtkDataArray* region = run.Output->GetCellData()->GetArray(vi::InterventionRegionArray);
  ASSERT_TRUE(cellIds && pointIds && region);
  vtkIdType same = 0, turnedOver = 0;
  for (vtkIdType t = 0; t < run.Output->GetNumberOfCells(); ++t)
  {
    const vtkIdType original = static_cast<vtkIdType>(cellIds->GetTuple1(t));
    if (original < 0 || original >= main->GetNumberOfCells() || region->GetTuple1(t) != 0)
    {
      continue;
    }
    const auto ids = vitest::CellPoints(run.Output, t);
    const auto input = vitest::CellPoints(main, original);
    std::array<vtkIdType, 3> mapped;
    for (int k = 0; k < 3; ++k)
    {
      mapped[k] = static_cast<vtkIdType>(pointIds->GetTuple1(ids[k]));
    }
    bool rotation = false;
    for (int r = 0; r < 3; ++r)
    {
      rotation = rotation || (mapped[0] == input[r] && mapped[1] == input[(r + 1) % 3] && mapped[2] == input[(r + 2) % 3]);
    }
    ++(rotation ? same : turnedOver);
  }
  EXPECT_GT(same, main->GetNumberOfCells() / 2);
  EXPECT_EQ(turnedOver, 0);
}

TEST(JoinBranchFilter, NamesItsMethods)
{
  vtkNew<vtkJoinBranch> join;
  EXPECT_EQ(std::string(join->GetBooleanMethodAsString()), "Corefinement");
  join->SetBooleanMethodToNef();
  EXPECT_EQ(std::string(join->GetBooleanMethodAsString()), "Nef");
  join->SetBooleanMethod(7);
  EXPECT_EQ(join->GetBooleanMethod(), vtkJoinBranch::COREFINEMENT);
}

} // namespace
