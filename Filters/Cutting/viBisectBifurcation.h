// The bifurcated device of section 6.1: from the parent's contour at Pi1 to
// the two children's at Pi4, one body that cleaves into two limbs. Between
// Pi1 and Pi3 each ring is the union of two overlapping circles (one per
// limb, its radius linear from the main radius to the limb's) whose
// centres are drawn apart along the separation of the children as they
// near Pi3; the two points where the circles cross (a and b of Fig. 6(b))
// split every ring into two halves, stitched independently. At Pi3 the
// bisecting line (the septum, the common chord of the two circles) closes
// each half into a ring; from there two tubes follow the limbs' axes to the
// children's contours, placed, spaced and stitched as the bridge's rings
// (viBridgeTube), the first strip of each stitching the septum to the
// limb's inner side (the minor sector) and its outer arc to the outer side
// (the major). The contours' own vertices are the first and last rings, so
// the device is watertight with the surface around it.
#ifndef viBisectBifurcation_h
#define viBisectBifurcation_h

#include "VirtualInterventionFiltersModule.h"
#include "viTriangleSurface.h"

#include <array>
#include <string>
#include <vector>

namespace vi
{

// The widest angle between the limbs' directions at the children's
// contours that bisection takes (radians); beyond it the limbs leave the
// body as side branches, the joining algorithm's case (section 7).
constexpr double MaximumLimbAngle = 75.0 * Pi / 180.0;

struct BisectionParameters
{
  // The contours, each ordered so that the surface beside it uses the
  // directed edges Loop[k] -> Loop[k + 1] (as an opening's boundary loop
  // runs).
  std::vector<vtkIdType> Parent;
  std::array<std::vector<vtkIdType>, 2> Children;
  // The device centerline as two paths, each from the parent's contour
  // through the branch point to one child's (Paths[i] to Children[i]);
  // either direction. Fewer than two points in either: a default Y whose
  // trunk runs down `Trunk` (or, empty, from the parent's centre along its
  // normal) to a branch point at Pi3, and whose limbs run on to the
  // children's centres: straight from the branch point where a child
  // stands a limb radius beyond the limbs' clearance; nearer, from where
  // the device's limb starts, beside the septum (a limb radius and a
  // little off the plane between the limbs), leaving it square and
  // reaching the child along its normal: a limb the device can follow,
  // and so the angle its limbs part at.
  std::array<std::vector<Point3>, 2> Paths;
  // The default Y's trunk: from the parent's contour down the parent (say
  // a vessel centerline), at least as far as Pi3 falls; ignored when Paths
  // are given.
  std::vector<Point3> Trunk;
  // Where the septum (Pi3) is, as a fraction of the paths' mean length from
  // the parent's contour (0, 1 exclusive; before the shorter one ends).
  double BisectionPosition = 0.5;
  // <= 0: the parent's, and each child's, mean distance from its centroid.
  double MainRadius = 0.0;
  std::array<double, 2> LimbRadii{ 0.0, 0.0 };
};

struct BisectionResult
{
  std::string Error;
  // Set where a given device centerline cannot be followed: a child's
  // centre stands within a limb radius of where the limb must pass the
  // septum, and the limb bends onto it at a smaller angle than the path's.
  std::string Warning;
  std::vector<Triangle> Triangles;
  std::vector<vtkIdType> NewPoints;
  // The septum's vertices from a to b (both seams' last vertices at its
  // ends), its plane's centre (Pi3 on the body's axis) and normal.
  std::vector<vtkIdType> Septum;
  Point3 SeptumCenter = Point3::Zero(), SeptumNormal = Point3::Zero();
  // Ring centres and radii: the body's (one per ring, each circle's radius
  // per limb) from Pi1 to Pi3, and each limb's from Pi3 to Pi4.
  std::vector<Point3> BodyAxis;
  std::vector<std::array<Point3, 2>> BodyCircleCenters;
  std::vector<std::array<double, 2>> BodyCircleRadii;
  // Each body ring's two halves (a to b over circle 1, b to a over circle
  // 2), the parent's contour first.
  std::vector<std::array<std::vector<vtkIdType>, 2>> BodyHalves;
  std::array<std::vector<Point3>, 2> LimbAxes;
  std::array<std::vector<double>, 2> LimbRingRadii;
  // Ids of each limb's full rings after Pi3 (excluding the child contour).
  std::array<std::vector<std::vector<vtkIdType>>, 2> LimbRings;
  // The device centerline as taken (the given paths, or the default Y
  // with its limbs as the device took them), each from the parent's
  // contour to its child's.
  std::array<std::vector<Point3>, 2> Paths;
  // Each LimbAxes point's distance from Pi3 along its limb's axis, and the
  // stretch of that axis, from Pi3, where the limb runs free along the
  // device centerline: past where it leaves the other limb's side, before
  // where it bends onto the child's circle (empty where the limbs are too
  // short for one, or the child stands too close to the other limb for the
  // limb to follow its path).
  std::array<std::vector<double>, 2> LimbAbscissas;
  std::array<std::array<double, 2>, 2> LimbFreeStretch{};
};

// Adds the device's vertices to `surface` (Points and Inserted; the new
// points interpolate the contour vertices nearest to them) and returns its
// triangles; the contours' vertices are moved along their contour to even
// spacing. Inserted must be complete for the points before.
VIRTUALINTERVENTIONFILTERS_EXPORT BisectionResult BuildBisection(
  TriangleSurface& surface, const BisectionParameters& parameters);

// A surface with the device stitched in: the input's triangles, then the
// device's (InterventionRegion Device, taking the cell data of a wall
// triangle at the parent contour).
struct BisectedSurface : TriangleSurface
{
  std::string Error;
  std::vector<unsigned char> Region;
  BisectionResult Device;
};

// BuildBisection on a surface read from the input. The contours come in
// any order: the parent is the one the paths start nearest to (without
// paths, the largest), the children are matched to the paths' ends (without
// paths, they keep their order).
VIRTUALINTERVENTIONFILTERS_EXPORT BisectedSurface BisectCutContours(const TriangleSurface& surface,
  const std::vector<std::vector<vtkIdType>>& contours, BisectionParameters parameters);

} // namespace vi

#endif
