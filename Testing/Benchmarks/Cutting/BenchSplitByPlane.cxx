// vtkSplitByPlane against what a user would run instead with the same plane
// on the same mesh: one vtkCutter pass (the section only) and
// vtkClipPolyData (both halves, but cut wherever the plane meets the
// surface, with new points on every cut edge). Meshes: the thoracic
// aneurysm phantom at about 60k and 200k triangles, and both real meshes.
// The counters report how the split made its cut, including how often an
// edge had to be split instead of a vertex moved.
#include "viCenterlineGeometry.h"

#include <vtkSplitByPlane.h>
#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>

#include <vtkClipPolyData.h>
#include <vtkCutter.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkXMLPolyDataReader.h>

#include <benchmark/benchmark.h>

#include <map>

namespace
{

struct Case
{
  vtkSmartPointer<vtkPolyData> Surface;
  vi::Point3 Origin;
  vi::Point3 Normal; // the centerline tangent tilted by 20 degrees
};

// A point halfway along the first centerline path, and its tangent.
void PlaceCut(Case& c, vtkPolyData* centerlines)
{
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(centerlines);
  const std::vector<vi::Point3>& points = paths[0].Points;
  const std::size_t middle = points.size() / 2;
  const vi::Point3 tangent = vi::Tangents(points)[middle].normalized();
  c.Origin = points[middle];
  c.Normal = Eigen::AngleAxisd(20.0 * vi::Pi / 180.0, tangent.unitOrthogonal()) * tangent;
}

// range: 0, 1 the phantom at voxel factors 0.68 and 0.375 (60k, 200k); 2 the thoracic
// aorta; 3 the abdominal aorta.
const Case& GetCase(int which)
{
  static std::map<int, Case> cases;
  auto found = cases.find(which);
  if (found != cases.end())
  {
    return found->second;
  }
  Case c;
  if (which <= 1)
  {
    vtkNew<vtkVesselPhantomSource> source;
    source->SetModelToThoracicAneurysm();
    source->Update();
    source->SetVoxelSize(source->GetVoxelSizeUsed() * (which == 0 ? 0.68 : 0.375));
    source->Update();
    c.Surface = source->GetOutput(0);
    PlaceCut(c, source->GetOutput(1));
  }
  else if (which == 2)
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(VI_TEST_DATA_DIR "/thoracic_aorta_arch.vtp");
    reader->Update();
    c.Surface = reader->GetOutput();
    vtkNew<vtkXMLPolyDataReader> centerlines;
    centerlines->SetFileName(VI_TEST_DATA_DIR "/thoracic_aorta_arch_centerlines.vtp");
    centerlines->Update();
    PlaceCut(c, centerlines->GetOutput());
  }
  else
  {
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(VI_TEST_DATA_DIR "/abdominal_aorta_open_ends.stl");
    reader->Update();
    c.Surface = reader->GetOutput();
    vtkNew<vtkVesselCenterline> centerline;
    centerline->SetInputData(c.Surface);
    centerline->Update();
    PlaceCut(c, centerline->GetOutput());
  }
  return cases.emplace(which, c).first->second;
}

void SplitBenchmark(benchmark::State& state, bool optimize)
{
  const Case& c = GetCase(static_cast<int>(state.range(0)));
  vtkNew<vtkSplitByPlane> split;
  split->SetInputData(c.Surface);
  split->SetOrigin(c.Origin.data());
  split->SetNormal(c.Normal.data());
  split->SetOptimizeNormal(optimize);
  for (auto _ : state)
  {
    split->Modified();
    split->Update();
  }
  state.counters["triangles"] = static_cast<double>(c.Surface->GetNumberOfCells());
  state.counters["moved"] = static_cast<double>(split->GetNumberOfMovedVertices());
  state.counters["split"] = static_cast<double>(split->GetNumberOfSplitEdges());
  state.counters["splitForFolds"] = static_cast<double>(split->GetNumberOfSplitEdgesForFolds());
  state.counters["flipped"] = static_cast<double>(split->GetNumberOfFlippedEdges());
  state.counters["areaRatio"] = split->GetCrossSectionArea() / split->GetInitialCrossSectionArea();
}

vtkSmartPointer<vtkPlane> SamePlane(const Case& c)
{
  auto plane = vtkSmartPointer<vtkPlane>::New();
  plane->SetOrigin(c.Origin.data());
  plane->SetNormal(c.Normal.data());
  return plane;
}

} // namespace

static void BM_vtkSplitByPlane(benchmark::State& state)
{
  SplitBenchmark(state, true);
}
BENCHMARK(BM_vtkSplitByPlane)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

static void BM_vtkSplitByPlane_FixedNormal(benchmark::State& state)
{
  SplitBenchmark(state, false);
}
BENCHMARK(BM_vtkSplitByPlane_FixedNormal)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

static void BM_vtkCutter(benchmark::State& state)
{
  const Case& c = GetCase(static_cast<int>(state.range(0)));
  vtkNew<vtkCutter> cutter;
  cutter->SetInputData(c.Surface);
  cutter->SetCutFunction(SamePlane(c));
  for (auto _ : state)
  {
    cutter->Modified();
    cutter->Update();
  }
  state.counters["triangles"] = static_cast<double>(c.Surface->GetNumberOfCells());
}
BENCHMARK(BM_vtkCutter)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

static void BM_vtkClipPolyData(benchmark::State& state)
{
  const Case& c = GetCase(static_cast<int>(state.range(0)));
  vtkNew<vtkClipPolyData> clip;
  clip->SetInputData(c.Surface);
  clip->SetClipFunction(SamePlane(c));
  clip->GenerateClippedOutputOn();
  for (auto _ : state)
  {
    clip->Modified();
    clip->Update();
  }
  state.counters["triangles"] = static_cast<double>(c.Surface->GetNumberOfCells());
}
BENCHMARK(BM_vtkClipPolyData)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
