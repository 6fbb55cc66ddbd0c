// vtkBisectBifurcation against one vtkCleanPolyData pass of the same input:
// the AbdominalAneurysm phantom cut above the aneurysm and in both iliacs
// (the three outer parts in one surface), bisected with the default Y. The
// voxel sizes (0.4 and 0.2 of the default) make inputs of about 50k and 200k
// triangles, the sizes the goal (under 150 ms at 200k) is set at.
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

#include "viBenchPhantoms.h"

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

// range: the voxel size in hundredths of the default.
vtkPolyData* GetCase(int hundredths)
{
  static std::map<int, vtkSmartPointer<vtkPolyData>> cases;
  auto found = cases.find(hundredths);
  if (found != cases.end())
  {
    return found->second;
  }
  const vibench::Phantom& phantom = vibench::CachedPhantom(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM, hundredths);
  vtkPolyData* surface = phantom.Surface;
  vtkPolyData* centerlines = phantom.Centerline;
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(Part(surface, centerlines, "ProximalPoint", 0));
  append->AddInputData(Part(surface, centerlines, "DistalPoint1", 1));
  append->AddInputData(Part(surface, centerlines, "DistalPoint2", 1));
  append->Update();
  auto cut = vtkSmartPointer<vtkPolyData>::New();
  cut->DeepCopy(append->GetOutput());
  return cases.emplace(hundredths, cut).first->second;
}

} // namespace

static void BM_vtkBisectBifurcation(benchmark::State& state)
{
  vtkPolyData* input = GetCase(static_cast<int>(state.range(0)));
  vtkNew<vtkBisectBifurcation> bisect;
  bisect->SetInputData(input);
  vibench::TimeUpdates(state, bisect, input);
}
BENCHMARK(BM_vtkBisectBifurcation)->Arg(40)->Arg(20)->Unit(benchmark::kMillisecond);

static void BM_vtkCleanPolyData_BisectInput(benchmark::State& state)
{
  vtkPolyData* input = GetCase(static_cast<int>(state.range(0)));
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(input);
  vibench::TimeUpdates(state, clean, input, false);
}
BENCHMARK(BM_vtkCleanPolyData_BisectInput)->Arg(40)->Arg(20)->Unit(benchmark::kMillisecond);
