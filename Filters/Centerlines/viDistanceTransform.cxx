#include "viDistanceTransform.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <limits>

namespace vi
{
namespace
{
// Felzenszwalb and Huttenlocher's 1D squared distance transform of `f` in
// place. "Far" is a large finite value, so that the parabola intersections
// need no special cases.
void DistanceTransform1D(std::vector<double>& f, std::vector<double>& d, std::vector<std::size_t>& v,
  std::vector<double>& z)
{
  const std::size_t n = f.size();
  d.resize(n);
  v.resize(n);
  z.resize(n + 1);
  std::size_t k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  auto intersection = [&f](std::size_t q, std::size_t p) {
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (double(q) - double(p)));
  };
  for (std::size_t q = 1; q < n; ++q)
  {
    double s = intersection(q, v[k]);
    while (s <= z[k]) // never at k = 0, where z is minus infinity
    {
      --k;
      s = intersection(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (std::size_t q = 0; q < n; ++q)
  {
    while (z[k + 1] < static_cast<double>(q))
    {
      ++k;
    }
    const double dq = static_cast<double>(q) - static_cast<double>(v[k]);
    d[q] = dq * dq + f[v[k]];
  }
  f.swap(d);
}

// The buffers of one thread.
struct LineScratch
{
  std::vector<double> F, D, Z, Sheet;
  std::vector<std::size_t> V;
  std::vector<std::size_t> Bricks;
};

// The 1D transform of a line of `n` values. Where the line is zero (wall)
// before its first non-zero value and after its last, those zeros stay, and
// the one next to each end is nearer than any beyond: only the part from
// there to there needs transforming, and an all-wall line none.
void TransformLine(double* line, std::size_t n, LineScratch& scratch)
{
  std::size_t first = 0;
  while (first < n && line[first] == 0.0)
  {
    ++first;
  }
  if (first == n)
  {
    return;
  }
  std::size_t last = n - 1;
  while (line[last] == 0.0)
  {
    --last;
  }
  const std::size_t lo = first > 0 ? first - 1 : 0;
  const std::size_t hi = std::min(last + 1, n - 1);
  scratch.F.assign(line + lo, line + hi + 1);
  DistanceTransform1D(scratch.F, scratch.D, scratch.V, scratch.Z);
  std::copy(scratch.F.begin(), scratch.F.end(), line + lo);
}

// One row of bricks along `axis`: its 8 x 8 lines copied into a dense
// buffer from the first stored brick to the last (with the wall voxel
// beyond each), transformed, copied back. Bricks not stored are wall.
void TransformBrickRow(
  const VoxelModel& model, int axis, std::size_t row, std::vector<float>& field, LineScratch& scratch)
{
  constexpr int side = VoxelModel::BrickSide;
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  const int length = model.Dims[axis];
  Voxel corner;
  corner[u] = static_cast<int>(row % model.Bricks[u]) * side;
  corner[w] = static_cast<int>(row / model.Bricks[u]) * side;
  std::vector<std::size_t>& bricks = scratch.Bricks; // stored bricks of the row, in order
  bricks.clear();
  for (int a = 0; a < length; a += side)
  {
    corner[axis] = a;
    const std::uint32_t brick = model.BrickAt[model.BrickIndex(corner)];
    if (brick != VoxelModel::NoBrick)
    {
      bricks.push_back(brick);
    }
  }
  if (bricks.empty())
  {
    return;
  }
  const int lo = std::max(model.BrickOrigin[bricks.front()][axis] - 1, 0);
  const int hi = std::min(model.BrickOrigin[bricks.back()][axis] + side, length - 1);
  const std::size_t width = hi - lo + 1;
  std::vector<double>& buffer = scratch.Sheet;
  buffer.assign(width * side * side, 0.0);
  auto eachVoxel = [&](auto&& visit) {
    for (std::size_t brick : bricks)
    {
      const Voxel& origin = model.BrickOrigin[brick];
      for (int local = 0; local < VoxelModel::BrickVoxels; ++local)
      {
        const Voxel v = model.At(brick * VoxelModel::BrickVoxels + local);
        if (model.InGrid(v))
        {
          const std::size_t line = (v[u] - origin[u]) + side * (v[w] - origin[w]);
          visit(buffer[line * width + (v[axis] - lo)], field[brick * VoxelModel::BrickVoxels + local]);
        }
      }
    }
  };
  eachVoxel([](double& b, float f) { b = f; });
  for (int line = 0; line < side * side; ++line)
  {
    TransformLine(buffer.data() + line * width, width, scratch);
  }
  eachVoxel([](double b, float& f) { f = static_cast<float>(b); });
}
} // namespace

std::vector<float> SquaredWallDistance(const VoxelModel& model)
{
  const float far = 1.0e10f; // beyond any squared distance on a grid of 1e4 voxels a side
  std::vector<float> field(model.Stored());
  for (std::size_t s = 0; s < field.size(); ++s)
  {
    field[s] = (model.Flags[s] & VoxelModel::Open) ? far : 0.0f;
  }
  vtkSMPThreadLocal<LineScratch> scratch;
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    const vtkIdType rows = static_cast<vtkIdType>(model.Bricks[u]) * model.Bricks[w];
    vtkSMPTools::For(0, rows, 1, [&](vtkIdType begin, vtkIdType end) {
      LineScratch& local = scratch.Local();
      for (vtkIdType row = begin; row < end; ++row)
      {
        TransformBrickRow(model, axis, static_cast<std::size_t>(row), field, local);
      }
    });
  }
  return field;
}

} // namespace vi
