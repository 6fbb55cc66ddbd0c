#include "viSurfaceMesh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <vector>

namespace vi
{

bool PolyDataToSurfaceMesh(vtkPolyData* surface, SurfaceMesh& mesh, std::string& error)
{
  mesh.clear();
  auto pointSource = mesh.add_property_map<VertexIndex, PointSource>(PointSourceProperty).first;
  auto cellSource = mesh.add_property_map<FaceIndex, vtkIdType>(CellSourceProperty, -1).first;

  const vtkIdType numberOfPoints = surface->GetNumberOfPoints();
  std::vector<VertexIndex> vertices(numberOfPoints);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    vertices[i] = mesh.add_vertex(Kernel::Point_3(p[0], p[1], p[2]));
    pointSource[vertices[i]] = PointSource{ { { i, -1, -1 } }, { { 1.0, 0.0, 0.0 } } };
  }

  if (surface->GetNumberOfVerts() + surface->GetNumberOfLines() + surface->GetNumberOfStrips() > 0)
  {
    error = "The surface has vertex, line or strip cells; pass only triangles.";
    return false;
  }
  vtkCellArray* polys = surface->GetPolys();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  vtkIdType cellId = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cellId)
  {
    if (npts != 3)
    {
      error = "Cell " + std::to_string(cellId) + " is a polygon of " + std::to_string(npts) +
        " points; triangulate the surface first (vtkTriangleFilter).";
      return false;
    }
    const FaceIndex face = mesh.add_face(vertices[pts[0]], vertices[pts[1]], vertices[pts[2]]);
    if (face == SurfaceMesh::null_face())
    {
      error = "Triangle " + std::to_string(cellId) +
        " breaks the 2-manifold (an edge with more than two triangles, a repeated vertex or an "
        "inconsistent orientation); repair the surface first.";
      return false;
    }
    cellSource[face] = cellId;
  }
  return true;
}

vtkSmartPointer<vtkPolyData> SurfaceMeshToPolyData(const SurfaceMesh& mesh, vtkPolyData* source)
{
  auto output = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.number_of_vertices()));
  auto pointSource = mesh.property_map<VertexIndex, PointSource>(PointSourceProperty);
  auto cellSource = mesh.property_map<FaceIndex, vtkIdType>(CellSourceProperty);

  vtkPointData* outPD = output->GetPointData();
  vtkCellData* outCD = output->GetCellData();
  vtkPointData* inPD = source ? source->GetPointData() : nullptr;
  vtkCellData* inCD = source ? source->GetCellData() : nullptr;
  if (inPD)
  {
    outPD->InterpolateAllocate(inPD, static_cast<vtkIdType>(mesh.number_of_vertices()));
  }
  if (inCD)
  {
    outCD->CopyAllocate(inCD, static_cast<vtkIdType>(mesh.number_of_faces()));
  }

  auto ids = vtkSmartPointer<vtkIdList>::New();
  std::vector<vtkIdType> newIndex(mesh.num_vertices(), -1);
  vtkIdType next = 0;
  for (VertexIndex v : mesh.vertices())
  {
    const Kernel::Point_3& p = mesh.point(v);
    points->SetPoint(next, p.x(), p.y(), p.z());
    newIndex[v.idx()] = next;
    if (inPD)
    {
      const PointSource s = pointSource.second ? pointSource.first[v] : PointSource{};
      ids->Reset();
      double weights[3];
      for (int k = 0; k < 3; ++k)
      {
        if (s.Ids[k] >= 0)
        {
          weights[ids->GetNumberOfIds()] = s.Weights[k];
          ids->InsertNextId(s.Ids[k]);
        }
      }
      if (ids->GetNumberOfIds() == 1 && weights[0] == 1.0)
      {
        outPD->CopyData(inPD, ids->GetId(0), next);
      }
      else
      {
        outPD->InterpolatePoint(inPD, next, ids, weights);
      }
    }
    ++next;
  }

  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateEstimate(static_cast<vtkIdType>(mesh.number_of_faces()), 3);
  vtkIdType cell = 0;
  for (FaceIndex f : mesh.faces())
  {
    vtkIdType triangle[3];
    int k = 0;
    for (VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      if (k < 3)
      {
        triangle[k] = newIndex[v.idx()];
      }
      ++k;
    }
    polys->InsertNextCell(3, triangle);
    if (inCD)
    {
      const vtkIdType from = cellSource.second ? cellSource.first[f] : -1;
      if (from >= 0)
      {
        outCD->CopyData(inCD, from, cell);
      }
      else
      {
        ids->Reset();
        outCD->InterpolatePoint(inCD, cell, ids, nullptr);
      }
    }
    ++cell;
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  return output;
}

} // namespace vi
