// vtkJoinBranch (both methods) against what a user would run instead on
// the same capped CoronaryStenosis phantom (about 60k and 200k triangles)
// and a side-branch tube at 60 degrees: VTK's two booleans, and one
// vtkCleanPolyData pass for scale. The whole-mesh CGAL peers are in
// BenchJoinBranchCgal.cxx and BenchJoinBranchNef.cxx. Counter `valid`: 1
// when the result is one clean connected 2-manifold with the openings a
// union must have (the branch's outer end for the join; none for the
// peers, which need the branch closed).
#include "JoinBenchCases.h"
#include "viBenchPhantoms.h"

#include <vtkJoinBranch.h>

#include <vtkBooleanOperationPolyDataFilter.h>
#include <vtkCleanPolyData.h>
#include <vtkLoopBooleanPolyDataFilter.h>
#include <vtkNew.h>
#include <vtkTriangleFilter.h>

#include <benchmark/benchmark.h>

namespace
{

void JoinBenchmark(benchmark::State& state, int method)
{
  const joinbench::JoinCase& c = joinbench::GetJoinCase(static_cast<int>(state.range(0)));
  vtkNew<vtkJoinBranch> join;
  join->SetInputData(c.Main);
  join->SetBranchData(c.Branch);
  join->SetBooleanMethod(method);
  vibench::TimeUpdates(state, join, c.Main, false);
  state.counters["patch"] = static_cast<double>(join->GetNumberOfPatchTriangles());
  state.counters["junction"] = static_cast<double>(join->GetNumberOfJunctionTriangles());
  state.counters["valid"] = joinbench::IsValidUnion(join->GetOutput(), 1) ? 1.0 : 0.0;
}

// VTK's booleans leave polygons and lines: triangulated for the check.
bool ValidPeerUnion(vtkPolyData* output)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(output);
  triangles->PassLinesOff();
  triangles->PassVertsOff();
  triangles->Update();
  return joinbench::IsValidUnion(triangles->GetOutput(), 0);
}

} // namespace

static void BM_vtkJoinBranch_Corefinement(benchmark::State& state)
{
  JoinBenchmark(state, vtkJoinBranch::COREFINEMENT);
}
BENCHMARK(BM_vtkJoinBranch_Corefinement)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

static void BM_vtkJoinBranch_Nef(benchmark::State& state)
{
  JoinBenchmark(state, vtkJoinBranch::NEF);
}
BENCHMARK(BM_vtkJoinBranch_Nef)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

// One of VTK's boolean filters, as a user would set it up for a union.
template <class BooleanFilter>
void VtkBooleanBenchmark(benchmark::State& state)
{
  const joinbench::JoinCase& c = joinbench::GetJoinCase(static_cast<int>(state.range(0)));
  vtkNew<BooleanFilter> boolean;
  boolean->SetOperationToUnion();
  boolean->SetInputData(0, c.Main);
  boolean->SetInputData(1, c.ClosedBranch);
  vibench::TimeUpdates(state, boolean, c.Main, false);
  state.counters["valid"] = ValidPeerUnion(boolean->GetOutput()) ? 1.0 : 0.0;
}

static void BM_vtkBooleanOperationPolyDataFilter(benchmark::State& state)
{
  VtkBooleanBenchmark<vtkBooleanOperationPolyDataFilter>(state);
}
BENCHMARK(BM_vtkBooleanOperationPolyDataFilter)->DenseRange(0, 1)->Iterations(1)->Unit(benchmark::kMillisecond);

static void BM_vtkLoopBooleanPolyDataFilter(benchmark::State& state)
{
  VtkBooleanBenchmark<vtkLoopBooleanPolyDataFilter>(state);
}
BENCHMARK(BM_vtkLoopBooleanPolyDataFilter)->DenseRange(0, 1)->Iterations(1)->Unit(benchmark::kMillisecond);

static void BM_JoinInput_vtkCleanPolyData(benchmark::State& state)
{
  const joinbench::JoinCase& c = joinbench::GetJoinCase(static_cast<int>(state.range(0)));
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(c.Main);
  vibench::TimeUpdates(state, clean, c.Main, false);
}
BENCHMARK(BM_JoinInput_vtkCleanPolyData)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);
