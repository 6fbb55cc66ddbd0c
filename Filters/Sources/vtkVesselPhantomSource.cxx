#include "vtkVesselPhantomSource.h"

#include "viConventions.h"
#include "viPhantomSurface.h"
#include "viVesselPhantom.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkVesselPhantomSource);

vtkVesselPhantomSource::vtkVesselPhantomSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

const char* vtkVesselPhantomSource::GetModelAsString()
{
  switch (this->Model)
  {
    case THORACIC_ANEURYSM:
      return "ThoracicAneurysm";
    case COARCTATION:
      return "Coarctation";
    case ABDOMINAL_ANEURYSM:
      return "AbdominalAneurysm";
    case CORONARY_STENOSIS:
      return "CoronaryStenosis";
    case CORONARY_TREE:
      return "CoronaryTree";
    default:
      return "Tube";
  }
}

const char* vtkVesselPhantomSource::GetTriangulationAsString()
{
  return this->Triangulation == LOFTED ? "Lofted" : "Segmentation";
}

int vtkVesselPhantomSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* centerlines = vtkPolyData::GetData(outputVector, 1);
  surface->Initialize();
  centerlines->Initialize();

  if (!(this->UnitScale > 0.0) || !std::isfinite(this->UnitScale))
  {
    vtkErrorMacro("UnitScale is " << this->UnitScale
                                  << "; set it to a positive length of one millimetre in output units.");
    return 1;
  }
  if (!std::isfinite(this->VoxelSize) || this->VoxelSize < 0.0)
  {
    vtkErrorMacro("VoxelSize is " << this->VoxelSize << "; set it to a positive size, or 0 for the default.");
    return 1;
  }

  const vi::PhantomDescription description = vi::DescribePhantom(
    static_cast<vi::PhantomModel>(this->Model), static_cast<unsigned int>(this->Seed), this->UnitScale);
  this->VoxelSizeUsed = this->VoxelSize > 0.0 ? this->VoxelSize : vi::DefaultPhantomVoxelSize(description);
  vi::PhantomOptions options;
  options.Triangulation =
    this->Triangulation == LOFTED ? vi::PhantomTriangulation::Lofted : vi::PhantomTriangulation::Segmentation;
  options.LoftAspect = this->LoftAspect;
  options.Capped = this->Capped;
  const vi::PhantomGeometry geometry =
    vi::BuildPhantom(description, this->VoxelSizeUsed, options, [this](double f) { this->UpdateProgress(f); });
  if (!geometry.Error.empty())
  {
    vtkErrorMacro(<< geometry.Error);
    return 1;
  }

  surface->ShallowCopy(vi::ToPolyData(geometry.Surface));
  if (!geometry.ModelFaceIds.empty())
  {
    auto faceIds = vtkSmartPointer<vtkIntArray>::New();
    faceIds->SetName(vi::ModelFaceIDArray);
    faceIds->SetNumberOfValues(static_cast<vtkIdType>(geometry.ModelFaceIds.size()));
    std::copy(geometry.ModelFaceIds.begin(), geometry.ModelFaceIds.end(), faceIds->GetPointer(0));
    surface->GetCellData()->AddArray(faceIds);
  }
  centerlines->ShallowCopy(vi::MakeCenterlinePolyData(geometry.Centerlines));
  for (const vi::PhantomLandmark& landmark : description.Landmarks)
  {
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(landmark.Name.c_str());
    array->SetNumberOfComponents(3);
    array->InsertNextTuple(landmark.Position.data());
    surface->GetFieldData()->AddArray(array);
    centerlines->GetFieldData()->AddArray(array);
  }
  auto voxelSize = vtkSmartPointer<vtkDoubleArray>::New();
  voxelSize->SetName("VoxelSize");
  voxelSize->InsertNextValue(this->VoxelSizeUsed);
  surface->GetFieldData()->AddArray(voxelSize);
  return 1;
}

void vtkVesselPhantomSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Model: " << this->GetModelAsString() << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "UnitScale: " << this->UnitScale << "\n";
  os << indent << "Triangulation: " << this->GetTriangulationAsString() << "\n";
  os << indent << "LoftAspect: " << this->LoftAspect << "\n";
  os << indent << "Capped: " << (this->Capped ? "on" : "off") << "\n";
  os << indent << "VoxelSizeUsed: " << this->VoxelSizeUsed << "\n";
}
