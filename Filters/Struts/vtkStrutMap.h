/**
 * @class   vtkStrutMap
 * @brief   a stent's strut pattern rolled onto the stented wall and pressed in
 *
 * vtkStrutMap does section 9 of the paper. Port 0 takes the stented
 * surface: its stented region is the cells with InterventionRegion 2
 * (vtkVirtualStent's device), or, with UseAbscissaRange on, the
 * triangles whose corners project onto the first centerline path between
 * the two AbscissaRange values. Port 1 takes the centerline (optional:
 * without one vtkVesselCenterline's core computes it). Port 2 takes the
 * pattern, a 2D vtkImageData whose scalars are 0 off the struts; on a
 * strut the value scales the depth (floating-point values as they are,
 * integer ones divided by their type's maximum, so 255 in unsigned char is
 * 1). vtkStrutPatternSource makes such images.
 *
 * Each vertex of the region gets cylindrical coordinates about its
 * closest point on the centerline (azimuth from parallel-transported
 * frames, abscissa from the region's start) and so a place in the image:
 * x = phi / 2 pi W PatternRepeats[0], y = z / L H PatternRepeats[1],
 * the image repeating PatternRepeats times around and along, turned by
 * PatternPhase degrees. A region along several centerline paths (a
 * bifurcated graft's trunk and limbs) is mapped part by part, each part
 * along its own path from its own start (section 9.4); triangles whose
 * corners lie along different paths (the crotch) stay as they are.
 * Triangles whose image meets a strut pixel are
 * refined by adaptive sqrt(3) subdivision, RefinementSteps times, while
 * their edges stay above MinimumEdgeLength; the mesh stays conforming.
 * Then every vertex inside the region (its rim stays, so the wall beside
 * it is untouched) moves towards its closest centerline point by the
 * interpolated intensity times StrutDepth (at most half its distance
 * to the axis), and SmoothingIterations steps
 * of implicit curvature flow fair the moved vertices (0: none).
 *
 * The output keeps the input's point data (interpolated on new points)
 * and cell data (refined cells take their parent's), adds the point array
 * StrutDepth (each vertex's depth before smoothing), and leaves every
 * vertex and triangle outside the region as it was, bit for bit.
 *
 * Bad input gets one error and an empty output: no pattern, a pattern
 * that is not 2D or has negative values, no stented cells, an empty
 * surface, parameters out of range.
 */
#ifndef vtkStrutMap_h
#define vtkStrutMap_h

#include "VirtualInterventionFiltersModule.h"

#include "vtkVesselEditAlgorithm.h"

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkStrutMap : public vtkVesselEditAlgorithm
{
public:
  static vtkStrutMap* New();
  vtkTypeMacro(vtkStrutMap, vtkVesselEditAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The pattern image on port 2.
   */
  void SetPatternConnection(vtkAlgorithmOutput* output);
  void SetPatternData(vtkDataObject* pattern);
  ///@}

  ///@{
  /**
   * Depth of a strut of intensity 1, in the surface's units (default 0: 3
   * % of the region's mean radius).
   */
  vtkSetMacro(StrutDepth, double);
  vtkGetMacro(StrutDepth, double);
  ///@}

  ///@{
  /**
   * sqrt(3) refinement steps along the struts (default 3).
   */
  vtkSetMacro(RefinementSteps, int);
  vtkGetMacro(RefinementSteps, int);
  ///@}

  ///@{
  /**
   * No triangle is refined into edges shorter than this (default 0: one
   * pattern pixel on the wall, finer than anything the image says).
   */
  vtkSetMacro(MinimumEdgeLength, double);
  vtkGetMacro(MinimumEdgeLength, double);
  ///@}

  ///@{
  /**
   * Implicit curvature-flow steps on the moved vertices (default 1; 0
   * turns the smoothing off). UniformLaplacian uses the umbrella operator
   * instead of cotangent weights.
   */
  vtkSetMacro(SmoothingIterations, int);
  vtkGetMacro(SmoothingIterations, int);
  vtkSetMacro(UniformLaplacian, bool);
  vtkGetMacro(UniformLaplacian, bool);
  vtkBooleanMacro(UniformLaplacian, bool);
  ///@}

  ///@{
  /**
   * How many times the image repeats around and along the stent (default
   * 1, 1), and the angle in degrees it is turned by (default 0).
   */
  vtkSetVector2Macro(PatternRepeats, double);
  vtkGetVector2Macro(PatternRepeats, double);
  vtkSetMacro(PatternPhase, double);
  vtkGetMacro(PatternPhase, double);
  ///@}

  ///@{
  /**
   * Take the stented region from an abscissa range along the first
   * centerline path instead of InterventionRegion (default off).
   */
  vtkSetMacro(UseAbscissaRange, bool);
  vtkGetMacro(UseAbscissaRange, bool);
  vtkBooleanMacro(UseAbscissaRange, bool);
  vtkSetVector2Macro(AbscissaRange, double);
  vtkGetVector2Macro(AbscissaRange, double);
  ///@}

protected:
  vtkStrutMap();
  ~vtkStrutMap() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void EditSurface(vtkPolyData* triangles, vtkPolyData* line, vtkInformationVector* outputVector) override;

  double StrutDepth = 0.0;
  int RefinementSteps = 3;
  double MinimumEdgeLength = 0.0;
  int SmoothingIterations = 1;
  bool UniformLaplacian = false;
  double PatternRepeats[2] = { 1.0, 1.0 };
  double PatternPhase = 0.0;
  bool UseAbscissaRange = false;
  double AbscissaRange[2] = { 0.0, 0.0 };

private:
  class vtkInternals;
  vtkInternals* Internals;

  vtkStrutMap(const vtkStrutMap&) = delete;
  void operator=(const vtkStrutMap&) = delete;
};

#endif
