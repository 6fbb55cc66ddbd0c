// The promises of a tubular stent (viTubularStent), checked on one result:
// shared by the stent's own tests and the placement search.
#ifndef StentChecks_h
#define StentChecks_h

#include "viTestUtilities.h"
#include "viTubularStent.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace stenttest
{

struct StentCase
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPolyData> Centerlines;
  vi::Point3 Proximal = vi::Point3::Zero(), Distal = vi::Point3::Zero();
  double StentRadius = 0.0;
  double TransitionLength = 0.0;
};

// The core on the case's input.
vi::TubularStentResult PlaceStent(const StentCase& c);

// vtkVirtualStent on the case's input: the error sentences it reported
// and its output.
struct FilterRun
{
  std::vector<std::string> Errors;
  vtkSmartPointer<vtkPolyData> Output;
};
FilterRun RunFilter(const StentCase& c);

// What the checks measured on the device's triangles, for the log.
struct DeviceQuality
{
  double WorstAngle = 180.0;            // degrees
  double ShortestEdge = 0.0; // in the finer cut contour's mean edge
  double LongestEdge = 0.0;  // in the larger of the wall's mean edge next to the device and the coarser contour's
  double WorstRoundness = 0.0;          // largest |distance from the axis - radius| / radius
};

// Expects a successful result to keep every promise: one connected, clean,
// consistently oriented 2-manifold without self-intersections; the input's
// openings bit for bit; every vertex outside the transitions bit for bit
// and none at or beyond a plane 2 moved; circles on the cut planes centred
// on the device's axis; a round device at its radius (StentRadius when
// given) of well-shaped triangles sized like the wall next to them; and,
// with `volumeMesh`, a TetGen volume mesh of the closed surface.
DeviceQuality ExpectEveryPromiseKept(
  const StentCase& c, const vi::TubularStentResult& stent, vtkPolyData* output, bool volumeMesh);

struct Checked
{
  vi::TubularStentResult Stent;
  vtkSmartPointer<vtkPolyData> Output;
};

// PlaceStent, expecting success and every promise kept (volume mesh
// included); prints the device's quality.
Checked RunAndCheck(const StentCase& c);

} // namespace stenttest

#endif
