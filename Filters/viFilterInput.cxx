#include "viFilterInput.h"

#include "viSurfaceInput.h"

#include "vtkVesselCenterline.h"

#include <vtkAlgorithm.h>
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
    bool usable = false;
    for (const CenterlinePath& path : paths)
    {
      usable = usable || path.Points.size() >= 2;
    }
    if (!usable)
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

} // namespace vi
