// The bridge between vtkPolyData and CGAL::Surface_mesh. Every vertex and
// face remembers where it came from, so that point and cell data survive a
// round trip through CGAL routines: original elements copy their data, new
// ones interpolate it from the sources the routine recorded.
#ifndef viSurfaceMesh_h
#define viSurfaceMesh_h

#include "VirtualInterventionFiltersModule.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include "viCgalKernel.h"

#include <CGAL/Surface_mesh.h>

#include <array>
#include <string>

class vtkPolyData;

namespace vi
{

using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = SurfaceMesh::Vertex_index;
using FaceIndex = SurfaceMesh::Face_index;

// A vertex's point data is the weighted sum of up to three input points
// (an input vertex: itself with weight 1; a point on an edge: two).
struct PointSource
{
  std::array<vtkIdType, 3> Ids{ { -1, -1, -1 } };
  std::array<double, 3> Weights{ { 0.0, 0.0, 0.0 } };
};

// Property map names.
constexpr const char* PointSourceProperty = "v:vi_point_source";
constexpr const char* CellSourceProperty = "f:vi_cell_source";

// Fills `mesh` with the points and triangles of `surface`. Fails, with a
// sentence in `error`, when a triangle cannot be added without breaking the
// 2-manifold (an edge of three triangles, a pinched vertex, an inconsistent
// orientation) or when a cell is not a triangle.
VIRTUALINTERVENTIONFILTERS_EXPORT bool PolyDataToSurfaceMesh(
  vtkPolyData* surface, SurfaceMesh& mesh, std::string& error);

// The polydata of `mesh` (removed elements skipped), with point and cell
// data taken from `source` through the source property maps; elements
// without a recorded source get zero data.
VIRTUALINTERVENTIONFILTERS_EXPORT vtkSmartPointer<vtkPolyData> SurfaceMeshToPolyData(
  const SurfaceMesh& mesh, vtkPolyData* source);

} // namespace vi

#endif
