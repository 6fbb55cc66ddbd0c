#include "viVoxelModel.h"

#include <algorithm>

namespace vi
{
namespace
{
std::string TooManyVoxels(const VoxelModel& model)
{
  double voxels = 1.0;
  for (int d = 0; d < 3; ++d)
  {
    voxels *= model.Dims[d];
  }
  return "VoxelSize " + std::to_string(model.Frame.Spacing) + " would need " + std::to_string(voxels) +
    " voxels; use a larger VoxelSize.";
}

// Whether the column through (i, j) meets the triangle `v` (in grid
// coordinates, with its signed xy area), and at which weights of its
// vertices. Edge functions, oriented so that inside is positive; a column
// on an edge belongs to the triangle only for "top-left" edges, so that
// exactly one of the triangles there counts it.
bool ColumnMeetsTriangle(const Point3 v[3], double area, int i, int j, double w[3])
{
  for (int e = 0; e < 3; ++e)
  {
    const Point3& a = v[(e + 1) % 3];
    const Point3& b = v[(e + 2) % 3];
    double f = (b.x() - a.x()) * (j - a.y()) - (b.y() - a.y()) * (i - a.x());
    double dx = b.x() - a.x(), dy = b.y() - a.y();
    if (area < 0.0)
    {
      f = -f;
      dx = -dx;
      dy = -dy;
    }
    const bool topLeft = dy > 0.0 || (dy == 0.0 && dx < 0.0);
    if (!(f > 0.0 || (f == 0.0 && topLeft)))
    {
      return false;
    }
    w[e] = f;
  }
  return true;
}

// The heights, in grid coordinates, where rays along z through the voxel
// columns cross the closed surface, sorted: a voxel centre is inside
// between alternate crossings. A watertight surface gives an even number
// of crossings (see ColumnMeetsTriangle).
std::vector<std::vector<double>> ColumnCrossings(const TriangleSurface& closed, const VoxelModel& model)
{
  const int nx = model.Dims[0], ny = model.Dims[1];
  std::vector<std::vector<double>> crossings(static_cast<std::size_t>(nx) * ny);
  for (const Triangle& triangle : closed.Triangles)
  {
    Point3 v[3];
    for (int k = 0; k < 3; ++k)
    {
      v[k] = model.Frame.ToGrid(closed.Points[triangle[k]]);
    }
    const double area = (v[1].x() - v[0].x()) * (v[2].y() - v[0].y()) - (v[2].x() - v[0].x()) * (v[1].y() - v[0].y());
    if (area == 0.0)
    {
      continue; // seen edge-on from the rays
    }
    const int i0 = std::max(0, static_cast<int>(std::ceil(std::min({ v[0].x(), v[1].x(), v[2].x() }))));
    const int i1 = std::min(nx - 1, static_cast<int>(std::floor(std::max({ v[0].x(), v[1].x(), v[2].x() }))));
    const int j0 = std::max(0, static_cast<int>(std::ceil(std::min({ v[0].y(), v[1].y(), v[2].y() }))));
    const int j1 = std::min(ny - 1, static_cast<int>(std::floor(std::max({ v[0].y(), v[1].y(), v[2].y() }))));
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        double w[3];
        if (ColumnMeetsTriangle(v, area, i, j, w))
        {
          const double sum = w[0] + w[1] + w[2];
          const double z = (w[0] * v[0].z() + w[1] * v[1].z() + w[2] * v[2].z()) / sum;
          crossings[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j].push_back(z);
        }
      }
    }
  }
  for (std::vector<double>& z : crossings)
  {
    std::sort(z.begin(), z.end());
  }
  return crossings;
}

// The voxels just past the openings, where the vessel would go on: within
// the rim's reach of the axis, less than that reach outside the plane.
std::vector<Voxel> VoxelsPastOpenings(const std::vector<GridOpening>& openings, const VoxelModel& model)
{
  std::vector<Voxel> open;
  for (const GridOpening& opening : openings)
  {
    const int reach = static_cast<int>(std::ceil(opening.Reach)) + 1;
    const Voxel c = model.Nearest(opening.Centroid);
    for (int k = c[2] - reach; k <= c[2] + reach; ++k)
      for (int j = c[1] - reach; j <= c[1] + reach; ++j)
        for (int i = c[0] - reach; i <= c[0] + reach; ++i)
        {
          const Voxel v{ i, j, k };
          if (!model.InGrid(v))
          {
            continue;
          }
          double height, radial;
          opening.Place(v, height, radial);
          if (height <= 0.0 && height > -opening.Reach && radial < opening.Reach)
          {
            open.push_back(v);
          }
        }
  }
  return open;
}

// Calls visit(i, j, k0, k1) for every run of voxels k0..k1 of column `c`
// between alternate crossings.
template <typename Visit>
void EachRun(const VoxelModel& model, const std::vector<std::vector<double>>& crossings, std::size_t c, Visit&& visit)
{
  const int nx = model.Dims[0], nz = model.Dims[2];
  const std::vector<double>& z = crossings[c];
  for (std::size_t r = 0; r + 1 < z.size(); r += 2)
  {
    const int k0 = std::max(0, static_cast<int>(std::ceil(z[r])));
    const int k1 = std::min(nz - 1, static_cast<int>(std::floor(z[r + 1])));
    if (k0 <= k1)
    {
      visit(static_cast<int>(c % nx), static_cast<int>(c / nx), k0, k1);
    }
  }
}

// Which bricks of the grid hold a voxel that is not wall.
std::vector<std::uint8_t> UsedBricks(
  const VoxelModel& model, const std::vector<std::vector<double>>& crossings, const std::vector<Voxel>& open)
{
  std::size_t bricks = 1;
  for (int d = 0; d < 3; ++d)
  {
    bricks *= model.Bricks[d];
  }
  std::vector<std::uint8_t> used(bricks, 0);
  for (std::size_t c = 0; c < crossings.size(); ++c)
  {
    EachRun(model, crossings, c, [&](int i, int j, int k0, int k1) {
      for (int k = k0 & ~(VoxelModel::BrickSide - 1); k <= k1; k += VoxelModel::BrickSide)
      {
        used[model.BrickIndex({ i, j, k })] = 1;
      }
    });
  }
  for (const Voxel& v : open)
  {
    used[model.BrickIndex(v)] = 1;
  }
  return used;
}
} // namespace

bool PlaceGrid(const TriangleSurface& closed, double voxelSize, VoxelModel& model, std::string& error)
{
  // The bounds of every point, used or not, as vtkPolyData gives them.
  Point3 low = Point3::Constant(std::numeric_limits<double>::infinity());
  Point3 high = -low;
  for (const Point3& p : closed.Points)
  {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  model.Frame.Corner = low;
  model.Frame.Spacing = voxelSize;
  double voxels = 1.0;
  for (int d = 0; d < 3; ++d)
  {
    model.Dims[d] = static_cast<int>(std::ceil((high[d] - low[d]) / voxelSize)) + 5;
    voxels *= model.Dims[d];
  }
  if (voxels > 4.0e8)
  {
    error = TooManyVoxels(model);
    return false;
  }
  return true;
}

std::vector<GridOpening> OpeningsOnGrid(
  const TriangleSurface& surface, const OpeningsResult& openings, const GridFrame& frame)
{
  std::vector<GridOpening> ends(openings.Openings.size());
  for (std::size_t o = 0; o < ends.size(); ++o)
  {
    ends[o].Centroid = frame.ToGrid(openings.Openings[o].Rim.Centroid);
    // Rounded too, for the same heights above the opening in every unit.
    const Point3& normal = openings.Openings[o].OutwardNormal;
    for (int d = 0; d < 3; ++d)
    {
      ends[o].OutwardNormal[d] = GridFrame::Snap(normal[d], 1.0 / (1 << 30));
    }
    for (vtkIdType id : openings.Openings[o].Rim.PointIds)
    {
      ends[o].Reach = std::max(ends[o].Reach, (frame.ToGrid(surface.Points[id]) - ends[o].Centroid).norm());
    }
  }
  return ends;
}

bool StoreVoxels(const TriangleSurface& closed, const std::vector<GridOpening>& openings, VoxelModel& model,
  std::string& error)
{
  const std::vector<std::vector<double>> crossings = ColumnCrossings(closed, model);
  const std::vector<Voxel> open = VoxelsPastOpenings(openings, model);
  for (int d = 0; d < 3; ++d)
  {
    model.Bricks[d] = (model.Dims[d] + VoxelModel::BrickSide - 1) / VoxelModel::BrickSide;
  }
  const std::vector<std::uint8_t> used = UsedBricks(model, crossings, open);
  const std::size_t stored = std::count(used.begin(), used.end(), 1);
  if (stored * VoxelModel::BrickVoxels >= VoxelModel::StoredLimit)
  {
    error = TooManyVoxels(model);
    return false;
  }
  model.BrickAt.assign(used.size(), VoxelModel::NoBrick);
  model.BrickOrigin.clear();
  model.BrickOrigin.reserve(stored);
  for (std::size_t b = 0; b < used.size(); ++b)
  {
    if (used[b])
    {
      model.BrickAt[b] = static_cast<std::uint32_t>(model.BrickOrigin.size());
      const int bi = static_cast<int>(b % model.Bricks[0]);
      const int bj = static_cast<int>((b / model.Bricks[0]) % model.Bricks[1]);
      const int bk = static_cast<int>(b / (static_cast<std::size_t>(model.Bricks[0]) * model.Bricks[1]));
      model.BrickOrigin.push_back(
        { bi * VoxelModel::BrickSide, bj * VoxelModel::BrickSide, bk * VoxelModel::BrickSide });
    }
  }
  model.Flags.assign(stored * VoxelModel::BrickVoxels, 0);
  for (std::size_t c = 0; c < crossings.size(); ++c)
  {
    EachRun(model, crossings, c, [&](int i, int j, int k0, int k1) {
      for (int k = k0; k <= k1; ++k)
      {
        model.Flags[model.Find({ i, j, k })] = VoxelModel::Open | VoxelModel::Lumen;
      }
    });
  }
  for (const Voxel& v : open)
  {
    model.Flags[model.Find(v)] |= VoxelModel::Open;
  }
  return true;
}

} // namespace vi
