#include "viBenchPhantoms.h"

#include <vtkNew.h>
#include <vtkVesselPhantomSource.h>

#include <map>
#include <utility>

namespace vibench
{
const Phantom& CachedPhantom(int model, int hundredths)
{
  static std::map<std::pair<int, int>, Phantom> phantoms;
  const auto key = std::make_pair(model, hundredths);
  auto found = phantoms.find(key);
  if (found != phantoms.end())
  {
    return found->second;
  }
  vtkNew<vtkVesselPhantomSource> source;
  source->SetModel(model);
  source->Update();
  source->SetVoxelSize(source->GetVoxelSizeUsed() * hundredths / 100.0);
  source->Update();
  Phantom phantom;
  phantom.Surface = source->GetOutput(0);
  phantom.Centerline = source->GetOutput(1);
  return phantoms.emplace(key, phantom).first->second;
}

void TimeUpdates(benchmark::State& state, vtkPolyDataAlgorithm* filter, vtkPolyData* input, bool countOutput)
{
  for (auto _ : state)
  {
    filter->Modified();
    filter->Update();
  }
  state.counters["triangles"] = static_cast<double>(input->GetNumberOfCells());
  if (countOutput)
  {
    state.counters["output"] = static_cast<double>(filter->GetOutput()->GetNumberOfCells());
  }
}
} // namespace vibench
