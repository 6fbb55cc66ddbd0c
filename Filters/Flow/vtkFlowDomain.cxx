#include "vtkFlowDomain.h"

#include "viConventions.h"
#include "viFilterInput.h"
#include "viFlowDomain.h"
#include "viGmshMesh.h"
#include "viOpenings.h"
#include "viTetGenMesh.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkFlowDomain);

namespace
{

constexpr const char* CellEntityIdsArray = "CellEntityIds";

vtkSmartPointer<vtkIntArray> IntArray(const char* name)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  return array;
}

vtkSmartPointer<vtkDoubleArray> DoubleArray(const char* name, int components)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  return array;
}

void AddCapFieldData(const vi::FlowDomain& domain, vtkFieldData* field)
{
  auto ids = IntArray("CapModelFaceID");
  auto centres = DoubleArray("CapCenter", 3), normals = DoubleArray("CapNormal", 3);
  auto areas = DoubleArray("CapArea", 1), radii = DoubleArray("CapEquivalentRadius", 1);
  for (const vi::FlowCap& cap : domain.Caps)
  {
    ids->InsertNextValue(cap.FaceId);
    centres->InsertNextTuple(cap.Center.data());
    normals->InsertNextTuple(cap.OutwardNormal.data());
    areas->InsertNextValue(cap.Area);
    radii->InsertNextValue(cap.EquivalentRadius);
  }
  for (vtkAbstractArray* array : { static_cast<vtkAbstractArray*>(ids), static_cast<vtkAbstractArray*>(centres),
         static_cast<vtkAbstractArray*>(normals), static_cast<vtkAbstractArray*>(areas),
         static_cast<vtkAbstractArray*>(radii) })
  {
    field->AddArray(array);
  }
}

// VMTK's layout: the tetrahedra (entity 0), then the labelled boundary
// triangles.
vtkSmartPointer<vtkUnstructuredGrid> MakeVolumeMesh(const vi::TetrahedralMesh& mesh, std::size_t capCount)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.Points.size()));
  for (std::size_t v = 0; v < mesh.Points.size(); ++v)
  {
    points->SetPoint(static_cast<vtkIdType>(v), mesh.Points[v].data());
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->Allocate(static_cast<vtkIdType>(mesh.Tetrahedra.size() + mesh.BoundaryFaces.size()));
  auto entities = IntArray(CellEntityIdsArray), faces = IntArray(vi::ModelFaceIDArray);
  for (const std::array<vtkIdType, 4>& tet : mesh.Tetrahedra)
  {
    grid->InsertNextCell(VTK_TETRA, 4, tet.data());
    entities->InsertNextValue(0);
    faces->InsertNextValue(0);
  }
  for (std::size_t f = 0; f < mesh.BoundaryFaces.size(); ++f)
  {
    grid->InsertNextCell(VTK_TRIANGLE, 3, mesh.BoundaryFaces[f].data());
    entities->InsertNextValue(vi::EntityId(mesh.BoundaryFaceIds[f], capCount));
    faces->InsertNextValue(mesh.BoundaryFaceIds[f]);
  }
  grid->GetCellData()->AddArray(entities);
  grid->GetCellData()->AddArray(faces);
  return grid;
}

} // namespace

vtkFlowDomain::vtkFlowDomain()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

vtkDataObject* vtkFlowDomain::GetVolumeMesh()
{
  return this->GetOutputDataObject(1);
}

int vtkFlowDomain::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkFlowDomain::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkUnstructuredGrid* volume = vtkUnstructuredGrid::GetData(outputVector, 1);
  output->Initialize();
  volume->Initialize();
  vtkSmartPointer<vtkPolyData> triangles = vi::TriangleSurfaceOrError(this, vtkPolyData::GetData(inputVector[0], 0));
  if (!triangles)
  {
    return 1;
  }
  if (this->GenerateVolumeMesh && this->VolumeMesher != TETGEN && this->VolumeMesher != GMSH)
  {
    vtkErrorMacro(<< "VolumeMesher is " << this->VolumeMesher
                  << ", which names no mesher; set it to 0 (TetGen) or 1 (Gmsh).");
    return 1;
  }
  const std::optional<std::vector<int>> faceIds = vi::ReadModelFaceIds(triangles);
  vi::FlowDomainParameters parameters;
  if (this->UseInletPoint)
  {
    parameters.InletPoint = vi::ReadPointParameter(this->InletPoint);
  }
  parameters.FlowExtensionLength = this->FlowExtensionLength;
  const vi::FlowDomain domain =
    vi::MakeFlowDomain(vi::ToTriangleSurface(triangles), faceIds ? &*faceIds : nullptr, parameters);
  if (!domain.Error.empty())
  {
    vtkErrorMacro(<< domain.Error);
    return 1;
  }
  this->UpdateProgress(0.2);

  vi::TetrahedralMesh mesh;
  if (this->GenerateVolumeMesh && this->VolumeMesher == GMSH)
  {
    vi::GmshOptions options;
    options.Executable = this->GmshExecutable;
    options.MaximumVolume = this->MaximumTetrahedronVolume;
    options.WallRefinement = this->WallRefinement;
    options.WallLayerThickness = this->WallRefinementThickness * domain.Caps.front().EquivalentRadius;
    options.TimeLimit = this->GmshTimeLimit;
    mesh = vi::RunGmsh(domain.Surface, domain.FaceIds, options);
  }
  else if (this->GenerateVolumeMesh)
  {
    if (this->WallRefinement != 0.0)
    {
      vtkWarningMacro(<< "WallRefinement is " << this->WallRefinement
                      << " but only Gmsh refines at the wall; set VolumeMesher to Gmsh for it.");
    }
    vi::TetGenOptions options;
    options.Executable = this->TetGenExecutable;
    options.RadiusEdgeRatio = this->RadiusEdgeRatio;
    options.MaximumVolume = this->MaximumTetrahedronVolume;
    options.TimeLimit = this->TetGenTimeLimit;
    mesh = vi::RunTetGen(domain.Surface, domain.FaceIds, options);
  }
  if (this->GenerateVolumeMesh)
  {
    this->UpdateProgress(0.9);
    if (!mesh.Error.empty())
    {
      vtkErrorMacro(<< mesh.Error);
      return 1;
    }
  }

  vtkSmartPointer<vtkPolyData> closed =
    vi::MakeSurfacePart(triangles, domain.Surface, std::vector<char>(domain.Surface.Triangles.size(), 1));
  auto labels = IntArray(vi::ModelFaceIDArray), entities = IntArray(CellEntityIdsArray);
  for (int id : domain.FaceIds)
  {
    labels->InsertNextValue(id);
    entities->InsertNextValue(vi::EntityId(id, domain.Caps.size()));
  }
  closed->GetCellData()->RemoveArray(vi::ModelFaceIDArray);
  closed->GetCellData()->RemoveArray(CellEntityIdsArray);
  closed->GetCellData()->AddArray(labels);
  closed->GetCellData()->AddArray(entities);
  AddCapFieldData(domain, closed->GetFieldData());
  output->ShallowCopy(closed);
  if (this->GenerateVolumeMesh)
  {
    volume->ShallowCopy(MakeVolumeMesh(mesh, domain.Caps.size()));
    AddCapFieldData(domain, volume->GetFieldData());
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkFlowDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InletPoint: " << this->InletPoint[0] << " " << this->InletPoint[1] << " " << this->InletPoint[2]
     << "\n";
  os << indent << "UseInletPoint: " << this->UseInletPoint << "\n";
  os << indent << "FlowExtensionLength: " << this->FlowExtensionLength << "\n";
  os << indent << "GenerateVolumeMesh: " << this->GenerateVolumeMesh << "\n";
  os << indent << "TetGenExecutable: " << this->TetGenExecutable << "\n";
  os << indent << "RadiusEdgeRatio: " << this->RadiusEdgeRatio << "\n";
  os << indent << "MaximumTetrahedronVolume: " << this->MaximumTetrahedronVolume << "\n";
  os << indent << "TetGenTimeLimit: " << this->TetGenTimeLimit << "\n";
  os << indent << "VolumeMesher: " << (this->VolumeMesher == GMSH ? "Gmsh" : "TetGen") << "\n";
  os << indent << "GmshExecutable: " << this->GmshExecutable << "\n";
  os << indent << "GmshTimeLimit: " << this->GmshTimeLimit << "\n";
  os << indent << "WallRefinement: " << this->WallRefinement << "\n";
  os << indent << "WallRefinementThickness: " << this->WallRefinementThickness << "\n";
}
