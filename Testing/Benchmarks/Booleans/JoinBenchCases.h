// The inputs of the join's benchmark, built once per size and shared by
// its translation units (the whole-mesh CGAL peers are compiled apart).
#ifndef JoinBenchCases_h
#define JoinBenchCases_h

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace joinbench
{

struct JoinCase
{
  vtkSmartPointer<vtkPolyData> Main;         // the capped CoronaryStenosis phantom
  vtkSmartPointer<vtkPolyData> Branch;       // a tube at 60 degrees, closed inside the vessel, open outside
  vtkSmartPointer<vtkPolyData> ClosedBranch; // the same, its open end closed by a fan (for the peers)
};

// 0: about 60k triangles, 1: about 200k.
const JoinCase& GetJoinCase(int size);

// One connected 2-manifold without self-intersections or degenerate
// triangles, with `openings` boundary loops.
bool IsValidUnion(vtkPolyData* surface, int openings);

} // namespace joinbench

#endif
