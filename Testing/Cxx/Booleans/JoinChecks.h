// The promises of vtkJoinBranch's union, checked on one result: shared by
// the core's tests and the filter's.
#ifndef JoinChecks_h
#define JoinChecks_h

#include "viJoinBranch.h"
#include "viTriangleSurface.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace jointest
{

struct JoinCase
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Main;
  vi::TriangleSurface Branch;
  double BranchRadius = 0.0;
};

// The CoronaryStenosis phantom with a branch tube (a third of the vessel's
// radius, three radii long) from its centerline past the distal landmark,
// `degrees` from the centerline, out of the bend's plane.
JoinCase PhantomCase(int triangulation, bool capped, double degrees);

vtkSmartPointer<vtkPolyData> BranchPolyData(const JoinCase& c);

struct Joined
{
  vi::JoinedSurface Surface;
  vtkSmartPointer<vtkPolyData> Stacked; // the two inputs in the join's index space
  vtkSmartPointer<vtkPolyData> Output;
};

// The core on the case.
Joined Join(const JoinCase& c, const vi::JoinParameters& parameters = {});

// Which of `points` lie inside the closed surface `closed`.
std::vector<char> Enclosed(vtkPolyData* closed, const std::vector<vi::Point3>& points);

// `surface`, its openings filled.
vtkSmartPointer<vtkPolyData> Closed(vtkPolyData* surface);

// Expects the promises of a union: one clean manifold; both inputs'
// openings bit for bit; every main vertex farther than two branch radii
// from the junction (the points the join inserted) there, bit for bit;
// no input vertex inside the other input kept; with `cleaned`, a minimum
// angle of 15 degrees on the junction's triangles. Returns that angle.
double ExpectValidUnion(const JoinCase& c, const Joined& joined, bool cleaned);

// TetGen meshes the (capped) result.
bool VolumeMeshes(const Joined& joined, const std::string& name);

} // namespace jointest

#endif
