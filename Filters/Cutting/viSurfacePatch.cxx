#include "viSurfacePatch.h"

#include <algorithm>

namespace vi
{

SurfacePatch::SurfacePatch(
  std::vector<Point3>& points, const std::vector<Triangle>& triangles, const Point3& center, double radius)
  : EditedPoints(points)
  , SlotOf(points.size(), -1)
{
  const double radius2 = radius * radius;
  auto inside = [&](vtkIdType v) { return (points[v] - center).squaredNorm() <= radius2; };
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const Triangle& tri = triangles[t];
    if (inside(tri[0]) || inside(tri[1]) || inside(tri[2]))
    {
      this->PatchTriangles.push_back(tri);
      this->SourceTriangles.push_back(static_cast<vtkIdType>(t));
    }
  }
  // Stars sized before they are filled: one allocation per vertex.
  std::vector<int> starSize;
  for (const Triangle& tri : this->PatchTriangles)
  {
    for (vtkIdType v : tri)
    {
      if (this->SlotOf[v] < 0)
      {
        this->SlotOf[v] = static_cast<int>(starSize.size());
        this->Vertices.push_back(v);
        starSize.push_back(0);
      }
      ++starSize[this->SlotOf[v]];
    }
  }
  this->Stars.resize(starSize.size());
  this->Complete.resize(starSize.size());
  for (std::size_t slot = 0; slot < starSize.size(); ++slot)
  {
    this->Stars[slot].reserve(starSize[slot]);
    this->Complete[slot] = inside(this->Vertices[slot]);
  }
  for (std::size_t t = 0; t < this->PatchTriangles.size(); ++t)
  {
    for (vtkIdType v : this->PatchTriangles[t])
    {
      this->Stars[this->SlotOf[v]].push_back(static_cast<int>(t));
    }
  }
}

int SurfacePatch::AddTriangle(const Triangle& triangle, vtkIdType source)
{
  const int t = static_cast<int>(this->PatchTriangles.size());
  this->PatchTriangles.push_back(triangle);
  this->SourceTriangles.push_back(source);
  for (vtkIdType v : triangle)
  {
    this->StarOf(v).push_back(t);
  }
  this->Log.push_back({ Edit::AddedTriangle, t, {} });
  return t;
}

void SurfacePatch::ReplaceTriangle(int t, const Triangle& triangle)
{
  this->Log.push_back({ Edit::ReplacedTriangle, t, this->PatchTriangles[t] });
  this->Relink(t, this->PatchTriangles[t], triangle);
}

vtkIdType SurfacePatch::AddVertex(const Point3& position)
{
  const vtkIdType v = static_cast<vtkIdType>(this->EditedPoints.size());
  this->EditedPoints.push_back(position);
  this->SlotOf.push_back(-1);
  this->StarOf(v);
  this->Complete[this->SlotOf[v]] = 1;
  this->Log.push_back({ Edit::AddedVertex, static_cast<int>(v), {} });
  return v;
}

void SurfacePatch::MoveVertex(vtkIdType v, const Point3& position)
{
  this->Moves.emplace_back(v, this->EditedPoints[v]);
  this->Log.push_back({ Edit::MovedVertex, static_cast<int>(this->Moves.size() - 1), {} });
  this->EditedPoints[v] = position;
}

void SurfacePatch::Undo(std::size_t checkpoint)
{
  while (this->Log.size() > checkpoint)
  {
    const Edit edit = this->Log.back();
    this->Log.pop_back();
    switch (edit.Kind)
    {
      case Edit::AddedTriangle:
        for (vtkIdType v : this->PatchTriangles[edit.Index])
        {
          std::vector<int>& star = this->StarOf(v);
          star.erase(std::remove(star.begin(), star.end(), edit.Index), star.end());
        }
        this->PatchTriangles.pop_back();
        this->SourceTriangles.pop_back();
        break;
      case Edit::ReplacedTriangle:
        this->Relink(edit.Index, this->PatchTriangles[edit.Index], edit.Old);
        break;
      case Edit::AddedVertex:
        // Edits are undone latest first, so the added vertex is the last
        // point and holds the last slot.
        this->EditedPoints.pop_back();
        this->SlotOf.pop_back();
        this->Stars.pop_back();
        this->Complete.pop_back();
        this->Vertices.pop_back();
        break;
      case Edit::MovedVertex:
        this->EditedPoints[this->Moves[edit.Index].first] = this->Moves[edit.Index].second;
        this->Moves.pop_back();
        break;
    }
  }
}

bool SurfacePatch::HasEdge(vtkIdType a, vtkIdType b) const
{
  for (int s : this->Star(a))
  {
    const Triangle& tri = this->PatchTriangles[s];
    if (tri[0] == b || tri[1] == b || tri[2] == b)
    {
      return true;
    }
  }
  return false;
}

std::vector<int>& SurfacePatch::StarOf(vtkIdType v)
{
  if (this->SlotOf[v] < 0)
  {
    this->SlotOf[v] = static_cast<int>(this->Stars.size());
    this->Stars.emplace_back();
    this->Complete.push_back(0);
    this->Vertices.push_back(v);
  }
  return this->Stars[this->SlotOf[v]];
}

void SurfacePatch::Relink(int t, const Triangle& from, const Triangle& to)
{
  for (vtkIdType v : from)
  {
    std::vector<int>& star = this->StarOf(v);
    star.erase(std::remove(star.begin(), star.end(), t), star.end());
  }
  for (vtkIdType v : to)
  {
    this->StarOf(v).push_back(t);
  }
  this->PatchTriangles[t] = to;
}

double SampledMeanEdgeLength(const std::vector<Point3>& points, const std::vector<Triangle>& triangles)
{
  const std::size_t step = std::max<std::size_t>(1, triangles.size() / 2000);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t t = 0; t < triangles.size(); t += step)
  {
    const Triangle& tri = triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      sum += (points[tri[k]] - points[tri[(k + 1) % 3]]).norm();
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

} // namespace vi
