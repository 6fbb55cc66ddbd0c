// vtkStrutMap at the paper's scale (Table 1: a thoracic stent graft of
// about 52k triangles goes to about 360k with struts): a stent that
// vtkVirtualStent put into the ThoracicAneurysm phantom, 8 x 6 diamonds of
// 14 pixels on a 480 x 480 image, four refinement steps. Beside it CGAL's
// global sqrt(3) subdivision (Subdivision_method_3::Sqrt3_subdivision,
// the same number of steps, on the whole mesh) and one vtkCleanPolyData
// pass over the output, the least a pipeline does to a mesh of that size.
// The goal: under 2 s.
#include <vtkStrutMap.h>
#include <vtkStrutPatternSource.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualStent.h>

#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include "viBenchPhantoms.h"
#include "viSurfaceMesh.h"
#include "viTriangleSurface.h"

#include <CGAL/subdivision_method_3.h>

#include <benchmark/benchmark.h>

#include <map>

namespace
{

constexpr int Steps = 4;

struct StrutCase
{
  vtkSmartPointer<vtkPolyData> Stented;
  vtkSmartPointer<vtkPolyData> Centerline;
  vtkSmartPointer<vtkImageData> Pattern;
};

// The stented phantom at `hundredths` of the default voxel size, made once.
const StrutCase& GetCase(int hundredths)
{
  static std::map<int, StrutCase> cases;
  auto found = cases.find(hundredths);
  if (found != cases.end())
  {
    return found->second;
  }
  const vibench::Phantom& phantom = vibench::CachedPhantom(vtkVesselPhantomSource::THORACIC_ANEURYSM, hundredths);
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputData(phantom.Surface);
  stent->SetCenterlineData(phantom.Centerline);
  stent->SetProximalPoint(phantom.Surface->GetFieldData()->GetArray("ProximalPoint")->GetTuple3(0));
  stent->SetDistalPoint(phantom.Surface->GetFieldData()->GetArray("DistalPoint")->GetTuple3(0));
  stent->Update();
  vtkNew<vtkStrutPatternSource> pattern;
  pattern->SetDimensions(480, 480);
  pattern->SetCellsAround(8);
  pattern->SetCellsAlong(6);
  pattern->SetStrutWidth(14.0);
  pattern->Update();
  StrutCase& c = cases[hundredths];
  c.Stented = vtkSmartPointer<vtkPolyData>::New();
  c.Stented->DeepCopy(stent->GetOutput());
  c.Centerline = phantom.Centerline;
  c.Pattern = vtkSmartPointer<vtkImageData>::New();
  c.Pattern->DeepCopy(pattern->GetOutput());
  return c;
}

void Configure(vtkStrutMap* map, const StrutCase& c)
{
  map->SetInputData(c.Stented);
  map->SetCenterlineData(c.Centerline);
  map->SetPatternData(c.Pattern);
  map->SetRefinementSteps(Steps);
  map->SetMinimumEdgeLength(0.0);
  map->SetSmoothingIterations(1);
}

} // namespace

static void BM_vtkStrutMap(benchmark::State& state)
{
  const StrutCase& c = GetCase(static_cast<int>(state.range(0)));
  vtkNew<vtkStrutMap> map;
  Configure(map, c);
  vibench::TimeUpdates(state, map, c.Stented);
}
BENCHMARK(BM_vtkStrutMap)->Arg(72)->Unit(benchmark::kMillisecond);

static void BM_WholeMesh_CgalSqrt3Subdivision(benchmark::State& state)
{
  const StrutCase& c = GetCase(static_cast<int>(state.range(0)));
  vi::SurfaceMesh mesh;
  std::string error;
  vi::ToSurfaceMesh(vi::ToTriangleSurface(c.Stented), mesh, error);
  std::size_t faces = 0;
  for (auto _ : state)
  {
    state.PauseTiming();
    vi::SurfaceMesh copy = mesh;
    state.ResumeTiming();
    CGAL::Subdivision_method_3::Sqrt3_subdivision(copy, CGAL::parameters::number_of_iterations(Steps));
    faces = copy.number_of_faces();
  }
  state.counters["triangles"] = static_cast<double>(c.Stented->GetNumberOfCells());
  state.counters["output"] = static_cast<double>(faces);
}
BENCHMARK(BM_WholeMesh_CgalSqrt3Subdivision)->Arg(72)->Unit(benchmark::kMillisecond);

static void BM_vtkCleanPolyDataOfTheStruts(benchmark::State& state)
{
  const StrutCase& c = GetCase(static_cast<int>(state.range(0)));
  vtkNew<vtkStrutMap> map;
  Configure(map, c);
  map->Update();
  vtkNew<vtkPolyData> struts;
  struts->DeepCopy(map->GetOutput());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(struts);
  vibench::TimeUpdates(state, clean, struts, false);
}
BENCHMARK(BM_vtkCleanPolyDataOfTheStruts)->Arg(72)->Unit(benchmark::kMillisecond);
