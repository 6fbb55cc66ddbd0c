// vtkVirtualStent end to end (two splits, two morphs, the bridge, the
// output with its data) with the phantom's centerline given, on the
// ThoracicAneurysm phantom at about 60k and 200k triangles; one
// vtkCleanPolyData pass over the same mesh is the yardstick (the least a
// pipeline does to a surface of that size). The goal is a stent that
// follows a dragged point in ParaView live: under 100 ms at 200k.
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualStent.h>

#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include "viBenchPhantoms.h"

#include <benchmark/benchmark.h>


namespace
{
using vibench::Phantom;

// range: the voxel size in hundredths of the default.
const Phantom& GetPhantom(int hundredths)
{
  return vibench::CachedPhantom(vtkVesselPhantomSource::THORACIC_ANEURYSM, hundredths);
}
} // namespace

static void BM_vtkVirtualStent(benchmark::State& state)
{
  const Phantom& phantom = GetPhantom(static_cast<int>(state.range(0)));
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputData(phantom.Surface);
  stent->SetCenterlineData(phantom.Centerline);
  stent->SetProximalPoint(phantom.Surface->GetFieldData()->GetArray("ProximalPoint")->GetTuple3(0));
  stent->SetDistalPoint(phantom.Surface->GetFieldData()->GetArray("DistalPoint")->GetTuple3(0));
  vibench::TimeUpdates(state, stent, phantom.Surface);
}
BENCHMARK(BM_vtkVirtualStent)->Arg(68)->Arg(38)->Unit(benchmark::kMillisecond);

static void BM_vtkCleanPolyData(benchmark::State& state)
{
  const Phantom& phantom = GetPhantom(static_cast<int>(state.range(0)));
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(phantom.Surface);
  vibench::TimeUpdates(state, clean, phantom.Surface, false);
}
BENCHMARK(BM_vtkCleanPolyData)->Arg(68)->Arg(38)->Unit(benchmark::kMillisecond);
