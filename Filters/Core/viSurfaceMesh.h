// The one bridge between the suite's mesh model (TriangleSurface) and
// CGAL::Surface_mesh, for the places where a CGAL algorithm runs. Vertices
// and faces remember which surface point and triangle they are, and a new
// vertex the weighted points it stands between, so that the surface that
// comes back carries provenance the way every edit does: MakeSurfacePart
// then gives the input's point and cell data to the result.
#ifndef viSurfaceMesh_h
#define viSurfaceMesh_h

#include "VirtualInterventionFiltersModule.h"
#include "viCgalKernel.h"
#include "viTriangleSurface.h"

#include <CGAL/Surface_mesh.h>

#include <string>

namespace vi
{

using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = SurfaceMesh::Vertex_index;
using FaceIndex = SurfaceMesh::Face_index;

// Property maps. Vertex: the surface point it is (-1: made by a CGAL
// routine) and, for a made one, what it interpolates. Face: the surface
// triangle it is or lies in (-1: new).
constexpr const char* SurfacePointProperty = "v:vi_surface_point";
constexpr const char* InsertedPointProperty = "v:vi_inserted_point";
constexpr const char* SurfaceTriangleProperty = "f:vi_surface_triangle";

// Fills `mesh` with every point of `surface` (vertex i is point i, used or
// not, so that ids agree) and its triangles. Fails, with a sentence in
// `error`, when there are no triangles or a triangle cannot be added
// without breaking the 2-manifold (an edge of three triangles, a pinched
// vertex, a repeated vertex, an inconsistent orientation).
VIRTUALINTERVENTIONFILTERS_EXPORT bool ToSurfaceMesh(
  const TriangleSurface& surface, SurfaceMesh& mesh, std::string& error);

// `mesh` back in `source`'s index space: source points keep their ids (with
// the mesh's coordinates, bit for bit where a routine left them), vertices
// a routine made are appended as inserted points, faces become triangles
// whose SourceTriangle and CellDataFrom follow `source`'s (-1 for new
// faces). Removed mesh elements are skipped.
VIRTUALINTERVENTIONFILTERS_EXPORT TriangleSurface FromSurfaceMesh(
  const SurfaceMesh& mesh, const TriangleSurface& source);

} // namespace vi

#endif
