// vtkVirtualBifurcatedStentGraft end to end (three splits, three morphs,
// the bisected device, the output with its data) with the phantom's
// centerline given, on the AbdominalAneurysm phantom at about 50k and 200k
// triangles (voxel sizes 0.84 and 0.42 of the default). Beside it, on the
// same mesh: one vtkCleanPolyData pass (the least a pipeline does to a
// surface of that size) and vtkVirtualStent as a straight tube graft over
// the same aneurysm, from ProximalPoint to the aorta 15 mm above the
// bifurcation, where the sac has ended (what the bifurcated device costs
// over the tubular one). The goal: under 150 ms at 200k. Times
// are wall-clock: the final self-intersection check counts on one slab
// of the mesh per thread of VTK's SMP backend.
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualBifurcatedStentGraft.h>
#include <vtkVirtualStent.h>

#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include "viBenchPhantoms.h"

#include <benchmark/benchmark.h>

#include <array>

namespace
{
using vibench::Phantom;

// range: the voxel size in hundredths of the default.
const Phantom& GetPhantom(int hundredths)
{
  return vibench::CachedPhantom(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM, hundredths);
}

std::array<double, 3> Landmark(const Phantom& phantom, const char* name)
{
  std::array<double, 3> point;
  phantom.Surface->GetFieldData()->GetArray(name)->GetTuple(0, point.data());
  return point;
}
} // namespace

static void BM_vtkVirtualBifurcatedStentGraft(benchmark::State& state)
{
  const Phantom& phantom = GetPhantom(static_cast<int>(state.range(0)));
  vtkNew<vtkVirtualBifurcatedStentGraft> graft;
  graft->SetInputData(phantom.Surface);
  graft->SetCenterlineData(phantom.Centerline);
  graft->SetProximalPoint(Landmark(phantom, "ProximalPoint").data());
  graft->SetDistalPoint1(Landmark(phantom, "DistalPoint1").data());
  graft->SetDistalPoint2(Landmark(phantom, "DistalPoint2").data());
  vibench::TimeUpdates(state, graft, phantom.Surface);
}
BENCHMARK(BM_vtkVirtualBifurcatedStentGraft)->Arg(84)->Arg(42)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_vtkVirtualStent_AbdominalAneurysm(benchmark::State& state)
{
  const Phantom& phantom = GetPhantom(static_cast<int>(state.range(0)));
  // The phantom's ProximalPoint is 35 mm down the aorta and its bifurcation
  // 150 mm: 0.87 of the way is 15 mm above the bifurcation. The stent
  // projects the point onto the centerline.
  const std::array<double, 3> proximal = Landmark(phantom, "ProximalPoint");
  const std::array<double, 3> bifurcation = Landmark(phantom, "BifurcationPoint");
  double distal[3];
  for (int k = 0; k < 3; ++k)
  {
    distal[k] = proximal[k] + 0.87 * (bifurcation[k] - proximal[k]);
  }
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputData(phantom.Surface);
  stent->SetCenterlineData(phantom.Centerline);
  stent->SetProximalPoint(proximal.data());
  stent->SetDistalPoint(distal);
  vibench::TimeUpdates(state, stent, phantom.Surface);
}
BENCHMARK(BM_vtkVirtualStent_AbdominalAneurysm)->Arg(84)->Arg(42)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_vtkCleanPolyData_AbdominalAneurysm(benchmark::State& state)
{
  const Phantom& phantom = GetPhantom(static_cast<int>(state.range(0)));
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(phantom.Surface);
  vibench::TimeUpdates(state, clean, phantom.Surface, false);
}
BENCHMARK(BM_vtkCleanPolyData_AbdominalAneurysm)->Arg(84)->Arg(42)->Unit(benchmark::kMillisecond)->UseRealTime();
