/**
 * @class   vtkSplitByPlane
 * @brief   cut a vessel surface in two along one plane section
 *
 * vtkSplitByPlane cuts the vessel that passes through `Origin` along the
 * plane section there, as in section 5.1 of the paper, and only there: other
 * places where the plane meets the surface (another branch, the far side of
 * an arch) are left whole. The plane passes through p_Pi, the surface vertex
 * nearest to Origin's closest surface point (a vertex is inserted there when
 * none is near). From p_Pi the section is walked around the vessel with
 * CGAL's exact side-of-plane predicates, and at every cut edge the nearer
 * vertex is moved onto the plane, so the cut adds no vertices. Where a move
 * would fold a triangle over (slivers of real segmentations), that edge is
 * split at the plane instead; the flat triangles of the paper's Fig. 3(b)
 * and 3(c) are repaired by edge flips. The surface is then cut along the
 * contour, whose vertices appear in both parts.
 *
 * With OptimizeNormal on (the default) the normal is first tilted to the
 * plane of least section area through p_Pi, by the Hager-Zhang conjugate
 * gradient method, starting from `Normal` or, when a centerline is connected
 * to port 1, from its tangent at the point nearest to Origin (in the
 * centerline's direction, so that "behind" is upstream).
 *
 * Outputs: 0 the part behind the plane (the side the normal points away
 * from), 1 the part in front, 2 the contour as one closed polyline in
 * traversal order. Both parts keep the input's point and cell data and carry
 * `vtkOriginalPointIds` (-1 on inserted points), `vtkOriginalCellIds` and the
 * point array `CutContour` (1 on contour vertices). Points are double
 * precision; every vertex off the contour keeps its coordinates exactly.
 *
 * Bad input gets one error and empty outputs: a plane that misses the
 * surface, an Origin far from it, a zero normal, a section that runs into an
 * opening or around a handle (the contour would not separate the surface).
 */
#ifndef vtkSplitByPlane_h
#define vtkSplitByPlane_h

#include "VirtualInterventionFiltersModule.h"

#include "vtkVesselEditAlgorithm.h"

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkSplitByPlane : public vtkVesselEditAlgorithm
{
public:
  static vtkSplitByPlane* New();
  vtkTypeMacro(vtkSplitByPlane, vtkVesselEditAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * A point on or inside the vessel where the cut goes (default 0, 0, 0).
   */
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /**
   * The plane's normal, or the start of the search for the one of least
   * section area (default 0, 0, 1). Unused as a start when a centerline is
   * connected.
   */
  vtkSetVector3Macro(Normal, double);
  vtkGetVector3Macro(Normal, double);
  ///@}

  ///@{
  /**
   * A place to cut on the current input, for user interfaces that need a
   * starting plane (ParaView starts its plane widget there): the field-data
   * landmark LesionPoint (as vtkVesselPhantomSource writes it) of the
   * surface or of the centerline on port 1, else the middle of the longest
   * stretch of the longest centerline path where no other path branches
   * off (the centerline on port 1, or one computed); DefaultNormal is the
   * centerline's tangent there (0, 0, 1 without a centerline). Worked out by
   * UpdateInformation() on an input that has its data, while Origin is
   * still 0, 0, 0; 0, 0, 0 until then. The filter itself cuts at Origin.
   */
  vtkGetVector3Macro(DefaultOrigin, double);
  vtkGetVector3Macro(DefaultNormal, double);
  ///@}

  ///@{
  /**
   * Tilt the normal to minimize the section's area (default on).
   */
  vtkSetMacro(OptimizeNormal, bool);
  vtkGetMacro(OptimizeNormal, bool);
  vtkBooleanMacro(OptimizeNormal, bool);
  ///@}


  ///@{
  /**
   * After an update: the unit normal and point p_Pi of the plane used, the
   * section's area with it and with the starting normal, and how the cut
   * was made: vertices moved onto the plane; edges split instead, in all
   * and where a move would have folded or flattened a triangle (the others
   * are edges whose both ends the contour already passed); edges flipped.
   */
  vtkGetVector3Macro(NormalUsed, double);
  vtkGetVector3Macro(PlanePoint, double);
  vtkGetMacro(CrossSectionArea, double);
  vtkGetMacro(InitialCrossSectionArea, double);
  vtkGetMacro(NumberOfMovedVertices, vtkIdType);
  vtkGetMacro(NumberOfSplitEdges, vtkIdType);
  vtkGetMacro(NumberOfSplitEdgesForFolds, vtkIdType);
  vtkGetMacro(NumberOfFlippedEdges, vtkIdType);
  ///@}

protected:
  vtkSplitByPlane();
  ~vtkSplitByPlane() override = default;

  void ClearResults() override;
  void EditSurface(vtkPolyData* triangles, vtkPolyData* line, vtkInformationVector* outputVector) override;
  bool UpdateDefaults(vtkPolyData* surface, vtkPolyData* line) override;

  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Normal[3] = { 0.0, 0.0, 1.0 };
  bool OptimizeNormal = true;
  double DefaultOrigin[3] = { 0.0, 0.0, 0.0 };
  double DefaultNormal[3] = { 0.0, 0.0, 1.0 };

  double NormalUsed[3] = { 0.0, 0.0, 0.0 };
  double PlanePoint[3] = { 0.0, 0.0, 0.0 };
  double CrossSectionArea = 0.0;
  double InitialCrossSectionArea = 0.0;
  vtkIdType NumberOfMovedVertices = 0;
  vtkIdType NumberOfSplitEdges = 0;
  vtkIdType NumberOfSplitEdgesForFolds = 0;
  vtkIdType NumberOfFlippedEdges = 0;

private:
  vtkSplitByPlane(const vtkSplitByPlane&) = delete;
  void operator=(const vtkSplitByPlane&) = delete;
};

#endif
