#include "viFilterInput.h"
#include "viConventions.h"

#include "viSurfaceInput.h"

#include "viBoundaryLoops.h"
#include "viTriangleSurface.h"

#include <vtkAlgorithm.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkPolyData.h>

#include <string>

namespace vi
{

vtkSmartPointer<vtkPolyData> TriangleSurfaceOrError(vtkAlgorithm* filter, vtkPolyData* input, Orientation orientation)
{
  PreparedSurface surface = PrepareSurface(input, orientation);
  if (!surface.Error.empty())
  {
    vtkErrorWithObjectMacro(filter, << surface.Error);
    return nullptr;
  }
  if (surface.WasTriangulated)
  {
    vtkWarningWithObjectMacro(filter, "The input has polygons other than triangles; they were triangulated.");
  }
  if (surface.FlippedTriangles > 0)
  {
    vtkWarningWithObjectMacro(filter, "" << surface.FlippedTriangles
                                         << " triangles faced against their neighbours (as hole fillers leave their "
                                            "caps) and were flipped.");
  }
  return surface.Triangles;
}


std::vector<std::vector<vtkIdType>> MarkedContours(vtkPolyData* surface, const TriangleSurface& triangles)
{
  std::vector<std::vector<vtkIdType>> contours;
  vtkDataArray* marks = surface->GetPointData()->GetArray(CutContourArray);
  if (!marks)
  {
    return contours;
  }
  for (const BoundaryLoop& loop : ExtractBoundaryLoops(triangles))
  {
    bool marked = !loop.PointIds.empty();
    for (vtkIdType v : loop.PointIds)
    {
      marked = marked && marks->GetTuple1(v) != 0.0;
    }
    if (marked)
    {
      contours.push_back(loop.PointIds);
    }
  }
  return contours;
}

namespace
{
void MarkInterventionRegion(vtkPolyData* surface, const std::vector<unsigned char>& region)
{
  vtkCellData* cells = surface->GetCellData();
  auto* existing = vtkUnsignedCharArray::SafeDownCast(cells->GetArray(InterventionRegionArray));
  vtkSmartPointer<vtkUnsignedCharArray> array = existing;
  if (!array || array->GetNumberOfTuples() != static_cast<vtkIdType>(region.size()))
  {
    array = vtkSmartPointer<vtkUnsignedCharArray>::New();
    array->SetName(InterventionRegionArray);
    array->SetNumberOfTuples(static_cast<vtkIdType>(region.size()));
    array->FillValue(0);
    cells->RemoveArray(InterventionRegionArray);
    cells->AddArray(array);
  }
  for (std::size_t t = 0; t < region.size(); ++t)
  {
    if (region[t] != 0)
    {
      array->SetValue(static_cast<vtkIdType>(t), region[t]);
    }
  }
}
} // namespace

vtkSmartPointer<vtkPolyData> MakeEditedSurface(
  vtkPolyData* input, const TriangleSurface& surface, const std::vector<unsigned char>& region)
{
  vtkSmartPointer<vtkPolyData> result =
    MakeSurfacePart(input, surface, std::vector<char>(surface.Triangles.size(), 1));
  MarkInterventionRegion(result, region);
  return result;
}

} // namespace vi
