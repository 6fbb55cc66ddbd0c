// vtkVirtualSideBranchStent end to end (three splits, three morphs, the
// main stent, the side stent carried into it and closed, the local union
// with its junction cleanup, the output with its data) with the phantom's
// centerline given, on the CoronaryStenosis phantom at its landmarks at
// about 60k and 200k triangles (voxel sizes 0.84 and 0.46 of the default,
// as the join's benchmark). Beside it, on the same mesh: one
// vtkCleanPolyData pass (the least a pipeline does to a surface of that
// size) and vtkVirtualStent as a plain tubular stent over the same lesion,
// from ProximalPoint to 2 mm past the stenosis, short of the side branch's
// ostium (what the side stent and the union cost over the tubular one).
// Times are wall-clock: the self-intersection checks count on one slab of
// the mesh per thread of VTK's SMP backend.
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualSideBranchStent.h>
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
  return vibench::CachedPhantom(vtkVesselPhantomSource::CORONARY_STENOSIS, hundredths);
}

std::array<double, 3> Landmark(const Phantom& phantom, const char* name)
{
  std::array<double, 3> point;
  phantom.Surface->GetFieldData()->GetArray(name)->GetTuple(0, point.data());
  return point;
}
} // namespace

static void BM_vtkVirtualSideBranchStent(benchmark::State& state)
{
  const Phantom& phantom = GetPhantom(static_cast<int>(state.range(0)));
  vtkNew<vtkVirtualSideBranchStent> stent;
  stent->SetInputData(phantom.Surface);
  stent->SetCenterlineData(phantom.Centerline);
  stent->SetProximalPoint(Landmark(phantom, "ProximalPoint").data());
  stent->SetDistalPoint(Landmark(phantom, "DistalPoint").data());
  stent->SetSideBranchPoint(Landmark(phantom, "SideBranchPoint").data());
  vibench::TimeUpdates(state, stent, phantom.Surface);
  state.counters["junction"] = static_cast<double>(stent->GetNumberOfJunctionTriangles());
}
BENCHMARK(BM_vtkVirtualSideBranchStent)->Arg(84)->Arg(46)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_vtkVirtualStent_CoronaryStenosis(benchmark::State& state)
{
  const Phantom& phantom = GetPhantom(static_cast<int>(state.range(0)));
  // The main vessel's landmarks: ProximalPoint 10 mm along it, the
  // stenosis at 18 mm, the side branch at 24 mm and DistalPoint at 34 mm,
  // on a bend of 60 mm radius, close enough to the chord from the lesion
  // to DistalPoint that an eighth of that chord is about 20 mm along (the
  // stent projects the point onto the centerline).
  const std::array<double, 3> proximal = Landmark(phantom, "ProximalPoint");
  const std::array<double, 3> lesion = Landmark(phantom, "LesionPoint");
  const std::array<double, 3> distalLandmark = Landmark(phantom, "DistalPoint");
  double distal[3];
  for (int k = 0; k < 3; ++k)
  {
    distal[k] = lesion[k] + 0.125 * (distalLandmark[k] - lesion[k]);
  }
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputData(phantom.Surface);
  stent->SetCenterlineData(phantom.Centerline);
  stent->SetProximalPoint(proximal.data());
  stent->SetDistalPoint(distal);
  vibench::TimeUpdates(state, stent, phantom.Surface);
}
BENCHMARK(BM_vtkVirtualStent_CoronaryStenosis)->Arg(84)->Arg(46)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_vtkCleanPolyData_CoronaryStenosis(benchmark::State& state)
{
  const Phantom& phantom = GetPhantom(static_cast<int>(state.range(0)));
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(phantom.Surface);
  vibench::TimeUpdates(state, clean, phantom.Surface, false);
}
BENCHMARK(BM_vtkCleanPolyData_CoronaryStenosis)->Arg(84)->Arg(46)->Unit(benchmark::kMillisecond)->UseRealTime();
