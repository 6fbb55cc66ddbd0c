/**
 * @class   vtkVirtualSideBranchStent
 * @brief   a stent in the main vessel and a second one into a side branch at any angle
 *
 * vtkVirtualSideBranchStent does case 3 of the paper (section 7.2) in one
 * filter, as in a coronary bifurcation lesion: it splits the vessel square
 * to the centerline at ProximalPoint and DistalPoint on the main vessel
 * and at SideBranchPoint on a side branch that leaves it between them,
 * removes the diseased part between the three cuts (the side branch's
 * ostium included), makes the three cut contours circular and blends them
 * back into the vessel over TransitionLength (as vtkVirtualStent does at
 * its ends), bridges the main vessel's gap with the main stent along the
 * centerline, and carries the side branch's circle back along the side
 * branch's centerline into the main stent, where a planar disc closes it
 * (Π4), before uniting the two stents with vtkJoinBranch's local boolean.
 * Everything outside the three transitions and the junction keeps its
 * coordinates bit for bit.
 *
 * Port 1 takes a centerline (VMTK's or vtkVesselCenterline's); without
 * one, vtkVesselCenterline's core computes it (kept for the next update of
 * the same unmodified input).
 *
 * Points left unset (all three equal, as they are by default) are the
 * input's field-data landmarks ProximalPoint, DistalPoint and
 * SideBranchPoint (as vtkVesselPhantomSource writes them for its
 * CoronaryStenosis) when the side branch leaves between the first two;
 * else the centerline's widest side branch with room around it places
 * them: the main points three main radii up and down the main vessel from
 * the side branch's ostium, SideBranchPoint where the side branch's axis
 * lies three of its radii outside the main vessel's wall.
 * DefaultProximalPoint, DefaultDistalPoint and DefaultSideBranchPoint
 * report them.
 *
 * StentRadius <= 0 keeps each main cut contour's radius (linear in
 * between), SideBranchRadius <= 0 the side branch's. TransitionLength <= 0
 * takes one vessel diameter at each end, shortened where the next opening
 * or branch leaves less room (as vtkVirtualStent). BooleanMethod chooses
 * the union (vtkJoinBranch's: corefinement by default, or Nef).
 *
 * The output carries the input's point and cell data (interpolated on new
 * points), vtkOriginalPointIds and vtkOriginalCellIds (-1 on new ones), and
 * the cell array InterventionRegion: 0 untouched wall, 1 transition, 2
 * device (either stent), 4 junction.
 *
 * Bad input gets one error and an empty output, among others: points off
 * the vessel, a SideBranchPoint on the main vessel or on a branch that
 * does not leave between the main points, another branch between them, a
 * side branch as wide as the main stent, a SideBranchPoint so near the
 * main vessel that the cut touches its wall.
 */
#ifndef vtkVirtualSideBranchStent_h
#define vtkVirtualSideBranchStent_h

#include "VirtualInterventionFiltersModule.h"

#include "vtkVesselEditAlgorithm.h"

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkVirtualSideBranchStent : public vtkVesselEditAlgorithm
{
public:
  static vtkVirtualSideBranchStent* New();
  vtkTypeMacro(vtkVirtualSideBranchStent, vtkVesselEditAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The cuts: the ends of the main stent, either order, and one on the
   * side branch (default 0, 0, 0: unset while all three are equal, see
   * above).
   */
  vtkSetVector3Macro(ProximalPoint, double);
  vtkGetVector3Macro(ProximalPoint, double);
  vtkSetVector3Macro(DistalPoint, double);
  vtkGetVector3Macro(DistalPoint, double);
  vtkSetVector3Macro(SideBranchPoint, double);
  vtkGetVector3Macro(SideBranchPoint, double);
  ///@}

  ///@{
  /**
   * Where unset points go on the current input (its landmarks before an
   * update, the points used after it); 0, 0, 0 until they are known.
   */
  vtkGetVector3Macro(DefaultProximalPoint, double);
  vtkGetVector3Macro(DefaultDistalPoint, double);
  vtkGetVector3Macro(DefaultSideBranchPoint, double);
  ///@}

  ///@{
  /**
   * The stents' radii (default 0: the cut contours').
   */
  vtkSetMacro(StentRadius, double);
  vtkGetMacro(StentRadius, double);
  vtkSetMacro(SideBranchRadius, double);
  vtkGetMacro(SideBranchRadius, double);
  ///@}

  ///@{
  /**
   * Length of each transition along the centerline (default 0: one vessel
   * diameter, shortened where the next opening or branch leaves less room).
   */
  vtkSetMacro(TransitionLength, double);
  vtkGetMacro(TransitionLength, double);
  ///@}

  enum BooleanMethods
  {
    NEF = 0,
    COREFINEMENT = 1
  };

  ///@{
  /**
   * The exact boolean that unites the two stents (default COREFINEMENT;
   * see vtkJoinBranch).
   */
  vtkSetClampMacro(BooleanMethod, int, NEF, COREFINEMENT);
  vtkGetMacro(BooleanMethod, int);
  void SetBooleanMethodToNef() { this->SetBooleanMethod(NEF); }
  void SetBooleanMethodToCorefinement() { this->SetBooleanMethod(COREFINEMENT); }
  const char* GetBooleanMethodAsString();
  ///@}

  ///@{
  /**
   * Angle- and area-based smoothing of the junction after its cleanup
   * (default off, as vtkJoinBranch).
   */
  vtkSetMacro(JunctionSmoothing, bool);
  vtkGetMacro(JunctionSmoothing, bool);
  vtkBooleanMacro(JunctionSmoothing, bool);
  ///@}

  ///@{
  /**
   * After an update: the triangles marked as junction.
   */
  vtkGetMacro(NumberOfJunctionTriangles, vtkIdType);
  ///@}

protected:
  vtkVirtualSideBranchStent();
  ~vtkVirtualSideBranchStent() override;

  void ClearResults() override;
  void EditSurface(vtkPolyData* triangles, vtkPolyData* line, vtkInformationVector* outputVector) override;
  bool UpdateDefaults(vtkPolyData* surface, vtkPolyData* line) override;
  bool PointsUnset() const;

  double ProximalPoint[3] = { 0.0, 0.0, 0.0 };
  double DistalPoint[3] = { 0.0, 0.0, 0.0 };
  double SideBranchPoint[3] = { 0.0, 0.0, 0.0 };
  double DefaultProximalPoint[3] = { 0.0, 0.0, 0.0 };
  double DefaultDistalPoint[3] = { 0.0, 0.0, 0.0 };
  double DefaultSideBranchPoint[3] = { 0.0, 0.0, 0.0 };
  double StentRadius = 0.0;
  double SideBranchRadius = 0.0;
  double TransitionLength = 0.0;
  int BooleanMethod = COREFINEMENT;
  bool JunctionSmoothing = false;
  vtkIdType NumberOfJunctionTriangles = 0;

private:
  vtkVirtualSideBranchStent(const vtkVirtualSideBranchStent&) = delete;
  void operator=(const vtkVirtualSideBranchStent&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
