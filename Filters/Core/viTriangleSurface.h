// The one mesh model of the geometry cores: an editable triangle surface as
// flat arrays, with the provenance of every point and triangle an edit made,
// so that the input's point and cell data can be carried to the result;
// and the way to and from vtkPolyData at the filter boundary (data carried
// over, interpolated on inserted points, vtkOriginalPointIds /
// vtkOriginalCellIds saying where each element came from).
#ifndef viTriangleSurface_h
#define viTriangleSurface_h

#include "VirtualInterventionFiltersModule.h"
#include "viTypes.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkPolyData;

namespace vi
{

// A point an edit inserted: a weighted mean of earlier points (input points,
// or points an earlier stage inserted), whose data it interpolates.
struct InsertedPoint
{
  std::vector<vtkIdType> From;
  std::vector<double> Weights;
};

// A triangle surface in one index space through every stage of an edit: the
// input's points (some moved), then the inserted ones; every triangle with
// the input triangle it lies in (-1: new), and optionally the input
// triangle whose cell data a new one takes. A surface read from the input
// has no inserted points and leaves both triangle arrays empty (each
// triangle is its own source).
struct TriangleSurface
{
  std::vector<Point3> Points;
  std::vector<Triangle> Triangles;
  std::vector<InsertedPoint> Inserted; // Points[InputPointCount() + k] is Inserted[k]
  std::vector<vtkIdType> SourceTriangle; // empty: triangle t is input triangle t
  std::vector<vtkIdType> CellDataFrom;   // empty: SourceOf(t)

  vtkIdType InputPointCount() const { return static_cast<vtkIdType>(this->Points.size() - this->Inserted.size()); }
  vtkIdType SourceOf(std::size_t t) const
  {
    return this->SourceTriangle.empty() ? static_cast<vtkIdType>(t) : this->SourceTriangle[t];
  }
  vtkIdType CellDataSourceOf(std::size_t t) const
  {
    return this->CellDataFrom.empty() ? this->SourceOf(t) : this->CellDataFrom[t];
  }
  // Gives every triangle an explicit source (itself), so that an edit can
  // append triangles with other sources.
  void MakeSourcesExplicit();
};

// The triangles around each vertex, in compressed rows: the triangles of
// vertex v are Triangles[Offsets[v]] .. Triangles[Offsets[v + 1] - 1].
struct VertexStars
{
  std::vector<vtkIdType> Offsets;
  std::vector<vtkIdType> Triangles;
};
VIRTUALINTERVENTIONFILTERS_EXPORT VertexStars BuildVertexStars(
  std::size_t pointCount, const std::vector<Triangle>& triangles);

// The mean length of the triangles' edges (each counted once per triangle).
VIRTUALINTERVENTIONFILTERS_EXPORT double MeanEdgeLength(const TriangleSurface& surface);

// Requires a vtkPolyData whose polygons are all triangles (see
// PrepareSurface); other cells are ignored.
VIRTUALINTERVENTIONFILTERS_EXPORT TriangleSurface ToTriangleSurface(vtkPolyData* triangles);

// The points (double precision) and triangles of `surface` as vtkPolyData,
// without data: for surfaces a core made from nothing (the phantoms).
VIRTUALINTERVENTIONFILTERS_EXPORT vtkSmartPointer<vtkPolyData> ToPolyData(const TriangleSurface& surface);

// The triangles for which keep[t] is true, with only the points they use
// (double precision, so that moved points stay exactly where the edit put
// them), `input`'s point and cell data, vtkOriginalPointIds (-1 on inserted
// points) and vtkOriginalCellIds. `pointIdInPart`, if given, receives each
// edited-surface point's id in the part (-1: not in it).
VIRTUALINTERVENTIONFILTERS_EXPORT vtkSmartPointer<vtkPolyData> MakeSurfacePart(vtkPolyData* input,
  const TriangleSurface& surface, const std::vector<char>& keep, std::vector<vtkIdType>* pointIdInPart = nullptr);

} // namespace vi

#endif
