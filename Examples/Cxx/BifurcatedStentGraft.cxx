// A bifurcated stent graft in C++ (case 2): the AbdominalAneurysm
// phantom's aneurysm sac and bifurcation cut out between its ProximalPoint,
// DistalPoint1 and DistalPoint2 landmarks and closed by the bisected device;
// with "capped", the phantom's flat caps go through unchanged. The result is
// checked and written.
//   BifurcatedStentGraft [open|capped] [output.vtp]
#include <vtkSurfaceIntegrity.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualBifurcatedStentGraft.h>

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
  const bool capped = argc > 1 && std::string(argv[1]) == "capped";
  vtkNew<vtkVesselPhantomSource> phantom;
  phantom->SetModelToAbdominalAneurysm();
  phantom->SetCapped(capped);
  phantom->Update();
  vtkFieldData* landmarks = phantom->GetOutput(0)->GetFieldData();

  // The filter would take these landmarks by itself when no point is set;
  // here they are given, as a user's own points would be.
  vtkNew<vtkVirtualBifurcatedStentGraft> graft;
  graft->SetInputConnection(phantom->GetOutputPort(0));
  graft->SetCenterlineConnection(phantom->GetOutputPort(1));
  graft->SetProximalPoint(landmarks->GetArray("ProximalPoint")->GetTuple3(0));
  graft->SetDistalPoint1(landmarks->GetArray("DistalPoint1")->GetTuple3(0));
  graft->SetDistalPoint2(landmarks->GetArray("DistalPoint2")->GetTuple3(0));

  vtkNew<vtkSurfaceIntegrity> integrity;
  integrity->SetInputConnection(graft->GetOutputPort());
  integrity->Update();
  const vtkIdType triangles = integrity->GetOutput()->GetNumberOfCells();
  std::cout << phantom->GetModelAsString() << (capped ? " (capped)" : "") << " with a bifurcated stent graft: "
            << triangles << " triangles, " << integrity->GetNumberOfBoundaryLoops() << " openings, "
            << integrity->GetNumberOfSelfIntersections() << " self-intersections, "
            << (integrity->IsClean() ? "clean" : "NOT clean") << "\n";
  if (triangles == 0)
  {
    return EXIT_FAILURE; // the filter said why
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(integrity->GetOutputPort());
  writer->SetFileName(argc > 2 ? argv[2] : "bifurcated.vtp");
  writer->Write();
  return integrity->IsClean() ? EXIT_SUCCESS : EXIT_FAILURE;
}
