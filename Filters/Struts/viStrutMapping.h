// Section 9.1: where a vertex of the stented wall falls in the strut
// pattern. Cylindrical coordinates about the centerline (the closest point
// of the stented stretch, the azimuth from parallel-transported frames, the
// abscissa from the region's start), mapped inversely onto the image,
// x = phi / 2 pi W, y = z / L H, so that the pattern covers the region
// once, completely, without overlap.
#ifndef viStrutMapping_h
#define viStrutMapping_h

#include "VirtualInterventionFiltersModule.h"

#include "viCenterlineGeometry.h"
#include "viStrutPattern.h"
#include "viTypes.h"

#include <string>
#include <vector>

namespace vi
{

// The stretch of one centerline path that the stented region lies along,
// resampled finely enough for the pattern, with its rotation-minimizing
// frames.
struct StentAxis
{
  std::size_t Path = 0;          // which input path
  std::vector<Point3> Points;    // the stretch
  std::vector<Frame> Frames;     // at each point
  std::vector<double> Arc;       // arc length at each point
  double AbscissaOffset = 0.0;   // the input path's abscissa at Points[0]
  double MeanRadius = 0.0;       // of the region's vertices about the axis
};

struct WallCoordinates
{
  Point3 AxisPoint = Point3::Zero(); // closest point of the axis
  double Radius = 0.0;               // distance to it
  double Phi = 0.0;                  // azimuth in [0, 2 pi) from the frame's normal
  double Abscissa = 0.0;             // along the input path
  std::size_t Segment = 0;           // of the axis, where AxisPoint is
};

// The axis for the vertices `regionPoints`: the path most of them project
// onto (`pathId` >= 0 forces one), cut to where they lie plus two radii.
// `referenceNormal` sets phi = 0 at the stretch's start (zero: any).
// Empty Points when no path has two points.
VIRTUALINTERVENTIONFILTERS_EXPORT StentAxis MakeStentAxis(const std::vector<CenterlinePath>& paths,
  const std::vector<Point3>& regionPoints, const Point3& referenceNormal = Point3::Zero(), int pathId = -1);

// The axis point is where the plane through `p` square to the axis meets
// it (the closest point of a smooth axis, not of its chords).
// `near` (a segment, e.g. of a neighbouring vertex) starts a local search
// instead of a scan of the whole axis: for a point closer to the axis than
// the axis's bends are tight, the distance falls towards the closest
// segment.
VIRTUALINTERVENTIONFILTERS_EXPORT WallCoordinates LocateOnAxis(
  const StentAxis& axis, const Point3& p, long long near = -1);

// The inverse mapping of one stent: the axis, the region's abscissa range,
// the image and how it tiles.
struct StrutMapping
{
  StentAxis Axis;
  double Start = 0.0;  // abscissa of the region's start (y = 0)
  double Length = 0.0; // L
  int Width = 0, Height = 0; // W, H of the pattern
  double RepeatsAround = 1.0, RepeatsAlong = 1.0;
  double Phase = 0.0; // radians added to phi

  // Pattern coordinates in pixels, x in [0, RepeatsAround W) and y from 0
  // at the region's start to RepeatsAlong H at its end; the image repeats
  // beyond its own edges.
  Eigen::Vector2d PatternPoint(const WallCoordinates& at) const;
  // x's period: a triangle whose x values differ by more than half of it
  // straddles the phi seam.
  double PeriodAround() const { return this->RepeatsAround * this->Width; }
  // The size of one pixel on the wall (the smaller way).
  double PixelSize() const;
};

} // namespace vi

#endif
