#include "vtkVesselCenterline.h"

#include "viCenterlines.h"
#include "viFilterInput.h"
#include "viOpenings.h"
#include "viSurfaceInput.h"
#include "viTriangleSurface.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkVesselCenterline);

vtkVesselCenterline::vtkVesselCenterline()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

int vtkVesselCenterline::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  const bool unset = this->InletPoint[0] == 0.0 && this->InletPoint[1] == 0.0 && this->InletPoint[2] == 0.0;
  if (!unset || !input || input->GetNumberOfPoints() == 0 || input->GetMTime() == this->DefaultsInputTime)
  {
    return 1;
  }
  this->DefaultsInputTime = input->GetMTime();
  const vi::PreparedSurface prepared = vi::PrepareSurface(input);
  if (!prepared.Error.empty())
  {
    return 1;
  }
  const std::optional<std::vector<int>> faceIds = vi::ReadModelFaceIds(prepared.Triangles);
  const vi::OpeningsResult openings =
    vi::FindOpenings(vi::ToTriangleSurface(prepared.Triangles), faceIds ? &*faceIds : nullptr);
  if (openings.Error.empty() && !openings.Openings.empty())
  {
    for (int k = 0; k < 3; ++k)
    {
      this->DefaultInletPoint[k] = openings.Openings[0].Rim.Centroid[k];
    }
  }
  return 1;
}

int vtkVesselCenterline::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();

  vtkSmartPointer<vtkPolyData> triangles = vi::TriangleSurfaceOrError(this, input);
  if (!triangles)
  {
    return 1;
  }
  const std::optional<std::vector<int>> faceIds = vi::ReadModelFaceIds(triangles);
  vi::CenterlineOptions options;
  if (this->UseInletPoint)
  {
    options.InletPoint = vi::ReadPointParameter(this->InletPoint);
  }
  options.VoxelSize = this->VoxelSize;
  options.ModelFaceIds = faceIds ? &*faceIds : nullptr;
  const vi::Centerlines centerlines = vi::ComputeCenterlines(
    vi::ToTriangleSurface(triangles), options, [this](double f) { this->UpdateProgress(f); });
  if (centerlines.VoxelSizeUsed)
  {
    this->VoxelSizeUsed = *centerlines.VoxelSizeUsed;
  }
  if (!centerlines.Error.empty())
  {
    vtkErrorMacro(<< centerlines.Error);
    return 1;
  }
  output->ShallowCopy(vi::MakeCenterlinePolyData(centerlines.Paths));
  return 1;
}

void vtkVesselCenterline::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InletPoint: " << this->InletPoint[0] << " " << this->InletPoint[1] << " " << this->InletPoint[2]
     << "\n";
  os << indent << "UseInletPoint: " << this->UseInletPoint << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "VoxelSizeUsed: " << this->VoxelSizeUsed << "\n";
}
