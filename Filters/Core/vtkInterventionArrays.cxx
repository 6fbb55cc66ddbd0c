#include "vtkInterventionArrays.h"

#include "viConventions.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkInterventionArrays);

static_assert(vtkInterventionArrays::UNTOUCHED == vi::RegionValue(vi::Region::Untouched) &&
    vtkInterventionArrays::TRANSITION == vi::RegionValue(vi::Region::Transition) &&
    vtkInterventionArrays::DEVICE == vi::RegionValue(vi::Region::Device) &&
    vtkInterventionArrays::GRAFT == vi::RegionValue(vi::Region::Graft) &&
    vtkInterventionArrays::JUNCTION == vi::RegionValue(vi::Region::Junction),
  "the published region values are the cores' own");

const char* vtkInterventionArrays::CutContourArrayName()
{
  return vi::CutContourArray;
}

const char* vtkInterventionArrays::InterventionRegionArrayName()
{
  return vi::InterventionRegionArray;
}

const char* vtkInterventionArrays::OriginalPointIdsArrayName()
{
  return vi::OriginalPointIdsArray;
}

const char* vtkInterventionArrays::OriginalCellIdsArrayName()
{
  return vi::OriginalCellIdsArray;
}

const char* vtkInterventionArrays::MaximumInscribedSphereRadiusArrayName()
{
  return vi::MaximumInscribedSphereRadiusArray;
}

const char* vtkInterventionArrays::AbscissaArrayName()
{
  return vi::AbscissaArray;
}

const char* vtkInterventionArrays::CenterlineIdsArrayName()
{
  return vi::CenterlineIdsArray;
}

const char* vtkInterventionArrays::ModelFaceIDArrayName()
{
  return vi::ModelFaceIDArray;
}

const char* vtkInterventionArrays::GetRegionName(int value)
{
  switch (value)
  {
    case UNTOUCHED:
      return "Untouched";
    case TRANSITION:
      return "Transition";
    case DEVICE:
      return "Device";
    case GRAFT:
      return "Graft";
    case JUNCTION:
      return "Junction";
    default:
      return nullptr;
  }
}

void vtkInterventionArrays::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CutContourArrayName: " << CutContourArrayName() << "\n";
  os << indent << "InterventionRegionArrayName: " << InterventionRegionArrayName() << "\n";
  os << indent << "OriginalPointIdsArrayName: " << OriginalPointIdsArrayName() << "\n";
  os << indent << "OriginalCellIdsArrayName: " << OriginalCellIdsArrayName() << "\n";
  os << indent << "MaximumInscribedSphereRadiusArrayName: " << MaximumInscribedSphereRadiusArrayName() << "\n";
  os << indent << "AbscissaArrayName: " << AbscissaArrayName() << "\n";
  os << indent << "CenterlineIdsArrayName: " << CenterlineIdsArrayName() << "\n";
  os << indent << "ModelFaceIDArrayName: " << ModelFaceIDArrayName() << "\n";
}
