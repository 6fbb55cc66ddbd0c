// Struts on a stent graft in C++ (section 9): the ThoracicAneurysm
// phantom's stent graft (vtkVirtualStent at the landmarks), a pattern of
// diamonds, zigzag rings or a helix rolled onto it and pressed 0.3 mm into
// the lumen; the result is checked and written.
//   StrutPattern [diamond|zigzag|helix] [output.vtp]
#include <vtkStrutMap.h>
#include <vtkStrutPatternSource.h>
#include <vtkSurfaceIntegrity.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualStent.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  const std::string kind = argc > 1 ? argv[1] : "diamond";
  vtkNew<vtkVesselPhantomSource> phantom;
  phantom->SetModelToThoracicAneurysm();
  phantom->Update();
  vtkFieldData* landmarks = phantom->GetOutput(0)->GetFieldData();

  vtkNew<vtkVirtualStent> stent;
  stent->SetInputConnection(phantom->GetOutputPort(0));
  stent->SetCenterlineConnection(phantom->GetOutputPort(1));
  stent->SetProximalPoint(landmarks->GetArray("ProximalPoint")->GetTuple3(0));
  stent->SetDistalPoint(landmarks->GetArray("DistalPoint")->GetTuple3(0));

  vtkNew<vtkStrutPatternSource> pattern;
  if (kind == "zigzag")
  {
    pattern->SetPatternToZigzagRings();
  }
  else if (kind == "helix")
  {
    pattern->SetPatternToHelix();
  }
  pattern->SetDimensions(480, 480);
  pattern->SetCellsAround(6);
  pattern->SetCellsAlong(4);
  pattern->SetStrutWidth(12.0);

  vtkNew<vtkStrutMap> struts;
  struts->SetInputConnection(stent->GetOutputPort());
  struts->SetCenterlineConnection(phantom->GetOutputPort(1));
  struts->SetPatternConnection(pattern->GetOutputPort());
  struts->SetStrutDepth(0.3);

  vtkNew<vtkSurfaceIntegrity> integrity;
  integrity->SetInputConnection(struts->GetOutputPort());
  integrity->Update();
  vtkPolyData* result = integrity->GetOutput();
  vtkDataArray* depth = result->GetPointData()->GetArray("StrutDepth");
  std::cout << "ThoracicAneurysm stent graft with " << pattern->GetPatternAsString() << " struts: "
            << stent->GetOutput()->GetNumberOfCells() << " -> " << result->GetNumberOfCells() << " triangles, "
            << "deepest strut " << (depth ? depth->GetRange()[1] : 0.0) << ", "
            << integrity->GetNumberOfSelfIntersections() << " self-intersections, "
            << (integrity->IsClean() ? "clean" : "NOT clean") << "\n";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(integrity->GetOutputPort());
  writer->SetFileName(argc > 2 ? argv[2] : "struts.vtp");
  writer->Write();
  return integrity->IsClean() ? EXIT_SUCCESS : EXIT_FAILURE;
}
