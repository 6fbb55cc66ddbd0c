// What every benchmark shares: the phantoms it times the filters on,
// generated once per run and size (a benchmark's setup is not what it
// measures), and the timed loop.
#ifndef viBenchPhantoms_h
#define viBenchPhantoms_h

#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

#include <benchmark/benchmark.h>

namespace vibench
{
struct Phantom
{
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPolyData> Centerline; // the source's second output
};

// vtkVesselPhantomSource's `model` (its MODEL constants) at `hundredths`
// hundredths of the model's default voxel size.
const Phantom& CachedPhantom(int model, int hundredths);

// The timed loop: `filter` re-run on every iteration; counters give the
// input's triangles and, with `countOutput`, the output's.
void TimeUpdates(benchmark::State& state, vtkPolyDataAlgorithm* filter, vtkPolyData* input, bool countOutput = true);
} // namespace vibench

#endif
