#include "viSurfaceInput.h"

#include <vtkCellArray.h>
#include <vtkDataArrayRange.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <cmath>

namespace vi
{

PreparedSurface PrepareSurface(vtkPolyData* input)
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
    return result;
  }
  // Strips and polygons become triangles; vertices and lines are dropped.
  auto triangulate = vtkSmartPointer<vtkTriangleFilter>::New();
  triangulate->SetInputData(input);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  result.Triangles = triangulate->GetOutput();
  result.WasTriangulated = true;
  return result;
}

} // namespace vi
