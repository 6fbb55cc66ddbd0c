#include "JoinBenchCases.h"

#include "../../Cxx/viBranchTube.h"

#include "viBoundaryLoops.h"
#include "viMeshIntegrity.h"
#include "viTriangleSurface.h"

#include <vtkVesselPhantomSource.h>

#include <map>

namespace joinbench
{

const JoinCase& GetJoinCase(int size)
{
  static std::map<int, JoinCase> cases;
  auto found = cases.find(size);
  if (found != cases.end())
  {
    return found->second;
  }
  auto source = vtkSmartPointer<vtkVesselPhantomSource>::New();
  source->SetModelToCoronaryStenosis();
  source->SetCapped(true);
  source->Update();
  // Triangles grow as one over the voxel's square: 43k at the default.
  source->SetVoxelSize(source->GetVoxelSizeUsed() * (size == 0 ? 0.84 : 0.46));
  source->Update();
  JoinCase c;
  c.Main = source->GetOutput(0);
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(source->GetOutput(1));
  const vitest::BranchPlace place = vitest::PlaceBranch(paths[0], 38.0, 60.0, vi::Point3::UnitZ());
  vi::TriangleSurface tube =
    vitest::MakeBranchTube(place.Start, place.Axis, 0.35 * place.VesselRadius, 3.0 * place.VesselRadius);
  c.Branch = vi::ToPolyData(tube);
  for (const vi::BoundaryLoop& loop : vi::ExtractBoundaryLoops(tube))
  {
    const vtkIdType centre = static_cast<vtkIdType>(tube.Points.size());
    tube.Points.push_back(loop.Centroid);
    const std::size_t n = loop.PointIds.size();
    for (std::size_t k = 0; k < n; ++k)
    {
      tube.Triangles.push_back({ loop.PointIds[(k + 1) % n], loop.PointIds[k], centre });
    }
  }
  c.ClosedBranch = vi::ToPolyData(tube);
  return cases.emplace(size, c).first->second;
}

bool IsValidUnion(vtkPolyData* surface, int openings)
{
  if (!surface || surface->GetNumberOfPolys() == 0)
  {
    return false;
  }
  const vi::IntegrityReport report = vi::CheckSurfaceIntegrity(vi::ToTriangleSurface(surface));
  return report.NumberOfNonManifoldEdges == 0 && report.NumberOfSelfIntersections == 0 &&
    report.NumberOfDegenerateTriangles == 0 && report.NumberOfConnectedComponents == 1 &&
    report.IsConsistentlyOriented() && report.NumberOfBoundaryLoops == openings;
}

} // namespace joinbench
