// A reduced-order (steady, one-dimensional) flow model along the
// centerline, for planning: the lumen area from plane sections square to
// the centerline, Poiseuille's loss along every path and the Young-Tsai
// loss at each narrowing, the inflow shared between the outlets by
// Murray's law unless the caller gives the shares. Pressures and flows are
// SI; lengths and areas are in the surface's unit, which `UnitScale` names.
#ifndef viCenterlineHemodynamics_h
#define viCenterlineHemodynamics_h

#include "VirtualInterventionFiltersModule.h"

#include "viCenterlineGeometry.h"
#include "viTriangleSurface.h"
#include "viTypes.h"

#include <string>
#include <vector>

namespace vi
{

struct HemodynamicsParameters
{
  double InflowRate = 1e-6;          // m^3/s through the inlet
  double AorticPressure = 13332.24;  // Pa at the inlet (100 mmHg)
  double Viscosity = 0.0035;         // Pa s (blood)
  double Density = 1060.0;           // kg/m^3 (blood)
  double UnitScale = 1.0;            // length of one millimetre in surface units (0.001: metres)
  // One share of the inflow per path (its outlet), in the paths' order;
  // weights, normalized here. Empty: Murray's law, each outlet's share
  // its radius cubed.
  std::vector<double> OutletFlowFractions;
};

// A narrowing the expansion loss was applied at, by abscissa along its
// path (surface units); its viscous loss is the Poiseuille loss over the
// lesion.
struct Narrowing
{
  double Start = 0.0, Throat = 0.0, End = 0.0; // the lesion, shoulder to shoulder
  double ThroatArea = 0.0, ReferenceArea = 0.0; // surface units squared
  double ViscousLoss = 0.0, ExpansionLoss = 0.0; // Pa
};

struct PathHemodynamics
{
  CenterlinePath Path; // the input path resampled (radii interpolated)
  std::vector<double> Abscissa;
  std::vector<double> Area;     // lumen area square to the path, surface units squared
  std::vector<double> Flow;     // m^3/s
  std::vector<double> Pressure; // Pa
  std::vector<double> FFR;      // Pressure over the inlet pressure
  std::vector<Narrowing> Narrowings;
  double OutletFlowRate = 0.0; // m^3/s leaving at this path's outlet
  double PressureDrop = 0.0;   // Pa, from the inlet to this path's outlet
  double MinimumFFR = 1.0;
};

struct HemodynamicsResult
{
  std::vector<PathHemodynamics> Paths;
  std::string Error; // one sentence naming what to change
};

// The area of the lumen square to the path at each point: the plane section
// through the wall vertex nearest that point's plane (no more than half an
// edge from it), the loop around the point; +infinity where no closed loop
// around it was found (at an opening, in the crotch of a bifurcation).
// `wall`: the wall alone, caps taken off.
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<double> LumenAreas(
  const TriangleSurface& wall, const std::vector<Point3>& path);

// The model on `surface` (open or capped; `modelFaceIds` its ModelFaceID
// labels, or null) along `paths`, each running from the inlet to one
// outlet, as VMTK's and vtkVesselCenterline's do.
VIRTUALINTERVENTIONFILTERS_EXPORT HemodynamicsResult ComputeCenterlineHemodynamics(const TriangleSurface& surface,
  const std::vector<int>* modelFaceIds, const std::vector<CenterlinePath>& paths,
  const HemodynamicsParameters& parameters, const ProgressCallback& progress = {});

} // namespace vi

#endif
