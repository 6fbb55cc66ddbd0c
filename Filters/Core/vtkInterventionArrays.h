/**
 * @class   vtkInterventionArrays
 * @brief   the names and values of the arrays the intervention filters share
 *
 * The filters of VirtualIntervention pass information to each other, and to
 * the user, in named arrays: vtkSplitByPlane marks its cut with the point
 * array CutContour, which vtkMorphTransition and vtkBridgeTube read; every
 * output surface labels its triangles with the cell array
 * InterventionRegion (UNTOUCHED 0, TRANSITION 1, DEVICE 2, GRAFT 3,
 * JUNCTION 4); centerlines carry VMTK's arrays. This class only publishes
 * those names, so that a pipeline, a script or a ParaView threshold reads
 * them from one place instead of spelling strings:
 *
 * @code{.py}
 * import virtualintervention as vi
 * region = surface.GetCellData().GetArray(vi.vtkInterventionArrays.InterventionRegionArrayName())
 * device = vi.vtkInterventionArrays.DEVICE
 * @endcode
 */
#ifndef vtkInterventionArrays_h
#define vtkInterventionArrays_h

#include "VirtualInterventionFiltersModule.h"

#include <vtkObject.h>

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkInterventionArrays : public vtkObject
{
public:
  static vtkInterventionArrays* New();
  vtkTypeMacro(vtkInterventionArrays, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Values of the cell array InterventionRegionArrayName().
   */
  enum RegionValues
  {
    UNTOUCHED = 0,
    TRANSITION = 1,
    DEVICE = 2,
    GRAFT = 3,
    JUNCTION = 4
  };

  /**
   * Point array (unsigned char, 1 on the cut) of vtkSplitByPlane's parts.
   */
  static const char* CutContourArrayName();
  /**
   * Cell array (unsigned char, RegionValues) of every output surface.
   */
  static const char* InterventionRegionArrayName();
  ///@{
  /**
   * Where each output point and cell came from (-1: made by the filter).
   */
  static const char* OriginalPointIdsArrayName();
  static const char* OriginalCellIdsArrayName();
  ///@}
  ///@{
  /**
   * VMTK's centerline arrays: point data radius and arc length, cell data
   * path id.
   */
  static const char* MaximumInscribedSphereRadiusArrayName();
  static const char* AbscissaArrayName();
  static const char* CenterlineIdsArrayName();
  ///@}
  /**
   * SimVascular's face label of capped models (cell data).
   */
  static const char* ModelFaceIDArrayName();
  /**
   * The name of a RegionValues value ("Untouched", "Transition", ...), or
   * null for another value.
   */
  static const char* GetRegionName(int value);

protected:
  vtkInterventionArrays() = default;
  ~vtkInterventionArrays() override = default;

private:
  vtkInterventionArrays(const vtkInterventionArrays&) = delete;
  void operator=(const vtkInterventionArrays&) = delete;
};

#endif
