#include "vtkCenterlineHemodynamics.h"

#include "viCenterlineHemodynamics.h"
#include "viCenterlineInput.h"
#include "viOpenings.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>

vtkStandardNewMacro(vtkCenterlineHemodynamics);

namespace
{

vtkSmartPointer<vtkDoubleArray> NamedArray(const char* name)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  return array;
}

} // namespace

class vtkCenterlineHemodynamics::vtkInternals
{
public:
  vi::CenterlineCache Centerlines;
};

vtkCenterlineHemodynamics::vtkCenterlineHemodynamics()
  : vtkVesselEditAlgorithm(1)
  , Internals(new vtkInternals)
{
}

vtkCenterlineHemodynamics::~vtkCenterlineHemodynamics()
{
  delete this->Internals;
}

void vtkCenterlineHemodynamics::AddOutletFlowFraction(double fraction)
{
  this->OutletFlowFractions.push_back(fraction);
  this->Modified();
}

void vtkCenterlineHemodynamics::RemoveAllOutletFlowFractions()
{
  if (!this->OutletFlowFractions.empty())
  {
    this->OutletFlowFractions.clear();
    this->Modified();
  }
}

int vtkCenterlineHemodynamics::GetNumberOfOutletFlowFractions() const
{
  return static_cast<int>(this->OutletFlowFractions.size());
}

double vtkCenterlineHemodynamics::GetOutletFlowFraction(int path) const
{
  return path >= 0 && path < this->GetNumberOfOutletFlowFractions() ? this->OutletFlowFractions[path] : 0.0;
}

void vtkCenterlineHemodynamics::ClearResults()
{
  this->MaximumPressureDrop = 0.0;
  this->MinimumFFR = 1.0;
}

void vtkCenterlineHemodynamics::EditSurface(
  vtkPolyData* triangles, vtkPolyData* centerline, vtkInformationVector* outputVector)
{
  const vi::TriangleSurface surface = vi::ToTriangleSurface(triangles);
  const std::vector<vi::CenterlinePath> paths = this->Internals->Centerlines.PathsOrError(
    this, vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0)), triangles, surface, centerline);
  if (paths.empty())
  {
    return;
  }
  this->UpdateProgress(0.2);
  vi::HemodynamicsParameters parameters;
  parameters.InflowRate = this->InflowRate;
  parameters.AorticPressure = this->AorticPressure;
  parameters.Viscosity = this->Viscosity;
  parameters.Density = this->Density;
  parameters.UnitScale = this->UnitScale;
  parameters.OutletFlowFractions = this->OutletFlowFractions;
  const std::optional<std::vector<int>> faceIds = vi::ReadModelFaceIds(triangles);
  const vi::HemodynamicsResult flow = vi::ComputeCenterlineHemodynamics(surface, faceIds ? &*faceIds : nullptr,
    paths, parameters, [this](double progress) { this->UpdateProgress(0.2 + 0.8 * progress); });
  if (!flow.Error.empty())
  {
    vtkErrorMacro(<< flow.Error);
    return;
  }

  std::vector<vi::CenterlinePath> resampled;
  for (const vi::PathHemodynamics& path : flow.Paths)
  {
    resampled.push_back(path.Path);
  }
  vtkSmartPointer<vtkPolyData> output = vi::MakeCenterlinePolyData(resampled);
  auto area = NamedArray("Area"), rate = NamedArray("Flow"), pressure = NamedArray("Pressure"),
       ffr = NamedArray("FFR");
  auto drop = NamedArray("TotalPressureDrop"), minimum = NamedArray("MinimumFFR"),
       outflow = NamedArray("OutletFlowRate");
  for (const vi::PathHemodynamics& path : flow.Paths)
  {
    for (std::size_t i = 0; i < path.Area.size(); ++i)
    {
      area->InsertNextValue(path.Area[i]);
      rate->InsertNextValue(path.Flow[i]);
      pressure->InsertNextValue(path.Pressure[i]);
      ffr->InsertNextValue(path.FFR[i]);
    }
    drop->InsertNextValue(path.PressureDrop);
    minimum->InsertNextValue(path.MinimumFFR);
    outflow->InsertNextValue(path.OutletFlowRate);
    this->MaximumPressureDrop = std::max(this->MaximumPressureDrop, path.PressureDrop);
    this->MinimumFFR = std::min(this->MinimumFFR, path.MinimumFFR);
  }
  for (vtkDoubleArray* array : { area.Get(), rate.Get(), pressure.Get(), ffr.Get() })
  {
    output->GetPointData()->AddArray(array);
  }
  for (vtkDoubleArray* array : { drop.Get(), minimum.Get(), outflow.Get() })
  {
    output->GetFieldData()->AddArray(array);
  }
  if (this->MinimumFFR < 0.0)
  {
    vtkWarningMacro("The pressure falls below 0 along the centerline (minimum FFR "
      << this->MinimumFFR << "): InflowRate is more than this vessel passes at AorticPressure; lower it.");
  }
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(output);
  this->UpdateProgress(1.0);
}

void vtkCenterlineHemodynamics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InflowRate: " << this->InflowRate << "\n";
  os << indent << "AorticPressure: " << this->AorticPressure << "\n";
  os << indent << "Viscosity: " << this->Viscosity << "\n";
  os << indent << "Density: " << this->Density << "\n";
  os << indent << "UnitScale: " << this->UnitScale << "\n";
  os << indent << "OutletFlowFractions:";
  for (double fraction : this->OutletFlowFractions)
  {
    os << " " << fraction;
  }
  os << "\n";
  os << indent << "MaximumPressureDrop: " << this->MaximumPressureDrop << "\n";
  os << indent << "MinimumFFR: " << this->MinimumFFR << "\n";
}
