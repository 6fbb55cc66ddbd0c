// vtkVirtualBypassGraft end to end (the bowed path, the graft tube with its
// immersed ends closed, the union at both anastomoses with its junction
// cleanup, the output with its data) on the CoronaryStenosis phantom at its
// ProximalPoint and DistalPoint landmarks, at about 60k and 200k triangles
// (voxel sizes 0.84 and 0.46 of the default, as the side-branch stent's
// benchmark, whose vtkVirtualSideBranchStent and vtkCleanPolyData rows on
// the same meshes are the ones to compare with). The filter computes the
// vessel's centerline itself (port 1 is the graft's path, not a
// centerline) on its first update and keeps it for the next ones of the
// same input, as in ParaView; the timed updates reuse it. Times are
// wall-clock: the two anastomoses are united and cleaned on VTK's SMP
// threads, and the final check counts on one slab per thread.
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualBypassGraft.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include "viBenchPhantoms.h"

#include <benchmark/benchmark.h>

#include <array>

namespace
{
std::array<double, 3> Landmark(const vibench::Phantom& phantom, const char* name)
{
  std::array<double, 3> point;
  phantom.Surface->GetFieldData()->GetArray(name)->GetTuple(0, point.data());
  return point;
}
} // namespace

// range: the voxel size in hundredths of the default.
static void BM_vtkVirtualBypassGraft(benchmark::State& state)
{
  const vibench::Phantom& phantom =
    vibench::CachedPhantom(vtkVesselPhantomSource::CORONARY_STENOSIS, static_cast<int>(state.range(0)));
  vtkNew<vtkVirtualBypassGraft> graft;
  graft->SetInputData(phantom.Surface);
  graft->SetProximalPoint(Landmark(phantom, "ProximalPoint").data());
  graft->SetDistalPoint(Landmark(phantom, "DistalPoint").data());
  graft->Update(); // the centerline, computed once and kept
  vibench::TimeUpdates(state, graft, phantom.Surface);
  state.counters["junction"] = static_cast<double>(graft->GetNumberOfJunctionTriangles());
}
BENCHMARK(BM_vtkVirtualBypassGraft)->Arg(84)->Arg(46)->Unit(benchmark::kMillisecond)->UseRealTime();
