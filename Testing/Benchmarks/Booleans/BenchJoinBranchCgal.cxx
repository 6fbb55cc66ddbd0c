// The join's peer that CGAL offers for the whole mesh: corefinement and
// union of the capped phantom and the closed branch
// (PMP::corefine_and_compute_union, inexact constructions), on copies
// made outside the timing.
#include "JoinBenchCases.h"

#include "viSurfaceMesh.h"
#include "viTriangleSurface.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <benchmark/benchmark.h>

namespace PMP = CGAL::Polygon_mesh_processing;

static void BM_WholeMesh_CgalCorefinementUnion(benchmark::State& state)
{
  const joinbench::JoinCase& c = joinbench::GetJoinCase(static_cast<int>(state.range(0)));
  vi::SurfaceMesh main, branch;
  std::string error;
  vi::ToSurfaceMesh(vi::ToTriangleSurface(c.Main), main, error);
  vi::ToSurfaceMesh(vi::ToTriangleSurface(c.ClosedBranch), branch, error);
  bool manifold = false;
  vi::SurfaceMesh united;
  for (auto _ : state)
  {
    state.PauseTiming();
    vi::SurfaceMesh a = main, b = branch;
    united.clear();
    state.ResumeTiming();
    manifold = PMP::corefine_and_compute_union(a, b, united);
  }
  state.counters["triangles"] = static_cast<double>(c.Main->GetNumberOfCells());
  state.counters["valid"] = manifold && CGAL::is_closed(united) && !PMP::does_self_intersect(united) ? 1.0 : 0.0;
}
BENCHMARK(BM_WholeMesh_CgalCorefinementUnion)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);
