#include "vtkSurfaceIntegrity.h"

#include "viMeshIntegrity.h"
#include "viFilterInput.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkSurfaceIntegrity);

namespace
{
void AddValue(vtkFieldData* fieldData, const char* name, double value)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}

void AddCount(vtkFieldData* fieldData, const char* name, vtkIdType value)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}
} // namespace

bool vtkSurfaceIntegrity::IsClean() const
{
  return this->NumberOfConnectedComponents == 1 && this->NumberOfNonManifoldEdges == 0 &&
    this->NumberOfSelfIntersections == 0 && this->NumberOfDegenerateTriangles == 0 &&
    this->IsConsistentlyOriented;
}

int vtkSurfaceIntegrity::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->NumberOfBoundaryLoops = this->NumberOfNonManifoldEdges = this->NumberOfSelfIntersections = 0;
  this->NumberOfDegenerateTriangles = this->NumberOfConnectedComponents = 0;
  this->MinimumAngle = 0.0;
  this->IsConsistentlyOriented = false;

  vtkSmartPointer<vtkPolyData> triangles = vi::TriangleSurfaceOrError(this, input, vi::Orientation::Keep);
  if (!triangles)
  {
    return 1;
  }

  const vi::IntegrityReport report =
    vi::CheckSurfaceIntegrity(vi::ToTriangleSurface(triangles), [this](double f) { this->UpdateProgress(f); });
  this->NumberOfBoundaryLoops = report.NumberOfBoundaryLoops;
  this->NumberOfNonManifoldEdges = report.NumberOfNonManifoldEdges;
  this->NumberOfSelfIntersections = report.NumberOfSelfIntersections;
  this->NumberOfDegenerateTriangles = report.NumberOfDegenerateTriangles;
  this->NumberOfConnectedComponents = report.NumberOfConnectedComponents;
  this->MinimumAngle = report.MinimumAngle;
  this->IsConsistentlyOriented = report.IsConsistentlyOriented();

  output->ShallowCopy(input);
  auto fieldData = vtkSmartPointer<vtkFieldData>::New();
  fieldData->DeepCopy(input->GetFieldData());
  AddCount(fieldData, "NumberOfBoundaryLoops", this->NumberOfBoundaryLoops);
  AddCount(fieldData, "NumberOfNonManifoldEdges", this->NumberOfNonManifoldEdges);
  AddCount(fieldData, "NumberOfSelfIntersections", this->NumberOfSelfIntersections);
  AddCount(fieldData, "NumberOfDegenerateTriangles", this->NumberOfDegenerateTriangles);
  AddCount(fieldData, "NumberOfConnectedComponents", this->NumberOfConnectedComponents);
  AddValue(fieldData, "MinimumAngle", this->MinimumAngle);
  auto oriented = vtkSmartPointer<vtkIntArray>::New();
  oriented->SetName("IsConsistentlyOriented");
  oriented->InsertNextValue(this->IsConsistentlyOriented ? 1 : 0);
  fieldData->AddArray(oriented);
  output->SetFieldData(fieldData);
  return 1;
}

void vtkSurfaceIntegrity::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfBoundaryLoops: " << this->NumberOfBoundaryLoops << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
  os << indent << "NumberOfSelfIntersections: " << this->NumberOfSelfIntersections << "\n";
  os << indent << "NumberOfDegenerateTriangles: " << this->NumberOfDegenerateTriangles << "\n";
  os << indent << "NumberOfConnectedComponents: " << this->NumberOfConnectedComponents << "\n";
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "IsConsistentlyOriented: " << this->IsConsistentlyOriented << "\n";
}
