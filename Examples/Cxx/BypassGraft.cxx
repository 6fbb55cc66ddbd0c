// A bypass graft in C++ (case 4): the CoronaryStenosis phantom keeps its
// stenosis, and a graft tube bowed away from the vessel carries blood from
// before it to past it, joined to the wall at both anastomoses. No point is
// set: the filter takes the phantom's ProximalPoint and DistalPoint
// landmarks; every other parameter is at its default (the graft as wide as
// the narrower anastomosis, bowed four graft radii, sewn at 45 degrees).
// With "capped", the phantom's flat caps go through unchanged. The result
// is checked and written.
//   BypassGraft [open|capped] [output.vtp]
#include <vtkInterventionArrays.h>
#include <vtkSurfaceIntegrity.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualBypassGraft.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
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
  phantom->SetModelToCoronaryStenosis();
  phantom->SetCapped(capped);

  vtkNew<vtkVirtualBypassGraft> graft;
  graft->SetInputConnection(phantom->GetOutputPort(0));

  vtkNew<vtkSurfaceIntegrity> integrity;
  integrity->SetInputConnection(graft->GetOutputPort());
  integrity->Update();
  vtkPolyData* result = integrity->GetOutput();
  const vtkIdType triangles = result->GetNumberOfCells();
  if (triangles == 0)
  {
    return EXIT_FAILURE; // the filter said why
  }
  vtkDataArray* regions = result->GetCellData()->GetArray(vtkInterventionArrays::InterventionRegionArrayName());
  vtkIdType graftTriangles = 0;
  for (vtkIdType i = 0; i < triangles; ++i)
  {
    graftTriangles += regions->GetTuple1(i) == vtkInterventionArrays::GRAFT ? 1 : 0;
  }
  std::cout << phantom->GetModelAsString() << (capped ? " (capped)" : "") << " with a bypass graft: "
            << phantom->GetOutput()->GetNumberOfCells() << " triangles before, " << triangles << " after ("
            << graftTriangles << " of the graft, " << graft->GetNumberOfJunctionTriangles()
            << " at the junctions), " << integrity->GetNumberOfBoundaryLoops() << " openings, "
            << integrity->GetNumberOfSelfIntersections() << " self-intersections, "
            << (integrity->IsClean() ? "clean" : "NOT clean") << "\n";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(integrity->GetOutputPort());
  writer->SetFileName(argc > 2 ? argv[2] : "bypass.vtp");
  writer->Write();
  return integrity->IsClean() ? EXIT_SUCCESS : EXIT_FAILURE;
}
