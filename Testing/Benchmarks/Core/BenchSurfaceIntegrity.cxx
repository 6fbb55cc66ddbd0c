// vtkSurfaceIntegrity on a quarter-million triangles, against what a user
// would run instead: vtkFeatureEdges for boundary and non-manifold edges,
// and CGAL's does_self_intersect on a Surface_mesh.
#include "viSurfaceMesh.h"

#include <vtkSurfaceIntegrity.h>
#include <vtkVesselPhantomSource.h>

#include <vtkFeatureEdges.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <benchmark/benchmark.h>

#include <string>

namespace
{
// The thoracic aneurysm phantom at about 250k triangles.
vtkPolyData* Surface()
{
  static vtkSmartPointer<vtkPolyData> surface = [] {
    vtkNew<vtkVesselPhantomSource> source;
    source->SetModelToThoracicAneurysm();
    source->SetVoxelSize(0.5);
    source->Update();
    return vtkSmartPointer<vtkPolyData>(source->GetOutput());
  }();
  return surface;
}

void SetTriangles(benchmark::State& state)
{
  state.counters["triangles"] = static_cast<double>(Surface()->GetNumberOfCells());
}
} // namespace

static void BM_vtkSurfaceIntegrity(benchmark::State& state)
{
  vtkNew<vtkSurfaceIntegrity> integrity;
  integrity->SetInputData(Surface());
  for (auto _ : state)
  {
    integrity->Modified();
    integrity->Update();
    benchmark::DoNotOptimize(integrity->GetNumberOfSelfIntersections());
  }
  SetTriangles(state);
}
BENCHMARK(BM_vtkSurfaceIntegrity)->Unit(benchmark::kMillisecond);

static void BM_vtkFeatureEdges_BoundaryAndNonManifold(benchmark::State& state)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(Surface());
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  for (auto _ : state)
  {
    edges->Modified();
    edges->Update();
    benchmark::DoNotOptimize(edges->GetOutput()->GetNumberOfCells());
  }
  SetTriangles(state);
}
BENCHMARK(BM_vtkFeatureEdges_BoundaryAndNonManifold)->Unit(benchmark::kMillisecond);

static void BM_CGAL_does_self_intersect(benchmark::State& state)
{
  vi::SurfaceMesh mesh;
  std::string error;
  vi::ToSurfaceMesh(vi::ToTriangleSurface(Surface()), mesh, error);
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(CGAL::Polygon_mesh_processing::does_self_intersect(mesh));
  }
  SetTriangles(state);
}
BENCHMARK(BM_CGAL_does_self_intersect)->Unit(benchmark::kMillisecond);
