// The join alone (paper section 7.1): a closed cylinder from the Tube
// phantom's axis at its ProximalPoint out through the wall, united with the
// wall by vtkJoinBranch where the two meet and nowhere else. The result is
// checked (one clean piece) and written.
//   JoinBranch [output.vtp] [Nef|Corefinement]
#include <vtkJoinBranch.h>
#include <vtkSurfaceIntegrity.h>
#include <vtkVesselPhantomSource.h>

#include <vtkCleanPolyData.h>
#include <vtkCylinderSource.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  const std::string output = argc > 1 ? argv[1] : "joined.vtp";
  const bool nef = argc > 2 && std::string(argv[2]) == "Nef";

  vtkNew<vtkVesselPhantomSource> tube;
  tube->SetModelToTube();
  tube->Update();
  double proximal[3];
  tube->GetOutput()->GetFieldData()->GetArray("ProximalPoint")->GetTuple(0, proximal);

  // The Tube lies in the x-z plane with a radius of 4: the cylinder (along
  // y) runs from the axis to 4 beyond the wall. vtkCylinderSource gives its
  // caps their own points; triangulated and merged, it is one closed
  // surface.
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetCenter(proximal[0], proximal[1] + 4.0, proximal[2]);
  cylinder->SetRadius(1.5);
  cylinder->SetHeight(8.0);
  cylinder->SetResolution(24);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(cylinder->GetOutputPort());
  vtkNew<vtkCleanPolyData> branch;
  branch->SetInputConnection(triangles->GetOutputPort());

  vtkNew<vtkJoinBranch> join;
  join->SetInputConnection(tube->GetOutputPort());
  join->SetBranchConnection(branch->GetOutputPort());
  if (nef)
  {
    join->SetBooleanMethodToNef();
  }

  vtkNew<vtkSurfaceIntegrity> integrity;
  integrity->SetInputConnection(join->GetOutputPort());
  integrity->Update();
  const vtkIdType joined = integrity->GetOutput()->GetNumberOfCells();
  if (joined == 0)
  {
    std::cerr << "The join failed (see the error above).\n";
    return EXIT_FAILURE;
  }
  // Clean: one connected, consistently oriented 2-manifold without
  // self-intersections.
  const bool clean = integrity->IsClean();
  std::cout << join->GetBooleanMethodAsString() << ": " << joined << " triangles ("
            << join->GetNumberOfPatchTriangles() << " cut out of the wall and united, "
            << join->GetNumberOfJunctionTriangles() << " at the junction), " << integrity->GetNumberOfBoundaryLoops()
            << " openings, " << integrity->GetNumberOfSelfIntersections() << " self-intersections, "
            << integrity->GetNumberOfNonManifoldEdges() << " non-manifold edges, "
            << (clean ? "one clean piece" : "NOT one clean piece") << "\n";

  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(integrity->GetOutputPort());
  writer->SetFileName(output.c_str());
  writer->Write();
  std::cout << "wrote " << output << "\n";
  return clean ? EXIT_SUCCESS : EXIT_FAILURE;
}
