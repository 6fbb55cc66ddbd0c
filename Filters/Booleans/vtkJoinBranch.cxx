#include "vtkJoinBranch.h"

#include "viFilterInput.h"
#include "viJoinBranch.h"
#include "viJoinInputs.h"
#include "viTriangleSurface.h"

#include <vtkAlgorithm.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkJoinBranch);

vtkJoinBranch::vtkJoinBranch()
  : vtkVesselEditAlgorithm(1)
{
}

void vtkJoinBranch::SetBranchConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkJoinBranch::SetBranchData(vtkPolyData* branch)
{
  this->SetInputData(1, branch);
}

const char* vtkJoinBranch::GetBooleanMethodAsString()
{
  return this->BooleanMethod == NEF ? "Nef" : "Corefinement";
}

void vtkJoinBranch::ClearResults()
{
  this->NumberOfPatchTriangles = this->NumberOfJunctionTriangles = 0;
  this->NumberOfPerturbations = 0;
}

void vtkJoinBranch::EditSurface(vtkPolyData* triangles, vtkPolyData* branchInput, vtkInformationVector* outputVector)
{
  if (!branchInput || branchInput->GetNumberOfPoints() == 0 || branchInput->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("The branch on port 1 is missing or has no triangles; connect the branch surface with "
                  "SetBranchConnection.");
    return;
  }
  vtkSmartPointer<vtkPolyData> branch = vi::TriangleSurfaceOrError(this, branchInput);
  if (!branch)
  {
    return;
  }
  vi::JoinParameters parameters;
  parameters.Method = this->BooleanMethod == NEF ? vi::BooleanMethod::Nef : vi::BooleanMethod::Corefinement;
  parameters.CleanJunction = this->JunctionCleanup;
  parameters.SmoothJunction = this->JunctionSmoothing;
  parameters.PatchRings = this->PatchRings;
  const vi::JoinedSurface joined = vi::JoinBranch(vi::ToTriangleSurface(triangles), vi::ToTriangleSurface(branch),
    parameters, [this](double progress) { this->UpdateProgress(0.9 * progress); });
  if (!joined.Error.empty())
  {
    vtkErrorMacro(<< joined.Error);
    return;
  }
  this->NumberOfPatchTriangles = joined.PatchTriangles;
  this->NumberOfJunctionTriangles = joined.JunctionTriangles;
  this->NumberOfPerturbations = joined.Perturbations;
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(
    vi::MakeEditedSurface(vi::StackJoinInputs(triangles, branch), joined, joined.Region));
  this->UpdateProgress(1.0);
}

void vtkJoinBranch::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BooleanMethod: " << this->GetBooleanMethodAsString() << "\n";
  os << indent << "JunctionCleanup: " << this->JunctionCleanup << "\n";
  os << indent << "JunctionSmoothing: " << this->JunctionSmoothing << "\n";
  os << indent << "PatchRings: " << this->PatchRings << "\n";
}
