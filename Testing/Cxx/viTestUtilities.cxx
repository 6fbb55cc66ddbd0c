#include "viTestUtilities.h"

#include "viBoundaryLoops.h"
#include "viConventions.h"
#include "viTriangleSurface.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>

#include <vtkSplitByPlane.h>
#include <vtkVesselPhantomSource.h>

#include <vtkGenericCell.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkStaticCellLocator.h>
#include <vtkXMLPolyDataReader.h>

#include <Eigen/Geometry>

#include <cmath>
#include <set>


namespace vitest
{

vtkSmartPointer<vtkPolyData> ReadTestSurface(const std::string& fileName)
{
  const std::string path = std::string(VI_TEST_DATA_DIR) + "/" + fileName;
  if (fileName.size() > 4 && fileName.substr(fileName.size() - 4) == ".stl")
  {
    auto reader = vtkSmartPointer<vtkSTLReader>::New();
    reader->SetFileName(path.c_str());
    reader->Update();
    return reader->GetOutput();
  }
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

Phantom MakePhantom(int model, double voxelFactor, int seed, double unitScale,
  const std::function<void(vtkVesselPhantomSource*)>& configure)
{
  auto source = vtkSmartPointer<vtkVesselPhantomSource>::New();
  source->SetModel(model);
  source->SetSeed(seed);
  source->SetUnitScale(unitScale);
  if (configure)
  {
    configure(source);
  }
  source->Update();
  source->SetVoxelSize(source->GetVoxelSizeUsed() * voxelFactor);
  source->Update();
  Phantom phantom;
  phantom.Surface = source->GetOutput(0);
  phantom.Centerlines = source->GetOutput(1);
  phantom.VoxelSize = source->GetVoxelSizeUsed();
  return phantom;
}

std::string ModelName(int model)
{
  vtkNew<vtkVesselPhantomSource> source;
  source->SetModel(model);
  return source->GetModelAsString();
}

WallProbe ProbeWall(vtkStaticCellLocator* locator, vtkPolyData* surface, const double p[3], double facing)
{
  double closest[3];
  vtkIdType cellId = -1;
  int subId = 0;
  double distance2 = 0.0;
  vtkNew<vtkGenericCell> cell;
  locator->FindClosestPoint(p, closest, cell, cellId, subId, distance2);
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  surface->GetCellPoints(cellId, npts, pts);
  Eigen::Vector3d a, b, c;
  surface->GetPoint(pts[0], a.data());
  surface->GetPoint(pts[1], b.data());
  surface->GetPoint(pts[2], c.data());
  const Eigen::Vector3d toPoint =
    Eigen::Vector3d(p[0], p[1], p[2]) - Eigen::Vector3d(closest[0], closest[1], closest[2]);
  return { std::sqrt(distance2), facing * toPoint.dot((b - a).cross(c - a)) < 0.0 };
}

vi::Point3 PointOf(vtkPolyData* data, vtkIdType id)
{
  double p[3];
  data->GetPoint(id, p);
  return vi::Point3(p[0], p[1], p[2]);
}

bool SameBits(const vi::Point3& a, const vi::Point3& b)
{
  return a.x() == b.x() && a.y() == b.y() && a.z() == b.z();
}

vi::Point3 Landmark(vtkPolyData* surface, const char* name)
{
  double p[3];
  surface->GetFieldData()->GetArray(name)->GetTuple(0, p);
  return vi::Point3(p[0], p[1], p[2]);
}

std::array<vtkIdType, 3> CellPoints(vtkPolyData* data, vtkIdType cell)
{
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  data->GetPolys()->GetCellAtId(cell, count, ids);
  return { ids[0], ids[1], ids[2] };
}

vi::IntegrityReport ExpectOneCleanManifold(vtkPolyData* surface)
{
  const vi::IntegrityReport report = vi::CheckSurfaceIntegrity(vi::ToTriangleSurface(surface));
  EXPECT_EQ(report.NumberOfNonManifoldEdges, 0);
  EXPECT_EQ(report.NumberOfSelfIntersections, 0);
  EXPECT_EQ(report.NumberOfDegenerateTriangles, 0);
  EXPECT_EQ(report.NumberOfConnectedComponents, 1);
  EXPECT_TRUE(report.IsConsistentlyOriented());
  return report;
}

vtkSmartPointer<vtkPolyData> Copy(vtkPolyData* data)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(data);
  return copy;
}

vtkSmartPointer<vtkPolyData> Split(vtkPolyData* surface, vtkPolyData* centerlines, const vi::Point3& origin, int part)
{
  vtkNew<vtkSplitByPlane> split;
  split->SetInputData(surface);
  split->SetCenterlineData(centerlines);
  split->SetOrigin(origin.data());
  split->Update();
  return Copy(split->GetOutput(part));
}

double PartingAbscissa(const std::vector<vi::CenterlinePath>& paths)
{
  const std::vector<double> arc = vi::ArcLengths(paths[0].Points);
  for (std::size_t k = 0; k < paths[0].Points.size(); ++k)
  {
    if (vi::ClosestPointOnPolyline(paths[1].Points, paths[0].Points[k]).Distance > paths[0].Radii[k])
    {
      return arc[k];
    }
  }
  return arc.back();
}

void ExpectOpeningsKept(vtkPolyData* input, vtkPolyData* output)
{
  const std::vector<vi::BoundaryLoop> inputLoops = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(input));
  const std::vector<vi::BoundaryLoop> outputLoops = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(output));
  EXPECT_EQ(outputLoops.size(), inputLoops.size());
  auto* originalIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray(vi::OriginalPointIdsArray));
  ASSERT_NE(originalIds, nullptr);
  std::set<std::set<vtkIdType>> inputLoopSets;
  for (const vi::BoundaryLoop& loop : inputLoops)
  {
    inputLoopSets.insert(std::set<vtkIdType>(loop.PointIds.begin(), loop.PointIds.end()));
  }
  for (const vi::BoundaryLoop& loop : outputLoops)
  {
    std::set<vtkIdType> originals;
    for (vtkIdType v : loop.PointIds)
    {
      const vtkIdType original = originalIds->GetValue(v);
      originals.insert(original);
      EXPECT_GE(original, 0);
      if (original >= 0)
      {
        EXPECT_TRUE(SameBits(PointOf(output, v), PointOf(input, original)));
      }
    }
    EXPECT_TRUE(inputLoopSets.count(originals)) << "an opening changed";
  }
}

} // namespace vitest

static_assert(vitest::NumberOfPhantomModels == vtkVesselPhantomSource::CORONARY_TREE + 1,
  "a new phantom model joins every test over all phantoms");
