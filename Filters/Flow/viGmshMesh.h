// A tetrahedral mesh of a closed, labelled surface by the Gmsh program,
// run as a separate process: Gmsh is GPL, so this project (BSD) runs it
// and never links it. The surface goes in as a Gmsh 2.2 file with one
// discrete surface per label, which a .geo file closes into a volume and
// leaves as it is (the boundary is not remeshed); the tetrahedra and the
// labelled boundary triangles come back the same way.
#ifndef viGmshMesh_h
#define viGmshMesh_h

#include "VirtualInterventionFiltersModule.h"

#include "viVolumeMesh.h"

#include <string>
#include <vector>

namespace vi
{

struct GmshOptions
{
  std::string Executable = "gmsh"; // on PATH, or a path
  // The largest tetrahedron, surface units cubed, as TetGen's -a bound:
  // Gmsh is given the edge of the regular tetrahedron of that volume as
  // its largest size. 0: sizes from the surface's triangles.
  double MaximumVolume = 0.0;
  // 0: off. Above 1: the tetrahedra's edges at the wall (label 1) that many
  // times shorter than in the core, growing back linearly over
  // WallLayerThickness (surface units) from the wall.
  double WallRefinement = 0.0;
  double WallLayerThickness = 0.0;
  int TimeLimit = 300; // seconds
};

// `faceIds`: one label (above 0) per triangle of `closed`, the wall 1.
VIRTUALINTERVENTIONFILTERS_EXPORT TetrahedralMesh RunGmsh(
  const TriangleSurface& closed, const std::vector<int>& faceIds, const GmshOptions& options);

} // namespace vi

#endif
