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

private:
  vtkVesselEditAlgorithm(const vtkVesselEditAlgorithm&) = delete;
  void operator=(const vtkVesselEditAlgorithm&) = delete;
};

#endif
