#include "vtkBridgeTube.h"
#include "viConventions.h"
#include "viCenterlineGeometry.h"

#include "viBridgeTube.h"
#include "viFilterInput.h"
#include "viTriangleSurface.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <numeric>

vtkStandardNewMacro(vtkBridgeTube);

vtkBridgeTube::vtkBridgeTube()
  : vtkVesselEditAlgorithm(1)
{
}

void vtkBridgeTube::SetAxisConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkBridgeTube::SetAxisData(vtkPolyData* axis)
{
  this->SetInputData(1, axis);
}

int vtkBridgeTube::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* axisInput = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();

  vtkSmartPointer<vtkPolyData> triangles = vi::TriangleSurfaceOrError(this, input);
  if (!triangles)
  {
    return 1;
  }
  const std::vector<std::vector<vtkIdType>> contours = vi::MarkedContours(triangles);
  if (contours.size() != 2)
  {
    vtkErrorMacro("The surface has " << contours.size()
                                     << " cut contours (open loops marked by the point array CutContour); a bridge "
                                        "needs exactly two, for example both sides of a removed segment.");
    return 1;
  }
  if (!std::isfinite(this->FirstRadius) || !std::isfinite(this->SecondRadius))
  {
    vtkErrorMacro("FirstRadius and SecondRadius must be finite (0: from the contours).");
    return 1;
  }
  const vi::TriangleSurface flat = vi::ToTriangleSurface(triangles);
  vi::BridgeParameters parameters;
  parameters.First = contours[0];
  parameters.Second = contours[1];
  parameters.FirstRadius = this->FirstRadius;
  parameters.SecondRadius = this->SecondRadius;
  if (axisInput && axisInput->GetNumberOfPoints() > 0)
  {
    const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(axisInput);
    if (paths.empty() || paths[0].Points.size() < 2)
    {
      vtkErrorMacro("The axis on port 1 has no polyline of two or more points; connect one, or disconnect port 1 "
                    "for a straight tube.");
      return 1;
    }
    parameters.Axis = paths[0].Points;
    // Run the axis from the first contour to the second.
    vi::Point3 firstCenter = vi::Point3::Zero();
    for (vtkIdType v : parameters.First)
    {
      firstCenter += flat.Points[v];
    }
    firstCenter /= static_cast<double>(parameters.First.size());
    if ((parameters.Axis.back() - firstCenter).norm() < (parameters.Axis.front() - firstCenter).norm())
    {
      std::reverse(parameters.Axis.begin(), parameters.Axis.end());
    }
  }

  vi::TriangleSurface surface = flat;
  surface.MakeSourcesExplicit();
  surface.CellDataFrom = surface.SourceTriangle;
  const vi::BridgeResult tube = vi::BuildBridgeTube(surface, parameters);
  if (!tube.Error.empty())
  {
    vtkErrorMacro(<< tube.Error);
    return 1;
  }
  // Tube cells take the cell data of a wall triangle at the first contour.
  vtkIdType wall = 0;
  for (std::size_t t = 0; t < flat.Triangles.size(); ++t)
  {
    const vi::Triangle& tri = flat.Triangles[t];
    if (std::find(parameters.First.begin(), parameters.First.end(), tri[0]) != parameters.First.end())
    {
      wall = static_cast<vtkIdType>(t);
      break;
    }
  }
  std::vector<unsigned char> region(surface.Triangles.size(), 0);
  for (const vi::Triangle& tri : tube.Triangles)
  {
    surface.Triangles.push_back(tri);
    surface.SourceTriangle.push_back(-1);
    surface.CellDataFrom.push_back(wall);
    region.push_back(vi::RegionValue(vi::Region::Device));
  }
  vtkSmartPointer<vtkPolyData> result =
    vi::MakeSurfacePart(triangles, surface, std::vector<char>(surface.Triangles.size(), 1));
  vi::MarkInterventionRegion(result, region);
  output->ShallowCopy(result);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkBridgeTube::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FirstRadius: " << this->FirstRadius << "\n";
  os << indent << "SecondRadius: " << this->SecondRadius << "\n";
}
