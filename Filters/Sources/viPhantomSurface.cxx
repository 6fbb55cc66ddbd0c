#include "viPhantomSurface.h"

#include "viBoundaryLoops.h"
#include "viLoftedSurface.h"
#include "viMessageCapture.h"
#include "viOpenings.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkClipPolyData.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vi
{
namespace
{

// Signed distance-like field of the union of spheres: exact near the wall,
// where flying edges reads it, and capped at `outside` elsewhere.
vtkSmartPointer<vtkImageData> VoxelizeSpheres(const PhantomDescription& description, double voxelSize,
  std::string& error, const ProgressCallback& progress)
{
  const double band = 2.0 * voxelSize;
  Point3 lower = Point3::Constant(std::numeric_limits<double>::infinity());
  Point3 upper = -lower;
  std::size_t sphereCount = 0;
  for (const PhantomBranch& b : description.Branches)
  {
    for (std::size_t i = 0; i < b.Curve.Points.size(); ++i)
    {
      lower = lower.cwiseMin(b.Curve.Points[i] - Point3::Constant(b.Curve.Radii[i]));
      upper = upper.cwiseMax(b.Curve.Points[i] + Point3::Constant(b.Curve.Radii[i]));
      ++sphereCount;
    }
  }
  lower -= Point3::Constant(2.0 * band);
  upper += Point3::Constant(2.0 * band);
  int dims[3];
  double voxels = 1.0;
  for (int d = 0; d < 3; ++d)
  {
    dims[d] = static_cast<int>(std::ceil((upper[d] - lower[d]) / voxelSize)) + 1;
    voxels *= dims[d];
  }
  if (voxels > 1.0e9)
  {
    error = "VoxelSize " + std::to_string(voxelSize) + " would need " + std::to_string(voxels) +
      " voxels; use a larger VoxelSize.";
    return nullptr;
  }

  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetOrigin(lower.data());
  image->SetSpacing(voxelSize, voxelSize, voxelSize);
  auto field = vtkSmartPointer<vtkFloatArray>::New();
  field->SetName("Distance");
  field->SetNumberOfValues(static_cast<vtkIdType>(voxels));
  field->Fill(static_cast<float>(band));
  float* values = field->GetPointer(0);
  const std::size_t nx = dims[0];
  const std::size_t nxy = nx * dims[1];

  std::size_t done = 0;
  for (const PhantomBranch& b : description.Branches)
  {
    for (std::size_t i = 0; i < b.Curve.Points.size(); ++i, ++done)
    {
      const Point3 c = (b.Curve.Points[i] - lower) / voxelSize; // in voxel units
      const double r = b.Curve.Radii[i] / voxelSize;
      const double reach = r + band / voxelSize;
      const int k0 = std::max(0, static_cast<int>(std::ceil(c.z() - reach)));
      const int k1 = std::min(dims[2] - 1, static_cast<int>(std::floor(c.z() + reach)));
      for (int k = k0; k <= k1; ++k)
      {
        const double dz = k - c.z();
        const double reachY = std::sqrt(std::max(0.0, reach * reach - dz * dz));
        const int j0 = std::max(0, static_cast<int>(std::ceil(c.y() - reachY)));
        const int j1 = std::min(dims[1] - 1, static_cast<int>(std::floor(c.y() + reachY)));
        for (int j = j0; j <= j1; ++j)
        {
          const double dy = j - c.y();
          const double reachX = std::sqrt(std::max(0.0, reach * reach - dz * dz - dy * dy));
          const int i0 = std::max(0, static_cast<int>(std::ceil(c.x() - reachX)));
          const int i1 = std::min(dims[0] - 1, static_cast<int>(std::floor(c.x() + reachX)));
          float* row = values + k * nxy + j * nx;
          const double dyz2 = dy * dy + dz * dz;
          for (int x = i0; x <= i1; ++x)
          {
            const double dx = x - c.x();
            const float value = static_cast<float>((std::sqrt(dx * dx + dyz2) - r) * voxelSize);
            row[x] = std::min(row[x], value);
          }
        }
      }
      if (progress && done % 64 == 0)
      {
        progress(0.5 * done / sphereCount);
      }
    }
  }
  image->GetPointData()->SetScalars(field);
  return image;
}

// Cuts the closed surface open at every opening: the part behind each
// opening's plane, near the opening, goes. Vertices very near a plane are
// first moved onto it, so that the cut makes no slivers.
vtkSmartPointer<vtkPolyData> CutOpenings(
  vtkPolyData* closed, const PhantomDescription& description, double voxelSize, MessageCapture* vtkErrors)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->DeepCopy(closed->GetPoints());
  auto side = vtkSmartPointer<vtkDoubleArray>::New();
  side->SetName("OpeningSide");
  side->SetNumberOfValues(points->GetNumberOfPoints());
  const double snap = 0.3 * voxelSize;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    Point3 p;
    points->GetPoint(i, p.data());
    double value = std::numeric_limits<double>::max();
    for (const PhantomOpening& opening : description.Openings)
    {
      // Only near the opening: elsewhere the plane may cross other parts.
      if ((p - opening.Center).norm() < 3.0 * opening.Radius)
      {
        value = opening.InwardNormal.dot(p - opening.Center);
        if (std::abs(value) < snap)
        {
          p -= value * opening.InwardNormal;
          points->SetPoint(i, p.data());
          value = 0.0;
        }
        break;
      }
    }
    side->SetValue(i, value);
  }
  auto input = vtkSmartPointer<vtkPolyData>::New();
  input->SetPoints(points);
  input->SetPolys(closed->GetPolys());
  input->GetPointData()->SetScalars(side);

  auto clip = vtkSmartPointer<vtkClipPolyData>::New();
  clip->SetInputData(input);
  clip->SetValue(0.0);
  clip->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  // Exactly coincident points (a vertex on the plane and the clip point
  // made at it) merge; the triangles that collapse are dropped.
  auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
  clean->SetInputConnection(clip->GetOutputPort());
  clean->ToleranceIsAbsoluteOn();
  clean->SetAbsoluteTolerance(0.0);
  clean->ConvertPolysToLinesOff();
  clean->ConvertLinesToPointsOff();
  clean->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  auto largest = vtkSmartPointer<vtkPolyDataConnectivityFilter>::New();
  largest->SetInputConnection(clean->GetOutputPort());
  largest->SetExtractionModeToLargestRegion();
  auto compact = vtkSmartPointer<vtkCleanPolyData>::New();
  compact->SetInputConnection(largest->GetOutputPort());
  compact->PointMergingOff();
  compact->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  for (vtkAlgorithm* filter : { static_cast<vtkAlgorithm*>(clip), static_cast<vtkAlgorithm*>(clean),
         static_cast<vtkAlgorithm*>(largest), static_cast<vtkAlgorithm*>(compact) })
  {
    vtkErrors->Watch(filter);
  }
  compact->Update();

  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(compact->GetOutput()->GetPoints());
  result->SetPolys(compact->GetOutput()->GetPolys());
  return result;
}

// The open segmentation-like surface; an empty one, with `error`, when VTK's
// filters fail.
TriangleSurface SegmentPhantomSurface(
  const PhantomDescription& description, double voxelSize, std::string& error, const ProgressCallback& progress)
{
  auto report = [&progress](double fraction) {
    if (progress)
    {
      progress(fraction);
    }
  };
  vtkSmartPointer<vtkImageData> image = VoxelizeSpheres(description, voxelSize, error, progress);
  if (!image)
  {
    return TriangleSurface{};
  }

  auto extract = vtkSmartPointer<vtkFlyingEdges3D>::New();
  extract->SetInputData(image);
  extract->SetValue(0, 0.0);
  extract->ComputeNormalsOff();
  extract->ComputeGradientsOff();
  extract->ComputeScalarsOff();
  auto smooth = vtkSmartPointer<vtkWindowedSincPolyDataFilter>::New();
  smooth->SetInputConnection(extract->GetOutputPort());
  smooth->SetNumberOfIterations(12);
  smooth->SetPassBand(0.1);
  smooth->BoundarySmoothingOff();
  smooth->FeatureEdgeSmoothingOff();
  smooth->NonManifoldSmoothingOff();
  smooth->NormalizeCoordinatesOn();
  // VTK's filters report trouble as events; it becomes our error sentence.
  vtkNew<MessageCapture> vtkErrors;
  vtkErrors->Watch(extract);
  vtkErrors->Watch(smooth);
  smooth->Update();
  report(0.7);

  vtkSmartPointer<vtkPolyData> closed = smooth->GetOutput();
  if (SignedVolume(ToTriangleSurface(closed)) < 0.0)
  {
    // Outward normals, as VTK's surfaces have them.
    auto flipped = vtkSmartPointer<vtkCellArray>::New();
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    vtkCellArray* polys = closed->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
    {
      const vtkIdType reversed[3] = { pts[0], pts[2], pts[1] };
      flipped->InsertNextCell(3, reversed);
    }
    closed->SetPolys(flipped);
  }
  const vtkSmartPointer<vtkPolyData> open = CutOpenings(closed, description, voxelSize, vtkErrors);
  if (!vtkErrors->Errors.empty())
  {
    error = "The phantom surface could not be extracted at VoxelSize " + std::to_string(voxelSize) + " (" +
      MessageCapture::Sentence(vtkErrors->Errors.front()) + "); use a smaller VoxelSize.";
    return TriangleSurface{};
  }
  return ToTriangleSurface(open);
}

// The loop of each of the description's openings, in its order.
std::vector<const BoundaryLoop*> LoopsOfOpenings(
  const PhantomDescription& description, const std::vector<BoundaryLoop>& loops)
{
  std::vector<const BoundaryLoop*> result;
  for (const PhantomOpening& opening : description.Openings)
  {
    const BoundaryLoop* best = &loops.front();
    for (const BoundaryLoop& loop : loops)
    {
      if ((loop.Centroid - opening.Center).norm() < (best->Centroid - opening.Center).norm())
      {
        best = &loop;
      }
    }
    result.push_back(best);
  }
  return result;
}

// Whether the fan around the rim's centroid is a good cap: every fan
// triangle turns the way the rim does, its rim edge at least ten degrees
// off the radial direction. A segmentation's rim can fold back a little
// where the cut met a vertex near its plane; a lofted one never does.
bool FanFits(const TriangleSurface& surface, const BoundaryLoop& rim)
{
  const std::size_t n = rim.PointIds.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Point3 a = surface.Points[rim.PointIds[i]] - rim.Centroid;
    const Point3 b = surface.Points[rim.PointIds[(i + 1) % n]] - rim.Centroid;
    if (a.cross(b).dot(rim.PlaneNormal) < std::sin(10.0 * Pi / 180.0) * a.norm() * (b - a).norm())
    {
      return false;
    }
  }
  return true;
}

// Ear clipping in the rim's plane, the best-shaped ear (largest smallest
// angle) first; the triangles run against the rim, as a cap must.
std::vector<Triangle> EarClip(const TriangleSurface& surface, const BoundaryLoop& rim)
{
  const Point3 e1 = rim.PlaneNormal.unitOrthogonal();
  const Point3 e2 = rim.PlaneNormal.cross(e1);
  // The cap's polygon is the rim reversed: clockwise in (e1, e2).
  std::vector<vtkIdType> polygon(rim.PointIds.rbegin(), rim.PointIds.rend());
  auto at = [&](vtkIdType id) {
    const Point3 d = surface.Points[id] - rim.Centroid;
    return Eigen::Vector2d(d.dot(e1), d.dot(e2));
  };
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  auto smallestAngle = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const Eigen::Vector2d corners[3] = { a, b, c };
    double smallest = Pi;
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector2d u = corners[(k + 1) % 3] - corners[k];
      const Eigen::Vector2d v = corners[(k + 2) % 3] - corners[k];
      smallest = std::min(smallest, std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v)));
    }
    return smallest;
  };
  std::vector<Triangle> triangles;
  while (polygon.size() > 3)
  {
    const std::size_t n = polygon.size();
    std::size_t best = 0;
    double bestAngle = -1.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      const Eigen::Vector2d a = at(polygon[(i + n - 1) % n]), b = at(polygon[i]), c = at(polygon[(i + 1) % n]);
      if (cross(b - a, c - b) >= 0.0)
      {
        continue; // reflex or flat: clockwise ears turn right
      }
      bool empty = true;
      for (std::size_t k = 0; k < n && empty; ++k)
      {
        if (k == i || k == (i + n - 1) % n || k == (i + 1) % n)
        {
          continue;
        }
        const Eigen::Vector2d p = at(polygon[k]);
        empty = !(cross(b - a, p - a) <= 0.0 && cross(c - b, p - b) <= 0.0 && cross(a - c, p - c) <= 0.0);
      }
      const double angle = empty ? smallestAngle(a, b, c) : -1.0;
      if (angle > bestAngle)
      {
        bestAngle = angle;
        best = i;
      }
    }
    triangles.push_back({ polygon[(best + n - 1) % n], polygon[best], polygon[(best + 1) % n] });
    polygon.erase(polygon.begin() + static_cast<std::ptrdiff_t>(best));
  }
  triangles.push_back({ polygon[0], polygon[1], polygon[2] });
  return triangles;
}

// Flat caps over the openings, appended, so that the open surface's points
// and triangles stay as they are: a fan around the centroid (one point
// added) where it fits, ear clipping otherwise.
void CapOpenings(PhantomGeometry& geometry, const std::vector<const BoundaryLoop*>& rims)
{
  geometry.ModelFaceIds.assign(geometry.Surface.Triangles.size(), 1);
  for (std::size_t k = 0; k < rims.size(); ++k)
  {
    if (FanFits(geometry.Surface, *rims[k]))
    {
      OpeningsResult opening;
      opening.Openings.push_back({ *rims[k], {}, Point3::UnitZ() });
      geometry.Surface = CloseOpenings(geometry.Surface, opening);
    }
    else
    {
      geometry.Surface.MakeSourcesExplicit();
      for (const Triangle& triangle : EarClip(geometry.Surface, *rims[k]))
      {
        geometry.Surface.Triangles.push_back(triangle);
        geometry.Surface.SourceTriangle.push_back(-1);
      }
    }
    geometry.ModelFaceIds.resize(geometry.Surface.Triangles.size(), static_cast<int>(2 + k));
  }
}

} // namespace

PhantomGeometry BuildPhantom(const PhantomDescription& description, double voxelSize,
  const PhantomOptions& options, const ProgressCallback& progress)
{
  PhantomGeometry geometry;
  auto report = [&progress](double fraction) {
    if (progress)
    {
      progress(fraction);
    }
  };
  if (!(voxelSize > 0.0) || !std::isfinite(voxelSize))
  {
    voxelSize = DefaultPhantomVoxelSize(description);
  }
  if (voxelSize > 0.5 * description.ReferenceRadius)
  {
    geometry.Error = "VoxelSize " + std::to_string(voxelSize) + " is more than half the vessel radius " +
      std::to_string(description.ReferenceRadius) + "; use a smaller VoxelSize.";
    return geometry;
  }
  if (options.Triangulation == PhantomTriangulation::Lofted)
  {
    if (!(options.LoftAspect > 0.0) || !std::isfinite(options.LoftAspect))
    {
      geometry.Error = "LoftAspect is " + std::to_string(options.LoftAspect) +
        "; set it to a positive ratio of axial to circumferential spacing (3 is typical).";
      return geometry;
    }
    // About a voxel around, so that both triangulations are as fine.
    geometry.Surface = LoftPhantomSurface(description, voxelSize, options.LoftAspect, geometry.Error, progress);
  }
  else
  {
    geometry.Surface = SegmentPhantomSurface(description, voxelSize, geometry.Error, progress);
  }
  if (!geometry.Error.empty())
  {
    return geometry;
  }
  report(0.9);

  // The centerline ends where the openings really are.
  std::vector<BoundaryLoop> loops = ExtractBoundaryLoops(geometry.Surface);
  if (loops.size() != description.Openings.size())
  {
    geometry.Error = "The phantom surface has " + std::to_string(loops.size()) + " openings instead of " +
      std::to_string(description.Openings.size()) + "; use a smaller VoxelSize.";
    geometry.Surface = TriangleSurface{};
    return geometry;
  }
  std::vector<CenterlinePath> paths = PhantomCenterlinePaths(description);
  auto nearestLoop = [&loops](const Point3& p) {
    std::size_t best = 0;
    for (std::size_t l = 1; l < loops.size(); ++l)
    {
      if ((loops[l].Centroid - p).norm() < (loops[best].Centroid - p).norm())
      {
        best = l;
      }
    }
    return loops[best].Centroid;
  };
  for (CenterlinePath& path : paths)
  {
    path.Points.front() = nearestLoop(path.Points.front());
    path.Points.back() = nearestLoop(path.Points.back());
  }
  geometry.Centerlines = std::move(paths);
  if (options.Capped)
  {
    CapOpenings(geometry, LoopsOfOpenings(description, loops));
  }
  report(1.0);
  return geometry;
}

} // namespace vi
