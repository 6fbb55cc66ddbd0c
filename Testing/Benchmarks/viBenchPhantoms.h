// The phantoms the benchmarks time the filters on, generated once per run
// and size: a benchmark's setup is not what it measures.
#ifndef viBenchPhantoms_h
#define viBenchPhantoms_h

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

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
} // namespace vibench

#endif
