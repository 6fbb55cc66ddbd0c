// A tetrahedral mesh of a closed, labelled surface by the TetGen program,
// run as a separate process: TetGen is AGPL, so this project (BSD) runs
// it and never links it. The surface goes in as a .smesh file with a
// marker per facet; the .node, .ele and .face files come back as plain
// arrays, every boundary face with the marker of the facet it lies on.
#ifndef viTetGenMesh_h
#define viTetGenMesh_h

#include "VirtualInterventionFiltersModule.h"

#include "viVolumeMesh.h"

#include <string>
#include <vector>

namespace vi
{

struct TetGenOptions
{
  std::string Executable = "tetgen"; // on PATH, or a path
  double RadiusEdgeRatio = 1.414;    // TetGen's -q bound on the tetrahedra's quality
  double MaximumVolume = 0.0;        // -a bound, surface units cubed; 0: none
  int TimeLimit = 300;               // seconds: TetGen's refinement may not end on a poor surface
};

// `faceIds`: one label (above 0) per triangle of `closed`.
VIRTUALINTERVENTIONFILTERS_EXPORT TetrahedralMesh RunTetGen(
  const TriangleSurface& closed, const std::vector<int>& faceIds, const TetGenOptions& options);

} // namespace vi

#endif
