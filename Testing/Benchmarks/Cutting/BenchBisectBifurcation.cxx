// vtkBisectBifurcation against one vtkCleanPolyData pass of the same input:
// the AbdominalAneurysm phantom at its default voxel size and at 0.5 of it,
// cut above the aneurysm and in both iliacs (the three outer parts in one
// surface), bisected with the default Y.
#include "viTypes.h"

#include <vtkBisectBifurcation.h>
#include <vtkSplitByPlane.h>
#include <vtkVesselPhantomSource.h>

#include <vtkAppendPolyData.h>
#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <benchmark/benchmark.h>

#include <map>

namespace
{

vtkSmartPointer<vtkPolyData> Part(vtkPolyData* surface, vtkPolyData* centerlines, const char* landmark, int part)
{
  double origin[3];
  surface->GetFieldData()->GetArray(landmark)->GetTuple(0, origin);
  vtkNew<vtkSplitByPlane> split;
  split->SetInputData(surface);
  split->SetCenterlineData(centerlines);
  split->SetOrigin(origin);
  split->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(split->GetOutput(part));
  return copy;
}

// range: 0 the default voxel size, 1 half of it.
vtkPolyData* GetCase(int which)
{
  static std::map<int, vtkSmartPointer<vtkPolyData>> cases;
  auto found = cases.find(which);
  if (found != cases.end())
  {
    return found->second;
  }
  vtkNew<vtkVesselPhantomSource> source;
  source->SetModelToAbdominalAneurysm();
  source->Update();
  if (which == 1)
  {
    source->SetVoxelSize(0.5 * source->GetVoxelSizeUsed());
    source->Update();
  }
  vtkPolyData* surface = source->GetOutput(0);
  vtkPolyData* centerlines = source->GetOutput(1);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(Part(surface, centerlines, "ProximalPoint", 0));
  append->AddInputData(Part(surface, centerlines, "DistalPoint1", 1));
  append->AddInputData(Part(surface, centerlines, "DistalPoint2", 1));
  append->Update();
  auto cut = vtkSmartPointer<vtkPolyData>::New();
  cut->DeepCopy(append->GetOutput());
  return cases.emplace(which, cut).first->second;
}

} // namespace

static void BM_vtkBisectBifurcation(benchmark::State& state)
{
  vtkPolyData* input = GetCase(static_cast<int>(state.range(0)));
  vtkNew<vtkBisectBifurcation> bisect;
  bisect->SetInputData(input);
  for (auto _ : state)
  {
    bisect->Modified();
    bisect->Update();
  }
  state.counters["triangles"] = static_cast<double>(input->GetNumberOfCells());
  state.counters["output"] = static_cast<double>(bisect->GetOutput()->GetNumberOfCells());
}
BENCHMARK(BM_vtkBisectBifurcation)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

static void BM_vtkCleanPolyData_BisectInput(benchmark::State& state)
{
  vtkPolyData* input = GetCase(static_cast<int>(state.range(0)));
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(input);
  for (auto _ : state)
  {
    clean->Modified();
    clean->Update();
  }
  state.counters["triangles"] = static_cast<double>(input->GetNumberOfCells());
}
BENCHMARK(BM_vtkCleanPolyData_BisectInput)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);
