// A stent's strut pattern as a periodic 2D image (section 9): what
// vtkStrutPatternSource draws and what vtkStrutMap rolls onto the wall.
// Pixel (i, j) is the rectangle [i, i + 1) x [j, j + 1) of pattern
// coordinates (pixel units); the image repeats beyond its edges, as the
// pattern repeats around the stent.
#ifndef viStrutPattern_h
#define viStrutPattern_h

#include "VirtualInterventionFiltersModule.h"

#include <string>
#include <vector>

namespace vi
{

struct StrutPattern
{
  int Width = 0;  // pixels around the stent
  int Height = 0; // pixels along it
  std::vector<double> Intensity; // Intensity[j * Width + i]; 0 off the struts, the depth's factor on them

  bool Empty() const { return this->Width <= 0 || this->Height <= 0; }
  double At(long long i, long long j) const; // periodic in both directions
  // Bilinear between pixel centres (i + 0.5, j + 0.5), periodic: a binary
  // pattern's half-value line runs along the pixel edges of its struts.
  double Interpolate(double x, double y) const;
  // The share of pixels that are not 0.
  double StrutShare() const;
};

enum class StrutPatternKind
{
  Diamond,      // closed cells: two families of crossing helical struts
  ZigzagRings,  // open cells: zigzag rings, every second crown bridged to the next ring
  Helix         // one helical strut per cell around, winding once per cell along
};

struct StrutPatternParameters
{
  StrutPatternKind Kind = StrutPatternKind::Diamond;
  int Width = 480;
  int Height = 480;
  int CellsAround = 6;
  int CellsAlong = 4;
  double StrutWidth = 12.0; // pixels across a strut
};

struct StrutPatternResult
{
  StrutPattern Pattern; // empty on error
  std::string Error;
  std::string Warning; // a pattern made, but coarser than the paper advises
};

// A binary pattern (1 on struts): every pixel whose centre lies within
// StrutWidth / 2 of a strut's centreline, the distance taken across the
// image's edges, so that the pattern wraps.
VIRTUALINTERVENTIONFILTERS_EXPORT StrutPatternResult MakeStrutPattern(const StrutPatternParameters& parameters);

} // namespace vi

#endif
