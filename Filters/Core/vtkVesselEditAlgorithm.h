/**
 * @class   vtkVesselEditAlgorithm
 * @brief   superclass of the filters that edit a vessel surface along a line
 *
 * The interventions take a vessel surface (triangles) on port 0 and, on
 * the optional port 1, a polyline that guides them: a centerline (VMTK's
 * arrays are read as they are) or a device axis. Without it each filter
 * does what its documentation says (most compute a centerline with the
 * core of vtkVesselCenterline). The ports are ports rather than a
 * SetCenterlines() member, so that ParaView and any pipeline can connect
 * them.
 *
 * RequestData is written once, here: it empties every output, checks the
 * surface (vtkErrorMacro and empty outputs on an empty input, one without
 * polygons, or non-finite points; other polygons are triangulated with a
 * warning) and hands the triangles to the subclass's EditSurface.
 */
#ifndef vtkVesselEditAlgorithm_h
#define vtkVesselEditAlgorithm_h

#include "VirtualInterventionFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkVesselEditAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkVesselEditAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The optional polyline on port 1 (a centerline, or an axis).
   */
  void SetCenterlineConnection(vtkAlgorithmOutput* output);
  void SetCenterlineData(vtkPolyData* centerline);
  ///@}

protected:
  explicit vtkVesselEditAlgorithm(int numberOfOutputPorts = 1);
  ~vtkVesselEditAlgorithm() override = default;

  // Port 0: a vtkPolyData surface; port 1: an optional vtkPolyData line.
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) final;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * Called by RequestInformation with the input surface (not empty, not yet
   * checked) and the polyline on port 1 or null, when either changed since
   * the last call that returned true. Return false when nothing was worked
   * out (for example because the parameters are set), to be called again
   * next time. Default: nothing.
   */
  virtual bool UpdateDefaults(vtkPolyData* /*surface*/, vtkPolyData* /*line*/) { return true; }

  /**
   * The subclass's work: `triangles` is the checked input (triangles only),
   * `line` the polyline on port 1 or null, and the outputs are empty. On
   * bad input report one vtkErrorMacro sentence and leave them empty.
   */
  virtual void EditSurface(vtkPolyData* triangles, vtkPolyData* line, vtkInformationVector* outputVector) = 0;

  /**
   * Resets what the getters report about the last update, before the
   * input is checked (default: nothing).
   */
  virtual void ClearResults() {}

private:
  vtkMTimeType DefaultsInputTime = 0;

  vtkVesselEditAlgorithm(const vtkVesselEditAlgorithm&) = delete;
  void operator=(const vtkVesselEditAlgorithm&) = delete;
};

#endif
