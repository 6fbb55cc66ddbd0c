#include "viSurfaceMesh.h"

#include <vector>

namespace vi
{

bool ToSurfaceMesh(const TriangleSurface& surface, SurfaceMesh& mesh, std::string& error)
{
  mesh.clear();
  if (surface.Triangles.empty())
  {
    error = "The surface has no triangles; triangulate it first (vtkTriangleFilter).";
    return false;
  }
  auto point = mesh.add_property_map<VertexIndex, vtkIdType>(SurfacePointProperty, -1).first;
  mesh.add_property_map<VertexIndex, InsertedPoint>(InsertedPointProperty);
  auto triangle = mesh.add_property_map<FaceIndex, vtkIdType>(SurfaceTriangleProperty, -1).first;

  mesh.reserve(surface.Points.size(), 3 * surface.Triangles.size() / 2, surface.Triangles.size());
  std::vector<VertexIndex> vertices(surface.Points.size());
  for (std::size_t i = 0; i < surface.Points.size(); ++i)
  {
    vertices[i] = mesh.add_vertex(ToCgal(surface.Points[i]));
    point[vertices[i]] = static_cast<vtkIdType>(i);
  }
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    const Triangle& tri = surface.Triangles[t];
    const FaceIndex face = mesh.add_face(vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]);
    if (face == SurfaceMesh::null_face())
    {
      error = "Triangle " + std::to_string(t) +
        " breaks the 2-manifold (an edge with more than two triangles, a repeated vertex or an "
        "inconsistent orientation); repair the surface first.";
      mesh.clear();
      return false;
    }
    triangle[face] = static_cast<vtkIdType>(t);
  }
  return true;
}

TriangleSurface FromSurfaceMesh(const SurfaceMesh& mesh, const TriangleSurface& source)
{
  TriangleSurface result;
  result.Points = source.Points;
  result.Inserted = source.Inserted;
  const auto point = mesh.property_map<VertexIndex, vtkIdType>(SurfacePointProperty);
  const auto inserted = mesh.property_map<VertexIndex, InsertedPoint>(InsertedPointProperty);
  const auto triangle = mesh.property_map<FaceIndex, vtkIdType>(SurfaceTriangleProperty);

  std::vector<vtkIdType> id(mesh.num_vertices(), -1);
  for (VertexIndex v : mesh.vertices())
  {
    const Kernel::Point_3& p = mesh.point(v);
    vtkIdType& k = id[v.idx()];
    k = point.second ? point.first[v] : -1;
    if (k < 0)
    {
      k = static_cast<vtkIdType>(result.Points.size());
      result.Points.emplace_back(p.x(), p.y(), p.z());
      result.Inserted.push_back(inserted.second ? inserted.first[v] : InsertedPoint{});
    }
    else
    {
      result.Points[k] = Point3(p.x(), p.y(), p.z());
    }
  }

  result.Triangles.reserve(mesh.number_of_faces());
  result.SourceTriangle.reserve(mesh.number_of_faces());
  result.CellDataFrom.reserve(mesh.number_of_faces());
  for (FaceIndex f : mesh.faces())
  {
    Triangle tri{};
    int k = 0;
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      if (k < 3)
      {
        tri[k] = id[v.idx()];
      }
      ++k;
    }
    result.Triangles.push_back(tri);
    const vtkIdType from = triangle.second ? triangle.first[f] : -1;
    result.SourceTriangle.push_back(from >= 0 ? source.SourceOf(from) : -1);
    result.CellDataFrom.push_back(from >= 0 ? source.CellDataSourceOf(from) : -1);
  }
  return result;
}

} // namespace vi
