/**
 * @class   vtkStrutPatternSource
 * @brief   a stent's strut pattern as a periodic 2D image
 *
 * The pattern that vtkStrutMap rolls onto a stented wall (section 9 of the
 * paper): a Dimensions[0] x Dimensions[1] image of float scalars
 * StrutIntensity, 1 on the struts and 0 between them, x running around
 * the stent and y along it. Three kinds:
 *
 * - Diamond: closed cells, two families of crossing helical struts,
 *   CellsAround diamonds around and CellsAlong along;
 * - ZigzagRings: open cells, CellsAlong zigzag rings of two crowns per
 *   cell around, every second crown bridged to the next ring;
 * - Helix: CellsAround parallel helical struts, each winding once around
 *   per cell along.
 *
 * A pixel is on a strut when its centre lies within StrutWidth / 2 pixels
 * of the strut's centreline, the distance measured across the image's
 * edges: the pattern is periodic (a strut that leaves the right edge goes
 * on at the left, one that leaves the top at the bottom). The paper
 * advises at least 10 pixels across a strut; fewer gets a warning.
 * Struts that would fill the cells, and sizes or counts below 1, get one
 * error and an empty image.
 */
#ifndef vtkStrutPatternSource_h
#define vtkStrutPatternSource_h

#include "VirtualInterventionFiltersModule.h"

#include <vtkImageAlgorithm.h>

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkStrutPatternSource : public vtkImageAlgorithm
{
public:
  static vtkStrutPatternSource* New();
  vtkTypeMacro(vtkStrutPatternSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Patterns
  {
    DIAMOND = 0,
    ZIGZAG_RINGS,
    HELIX
  };

  ///@{
  /**
   * The kind of pattern (default Diamond).
   */
  vtkSetClampMacro(Pattern, int, DIAMOND, HELIX);
  vtkGetMacro(Pattern, int);
  void SetPatternToDiamond() { this->SetPattern(DIAMOND); }
  void SetPatternToZigzagRings() { this->SetPattern(ZIGZAG_RINGS); }
  void SetPatternToHelix() { this->SetPattern(HELIX); }
  const char* GetPatternAsString();
  ///@}

  ///@{
  /**
   * Cells around the stent (image x) and along it (image y); defaults 6
   * and 4.
   */
  vtkSetMacro(CellsAround, int);
  vtkGetMacro(CellsAround, int);
  vtkSetMacro(CellsAlong, int);
  vtkGetMacro(CellsAlong, int);
  ///@}

  ///@{
  /**
   * Pixels across a strut (default 12; at least 10 as the paper advises).
   */
  vtkSetMacro(StrutWidth, double);
  vtkGetMacro(StrutWidth, double);
  ///@}

  ///@{
  /**
   * Image size in pixels, around and along (default 480 x 480).
   */
  vtkSetVector2Macro(Dimensions, int);
  vtkGetVector2Macro(Dimensions, int);
  ///@}

protected:
  vtkStrutPatternSource();
  ~vtkStrutPatternSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Pattern = DIAMOND;
  int CellsAround = 6;
  int CellsAlong = 4;
  double StrutWidth = 12.0;
  int Dimensions[2] = { 480, 480 };

private:
  vtkStrutPatternSource(const vtkStrutPatternSource&) = delete;
  void operator=(const vtkStrutPatternSource&) = delete;
};

#endif
