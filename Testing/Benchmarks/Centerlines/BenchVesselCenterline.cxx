// vtkVesselCenterline on phantoms of 20k, 100k and 250k triangles, at three
// voxel sizes, on the CoronaryTree phantom with its defaults (its smallest
// outlets set the voxel size), and on the real thoracic aorta. Neither VTK nor Debian's
// CGAL has a vessel centerline to compare with in the same run (VMTK is not
// packaged); the tube filter of the phantom benchmark is the yardstick.
#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <benchmark/benchmark.h>


namespace
{
// The abdominal aneurysm (a bifurcation) at a voxel factor giving about
// the requested number of triangles.
vtkSmartPointer<vtkPolyData> Phantom(double voxelFactor)
{
  vtkNew<vtkVesselPhantomSource> source;
  source->SetModelToAbdominalAneurysm();
  source->Update();
  source->SetVoxelSize(source->GetVoxelSizeUsed() * voxelFactor);
  source->Update();
  return source->GetOutput();
}
} // namespace

static void BM_vtkVesselCenterline_Phantom(benchmark::State& state)
{
  // range(0): voxel factor of the phantom in hundredths; range(1): voxel
  // size of the centerline in hundredths of the default.
  vtkSmartPointer<vtkPolyData> surface = Phantom(state.range(0) / 100.0);
  vtkNew<vtkVesselCenterline> filter;
  filter->SetInputData(surface);
  filter->Update();
  filter->SetVoxelSize(filter->GetVoxelSizeUsed() * state.range(1) / 100.0);
  for (auto _ : state)
  {
    filter->Modified();
    filter->Update();
  }
  state.counters["triangles"] = static_cast<double>(surface->GetNumberOfCells());
  state.counters["voxel"] = filter->GetVoxelSizeUsed();
}
BENCHMARK(BM_vtkVesselCenterline_Phantom)
  ->Args({ 130, 100 })
  ->Args({ 60, 100 })
  ->Args({ 38, 100 })
  ->Args({ 60, 70 })
  ->Args({ 60, 140 })
  ->Unit(benchmark::kMillisecond);

static void BM_vtkVesselCenterline_ThoracicAorta(benchmark::State& state)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(VI_TEST_DATA_DIR "/thoracic_aorta_arch.vtp");
  reader->Update();
  vtkNew<vtkVesselCenterline> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  for (auto _ : state)
  {
    filter->Modified();
    filter->Update();
  }
  state.counters["triangles"] = static_cast<double>(reader->GetOutput()->GetNumberOfCells());
}
BENCHMARK(BM_vtkVesselCenterline_ThoracicAorta)->Unit(benchmark::kMillisecond);

static void BM_vtkVesselCenterline_CoronaryTree(benchmark::State& state)
{
  vtkNew<vtkVesselPhantomSource> source;
  source->SetModelToCoronaryTree();
  source->Update();
  vtkNew<vtkVesselCenterline> filter;
  filter->SetInputConnection(source->GetOutputPort(0));
  for (auto _ : state)
  {
    filter->Modified();
    filter->Update();
  }
  state.counters["triangles"] = static_cast<double>(source->GetOutput()->GetNumberOfCells());
  state.counters["voxel"] = filter->GetVoxelSizeUsed();
}
BENCHMARK(BM_vtkVesselCenterline_CoronaryTree)->Unit(benchmark::kMillisecond);
