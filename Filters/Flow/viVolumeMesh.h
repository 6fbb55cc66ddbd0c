// What the two volume meshers (TetGen, Gmsh) share: the tetrahedral mesh
// they hand back, and the means of running a mesher as a separate program
// on files in a scratch directory. Both are run, never linked: TetGen is
// AGPL and Gmsh GPL, and this project is BSD.
#ifndef viVolumeMesh_h
#define viVolumeMesh_h

#include "VirtualInterventionFiltersModule.h"

#include "viTriangleSurface.h"
#include "viTypes.h"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace vi
{

struct TetrahedralMesh
{
  std::vector<Point3> Points;
  std::vector<std::array<vtkIdType, 4>> Tetrahedra; // positive volume in VTK's order
  std::vector<Triangle> BoundaryFaces;              // facing out of the domain
  std::vector<int> BoundaryFaceIds;                 // the surface label each lies on
  std::string Error;
};

// A new directory of our own under the system's temporary one, named
// `prefix` and a random number; empty if none could be made.
VIRTUALINTERVENTIONFILTERS_EXPORT std::filesystem::path MakeScratchDirectory(const std::string& prefix);

// Runs `executable arguments` under `timeout`, its output to `log`, and
// returns its exit code: 127 when the program is not found, 124 when it ran
// out of time, -1 when it did not exit.
VIRTUALINTERVENTIONFILTERS_EXPORT int RunMesherProgram(const std::string& executable, const std::string& arguments,
  int timeLimit, const std::filesystem::path& log);

// Turns every boundary face away from the tetrahedron it bounds and every
// tetrahedron to positive volume: the meshers' own orders are theirs.
VIRTUALINTERVENTIONFILTERS_EXPORT void OrientTetrahedralMesh(TetrahedralMesh& mesh);

} // namespace vi

#endif
