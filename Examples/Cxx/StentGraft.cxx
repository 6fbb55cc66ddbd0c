// A virtual stent in C++: a stent graft across the ThoracicAneurysm
// phantom's aneurysm, or (with "coarctation") a 9 mm stent that opens the
// Coarctation phantom's narrowing; the result is checked and written.
//   StentGraft [thoracic|coarctation] [output.vtp]
#include <vtkSurfaceIntegrity.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualStent.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  const bool coarctation = argc > 1 && std::string(argv[1]) == "coarctation";
  vtkNew<vtkVesselPhantomSource> phantom;
  phantom->SetModel(coarctation ? vtkVesselPhantomSource::COARCTATION : vtkVesselPhantomSource::THORACIC_ANEURYSM);
  phantom->Update();
  vtkFieldData* landmarks = phantom->GetOutput(0)->GetFieldData();

  vtkNew<vtkVirtualStent> stent;
  stent->SetInputConnection(phantom->GetOutputPort(0));
  stent->SetCenterlineConnection(phantom->GetOutputPort(1));
  stent->SetProximalPoint(landmarks->GetArray("ProximalPoint")->GetTuple3(0));
  stent->SetDistalPoint(landmarks->GetArray("DistalPoint")->GetTuple3(0));
  stent->SetStentRadius(coarctation ? 9.0 : 0.0);

  vtkNew<vtkSurfaceIntegrity> integrity;
  integrity->SetInputConnection(stent->GetOutputPort());
  integrity->Update();
  std::cout << phantom->GetModelAsString() << " with a stent: " << integrity->GetOutput()->GetNumberOfCells()
            << " triangles, " << integrity->GetNumberOfBoundaryLoops() << " openings, "
            << integrity->GetNumberOfSelfIntersections() << " self-intersections, "
            << (integrity->IsClean() ? "clean" : "NOT clean") << "\n";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(integrity->GetOutputPort());
  writer->SetFileName(argc > 2 ? argv[2] : "stented.vtp");
  writer->Write();
  return integrity->IsClean() ? EXIT_SUCCESS : EXIT_FAILURE;
}
