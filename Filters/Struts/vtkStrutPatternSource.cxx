#include "vtkStrutPatternSource.h"

#include "viStrutPattern.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>

vtkStandardNewMacro(vtkStrutPatternSource);

vtkStrutPatternSource::vtkStrutPatternSource()
{
  this->SetNumberOfInputPorts(0);
}

const char* vtkStrutPatternSource::GetPatternAsString()
{
  switch (this->Pattern)
  {
    case ZIGZAG_RINGS:
      return "ZigzagRings";
    case HELIX:
      return "Helix";
    default:
      return "Diamond";
  }
}

int vtkStrutPatternSource::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, std::max(this->Dimensions[0], 1) - 1, 0, std::max(this->Dimensions[1], 1) - 1, 0, 0 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double spacing[3] = { 1.0, 1.0, 1.0 }, origin[3] = { 0.0, 0.0, 0.0 };
  info->Set(vtkDataObject::SPACING(), spacing, 3);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_FLOAT, 1);
  return 1;
}

int vtkStrutPatternSource::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(outputVector);
  image->Initialize();
  vi::StrutPatternParameters parameters;
  parameters.Kind = this->Pattern == ZIGZAG_RINGS ? vi::StrutPatternKind::ZigzagRings
    : this->Pattern == HELIX                      ? vi::StrutPatternKind::Helix
                                                  : vi::StrutPatternKind::Diamond;
  parameters.Width = this->Dimensions[0];
  parameters.Height = this->Dimensions[1];
  parameters.CellsAround = this->CellsAround;
  parameters.CellsAlong = this->CellsAlong;
  parameters.StrutWidth = this->StrutWidth;
  const vi::StrutPatternResult result = vi::MakeStrutPattern(parameters);
  if (!result.Error.empty())
  {
    vtkErrorMacro(<< result.Error);
    return 1;
  }
  if (!result.Warning.empty())
  {
    vtkWarningMacro(<< result.Warning);
  }
  const vi::StrutPattern& pattern = result.Pattern;
  image->SetDimensions(pattern.Width, pattern.Height, 1);
  image->SetSpacing(1.0, 1.0, 1.0);
  image->SetOrigin(0.0, 0.0, 0.0);
  auto intensity = vtkSmartPointer<vtkFloatArray>::New();
  intensity->SetName("StrutIntensity");
  intensity->SetNumberOfTuples(static_cast<vtkIdType>(pattern.Intensity.size()));
  for (std::size_t k = 0; k < pattern.Intensity.size(); ++k)
  {
    intensity->SetValue(static_cast<vtkIdType>(k), static_cast<float>(pattern.Intensity[k]));
  }
  image->GetPointData()->SetScalars(intensity);
  return 1;
}

void vtkStrutPatternSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Pattern: " << this->GetPatternAsString() << "\n";
  os << indent << "CellsAround: " << this->CellsAround << "\n";
  os << indent << "CellsAlong: " << this->CellsAlong << "\n";
  os << indent << "StrutWidth: " << this->StrutWidth << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << ", " << this->Dimensions[1] << "\n";
}
