#include "viFilterInput.h"
#include "viConventions.h"

#include "viSurfaceInput.h"

#include "vtkVesselCenterline.h"

#include "viBoundaryLoops.h"

#include <vtkAlgorithm.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <string>

namespace vi
{

vtkSmartPointer<vtkPolyData> TriangleSurfaceOrError(vtkAlgorithm* filter, vtkPolyData* input)
{
  PreparedSurface surface = PrepareSurface(input);
  if (!surface.Error.empty())
  {
    vtkErrorWithObjectMacro(filter, << surface.Error);
    return nullptr;
  }
  if (surface.WasTriangulated)
  {
    vtkWarningWithObjectMacro(filter, "The input has polygons other than triangles; they were triangulated.");
  }
  return surface.Triangles;
}

namespace
{
// Keeps the computing filter's error for our own sentence instead of
// letting it print.
class ErrorKeeper : public vtkCommand
{
public:
  static ErrorKeeper* New() { return new ErrorKeeper; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    if (data && this->Message.empty())
    {
      this->Message = static_cast<const char*>(data);
    }
  }
  std::string Message;
};
} // namespace

std::vector<CenterlinePath> CenterlinePathsOrError(vtkAlgorithm* filter, vtkPolyData* surface, vtkPolyData* centerline)
{
  if (centerline && centerline->GetNumberOfPoints() > 0)
  {
    std::vector<CenterlinePath> paths = ReadCenterlinePaths(centerline);
    if (!HasDirectedPath(paths))
    {
      vtkErrorWithObjectMacro(filter, "The centerline on port 1 has no polyline of two or more points; connect a "
                                      "centerline, or disconnect port 1 to have one computed.");
      return {};
    }
    return paths;
  }
  vtkNew<vtkVesselCenterline> compute;
  vtkNew<ErrorKeeper> keeper;
  compute->AddObserver(vtkCommand::ErrorEvent, keeper);
  compute->SetInputData(surface);
  compute->Update();
  std::vector<CenterlinePath> paths = ReadCenterlinePaths(compute->GetOutput());
  if (paths.empty())
  {
    std::string reason = keeper->Message;
    const std::size_t colon = reason.find("): ");
    if (colon != std::string::npos)
    {
      reason = reason.substr(colon + 3);
    }
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == ' '))
    {
      reason.pop_back();
    }
    vtkErrorWithObjectMacro(filter, "No centerline is connected on port 1, and none could be computed: " << reason);
    return {};
  }
  return paths;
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

vtkSmartPointer<vtkPolyData> MakeEditedSurface(
  vtkPolyData* input, const TriangleSurface& surface, const std::vector<unsigned char>& region)
{
  vtkSmartPointer<vtkPolyData> result =
    MakeSurfacePart(input, surface, std::vector<char>(surface.Triangles.size(), 1));
  MarkInterventionRegion(result, region);
  return result;
}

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

} // namespace vi
