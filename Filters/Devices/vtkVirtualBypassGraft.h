/**
 * @class   vtkVirtualBypassGraft
 * @brief   a bypass graft around a stenosis, joined to the vessel at both ends
 *
 * vtkVirtualBypassGraft does case 4 of the paper (section 8): the vessel
 * keeps every triangle of the stenosis; a graft tube of GraftRadius runs
 * from ProximalPoint to DistalPoint along a path that leaves the wall at
 * AnastomosisAngle to the vessel's axis and bows Bow away from it, each of
 * its ends immersed ImmersionDepth into the vessel and closed there by a
 * planar disc, and vtkJoinBranch's local boolean unites it with the vessel
 * at both anastomoses. Only the triangles near the two anastomoses change.
 *
 * Port 1 takes the graft's path instead (a polyline from one anastomosis to
 * the other, on the wall at both ends); the points are then its ends. The
 * vessel's centerline is computed (vtkVesselCenterline's core) and kept
 * for the next update of the same input.
 *
 * Points left unset (equal, as by default) are the input's ProximalPoint
 * and DistalPoint landmarks, else a third and two thirds of the longest
 * branch-free stretch (as vtkVirtualStent); DefaultProximalPoint and
 * DefaultDistalPoint report them. A point on the axis leaves the side
 * open: the graft bows to the side both points lie on, or else to one
 * square to the vessel's axis.
 *
 * GraftRadius <= 0 takes the smaller of the vessel's radii at the two
 * anastomoses, or three quarters or half of it where no path bends gently
 * enough for a graft that wide (anastomoses close together on a wide
 * vessel); Bow <= 0 four graft radii, or the nearest height to it at
 * which the path bends gently enough for the graft between the two
 * anastomoses (higher on a long span, lower on a short one);
 * ImmersionDepth <= 0 the vessel's radius at each end. DefaultGraftRadius
 * and DefaultBow report what the last update used. The output carries the input's point and cell data,
 * vtkOriginalPointIds and vtkOriginalCellIds, and InterventionRegion: 0
 * untouched wall, 3 graft, 4 junction.
 *
 * Bad input gets one error and an empty output: a point off the vessel, a
 * path through the vessel or crossing itself, a graft too wide for the
 * vessel at an anastomosis, an angle outside 10-90 degrees.
 */
#ifndef vtkVirtualBypassGraft_h
#define vtkVirtualBypassGraft_h

#include "VirtualInterventionFiltersModule.h"

#include "vtkVesselEditAlgorithm.h"

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkVirtualBypassGraft : public vtkVesselEditAlgorithm
{
public:
  static vtkVirtualBypassGraft* New();
  vtkTypeMacro(vtkVirtualBypassGraft, vtkVesselEditAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The anastomoses, on the vessel's wall (default 0, 0, 0: unset while
   * they are equal, see above).
   */
  vtkSetVector3Macro(ProximalPoint, double);
  vtkGetVector3Macro(ProximalPoint, double);
  vtkSetVector3Macro(DistalPoint, double);
  vtkGetVector3Macro(DistalPoint, double);
  ///@}

  ///@{
  /**
   * Where unset points go on the current input (its landmarks, or the
   * centerline's third and two thirds, before an update; the points used
   * after it); 0, 0, 0 until they are known.
   */
  vtkGetVector3Macro(DefaultProximalPoint, double);
  vtkGetVector3Macro(DefaultDistalPoint, double);
  ///@}

  ///@{
  /**
   * The graft's radius, how far its path bows away from the vessel, how far
   * each end reaches into it (default 0 each: see above).
   */
  vtkSetMacro(GraftRadius, double);
  vtkGetMacro(GraftRadius, double);
  vtkSetMacro(Bow, double);
  vtkGetMacro(Bow, double);
  vtkSetMacro(ImmersionDepth, double);
  vtkGetMacro(ImmersionDepth, double);
  ///@}

  ///@{
  /**
   * After an update: the graft's radius and the bowed path's height used
   * (GraftRadius and Bow where set; Bow 0 for a connected path).
   */
  vtkGetMacro(DefaultGraftRadius, double);
  vtkGetMacro(DefaultBow, double);
  ///@}

  ///@{
  /**
   * Degrees between the graft and the vessel's axis at each end (default
   * 45, as surgeons sew them; 10 to 90).
   */
  vtkSetMacro(AnastomosisAngle, double);
  vtkGetMacro(AnastomosisAngle, double);
  ///@}

  enum BooleanMethods
  {
    NEF = 0,
    COREFINEMENT = 1
  };

  ///@{
  /**
   * The exact boolean at the anastomoses (default COREFINEMENT; see
   * vtkJoinBranch).
   */
  vtkSetClampMacro(BooleanMethod, int, NEF, COREFINEMENT);
  vtkGetMacro(BooleanMethod, int);
  ///@}

  ///@{
  /**
   * After an update: the triangles marked as junction.
   */
  vtkGetMacro(NumberOfJunctionTriangles, vtkIdType);
  ///@}

protected:
  vtkVirtualBypassGraft();
  ~vtkVirtualBypassGraft() override;

  void ClearResults() override;
  void EditSurface(vtkPolyData* triangles, vtkPolyData* path, vtkInformationVector* outputVector) override;
  bool UpdateDefaults(vtkPolyData* surface, vtkPolyData* path) override;
  bool PointsUnset() const;

  double ProximalPoint[3] = { 0.0, 0.0, 0.0 };
  double DistalPoint[3] = { 0.0, 0.0, 0.0 };
  double DefaultProximalPoint[3] = { 0.0, 0.0, 0.0 };
  double DefaultDistalPoint[3] = { 0.0, 0.0, 0.0 };
  double DefaultGraftRadius = 0.0;
  double DefaultBow = 0.0;
  double GraftRadius = 0.0;
  double Bow = 0.0;
  double ImmersionDepth = 0.0;
  double AnastomosisAngle = 45.0;
  int BooleanMethod = COREFINEMENT;
  vtkIdType NumberOfJunctionTriangles = 0;

private:
  vtkVirtualBypassGraft(const vtkVirtualBypassGraft&) = delete;
  void operator=(const vtkVirtualBypassGraft&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
