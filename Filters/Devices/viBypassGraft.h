// Case 4 of the paper (section 8): a bypass graft. The vessel is left as it
// is, stenosis included; a graft tube runs from one anastomosis to the
// other along a path that bows away from the vessel, each of its ends
// immersed in the vessel and closed there by a planar disc, and the tube is
// united with the vessel by the local boolean of viJoinBranch at both
// anastomoses at once.
#ifndef viBypassGraft_h
#define viBypassGraft_h

#include "VirtualInterventionFiltersModule.h"
#include "viCenterlineGeometry.h"
#include "viJoinBranch.h"
#include "viTriangleSurface.h"

#include <array>
#include <string>
#include <vector>

namespace vi
{

struct BypassGraftParameters
{
  // The anastomoses, on or in the vessel, either order.
  Point3 ProximalPoint = Point3::Zero(), DistalPoint = Point3::Zero();
  // The graft's path from one anastomosis to the other; fewer than two
  // points: made from the points (see BypassPath).
  std::vector<Point3> Path;
  double GraftRadius = 0.0;   // <= 0: the smaller of the vessel's radii at the anastomoses (3/4 or 1/2 of it where no path suits that)
  double Bow = 0.0;           // <= 0: four graft radii, scaled until the path's bend suits the graft
  double ImmersionDepth = 0.0; // <= 0: at each end the vessel's radius there
  double AnastomosisAngle = 45.0; // degrees between the graft and the vessel's axis at each end
  // The join smooths its junction by angles after the remeshing: beside a
  // lofted wall's short edges, which its rim keeps, the remeshing alone
  // leaves 12-degree triangles.
  JoinParameters Join = SmoothedJoin();

  static JoinParameters SmoothedJoin()
  {
    JoinParameters join;
    join.SmoothJunction = true;
    return join;
  }
};

// The surface with the graft in the input's index space (see
// TriangleSurface), each triangle's InterventionRegion (0 untouched, 3
// graft, 4 junction) and what was built.
struct BypassGraftResult : TriangleSurface
{
  std::string Error;
  std::vector<unsigned char> Region;
  std::vector<Point3> GraftAxis; // as built, from the proximal immersed end to the distal one
  double GraftRadius = 0.0;
  // The bowed-path search found no path gentle enough for GraftRadius
  // (the error then says to make it smaller).
  bool NoGentlePath = false;
  double Bow = 0.0; // the bowed path's, 0 for a given path
  std::array<Point3, 2> Anastomoses; // where the path meets the wall
  std::array<Point3, 2> ImmersedEnds, EndNormals; // the discs' centres, and their normals into the vessel
  std::vector<vtkIdType> JunctionPoints; // every vertex the join moved or inserted
  vtkIdType JunctionTriangles = 0;
};

// The default path between two wall points: from each anastomosis W along
// a direction D that leaves the wall at `angle` to the vessel's axis
// (towards the other end), a quartic curve that leaves and meets the wall
// along D and whose middle stands `bow` away from the chord between the
// two wall points, lifted away from the vessel.
struct WallEnd
{
  Point3 Wall = Point3::Zero();      // W: where the graft meets the wall
  Point3 Leaving = Point3::UnitZ();  // D: the graft's direction out of the vessel there
  Point3 Outward = Point3::UnitZ();  // the wall's outward normal there
  double VesselRadius = 0.0;
};
VIRTUALINTERVENTIONFILTERS_EXPORT std::vector<Point3> BypassPath(
  const WallEnd& proximal, const WallEnd& distal, double bow, std::size_t samples);

// The largest curvature of a polyline (turning angle over the mean length
// of the two segments at each interior point).
VIRTUALINTERVENTIONFILTERS_EXPORT double LargestCurvature(const std::vector<Point3>& path);

// Requires a triangle surface and its centerline paths (inlet to outlets).
VIRTUALINTERVENTIONFILTERS_EXPORT BypassGraftResult PlaceBypassGraft(const TriangleSurface& surface,
  const std::vector<CenterlinePath>& centerlines, const BypassGraftParameters& parameters,
  const ProgressCallback& progress = {});

} // namespace vi

#endif
