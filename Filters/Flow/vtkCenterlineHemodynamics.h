/**
 * @class   vtkCenterlineHemodynamics
 * @brief   pressure and FFR along a vessel's centerline by a 1D flow model
 *
 * The quick planning model: for a vessel surface (port 0, open or capped
 * with ModelFaceID labels) and its centerline (port 1, VMTK's or
 * vtkVesselCenterline's, one path from the inlet to each outlet; computed
 * by vtkVesselCenterline's core when nothing is connected),
 * vtkCenterlineHemodynamics measures the lumen area square to each path
 * and solves steady flow along it: Poiseuille's loss 8 mu Q dL / (pi r^4)
 * with r from the area, and at each narrowing the expansion loss of the
 * jet where it widens again, Kt rho / 2 (A0 / As - 1)^2 U0^2 in Young and
 * Tsai's (1973) form with Borda and Carnot's Kt = 1 (the viscous term of
 * theirs is Poiseuille's loss along the measured profile: with their
 * fitted coefficients the loss of a gradual lesion came out twice
 * simpleFoam's, with these within 10 %). InflowRate enters
 * at the inlet; it leaves through the outlets in the shares
 * OutletFlowFractions gives (one weight per path), or, without them, by
 * Murray's law (each outlet's share its radius cubed). A trunk carries
 * the flow of every path that runs through it.
 *
 * The output is the centerline, resampled at about the surface's edge
 * length, with point data Area (lumen area, in the surface's unit
 * squared), Flow (m^3/s), Pressure (Pa, AorticPressure at the inlet) and
 * FFR (Pressure over the inlet's), and field data with one tuple per
 * path: TotalPressureDrop (Pa, inlet to outlet), MinimumFFR and
 * OutletFlowRate (m^3/s).
 *
 * Parameters are SI; UnitScale says what the surface is in (the length of
 * one millimetre in its unit: 1 for mm, 0.001 for m), so that the same
 * vessel in mm and in m gives the same pressures.
 *
 * Bad input gets one error and an empty output: parameters not above 0,
 * a count of OutletFlowFractions other than the paths', a centerline that
 * crosses the lumen nowhere.
 */
#ifndef vtkCenterlineHemodynamics_h
#define vtkCenterlineHemodynamics_h

#include "VirtualInterventionFiltersModule.h"

#include "vtkVesselEditAlgorithm.h"

#include <vector>

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkCenterlineHemodynamics : public vtkVesselEditAlgorithm
{
public:
  static vtkCenterlineHemodynamics* New();
  vtkTypeMacro(vtkCenterlineHemodynamics, vtkVesselEditAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Flow into the inlet, m^3/s (default 1e-6, 1 ml/s).
   */
  vtkSetMacro(InflowRate, double);
  vtkGetMacro(InflowRate, double);
  ///@}

  ///@{
  /**
   * Pressure at the inlet, Pa (default 13332.24, 100 mmHg): the reference
   * of FFR.
   */
  vtkSetMacro(AorticPressure, double);
  vtkGetMacro(AorticPressure, double);
  ///@}

  ///@{
  /**
   * Dynamic viscosity, Pa s (default 0.0035), and density, kg/m^3
   * (default 1060): blood's.
   */
  vtkSetMacro(Viscosity, double);
  vtkGetMacro(Viscosity, double);
  vtkSetMacro(Density, double);
  vtkGetMacro(Density, double);
  ///@}

  ///@{
  /**
   * Length of one millimetre in the surface's unit (default 1: the surface
   * is in mm; 0.001: in m).
   */
  vtkSetMacro(UnitScale, double);
  vtkGetMacro(UnitScale, double);
  ///@}

  ///@{
  /**
   * Each outlet's share of the inflow, one weight per centerline path in
   * its order (normalized). None (default): Murray's law.
   */
  void AddOutletFlowFraction(double fraction);
  void RemoveAllOutletFlowFractions();
  int GetNumberOfOutletFlowFractions() const;
  double GetOutletFlowFraction(int path) const;
  ///@}

  ///@{
  /**
   * After an update: the largest pressure drop of any path (Pa) and the
   * smallest FFR anywhere; 0 and 1 before or after a failed one.
   */
  vtkGetMacro(MaximumPressureDrop, double);
  vtkGetMacro(MinimumFFR, double);
  ///@}

protected:
  vtkCenterlineHemodynamics();
  ~vtkCenterlineHemodynamics() override;

  void EditSurface(vtkPolyData* triangles, vtkPolyData* line, vtkInformationVector* outputVector) override;
  void ClearResults() override;

  double InflowRate = 1e-6;
  double AorticPressure = 13332.24;
  double Viscosity = 0.0035;
  double Density = 1060.0;
  double UnitScale = 1.0;
  std::vector<double> OutletFlowFractions;
  double MaximumPressureDrop = 0.0;
  double MinimumFFR = 1.0;

private:
  // The centerline computed for the input, when none is connected.
  class vtkInternals;
  vtkInternals* Internals;

  vtkCenterlineHemodynamics(const vtkCenterlineHemodynamics&) = delete;
  void operator=(const vtkCenterlineHemodynamics&) = delete;
};

#endif
