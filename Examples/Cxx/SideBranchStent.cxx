// A side-branch stent in C++ (case 3): the CoronaryStenosis phantom's
// lesion and the ostium of its side branch cut out, bridged by the main
// stent and a second stent carried from the side branch into it, the two
// united at the junction. No point is set: the filter takes the phantom's
// ProximalPoint, DistalPoint and SideBranchPoint landmarks and says where
// it put them. With "capped", the phantom's flat caps go through
// unchanged. The result is checked and written.
//   SideBranchStent [open|capped] [output.vtp]
#include <vtkSurfaceIntegrity.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualSideBranchStent.h>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
void PrintPoint(const char* name, const double p[3])
{
  std::cout << "  " << name << ": " << p[0] << ", " << p[1] << ", " << p[2] << "\n";
}
} // namespace

int main(int argc, char* argv[])
{
  const bool capped = argc > 1 && std::string(argv[1]) == "capped";
  vtkNew<vtkVesselPhantomSource> phantom;
  phantom->SetModelToCoronaryStenosis();
  phantom->SetCapped(capped);

  vtkNew<vtkVirtualSideBranchStent> stent;
  stent->SetInputConnection(phantom->GetOutputPort(0));
  stent->SetCenterlineConnection(phantom->GetOutputPort(1));

  vtkNew<vtkSurfaceIntegrity> integrity;
  integrity->SetInputConnection(stent->GetOutputPort());
  integrity->Update();
  const vtkIdType triangles = integrity->GetOutput()->GetNumberOfCells();
  std::cout << phantom->GetModelAsString() << (capped ? " (capped)" : "") << " with a side-branch stent ("
            << stent->GetBooleanMethodAsString() << "): " << triangles << " triangles, "
            << stent->GetNumberOfJunctionTriangles() << " at the junction, " << integrity->GetNumberOfBoundaryLoops()
            << " openings, " << integrity->GetNumberOfSelfIntersections() << " self-intersections, "
            << (integrity->IsClean() ? "clean" : "NOT clean") << "\n";
  PrintPoint("ProximalPoint", stent->GetDefaultProximalPoint());
  PrintPoint("DistalPoint", stent->GetDefaultDistalPoint());
  PrintPoint("SideBranchPoint", stent->GetDefaultSideBranchPoint());
  if (triangles == 0)
  {
    return EXIT_FAILURE; // the filter said why
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(integrity->GetOutputPort());
  writer->SetFileName(argc > 2 ? argv[2] : "sidebranch.vtp");
  writer->Write();
  return integrity->IsClean() ? EXIT_SUCCESS : EXIT_FAILURE;
}
