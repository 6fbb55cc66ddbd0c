#include "viTestUtilities.h"

#include "viBoundaryLoops.h"
#include "viConventions.h"
#include "viTriangleSurface.h"
#include "viVesselPhantom.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>

#include <vtkSplitByPlane.h>
#include <vtkVesselPhantomSource.h>

#include <vtkFillHolesFilter.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkMassProperties.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkStaticCellLocator.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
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

Phantom MakePhantom(int model, double voxelFactor, int seed, double unitScale, const PhantomMesh& mesh)
{
  // The default voxel from the description, so that the phantom is built once.
  const double defaultVoxel = vi::DefaultPhantomVoxelSize(
    vi::DescribePhantom(static_cast<vi::PhantomModel>(model), static_cast<unsigned int>(seed), unitScale));
  auto source = vtkSmartPointer<vtkVesselPhantomSource>::New();
  source->SetModel(model);
  source->SetSeed(seed);
  source->SetUnitScale(unitScale);
  source->SetVoxelSize(defaultVoxel * voxelFactor);
  source->SetTriangulation(mesh.Triangulation);
  source->SetCapped(mesh.Capped);
  source->SetLoftAspect(mesh.LoftAspect);
  source->Update();
  Phantom phantom;
  phantom.Surface = source->GetOutput(0);
  phantom.Centerlines = source->GetOutput(1);
  phantom.VoxelSize = source->GetVoxelSizeUsed();
  return phantom;
}

vtkSmartPointer<vtkPolyData> CoarseCoronaryTree()
{
  const Phantom phantom = MakePhantom(vtkVesselPhantomSource::CORONARY_TREE);
  const vi::TriangleSurface fine = vi::ToTriangleSurface(phantom.Surface);
  double smallest = std::numeric_limits<double>::infinity();
  for (const vi::BoundaryLoop& loop : vi::ExtractBoundaryLoops(fine))
  {
    smallest = std::min(smallest, 2.0 * loop.MeanRadius);
  }
  // Edges grow as one over the square root of the triangles kept.
  const double growth = 1.8 * smallest / vi::MeanEdgeLength(fine);
  vtkNew<vtkQuadricDecimation> decimation;
  decimation->SetInputData(phantom.Surface);
  decimation->SetTargetReduction(1.0 - 1.0 / (growth * growth));
  decimation->VolumePreservationOn();
  decimation->Update();
  auto coarse = vtkSmartPointer<vtkPolyData>::New();
  coarse->DeepCopy(decimation->GetOutput());
  coarse->GetFieldData()->ShallowCopy(phantom.Surface->GetFieldData());
  return coarse;
}

bool TetGenMeshes(vtkPolyData* surface, const std::string& name)
{
  vtkNew<vtkPolyData> closed;
  closed->DeepCopy(surface);
  closed->GetPointData()->Initialize();
  closed->GetCellData()->Initialize();
  // A flat opening (the phantoms' are cut flat) becomes one polygon facet;
  // a real segmentation's, not quite flat, a fan around its centroid.
  for (const vi::BoundaryLoop& loop : vi::ExtractBoundaryLoops(vi::ToTriangleSurface(surface)))
  {
    std::vector<vtkIdType> cap(loop.PointIds.rbegin(), loop.PointIds.rend());
    if (loop.PlaneDeviation <= 1e-6 * loop.MeanRadius)
    {
      closed->GetPolys()->InsertNextCell(static_cast<vtkIdType>(cap.size()), cap.data());
      continue;
    }
    const vtkIdType center = closed->GetPoints()->InsertNextPoint(loop.Centroid.data());
    for (std::size_t k = 0; k < cap.size(); ++k)
    {
      const vtkIdType fan[3] = { cap[k], cap[(k + 1) % cap.size()], center };
      closed->GetPolys()->InsertNextCell(3, fan);
    }
  }
  const std::filesystem::path directory = std::filesystem::temp_directory_path() / ("vi_tetgen_" + name);
  std::filesystem::create_directories(directory);
  // Debian's TetGen reads ASCII PLY (its binary STL reader aborts).
  const std::string file = (directory / "surface.ply").string();
  vtkNew<vtkPLYWriter> writer;
  writer->SetInputData(closed);
  writer->SetFileName(file.c_str());
  writer->SetFileTypeToASCII();
  writer->Write();
  // A time limit: TetGen's refinement runs without end on some surfaces.
  const std::string command = "timeout 300 tetgen -pq1.414 -Q " + file + " > " + (directory / "log.txt").string() + " 2>&1";
  const int status = std::system(command.c_str());
  return status == 0 && std::filesystem::exists(directory / "surface.1.ele");
}

vtkSmartPointer<vtkPolyData> FillHolesAlone(vtkPolyData* surface)
{
  vtkNew<vtkFillHolesFilter> fill;
  fill->SetInputData(surface);
  fill->SetHoleSize(1e30);
  fill->Update();
  vtkSmartPointer<vtkPolyData> capped = Copy(fill->GetOutput());
  capped->GetPointData()->Initialize();
  return capped;
}

vtkSmartPointer<vtkPolyData> FillHoles(vtkPolyData* surface)
{
  vtkNew<vtkFillHolesFilter> fill;
  fill->SetInputData(surface);
  fill->SetHoleSize(1e30);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(fill->GetOutputPort());
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(triangles->GetOutputPort());
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->Update(); // with no normals to compute, it would not reorient
  vtkSmartPointer<vtkPolyData> capped = Copy(normals->GetOutput());
  capped->GetPointData()->Initialize();
  return capped;
}

std::string TriangulationName(int triangulation)
{
  vtkNew<vtkVesselPhantomSource> source;
  source->SetTriangulation(triangulation);
  return source->GetTriangulationAsString();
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
  // Where the closest point is on an edge or a vertex, every triangle there
  // is as close, and one alone may face the wrong way where the wall
  // creases (a lofted junction's seam): their unit normals summed decide
  // (exactly at an edge, nearly at a vertex).
  const double reach = 1e-9 * (1.0 + std::abs(closest[0]) + std::abs(closest[1]) + std::abs(closest[2]));
  double box[6] = { closest[0] - reach, closest[0] + reach, closest[1] - reach, closest[1] + reach,
    closest[2] - reach, closest[2] + reach };
  vtkNew<vtkIdList> around;
  locator->FindCellsWithinBounds(box, around);
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (vtkIdType k = 0; k < around->GetNumberOfIds(); ++k)
  {
    const vtkIdType c = around->GetId(k);
    surface->GetCell(c, cell);
    double nearest[3], pcoords[3], weights[3], d2 = 0.0;
    cell->EvaluatePosition(p, nearest, subId, pcoords, d2, weights);
    // The locator's bins hold farther cells too: only those touching the
    // closest point count.
    const double gap = std::abs(nearest[0] - closest[0]) + std::abs(nearest[1] - closest[1]) +
      std::abs(nearest[2] - closest[2]);
    if (gap <= reach)
    {
      vtkIdType n = 0;
      const vtkIdType* ids = nullptr;
      surface->GetCellPoints(c, n, ids);
      Eigen::Vector3d a, b, d;
      surface->GetPoint(ids[0], a.data());
      surface->GetPoint(ids[1], b.data());
      surface->GetPoint(ids[2], d.data());
      normal += (b - a).cross(d - a).normalized();
    }
  }
  const Eigen::Vector3d toPoint =
    Eigen::Vector3d(p[0], p[1], p[2]) - Eigen::Vector3d(closest[0], closest[1], closest[2]);
  return { std::sqrt(distance2), facing * toPoint.dot(normal) < 0.0 };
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


double MinimumAngle(const vi::Point3& a, const vi::Point3& b, const vi::Point3& c)
{
  auto angle = [](const vi::Point3& p, const vi::Point3& q, const vi::Point3& r) {
    return std::acos(std::clamp((q - p).normalized().dot((r - p).normalized()), -1.0, 1.0)) * 180.0 / vi::Pi;
  };
  return std::min({ angle(a, b, c), angle(b, c, a), angle(c, a, b) });
}

double EnclosedVolume(vtkPolyData* surface)
{
  const bool open = !vi::ExtractBoundaryLoops(vi::ToTriangleSurface(surface)).empty();
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(open ? FillHoles(surface) : Copy(surface));
  mass->Update();
  return mass->GetVolume();
}

double VertexHausdorff(vtkPolyData* a, vtkPolyData* b)
{
  double largest = 0.0;
  for (int pass = 0; pass < 2; ++pass)
  {
    vtkPolyData* from = pass == 0 ? a : b;
    vtkPolyData* to = pass == 0 ? b : a;
    vtkNew<vtkStaticCellLocator> locator;
    locator->SetDataSet(to);
    locator->BuildLocator();
    for (vtkIdType v = 0; v < from->GetNumberOfPoints(); ++v)
    {
      double p[3], closest[3], d2 = 0.0;
      from->GetPoint(v, p);
      vtkIdType cell = -1;
      int sub = 0;
      locator->FindClosestPoint(p, closest, cell, sub, d2);
      largest = std::max(largest, std::sqrt(d2));
    }
  }
  return largest;
}

double ModelSize(vtkPolyData* surface)
{
  double bounds[6];
  surface->GetBounds(bounds);
  return std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
    std::pow(bounds[5] - bounds[4], 2));
}

namespace
{
// The direction of the least-squares line p(s) = a + b s through points
// at abscissae s.
vi::Point3 FittedDirection(const std::vector<vi::Point3>& points, const std::vector<double>& abscissas)
{
  double meanS = 0.0;
  vi::Point3 meanP = vi::Point3::Zero();
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    meanS += abscissas[k];
    meanP += points[k];
  }
  meanS /= static_cast<double>(points.size());
  meanP /= static_cast<double>(points.size());
  vi::Point3 slope = vi::Point3::Zero();
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    slope += (abscissas[k] - meanS) * (points[k] - meanP);
  }
  return slope.normalized();
}

double AngleBetween(const vi::Point3& a, const vi::Point3& b)
{
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180.0 / vi::Pi;
}
} // namespace

namespace
{
// The angle between the two limbs fitted over [low, high] of each limb's
// axis abscissa (low[i], high[i]), and between the device centerline's
// limbs over the same stretch.
LimbAngles AnglesOver(const vi::BisectionResult& device, const std::array<double, 2>& low,
  const std::array<double, 2>& high)
{
  LimbAngles angles;
  std::array<vi::Point3, 2> limb, path;
  for (int i = 0; i < 2; ++i)
  {
    std::vector<vi::Point3> centres;
    std::vector<double> abscissas;
    for (std::size_t k = 0; k < device.LimbAxes[i].size(); ++k)
    {
      if (device.LimbAbscissas[i][k] >= low[i] && device.LimbAbscissas[i][k] <= high[i])
      {
        centres.push_back(device.LimbAxes[i][k]);
        abscissas.push_back(device.LimbAbscissas[i][k]);
      }
    }
    angles.Rings[i] = centres.size();
    if (centres.size() < 2)
    {
      return LimbAngles{};
    }
    limb[i] = FittedDirection(centres, abscissas);
    const std::vector<vi::Point3>& y = device.Paths[i];
    const std::vector<double> arc = vi::ArcLengths(y);
    const double a = vi::ClosestPointOnPolyline(y, centres.front()).Abscissa;
    const double b = vi::ClosestPointOnPolyline(y, centres.back()).Abscissa;
    std::vector<vi::Point3> samples;
    std::vector<double> along;
    for (int k = 0; k <= 32; ++k)
    {
      along.push_back(a + (b - a) * k / 32.0);
      samples.push_back(vi::LocateAbscissa(y, arc, along.back()).Point);
    }
    path[i] = FittedDirection(samples, along);
  }
  angles.Device = AngleBetween(limb[0], limb[1]);
  angles.Centerline = AngleBetween(path[0], path[1]);
  return angles;
}
} // namespace

LimbAngles MeasureLimbAngles(const vi::BisectionResult& device)
{
  std::array<double, 2> low{}, high{};
  for (int i = 0; i < 2; ++i)
  {
    const auto [from, to] = device.LimbFreeStretch[i];
    low[i] = from + 0.25 * (to - from);
    high[i] = from + 0.75 * (to - from);
  }
  return AnglesOver(device, low, high);
}

LimbAngles MeasureLimbPartingAngles(const vi::BisectionResult& device, double from, double to)
{
  std::array<double, 2> low{}, high{};
  for (int i = 0; i < 2; ++i)
  {
    const double r = device.LimbRingRadii[i].empty() ? 0.0 : device.LimbRingRadii[i].front();
    low[i] = from * r;
    high[i] = to * r;
  }
  return AnglesOver(device, low, high);
}

LimbAngles MeasureLimbEndAngles(const vi::BisectionResult& device, double radii)
{
  std::array<double, 2> low{}, high{};
  for (int i = 0; i < 2; ++i)
  {
    if (device.LimbAbscissas[i].empty())
    {
      return LimbAngles{};
    }
    high[i] = device.LimbAbscissas[i].back();
    low[i] = high[i] - radii * device.LimbRingRadii[i].front();
  }
  return AnglesOver(device, low, high);
}

} // namespace vitest

static_assert(vitest::NumberOfPhantomModels == vtkVesselPhantomSource::CORONARY_TREE + 1,
  "a new phantom model joins every test over all phantoms");
