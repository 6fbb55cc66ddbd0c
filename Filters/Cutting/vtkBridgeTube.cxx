#include "vtkBridgeTube.h"
#include "viCenterlineGeometry.h"

#include "viBridgeTube.h"
#include "viFilterInput.h"
#include "viTriangleSurface.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>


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

void vtkBridgeTube::EditSurface(vtkPolyData* triangles, vtkPolyData* axisInput, vtkInformationVector* outputVector)
{
  const vi::TriangleSurface surface = vi::ToTriangleSurface(triangles);
  const std::vector<std::vector<vtkIdType>> contours = vi::MarkedContours(triangles, surface);
  if (contours.size() != 2)
  {
    vtkErrorMacro("The surface has " << contours.size()
                                     << " cut contours (open loops marked by the point array CutContour); a bridge "
                                        "needs exactly two, for example both sides of a removed segment.");
    return;
  }
  if (!std::isfinite(this->FirstRadius) || !std::isfinite(this->SecondRadius))
  {
    vtkErrorMacro("FirstRadius and SecondRadius must be finite (0: from the contours).");
    return;
  }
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
      return;
    }
    parameters.Axis = paths[0].Points;
  }
  const vi::BridgedSurface bridged = vi::BridgeCutContours(surface, parameters);
  if (!bridged.Error.empty())
  {
    vtkErrorMacro(<< bridged.Error);
    return;
  }
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(vi::MakeEditedSurface(triangles, bridged, bridged.Region));
  this->UpdateProgress(1.0);
}

void vtkBridgeTube::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FirstRadius: " << this->FirstRadius << "\n";
  os << indent << "SecondRadius: " << this->SecondRadius << "\n";
}
