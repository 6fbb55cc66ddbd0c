// A triangle surface as flat arrays, the form the editing cores work on, and
// the way back to vtkPolyData: a part of an edited surface with the input's
// point and cell data carried over (interpolated on inserted points) and
// the vtkOriginalPointIds / vtkOriginalCellIds that say where each came from.
#ifndef viTriangleSurface_h
#define viTriangleSurface_h

#include "VirtualInterventionFiltersModule.h"
#include "viCenterlineGeometry.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <array>
#include <vector>

class vtkPolyData;

namespace vi
{

using Triangle = std::array<vtkIdType, 3>;

struct TriangleSurface
{
  std::vector<Point3> Points;
  std::vector<Triangle> Triangles;
};

// Requires a vtkPolyData whose polygons are all triangles (see
// PrepareSurface); other cells are ignored.
VIRTUALINTERVENTIONFILTERS_EXPORT TriangleSurface ToTriangleSurface(vtkPolyData* triangles);

// A point an edit inserted: a weighted mean of earlier points (input points,
// or points an earlier stage inserted), whose data it interpolates.
struct InsertedPoint
{
  std::vector<vtkIdType> From;
  std::vector<double> Weights;
};

// An edited surface, in one index space through every stage of an edit: the
// input's points (some moved), then the inserted ones; every triangle with
// the input triangle it lies in (-1: new), and optionally the input
// triangle whose cell data a new one takes (empty: SourceTriangle).
struct EditedSurface
{
  std::vector<Point3> Points;
  std::vector<InsertedPoint> Inserted; // Points[input point count + k] is Inserted[k]
  std::vector<Triangle> Triangles;
  std::vector<vtkIdType> SourceTriangle;
  std::vector<vtkIdType> CellDataFrom;
};

// The triangles for which keep[t] is true, with only the points they use
// (double precision, so that moved points stay exactly where the edit put
// them), `input`'s point and cell data, vtkOriginalPointIds (-1 on inserted
// points) and vtkOriginalCellIds. `pointIdInPart`, if given, receives each
// edited-surface point's id in the part (-1: not in it).
VIRTUALINTERVENTIONFILTERS_EXPORT vtkSmartPointer<vtkPolyData> MakeSurfacePart(vtkPolyData* input,
  const EditedSurface& surface, const std::vector<char>& keep, std::vector<vtkIdType>* pointIdInPart = nullptr);

} // namespace vi

#endif
