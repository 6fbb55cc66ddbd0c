#include "vtkVesselEditAlgorithm.h"

#include "viFilterInput.h"

#include <vtkAlgorithm.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkPolyData.h>

#include <algorithm>

vtkVesselEditAlgorithm::vtkVesselEditAlgorithm(int numberOfOutputPorts)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(numberOfOutputPorts);
}

void vtkVesselEditAlgorithm::SetCenterlineConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkVesselEditAlgorithm::SetCenterlineData(vtkPolyData* centerline)
{
  this->SetInputData(1, centerline);
}

int vtkVesselEditAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkVesselEditAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
  {
    vtkPolyData::GetData(outputVector, port)->Initialize();
  }
  this->ClearResults();
  vtkSmartPointer<vtkPolyData> triangles = vi::TriangleSurfaceOrError(this, vtkPolyData::GetData(inputVector[0], 0));
  if (triangles)
  {
    this->EditSurface(triangles, vtkPolyData::GetData(inputVector[1], 0), outputVector);
  }
  return 1;
}

int vtkVesselEditAlgorithm::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* line = vtkPolyData::GetData(inputVector[1], 0);
  if (surface && surface->GetNumberOfPoints() > 0)
  {
    const vtkMTimeType inputTime = std::max(surface->GetMTime(), line ? line->GetMTime() : vtkMTimeType(0));
    if (inputTime != this->DefaultsInputTime && this->UpdateDefaults(surface, line))
    {
      this->DefaultsInputTime = inputTime;
    }
  }
  return 1;
}

void vtkVesselEditAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Centerline connected: " << (this->GetNumberOfInputConnections(1) > 0 ? "yes" : "no") << "\n";
}
