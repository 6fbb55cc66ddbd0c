#include "viTriangleSurface.h"
#include "viConventions.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace vi
{

void TriangleSurface::MakeSourcesExplicit()
{
  if (this->SourceTriangle.empty())
  {
    this->SourceTriangle.resize(this->Triangles.size());
    for (std::size_t t = 0; t < this->Triangles.size(); ++t)
    {
      this->SourceTriangle[t] = static_cast<vtkIdType>(t);
    }
  }
}

VertexStars BuildVertexStars(std::size_t pointCount, const std::vector<Triangle>& triangles)
{
  VertexStars stars;
  stars.Offsets.assign(pointCount + 1, 0);
  for (const Triangle& tri : triangles)
  {
    for (vtkIdType v : tri)
    {
      ++stars.Offsets[v + 1];
    }
  }
  for (std::size_t v = 0; v < pointCount; ++v)
  {
    stars.Offsets[v + 1] += stars.Offsets[v];
  }
  stars.Triangles.resize(stars.Offsets[pointCount]);
  std::vector<vtkIdType> fill(stars.Offsets.begin(), stars.Offsets.end() - 1);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (vtkIdType v : triangles[t])
    {
      stars.Triangles[fill[v]++] = static_cast<vtkIdType>(t);
    }
  }
  return stars;
}

double MeanEdgeLength(const TriangleSurface& surface)
{
  double total = 0.0;
  for (const Triangle& tri : surface.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      total += (surface.Points[tri[(k + 1) % 3]] - surface.Points[tri[k]]).norm();
    }
  }
  return surface.Triangles.empty() ? 0.0 : total / (3.0 * static_cast<double>(surface.Triangles.size()));
}

TriangleSurface ToTriangleSurface(vtkPolyData* triangles)
{
  TriangleSurface surface;
  const vtkIdType pointCount = triangles->GetNumberOfPoints();
  surface.Points.resize(pointCount);
  vtkDataArray* coordinates = triangles->GetPoints()->GetData();
  if (auto* doubles = vtkDoubleArray::FastDownCast(coordinates))
  {
    const double* xyz = doubles->GetPointer(0);
    for (vtkIdType v = 0; v < pointCount; ++v)
    {
      surface.Points[v] = Point3(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]);
    }
  }
  else
  {
    for (vtkIdType v = 0; v < pointCount; ++v)
    {
      double p[3];
      coordinates->GetTuple(v, p);
      surface.Points[v] = Point3(p[0], p[1], p[2]);
    }
  }
  vtkCellArray* polys = triangles->GetPolys();
  surface.Triangles.reserve(polys->GetNumberOfCells());
  polys->Visit([&](auto& state) {
    for (vtkIdType c = 0; c < state.GetNumberOfCells(); ++c)
    {
      const auto range = state.GetCellRange(c);
      if (range.size() == 3)
      {
        surface.Triangles.push_back({ static_cast<vtkIdType>(range[0]), static_cast<vtkIdType>(range[1]),
          static_cast<vtkIdType>(range[2]) });
      }
    }
  });
  return surface;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const TriangleSurface& surface)
{
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(surface.Points.size()));
  double* xyz = coordinates->GetPointer(0);
  for (const Point3& p : surface.Points)
  {
    *xyz++ = p.x();
    *xyz++ = p.y();
    *xyz++ = p.z();
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  const vtkIdType count = static_cast<vtkIdType>(surface.Triangles.size());
  offsets->SetNumberOfTuples(count + 1);
  connectivity->SetNumberOfTuples(3 * count);
  for (vtkIdType t = 0; t < count; ++t)
  {
    offsets->SetValue(t, 3 * t);
    for (int k = 0; k < 3; ++k)
    {
      connectivity->SetValue(3 * t + k, surface.Triangles[t][k]);
    }
  }
  offsets->SetValue(count, 3 * count);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(points);
  result->SetPolys(polys);
  return result;
}

vtkSmartPointer<vtkPolyData> MakeSurfacePart(vtkPolyData* input, const TriangleSurface& surface,
  const std::vector<char>& keep, std::vector<vtkIdType>* pointIdInPart)
{
  const vtkIdType inputPoints = input->GetNumberOfPoints();
  const std::size_t pointCount = surface.Points.size();
  std::vector<vtkIdType> local(pointCount, -1);
  vtkIdType triangleCount = 0;
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    if (keep[t])
    {
      ++triangleCount;
      for (vtkIdType v : surface.Triangles[t])
      {
        local[v] = 0;
      }
    }
  }
  // Ids in the order of the input's, so that a part reads like a subset.
  vtkIdType used = 0;
  for (std::size_t v = 0; v < pointCount; ++v)
  {
    if (local[v] == 0)
    {
      local[v] = used++;
    }
  }

  auto part = vtkSmartPointer<vtkPolyData>::New();
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(used);
  double* xyz = coordinates->GetPointer(0);
  auto fromOriginal = vtkSmartPointer<vtkIdList>::New();
  auto toPart = vtkSmartPointer<vtkIdList>::New();
  fromOriginal->Allocate(used);
  toPart->Allocate(used);
  auto originalPointIds = vtkSmartPointer<vtkIdTypeArray>::New();
  originalPointIds->SetName(OriginalPointIdsArray);
  originalPointIds->SetNumberOfTuples(used);
  for (std::size_t v = 0; v < pointCount; ++v)
  {
    if (local[v] < 0)
    {
      continue;
    }
    const Point3& p = surface.Points[v];
    xyz[3 * local[v]] = p.x();
    xyz[3 * local[v] + 1] = p.y();
    xyz[3 * local[v] + 2] = p.z();
    const bool original = static_cast<vtkIdType>(v) < inputPoints;
    originalPointIds->SetValue(local[v], original ? static_cast<vtkIdType>(v) : -1);
    if (original)
    {
      fromOriginal->InsertNextId(static_cast<vtkIdType>(v));
      toPart->InsertNextId(local[v]);
    }
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  part->SetPoints(points);

  vtkPointData* pointData = part->GetPointData();
  pointData->CopyAllocate(input->GetPointData(), used);
  pointData->SetNumberOfTuples(used);
  pointData->CopyData(input->GetPointData(), fromOriginal, toPart);
  // Inserted points may derive from points inserted before them: expand to
  // input points, in order, so that each expansion reads finished ones.
  // The expansions are kept in one flat list (inserted point k's terms at
  // termStart[k] .. termStart[k + 1]): a device adds hundreds of thousands.
  std::vector<std::size_t> termStart(surface.Inserted.size() + 1, 0);
  std::vector<vtkIdType> termPoint;
  std::vector<double> termWeight;
  for (std::size_t k = 0; k < surface.Inserted.size(); ++k)
  {
    const InsertedPoint& inserted = surface.Inserted[k];
    for (std::size_t j = 0; j < inserted.From.size(); ++j)
    {
      const vtkIdType from = inserted.From[j];
      if (from < inputPoints)
      {
        termPoint.push_back(from);
        termWeight.push_back(inserted.Weights[j]);
      }
      else
      {
        const std::size_t earlier = static_cast<std::size_t>(from - inputPoints);
        for (std::size_t term = termStart[earlier]; term < termStart[earlier + 1]; ++term)
        {
          const vtkIdType point = termPoint[term];
          const double weight = termWeight[term] * inserted.Weights[j];
          termPoint.push_back(point);
          termWeight.push_back(weight);
        }
      }
    }
    termStart[k + 1] = termPoint.size();
  }
  auto ids = vtkSmartPointer<vtkIdList>::New();
  for (std::size_t k = 0; k < surface.Inserted.size(); ++k)
  {
    const vtkIdType id = local[inputPoints + static_cast<vtkIdType>(k)];
    const std::size_t first = termStart[k], count = termStart[k + 1] - first;
    if (id < 0 || count == 0)
    {
      continue;
    }
    ids->SetNumberOfIds(static_cast<vtkIdType>(count));
    for (std::size_t j = 0; j < count; ++j)
    {
      ids->SetId(static_cast<vtkIdType>(j), termPoint[first + j]);
    }
    pointData->InterpolatePoint(input->GetPointData(), id, ids, termWeight.data() + first);
  }
  pointData->AddArray(originalPointIds);

  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfTuples(triangleCount + 1);
  connectivity->SetNumberOfTuples(3 * triangleCount);
  auto fromCells = vtkSmartPointer<vtkIdList>::New();
  auto toCells = vtkSmartPointer<vtkIdList>::New();
  fromCells->SetNumberOfIds(triangleCount);
  toCells->SetNumberOfIds(triangleCount);
  auto originalCellIds = vtkSmartPointer<vtkIdTypeArray>::New();
  originalCellIds->SetName(OriginalCellIdsArray);
  originalCellIds->SetNumberOfTuples(triangleCount);
  vtkIdType cell = 0;
  bool everyCellHasSource = true;
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    if (!keep[t])
    {
      continue;
    }
    offsets->SetValue(cell, 3 * cell);
    for (int j = 0; j < 3; ++j)
    {
      connectivity->SetValue(3 * cell + j, local[surface.Triangles[t][j]]);
    }
    const vtkIdType source = surface.SourceOf(t);
    const vtkIdType dataFrom = surface.CellDataSourceOf(t);
    everyCellHasSource = everyCellHasSource && dataFrom >= 0;
    fromCells->SetId(cell, dataFrom >= 0 ? dataFrom : 0);
    toCells->SetId(cell, cell);
    originalCellIds->SetValue(cell, source);
    ++cell;
  }
  offsets->SetValue(triangleCount, 3 * triangleCount);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  part->SetPolys(polys);

  vtkCellData* cellData = part->GetCellData();
  if (everyCellHasSource)
  {
    cellData->CopyAllocate(input->GetCellData(), triangleCount);
    cellData->SetNumberOfTuples(triangleCount);
    cellData->CopyData(input->GetCellData(), fromCells, toCells);
  }
  cellData->AddArray(originalCellIds);

  if (pointIdInPart)
  {
    *pointIdInPart = std::move(local);
  }
  return part;
}

} // namespace vi
