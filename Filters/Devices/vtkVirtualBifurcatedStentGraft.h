/**
 * @class   vtkVirtualBifurcatedStentGraft
 * @brief   a bifurcated stent graft with a small angle put into a vessel surface
 *
 * vtkVirtualBifurcatedStentGraft does case 2 of the paper (section 6.2) in
 * one filter, for an abdominal aortic aneurysm: it splits the vessel square
 * to the centerline at ProximalPoint (on the parent, above the
 * bifurcation) and at DistalPoint1 and DistalPoint2 (one on each child,
 * either child first), removes the diseased part between the three cuts
 * (the aneurysm sac and the bifurcation), makes the three cut contours
 * circular and blends them back into the vessel over TransitionLength
 * (vtkMorphTransition's core, as vtkVirtualStent does at its ends), and
 * closes the gap with the bisected device (vtkBisectBifurcation's core)
 * along the centerline between the cuts: from the parent's cut through the
 * bifurcation to each child's. Everything outside the three transitions
 * keeps its coordinates bit for bit.
 *
 * Port 1 takes a centerline (VMTK's or vtkVesselCenterline's); without
 * one, vtkVesselCenterline's core computes it (kept for the next update of
 * the same unmodified input).
 *
 * Points left unset (all three equal, as they are by default) are the
 * input's field-data landmarks ProximalPoint, DistalPoint1 and
 * DistalPoint2 (one-tuple, three-component arrays, as
 * vtkVesselPhantomSource writes them for its AbdominalAneurysm) of the
 * surface or else of the centerline; without all three, the centerline's
 * widest bifurcation places them: ProximalPoint six parent radii above
 * where the children's paths part, a distal point two radii into each
 * child. DefaultProximalPoint, DefaultDistalPoint1 and DefaultDistalPoint2
 * report them (the landmarks before an update, the points used after it).
 *
 * MainRadius, LimbRadius1 and LimbRadius2 <= 0 keep the cut contours'
 * radii. TransitionLength <= 0 takes one vessel diameter at each end, or,
 * where that does not fit before the next opening or branch, that room
 * less a vessel radius (as vtkVirtualStent). BisectionPosition places the
 * septum, a fraction of the way from the parent's cut to the children's:
 * the device centerline follows the computed one down the parent to
 * there, and from there runs straight to each child's cut (a device's
 * limbs part at its septum at a small angle, above the vessel's own
 * bifurcation).
 *
 * The output carries the input's point and cell data (interpolated on new
 * points), vtkOriginalPointIds and vtkOriginalCellIds (-1 on new ones), and
 * the cell array InterventionRegion: 0 untouched wall, 1 transition, 2
 * device.
 *
 * Bad input gets one error and an empty output, among others: both distal
 * points on the same child, a proximal point below the bifurcation, limb
 * radii that would make the limbs overlap, children at an angle too wide
 * for bisection (the side-branch case of section 7,
 * vtkVirtualSideBranchStent with vtkJoinBranch), another branch leaving
 * between the points.
 */
#ifndef vtkVirtualBifurcatedStentGraft_h
#define vtkVirtualBifurcatedStentGraft_h

#include "VirtualInterventionFiltersModule.h"

#include "vtkVesselEditAlgorithm.h"

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkVirtualBifurcatedStentGraft : public vtkVesselEditAlgorithm
{
public:
  static vtkVirtualBifurcatedStentGraft* New();
  vtkTypeMacro(vtkVirtualBifurcatedStentGraft, vtkVesselEditAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The cuts: on the parent above the bifurcation, and on each child
   * (default 0, 0, 0: unset while all three are equal, see above).
   */
  vtkSetVector3Macro(ProximalPoint, double);
  vtkGetVector3Macro(ProximalPoint, double);
  vtkSetVector3Macro(DistalPoint1, double);
  vtkGetVector3Macro(DistalPoint1, double);
  vtkSetVector3Macro(DistalPoint2, double);
  vtkGetVector3Macro(DistalPoint2, double);
  ///@}

  ///@{
  /**
   * Where unset points go on the current input (its landmarks); 0, 0, 0
   * until they have been found.
   */
  vtkGetVector3Macro(DefaultProximalPoint, double);
  vtkGetVector3Macro(DefaultDistalPoint1, double);
  vtkGetVector3Macro(DefaultDistalPoint2, double);
  ///@}

  ///@{
  /**
   * The device's radii: the main body's and each limb's (default 0: the
   * cut contours').
   */
  vtkSetMacro(MainRadius, double);
  vtkGetMacro(MainRadius, double);
  vtkSetMacro(LimbRadius1, double);
  vtkGetMacro(LimbRadius1, double);
  vtkSetMacro(LimbRadius2, double);
  vtkGetMacro(LimbRadius2, double);
  ///@}

  ///@{
  /**
   * Length of each transition along the centerline (default 0: one vessel
   * diameter, shortened where the next opening or branch leaves less room).
   */
  vtkSetMacro(TransitionLength, double);
  vtkGetMacro(TransitionLength, double);
  ///@}

  ///@{
  /**
   * Where the septum lies, as a fraction of the way from the parent's cut
   * to the children's (0, 1 exclusive; default 0.5).
   */
  vtkSetMacro(BisectionPosition, double);
  vtkGetMacro(BisectionPosition, double);
  ///@}

protected:
  vtkVirtualBifurcatedStentGraft();
  ~vtkVirtualBifurcatedStentGraft() override;

  void EditSurface(vtkPolyData* triangles, vtkPolyData* line, vtkInformationVector* outputVector) override;
  bool UpdateDefaults(vtkPolyData* surface, vtkPolyData* line) override;
  bool PointsUnset() const;

  double ProximalPoint[3] = { 0.0, 0.0, 0.0 };
  double DistalPoint1[3] = { 0.0, 0.0, 0.0 };
  double DistalPoint2[3] = { 0.0, 0.0, 0.0 };
  double DefaultProximalPoint[3] = { 0.0, 0.0, 0.0 };
  double DefaultDistalPoint1[3] = { 0.0, 0.0, 0.0 };
  double DefaultDistalPoint2[3] = { 0.0, 0.0, 0.0 };
  double MainRadius = 0.0;
  double LimbRadius1 = 0.0;
  double LimbRadius2 = 0.0;
  double TransitionLength = 0.0;
  double BisectionPosition = 0.5;

private:
  vtkVirtualBifurcatedStentGraft(const vtkVirtualBifurcatedStentGraft&) = delete;
  void operator=(const vtkVirtualBifurcatedStentGraft&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
