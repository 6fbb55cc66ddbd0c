// vtkVesselPhantomSource, segmented and lofted, against the quick vessel a
// VTK user would build instead: vtkTubeFilter around the same centerline,
// triangulated.
#include <vtkVesselPhantomSource.h>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>
#include <vtkTubeFilter.h>

#include <benchmark/benchmark.h>

#include <string>

static void BM_vtkVesselPhantomSource(benchmark::State& state)
{
  // range(0): model; range(1): voxel size in hundredths of the default;
  // range(2): triangulation (0 segmentation, 1 lofted).
  vtkNew<vtkVesselPhantomSource> source;
  source->SetModel(static_cast<int>(state.range(0)));
  source->SetTriangulation(static_cast<int>(state.range(2)));
  source->Update();
  source->SetVoxelSize(source->GetVoxelSizeUsed() * state.range(1) / 100.0);
  for (auto _ : state)
  {
    source->Modified();
    source->Update();
  }
  state.counters["triangles"] = static_cast<double>(source->GetOutput()->GetNumberOfCells());
  state.SetLabel(std::string(source->GetModelAsString()) + ", " + source->GetTriangulationAsString());
}
BENCHMARK(BM_vtkVesselPhantomSource)
  ->ArgsProduct({ { 0, 1, 2, 3, 4, 5 }, { 100 }, { 0 } })
  ->Args({ 1, 33, 0 })
  ->ArgsProduct({ { 1, 3, 5 }, { 100 }, { 1 } })
  ->Unit(benchmark::kMillisecond);

static void BM_vtkTubeFilter_SameCenterline(benchmark::State& state)
{
  vtkNew<vtkVesselPhantomSource> source;
  source->SetModelToThoracicAneurysm();
  source->Update();
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(source->GetOutput(1));
  tube->SetRadius(12.0);
  tube->SetNumberOfSides(static_cast<int>(state.range(0)));
  tube->CappingOff();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(tube->GetOutputPort());
  for (auto _ : state)
  {
    tube->Modified();
    triangles->Update();
  }
  state.counters["triangles"] = static_cast<double>(triangles->GetOutput()->GetNumberOfCells());
}
BENCHMARK(BM_vtkTubeFilter_SameCenterline)->Arg(60)->Arg(240)->Unit(benchmark::kMillisecond);
