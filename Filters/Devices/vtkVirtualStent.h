/**
 * @class   vtkVirtualStent
 * @brief   a tubular stent or stent graft put into a vessel surface
 *
 * vtkVirtualStent does case 1 of the paper (section 5.4) in one filter: it
 * splits the vessel at ProximalPoint and DistalPoint (vtkSplitByPlane's
 * core, planes of least section area), removes the diseased segment between
 * them, makes both cut contours circular and blends them back into the
 * vessel over TransitionLength (vtkMorphTransition's core), and bridges the
 * gap with the device tube along the centerline of the removed segment
 * (vtkBridgeTube's core). Everything outside the two transitions keeps its
 * coordinates bit for bit.
 *
 * Port 1 takes a centerline (VMTK's or vtkVesselCenterline's); without one,
 * vtkVesselCenterline computes it. The two points are projected onto one
 * centerline path, and the path's direction decides which is upstream, so
 * they can be given in either order.
 *
 * Points left unset (ProximalPoint == DistalPoint, as both are by
 * default) are taken from the input: the field-data landmarks
 * ProximalPoint and DistalPoint (one-tuple, three-component arrays, as
 * vtkVesselPhantomSource writes them on both its outputs) of the surface or
 * else of the centerline, when the input has both and no branch leaves
 * between them; otherwise the points at a third and two thirds of the
 * longest stretch of the longest centerline path where no other path
 * branches off. DefaultProximalPoint and DefaultDistalPoint report them:
 * after an update that used them, and already after UpdateInformation()
 * on an input that has its data (ParaView reads them when the filter is
 * created, to start its point handles there).
 *
 * StentRadius <= 0 keeps each contour's radius, varying linearly along the
 * device; > 0 is the device radius (for example to open a coarctation).
 * TransitionLength <= 0 takes one vessel diameter at each end (twice the
 * cut contour's mean radius), or, where that does not fit along the
 * centerline between the cut and the next opening or branch beyond it,
 * that room less a vessel radius and at least half of it: the plane where
 * a transition ends must still cross the vessel as one loop. So the
 * transitions from the default points (a third and two thirds of a stretch
 * between branches) stop short of the stretch's ends.
 *
 * The output carries the input's point and cell data (interpolated on new
 * points), vtkOriginalPointIds and vtkOriginalCellIds (-1 on new ones), and
 * the cell array InterventionRegion: 0 untouched wall, 1 transition, 2
 * device.
 *
 * Bad input gets one error and an empty output: points on different vessel
 * paths or far from every vessel, points so close that the cuts overlap, a
 * transition that reaches an opening, a segment with a side branch (open,
 * or capped: a centerline path parting between the points), a
 * device radius far from the vessel's, a radius that makes the tube cut
 * into itself.
 */
#ifndef vtkVirtualStent_h
#define vtkVirtualStent_h

#include "VirtualInterventionFiltersModule.h"

#include "vtkVesselEditAlgorithm.h"

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkVirtualStent : public vtkVesselEditAlgorithm
{
public:
  static vtkVirtualStent* New();
  vtkTypeMacro(vtkVirtualStent, vtkVesselEditAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The ends of the diseased segment, on or in the vessel (default 0, 0, 0:
   * unset while they are equal, see above).
   */
  vtkSetVector3Macro(ProximalPoint, double);
  vtkGetVector3Macro(ProximalPoint, double);
  vtkSetVector3Macro(DistalPoint, double);
  vtkGetVector3Macro(DistalPoint, double);
  ///@}

  ///@{
  /**
   * Where unset points go on the current input (landmarks, or a third and
   * two thirds of the centerline; see above); 0, 0, 0 until they have been
   * worked out.
   */
  vtkGetVector3Macro(DefaultProximalPoint, double);
  vtkGetVector3Macro(DefaultDistalPoint, double);
  ///@}

  ///@{
  /**
   * Device radius (default 0: each end keeps its contour's radius).
   */
  vtkSetMacro(StentRadius, double);
  vtkGetMacro(StentRadius, double);
  ///@}

  ///@{
  /**
   * Length of each transition along the centerline (default 0: one vessel
   * diameter, shortened where the next opening or branch leaves less room;
   * see above).
   */
  vtkSetMacro(TransitionLength, double);
  vtkGetMacro(TransitionLength, double);
  ///@}


protected:
  vtkVirtualStent();
  ~vtkVirtualStent() override;

  void EditSurface(vtkPolyData* triangles, vtkPolyData* line, vtkInformationVector* outputVector) override;
  bool UpdateDefaults(vtkPolyData* surface, vtkPolyData* line) override;
  bool PointsUnset() const;

  double ProximalPoint[3] = { 0.0, 0.0, 0.0 };
  double DistalPoint[3] = { 0.0, 0.0, 0.0 };
  double DefaultProximalPoint[3] = { 0.0, 0.0, 0.0 };
  double DefaultDistalPoint[3] = { 0.0, 0.0, 0.0 };
  double StentRadius = 0.0;
  double TransitionLength = 0.0;

private:
  // The centerline computed for the input, when none is connected, kept
  // for the next update of the same input.
  class vtkInternals;
  vtkInternals* Internals;

  vtkVirtualStent(const vtkVirtualStent&) = delete;
  void operator=(const vtkVirtualStent&) = delete;
};

#endif
