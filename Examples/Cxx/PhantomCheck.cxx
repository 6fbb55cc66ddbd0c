// Generates a vessel phantom, checks it as a user would before volume
// meshing, and writes it: the C++ face of the main job.
//   PhantomCheck [model 0-4] [output.vtp]
#include <vtkSurfaceIntegrity.h>
#include <vtkVesselPhantomSource.h>

#include <vtkNew.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  vtkNew<vtkVesselPhantomSource> phantom;
  phantom->SetModel(argc > 1 ? std::atoi(argv[1]) : vtkVesselPhantomSource::THORACIC_ANEURYSM);
  vtkNew<vtkSurfaceIntegrity> integrity;
  integrity->SetInputConnection(phantom->GetOutputPort(0));
  integrity->Update();
  std::cout << phantom->GetModelAsString() << ": " << integrity->GetOutput()->GetNumberOfCells()
            << " triangles, " << integrity->GetNumberOfBoundaryLoops() << " openings, "
            << integrity->GetNumberOfSelfIntersections() << " self-intersections, minimum angle "
            << integrity->GetMinimumAngle() << " degrees, " << (integrity->IsClean() ? "clean" : "NOT clean")
            << "\n";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(integrity->GetOutputPort());
  writer->SetFileName(argc > 2 ? argv[2] : "phantom.vtp");
  writer->Write();
  return integrity->IsClean() ? EXIT_SUCCESS : EXIT_FAILURE;
}
