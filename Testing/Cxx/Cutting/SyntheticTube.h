// A tube of regular rings, open at both ends, whose vertices, triangles and
// adjacencies are known by formula: the patch and trace tests assert exact
// counts and indices against it instead of "no crash" on a phantom.
#ifndef SyntheticTube_h
#define SyntheticTube_h

#include "viTypes.h"

#include <cmath>
#include <vector>

namespace vitest
{

// `columns` vertices around each of `rings` rings of radius `radius`, ring j
// at z = j * spacing, column i at angle 2 pi i / columns. Vertex (i, j) has
// id j * columns + i. The quad from (i, j) to (i + 1, j + 1) is triangles
// 2q = ((i, j), (i + 1, j), (i + 1, j + 1)) and 2q + 1 = ((i, j), (i + 1, j + 1),
// (i, j + 1)), q = j * columns + i, facing outwards.
struct SyntheticTube
{
  int Columns = 0;
  int Rings = 0;
  std::vector<vi::Point3> Points;
  std::vector<vi::Triangle> Triangles;

  vtkIdType Vertex(int i, int j) const { return static_cast<vtkIdType>(j * this->Columns + (i % this->Columns)); }
  int Ring(vtkIdType v) const { return static_cast<int>(v / this->Columns); }
  int Column(vtkIdType v) const { return static_cast<int>(v % this->Columns); }
  int Quad(int i, int j) const { return j * this->Columns + ((i + this->Columns) % this->Columns); }
};

inline SyntheticTube MakeSyntheticTube(int columns, int rings, double radius, double spacing)
{
  SyntheticTube tube;
  tube.Columns = columns;
  tube.Rings = rings;
  for (int j = 0; j < rings; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const double angle = 2.0 * vi::Pi * i / columns;
      tube.Points.emplace_back(radius * std::cos(angle), radius * std::sin(angle), j * spacing);
    }
  }
  for (int j = 0; j + 1 < rings; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const vtkIdType a = tube.Vertex(i, j), b = tube.Vertex(i + 1, j), c = tube.Vertex(i + 1, j + 1),
                      d = tube.Vertex(i, j + 1);
      tube.Triangles.push_back({ a, b, c });
      tube.Triangles.push_back({ a, c, d });
    }
  }
  return tube;
}

} // namespace vitest

#endif
