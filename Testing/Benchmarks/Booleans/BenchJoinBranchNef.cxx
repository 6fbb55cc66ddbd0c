// The paper's way for the whole mesh: the capped phantom and the closed
// branch as Nef polyhedra (exact kernel), united and converted back. At
// 60k triangles only: it takes seconds and about a gigabyte.
#include "JoinBenchCases.h"

#include "viTriangleSurface.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>

#include <benchmark/benchmark.h>

namespace
{

using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;
using Nef = CGAL::Nef_polyhedron_3<ExactKernel>;

ExactMesh ToExactMesh(vtkPolyData* data)
{
  const vi::TriangleSurface surface = vi::ToTriangleSurface(data);
  ExactMesh mesh;
  std::vector<ExactMesh::Vertex_index> vertices;
  for (const vi::Point3& p : surface.Points)
  {
    vertices.push_back(mesh.add_vertex(ExactKernel::Point_3(p.x(), p.y(), p.z())));
  }
  for (const vi::Triangle& tri : surface.Triangles)
  {
    mesh.add_face(vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]);
  }
  return mesh;
}

} // namespace

static void BM_WholeMesh_NefUnion(benchmark::State& state)
{
  const joinbench::JoinCase& c = joinbench::GetJoinCase(static_cast<int>(state.range(0)));
  const ExactMesh main = ToExactMesh(c.Main);
  const ExactMesh branch = ToExactMesh(c.ClosedBranch);
  ExactMesh united;
  for (auto _ : state)
  {
    united.clear();
    const Nef result = Nef(main) + Nef(branch);
    CGAL::convert_nef_polyhedron_to_polygon_mesh(result, united, true);
  }
  state.counters["triangles"] = static_cast<double>(c.Main->GetNumberOfCells());
  state.counters["valid"] = CGAL::is_closed(united) && CGAL::is_triangle_mesh(united) ? 1.0 : 0.0;
}
BENCHMARK(BM_WholeMesh_NefUnion)->Arg(0)->Iterations(1)->Unit(benchmark::kMillisecond);
