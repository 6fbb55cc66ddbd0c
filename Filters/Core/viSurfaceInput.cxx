#include "viSurfaceInput.h"

#include "viOrientation.h"
#include "viTriangleSurface.h"

#include <vtkCellArray.h>
#include <vtkDataArrayRange.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <cmath>
#include <vector>

namespace vi
{

namespace
{

// Whether some directed edge is used by two triangles, which never happens
// on a consistently oriented manifold: the triangles of each vertex, by
// the vertex that follows it in each. One pass over the cells, so that a
// consistent input (nearly every one) costs little next to the edit.
bool RepeatsADirectedEdge(vtkPolyData* triangles)
{
  const vtkIdType pointCount = triangles->GetNumberOfPoints();
  std::vector<vtkIdType> offsets(pointCount + 1, 0);
  std::vector<vtkIdType> next;
  vtkCellArray* polys = triangles->GetPolys();
  polys->Visit([&](auto& state) {
    for (vtkIdType c = 0; c < state.GetNumberOfCells(); ++c)
    {
      for (const auto v : state.GetCellRange(c))
      {
        ++offsets[v + 1];
      }
    }
    for (vtkIdType v = 0; v < pointCount; ++v)
    {
      offsets[v + 1] += offsets[v];
    }
    next.resize(offsets[pointCount]);
    std::vector<vtkIdType> fill(offsets.begin(), offsets.end() - 1);
    for (vtkIdType c = 0; c < state.GetNumberOfCells(); ++c)
    {
      const auto range = state.GetCellRange(c);
      const vtkIdType size = static_cast<vtkIdType>(range.size());
      for (vtkIdType k = 0; k < size; ++k)
      {
        next[fill[range[k]]++] = range[(k + 1) % size];
      }
    }
  });
  for (vtkIdType v = 0; v < pointCount; ++v)
  {
    for (vtkIdType i = offsets[v]; i < offsets[v + 1]; ++i)
    {
      for (vtkIdType j = i + 1; j < offsets[v + 1]; ++j)
      {
        if (next[i] == next[j])
        {
          return true;
        }
      }
    }
  }
  return false;
}

// `triangles` with the triangles that disagree with their neighbours
// flipped (the same polydata when none do); points, point and cell data
// shared.
vtkSmartPointer<vtkPolyData> OrientedConsistently(vtkPolyData* triangles, std::size_t& flipped)
{
  flipped = 0;
  if (!RepeatsADirectedEdge(triangles))
  {
    return triangles;
  }
  TriangleSurface surface = ToTriangleSurface(triangles);
  flipped = OrientConsistently(surface.Points, surface.Triangles);
  if (flipped == 0)
  {
    return triangles;
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateExact(static_cast<vtkIdType>(surface.Triangles.size()), 3 * static_cast<vtkIdType>(surface.Triangles.size()));
  for (const Triangle& tri : surface.Triangles)
  {
    polys->InsertNextCell(3, tri.data());
  }
  auto oriented = vtkSmartPointer<vtkPolyData>::New();
  oriented->ShallowCopy(triangles);
  oriented->SetPolys(polys);
  return oriented;
}

} // namespace

PreparedSurface PrepareSurface(vtkPolyData* input, Orientation orientation)
{
  PreparedSurface result;
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    result.Error = "The input surface is empty; connect a vtkPolyData with triangles.";
    return result;
  }
  if (input->GetNumberOfPolys() == 0)
  {
    result.Error = "The input has no polygons (only vertices, lines or strips); connect a triangle surface.";
    return result;
  }
  vtkIdType nonFinite = 0;
  for (const auto point : vtk::DataArrayTupleRange<3>(input->GetPoints()->GetData()))
  {
    const bool finite = std::isfinite(static_cast<double>(point[0])) && std::isfinite(static_cast<double>(point[1])) &&
      std::isfinite(static_cast<double>(point[2]));
    nonFinite += !finite;
  }
  if (nonFinite > 0)
  {
    result.Error = "The input has " + std::to_string(nonFinite) +
      " points with NaN or infinite coordinates; repair or remove them first.";
    return result;
  }

  const bool onlyTriangles = input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips() == 0 &&
    input->GetPolys()->IsHomogeneous() == 3;
  if (onlyTriangles)
  {
    result.Triangles = input;
  }
  else
  {
    // Strips and polygons become triangles; vertices and lines are dropped.
    auto triangulate = vtkSmartPointer<vtkTriangleFilter>::New();
    triangulate->SetInputData(input);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    result.Triangles = triangulate->GetOutput();
    result.WasTriangulated = true;
  }
  if (orientation == Orientation::MakeConsistent)
  {
    result.Triangles = OrientedConsistently(result.Triangles, result.FlippedTriangles);
  }
  return result;
}

} // namespace vi
