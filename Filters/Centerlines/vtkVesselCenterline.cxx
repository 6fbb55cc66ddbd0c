#include "vtkVesselCenterline.h"

#include "viCenterlineExtraction.h"
#include "viMeshIntegrity.h"
#include "viOpenings.h"
#include "viFilterInput.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkVesselCenterline);

vtkVesselCenterline::vtkVesselCenterline()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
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
  if (!std::isfinite(this->VoxelSize) || this->VoxelSize < 0.0)
  {
    vtkErrorMacro("VoxelSize is " << this->VoxelSize << "; set it to a positive size, or 0 for the mean edge length.");
    return 1;
  }
  const vtkIdType parts = vi::CountConnectedComponents(vi::ToTriangleSurface(triangles));
  if (parts != 1)
  {
    vtkErrorMacro("The surface has " << parts
                                     << " disconnected parts; keep the vessel alone, for example with "
                                        "vtkPolyDataConnectivityFilter's largest region.");
    return 1;
  }
  const vi::OpeningsResult openings = vi::FindOpenings(triangles);
  if (!openings.Error.empty())
  {
    vtkErrorMacro(<< openings.Error);
    return 1;
  }
  if (openings.Openings.size() < 2)
  {
    vtkErrorMacro("The surface has a single opening; a centerline needs an inlet and at least one outlet.");
    return 1;
  }

  std::size_t inlet = 0; // the largest opening
  if (this->UseInletPoint)
  {
    const vi::Point3 point(this->InletPoint[0], this->InletPoint[1], this->InletPoint[2]);
    for (std::size_t o = 1; o < openings.Openings.size(); ++o)
    {
      if ((openings.Openings[o].Rim.Centroid - point).norm() < (openings.Openings[inlet].Rim.Centroid - point).norm())
      {
        inlet = o;
      }
    }
    const vi::BoundaryLoop& rim = openings.Openings[inlet].Rim;
    const double distance = (rim.Centroid - point).norm();
    if (!(distance <= 2.0 * rim.MeanRadius))
    {
      vtkErrorMacro("InletPoint is " << distance << " from the nearest opening, whose radius is " << rim.MeanRadius
                                     << "; place it at an inlet or outlet, or turn UseInletPoint off.");
      return 1;
    }
  }

  this->VoxelSizeUsed = this->VoxelSize > 0.0 ? this->VoxelSize : vi::DefaultCenterlineVoxelSize(triangles);
  const vi::CenterlineExtraction extraction = vi::ExtractCenterlines(triangles, openings, inlet,
    this->VoxelSizeUsed, [this](double f) { this->UpdateProgress(f); });
  if (!extraction.Error.empty())
  {
    vtkErrorMacro(<< extraction.Error);
    return 1;
  }
  output->ShallowCopy(vi::MakeCenterlinePolyData(extraction.Paths));
  return 1;
}

void vtkVesselCenterline::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InletPoint: " << this->InletPoint[0] << " " << this->InletPoint[1] << " " << this->InletPoint[2]
     << "\n";
  os << indent << "UseInletPoint: " << this->UseInletPoint << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
}
