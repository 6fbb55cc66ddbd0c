/**
 * @class   vtkFlowDomain
 * @brief   a vessel surface closed and labelled for a flow solver, and its volume mesh
 *
 * vtkFlowDomain closes every opening of a vessel surface with a flat cap
 * (a fan around the rim's centroid; caps the input has, recognized by
 * their ModelFaceID labels or as flat creased ends, are kept) and labels
 * the faces as solvers read them: cell data ModelFaceID (SimVascular's:
 * the wall 1, the caps from 2) and CellEntityIds (VMTK's, the same
 * numbers), the inlet first (the largest opening, or the one nearest
 * InletPoint when UseInletPoint is on), then the outlets largest first.
 *
 * FlowExtensionLength > 0 lengthens each opening by a straight tube along
 * its outward normal, that many of the opening's radii long, whose
 * section goes smoothly from the rim's shape to a circle, so that the flow
 * develops before it reaches the vessel; the cap moves to its far end
 * (flat and round). With N caps, the extension at cap c has ModelFaceID
 * c + N, and CellEntityIds 1 (wall).
 *
 * Field data, one tuple per cap in label order: CapModelFaceID,
 * CapCenter, CapNormal (unit, outward), CapArea and CapEquivalentRadius
 * (sqrt(area / pi)).
 *
 * Output 1, with GenerateVolumeMesh on, is a tetrahedral mesh of the
 * domain by the mesher VolumeMesher names, run as a separate program and
 * never linked (TetGen is AGPL, Gmsh GPL): TetGen (the default;
 * TetGenExecutable, -pq<RadiusEdgeRatio>[a<MaximumTetrahedronVolume>]) or
 * Gmsh (GmshExecutable, -3 on the surface's triangles as they are, its
 * largest size the edge of the regular tetrahedron of
 * MaximumTetrahedronVolume). With Gmsh, WallRefinement > 1 makes the
 * tetrahedra's edges that many times shorter at the wall, growing back to
 * the core's size over WallRefinementThickness inlet radii. Either way the
 * mesh is laid out as VMTK writes meshes: the tetrahedra (CellEntityIds
 * 0, positive volume), then the boundary triangles facing outward with
 * the label of the face they lie on, in CellEntityIds and ModelFaceID,
 * and the caps' field data.
 *
 * The output keeps the input's point and cell data (interpolated on new
 * points), with vtkOriginalPointIds and vtkOriginalCellIds (-1 on new
 * elements). Bad input gets one error and empty outputs: fewer than two
 * openings, a negative FlowExtensionLength, an unknown VolumeMesher, a
 * WallRefinement between 0 and 1, the mesher missing or failing.
 */
#ifndef vtkFlowDomain_h
#define vtkFlowDomain_h

#include "VirtualInterventionFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <string>

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkFlowDomain : public vtkPolyDataAlgorithm
{
public:
  static vtkFlowDomain* New();
  vtkTypeMacro(vtkFlowDomain, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * With UseInletPoint on (default off), the inlet is the opening nearest
   * InletPoint; otherwise the largest.
   */
  vtkSetVector3Macro(InletPoint, double);
  vtkGetVector3Macro(InletPoint, double);
  vtkSetMacro(UseInletPoint, bool);
  vtkGetMacro(UseInletPoint, bool);
  vtkBooleanMacro(UseInletPoint, bool);
  ///@}

  ///@{
  /**
   * Length of the flow extensions in radii of each opening (default 0:
   * none).
   */
  vtkSetMacro(FlowExtensionLength, double);
  vtkGetMacro(FlowExtensionLength, double);
  ///@}

  ///@{
  /**
   * Whether output 1 gets a volume mesh (default off).
   */
  vtkSetMacro(GenerateVolumeMesh, bool);
  vtkGetMacro(GenerateVolumeMesh, bool);
  vtkBooleanMacro(GenerateVolumeMesh, bool);
  ///@}

  ///@{
  /**
   * The TetGen program (default "tetgen", found on PATH), the bound on the
   * tetrahedra's radius-edge ratio (default 1.414), the largest volume of
   * a tetrahedron in the surface's unit cubed (default 0: no bound) and
   * the seconds TetGen may run (default 300).
   */
  vtkSetStdStringFromCharMacro(TetGenExecutable);
  vtkGetCharFromStdStringMacro(TetGenExecutable);
  vtkSetMacro(RadiusEdgeRatio, double);
  vtkGetMacro(RadiusEdgeRatio, double);
  vtkSetMacro(MaximumTetrahedronVolume, double);
  vtkGetMacro(MaximumTetrahedronVolume, double);
  vtkSetMacro(TetGenTimeLimit, int);
  vtkGetMacro(TetGenTimeLimit, int);
  ///@}

  enum VolumeMesherType
  {
    TETGEN = 0,
    GMSH = 1
  };

  ///@{
  /**
   * The program that makes the volume mesh: TETGEN (default) or GMSH.
   */
  vtkSetMacro(VolumeMesher, int);
  vtkGetMacro(VolumeMesher, int);
  void SetVolumeMesherToTetGen() { this->SetVolumeMesher(TETGEN); }
  void SetVolumeMesherToGmsh() { this->SetVolumeMesher(GMSH); }
  ///@}

  ///@{
  /**
   * The Gmsh program (default "gmsh", found on PATH) and the seconds it
   * may run (default 300).
   */
  vtkSetStdStringFromCharMacro(GmshExecutable);
  vtkGetCharFromStdStringMacro(GmshExecutable);
  vtkSetMacro(GmshTimeLimit, int);
  vtkGetMacro(GmshTimeLimit, int);
  ///@}

  ///@{
  /**
   * Gmsh only: how many times shorter the tetrahedra's edges are at the
   * wall than in the core (default 0: no refinement; else at least 1),
   * and the distance from the wall, in the inlet's equivalent radii, over
   * which they grow back to the core's size (default 0.3). The core's size
   * is the edge of the regular tetrahedron of MaximumTetrahedronVolume, or
   * without that bound the wall triangles' mean edge.
   */
  vtkSetMacro(WallRefinement, double);
  vtkGetMacro(WallRefinement, double);
  vtkSetMacro(WallRefinementThickness, double);
  vtkGetMacro(WallRefinementThickness, double);
  ///@}

  /**
   * The volume mesh (output 1).
   */
  vtkDataObject* GetVolumeMesh();

protected:
  vtkFlowDomain();
  ~vtkFlowDomain() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double InletPoint[3] = { 0.0, 0.0, 0.0 };
  bool UseInletPoint = false;
  double FlowExtensionLength = 0.0;
  bool GenerateVolumeMesh = false;
  std::string TetGenExecutable = "tetgen";
  double RadiusEdgeRatio = 1.414;
  double MaximumTetrahedronVolume = 0.0;
  int TetGenTimeLimit = 300;
  int VolumeMesher = TETGEN;
  std::string GmshExecutable = "gmsh";
  int GmshTimeLimit = 300;
  double WallRefinement = 0.0;
  double WallRefinementThickness = 0.3;

private:
  vtkFlowDomain(const vtkFlowDomain&) = delete;
  void operator=(const vtkFlowDomain&) = delete;
};

#endif
