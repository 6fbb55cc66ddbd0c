#include "viCenterlineExtraction.h"

#include <vtkCellArray.h>
#include <vtkGenericCell.h>
#include <vtkPolyData.h>
#include <vtkPoints.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <thread>

namespace vi
{

double MeanEdgeLength(vtkPolyData* surface)
{
  double sum = 0.0;
  vtkIdType count = 0;
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  vtkCellArray* polys = surface->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    for (vtkIdType k = 0; k < npts; ++k)
    {
      Point3 a, b;
      surface->GetPoint(pts[k], a.data());
      surface->GetPoint(pts[(k + 1) % npts], b.data());
      sum += (a - b).norm();
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

double DefaultCenterlineVoxelSize(vtkPolyData* surface)
{
  return MeanEdgeLength(surface);
}

std::vector<Point3> SampleCubicBSpline(const std::vector<Point3>& control, std::size_t samples)
{
  const std::size_t n = control.size();
  std::vector<Point3> curve;
  if (n < 4)
  {
    // Too few for a cubic: the control polygon itself.
    return control;
  }
  // Clamped knots 0,0,0,0,1,...,n-4,n-3,n-3,n-3,n-3.
  std::vector<double> knots(n + 4);
  for (std::size_t i = 0; i < knots.size(); ++i)
  {
    knots[i] = static_cast<double>(std::clamp<long>(static_cast<long>(i) - 3, 0, static_cast<long>(n) - 3));
  }
  const double end = static_cast<double>(n - 3);
  samples = std::max<std::size_t>(samples, 2);
  for (std::size_t s = 0; s < samples; ++s)
  {
    const double u = end * s / (samples - 1);
    std::size_t k = std::min<std::size_t>(3 + static_cast<std::size_t>(u), n - 1);
    Point3 d[4];
    for (int j = 0; j < 4; ++j)
    {
      d[j] = control[k - 3 + j];
    }
    // de Boor's recursion.
    for (int r = 1; r <= 3; ++r)
    {
      for (int j = 3; j >= r; --j)
      {
        const std::size_t i = k - 3 + j;
        const double denominator = knots[i + 4 - r] - knots[i];
        const double alpha = denominator > 0.0 ? (u - knots[i]) / denominator : 0.0;
        d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
      }
    }
    curve.push_back(d[3]);
  }
  curve.front() = control.front();
  curve.back() = control.back();
  return curve;
}

namespace
{
constexpr float Infinity = std::numeric_limits<float>::infinity();

// A voxel grid over the model: index = i + nx * (j + ny * k).
struct Grid
{
  int Dims[3] = { 0, 0, 0 };
  Point3 Origin = Point3::Zero();
  double Spacing = 1.0;
  std::size_t Size() const { return static_cast<std::size_t>(Dims[0]) * Dims[1] * Dims[2]; }
  std::size_t Index(int i, int j, int k) const
  {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(Dims[0]) * (j + static_cast<std::size_t>(Dims[1]) * k);
  }
  void Ijk(std::size_t index, int& i, int& j, int& k) const
  {
    i = static_cast<int>(index % Dims[0]);
    j = static_cast<int>((index / Dims[0]) % Dims[1]);
    k = static_cast<int>(index / (static_cast<std::size_t>(Dims[0]) * Dims[1]));
  }
  Point3 Center(std::size_t index) const
  {
    int i, j, k;
    Ijk(index, i, j, k);
    return Origin + Spacing * Point3(i, j, k);
  }
  bool Inside(int i, int j, int k) const
  {
    return i >= 0 && j >= 0 && k >= 0 && i < Dims[0] && j < Dims[1] && k < Dims[2];
  }
};

// 1 inside the closed surface, 0 outside: rays along z through the voxel
// columns, filled between alternate crossings. A column through an edge or
// vertex is counted by exactly one of the triangles there (half-open edge
// rule), so a watertight surface gives an even number of crossings.
std::vector<std::uint8_t> Voxelize(vtkPolyData* closed, const Grid& grid)
{
  const int nx = grid.Dims[0], ny = grid.Dims[1], nz = grid.Dims[2];
  std::vector<std::vector<double>> crossings(static_cast<std::size_t>(nx) * ny);
  vtkPoints* points = closed->GetPoints();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  vtkCellArray* polys = closed->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    Point3 v[3];
    for (int k = 0; k < 3; ++k)
    {
      points->GetPoint(pts[k], v[k].data());
      v[k] = (v[k] - grid.Origin) / grid.Spacing; // in voxel units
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
        // Edge functions, oriented so that inside is positive; a point on
        // an edge belongs to the triangle only for "top-left" edges.
        double w[3];
        bool inside = true;
        for (int e = 0; e < 3 && inside; ++e)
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
          inside = f > 0.0 || (f == 0.0 && topLeft);
          w[e] = f;
        }
        if (!inside)
        {
          continue;
        }
        const double sum = w[0] + w[1] + w[2];
        const double z = (w[0] * v[0].z() + w[1] * v[1].z() + w[2] * v[2].z()) / sum;
        crossings[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j].push_back(z);
      }
    }
  }
  std::vector<std::uint8_t> inside(grid.Size(), 0);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      std::vector<double>& z = crossings[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j];
      std::sort(z.begin(), z.end());
      for (std::size_t c = 0; c + 1 < z.size(); c += 2)
      {
        const int k0 = std::max(0, static_cast<int>(std::ceil(z[c])));
        const int k1 = std::min(nz - 1, static_cast<int>(std::floor(z[c + 1])));
        for (int k = k0; k <= k1; ++k)
        {
          inside[grid.Index(i, j, k)] = 1;
        }
      }
    }
  }
  return inside;
}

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

// Squared distance, in voxels, from every voxel to the nearest wall voxel
// centre (0 on the wall). Lines without a voxel off the wall are all zero
// and skipped: most of the grid around a vessel is wall.
std::vector<float> SquaredWallDistance(const std::vector<std::uint8_t>& wall, const Grid& grid)
{
  const double far = 1.0e10; // beyond any squared distance on a grid of 1e4 voxels a side
  std::vector<double> field(wall.size());
  for (std::size_t i = 0; i < field.size(); ++i)
  {
    field[i] = wall[i] ? 0.0 : far;
  }
  // One pass along an axis: its lines are independent, so two threads take
  // half of them each.
  auto pass = [&field](std::size_t lines, std::size_t n, std::size_t stride,
                const std::function<std::size_t(std::size_t)>& firstOf) {
    auto work = [&](std::size_t begin, std::size_t end) {
      std::vector<double> line(n), d, z;
      std::vector<std::size_t> v;
      for (std::size_t l = begin; l < end; ++l)
      {
        const std::size_t first = firstOf(l);
        bool any = false;
        for (std::size_t q = 0; q < n; ++q)
        {
          line[q] = field[first + q * stride];
          any = any || line[q] > 0.0;
        }
        if (!any)
        {
          continue;
        }
        DistanceTransform1D(line, d, v, z);
        for (std::size_t q = 0; q < n; ++q)
        {
          field[first + q * stride] = line[q];
        }
      }
    };
    std::thread half(work, 0, lines / 2);
    work(lines / 2, lines);
    half.join();
  };
  const std::size_t nx = grid.Dims[0], ny = grid.Dims[1], nz = grid.Dims[2];
  pass(ny * nz, nx, 1, [&](std::size_t l) { return grid.Index(0, static_cast<int>(l % ny), static_cast<int>(l / ny)); });
  pass(nx * nz, ny, nx, [&](std::size_t l) { return grid.Index(static_cast<int>(l % nx), 0, static_cast<int>(l / nx)); });
  pass(nx * ny, nz, nx * ny, [&](std::size_t l) { return grid.Index(static_cast<int>(l % nx), static_cast<int>(l / nx), 0); });
  return std::vector<float>(field.begin(), field.end());
}

// First-order fast marching of the arrival time from the seeded voxels
// through the inside ones. The front moves at the squared wall distance (at
// least a quarter voxel squared), so it runs fastest along the middle of
// the lumen, and the minimal paths keep to it.
std::vector<float> MarchFrom(const std::vector<std::size_t>& seeds, const std::vector<std::uint8_t>& inside,
  const std::vector<float>& wall2, const Grid& grid)
{
  std::vector<float> t(inside.size(), Infinity);
  std::vector<std::uint8_t> known(inside.size(), 0);
  // Grids stay below 2^32 voxels (see the size limit), so an entry packs
  // into eight bytes.
  using Entry = std::pair<float, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> trial;
  for (std::size_t index : seeds)
  {
    t[index] = 0.0f;
    trial.emplace(0.0f, static_cast<std::uint32_t>(index));
  }
  const std::size_t stride[3] = { 1, static_cast<std::size_t>(grid.Dims[0]),
    static_cast<std::size_t>(grid.Dims[0]) * grid.Dims[1] };
  while (!trial.empty())
  {
    const auto [time, index] = trial.top();
    trial.pop();
    if (known[index] || time > t[index])
    {
      continue;
    }
    known[index] = 1;
    int ijk[3];
    grid.Ijk(index, ijk[0], ijk[1], ijk[2]);
    for (int axis = 0; axis < 3; ++axis)
    {
      for (int step : { -1, 1 })
      {
        if (ijk[axis] + step < 0 || ijk[axis] + step >= grid.Dims[axis])
        {
          continue;
        }
        const std::size_t n = step < 0 ? index - stride[axis] : index + stride[axis];
        if (!inside[n] || known[n])
        {
          continue;
        }
        // The smallest known value along each axis, in increasing order.
        int nijk[3];
        grid.Ijk(n, nijk[0], nijk[1], nijk[2]);
        float a[3];
        for (int b = 0; b < 3; ++b)
        {
          a[b] = Infinity;
          if (nijk[b] > 0 && known[n - stride[b]])
          {
            a[b] = t[n - stride[b]];
          }
          if (nijk[b] + 1 < grid.Dims[b] && known[n + stride[b]])
          {
            a[b] = std::min(a[b], t[n + stride[b]]);
          }
        }
        std::sort(a, a + 3);
        // Solve sum (T - a_i)^2 = (1 / speed)^2 over the a_i below T.
        const float h = 1.0f / std::max(wall2[n], 0.25f);
        float value = a[0] + h;
        for (int used = 2; used <= 3; ++used)
        {
          if (value <= a[used - 1])
          {
            break;
          }
          float sum = 0.0f, sum2 = 0.0f;
          for (int i = 0; i < used; ++i)
          {
            sum += a[i];
            sum2 += a[i] * a[i];
          }
          const float discriminant = sum * sum - used * (sum2 - h * h);
          if (discriminant < 0.0f)
          {
            break;
          }
          value = (sum + std::sqrt(discriminant)) / used;
        }
        if (value < t[n])
        {
          t[n] = value;
          trial.emplace(value, static_cast<std::uint32_t>(n));
        }
      }
    }
  }
  return t;
}

// The voxel offsets of the 26-neighbourhood.
const std::vector<std::array<int, 3>>& Neighbourhood26()
{
  static const std::vector<std::array<int, 3>> offsets = [] {
    std::vector<std::array<int, 3>> o;
    for (int k = -1; k <= 1; ++k)
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i)
          if (i || j || k)
            o.push_back({ i, j, k });
    return o;
  }();
  return offsets;
}

std::size_t NearestVoxel(const Grid& grid, const Point3& p)
{
  const Point3 local = (p - grid.Origin) / grid.Spacing;
  return grid.Index(std::clamp(static_cast<int>(std::lround(local.x())), 0, grid.Dims[0] - 1),
    std::clamp(static_cast<int>(std::lround(local.y())), 0, grid.Dims[1] - 1),
    std::clamp(static_cast<int>(std::lround(local.z())), 0, grid.Dims[2] - 1));
}

// Everything the path steps need of the voxelized model.
struct VoxelModel
{
  Grid Voxels;
  std::vector<std::uint8_t> Inside;
  std::vector<float> Wall2;   // squared distance to the wall, in voxels
  std::vector<float> Arrival; // minimal-cost arrival time from the inlet
  // Scratch for the cross-section walks: the walk that last visited a voxel.
  mutable std::vector<std::uint32_t> VisitedBy;
  mutable std::uint32_t Walk = 0;
};

// Steepest descent of the arrival time from `start` to the inlet: the
// minimal path, which keeps to the middle of the lumen.
std::vector<std::size_t> DescendToInlet(const VoxelModel& model, std::size_t start)
{
  const Grid& grid = model.Voxels;
  std::vector<std::size_t> voxels{ start };
  std::size_t current = start;
  while (model.Arrival[current] > 0.0f)
  {
    int i, j, k;
    grid.Ijk(current, i, j, k);
    std::size_t next = current;
    for (const auto& o : Neighbourhood26())
    {
      if (grid.Inside(i + o[0], j + o[1], k + o[2]))
      {
        const std::size_t n = grid.Index(i + o[0], j + o[1], k + o[2]);
        if (model.Arrival[n] < model.Arrival[next])
        {
          next = n;
        }
      }
    }
    if (next == current)
    {
      break; // cannot happen on a fast-marching field without minima
    }
    current = next;
    voxels.push_back(current);
  }
  return voxels;
}

// The centroid of the lumen's cross-section through `p` perpendicular to
// `tangent` (the piece connected to p, sampled on the voxels within about
// half a voxel of the plane), projected onto that plane; p itself when the
// section is no disc: larger than the disc of its deepest point's wall
// distance, as where it takes in two branches.
Point3 CrossSectionCentre(const VoxelModel& model, const Point3& p, const Point3& tangent, double reach)
{
  const Grid& grid = model.Voxels;
  const std::size_t start = NearestVoxel(grid, p);
  if (!model.Inside[start])
  {
    return p;
  }
  const double halfThickness = 0.75 * grid.Spacing;
  if (model.VisitedBy.size() != model.Inside.size())
  {
    model.VisitedBy.assign(model.Inside.size(), 0);
  }
  const std::uint32_t walk = ++model.Walk;
  model.VisitedBy[start] = walk;
  std::vector<std::size_t> stack{ start };
  Point3 sum = Point3::Zero();
  std::size_t count = 0;
  float deepest2 = 0.0f;
  while (!stack.empty())
  {
    const std::size_t index = stack.back();
    stack.pop_back();
    const Point3 c = grid.Center(index);
    sum += c;
    ++count;
    deepest2 = std::max(deepest2, model.Wall2[index]);
    int i, j, k;
    grid.Ijk(index, i, j, k);
    for (const auto& o : Neighbourhood26())
    {
      if (!grid.Inside(i + o[0], j + o[1], k + o[2]))
      {
        continue;
      }
      const std::size_t n = grid.Index(i + o[0], j + o[1], k + o[2]);
      if (!model.Inside[n] || model.VisitedBy[n] == walk)
      {
        continue;
      }
      const Point3 c2 = grid.Center(n);
      if (std::abs((c2 - p).dot(tangent)) <= halfThickness && (c2 - p).norm() <= reach)
      {
        model.VisitedBy[n] = walk;
        stack.push_back(n);
      }
    }
  }
  // The slab holds about 2 * halfThickness / spacing voxel layers.
  const double area = count * grid.Spacing * grid.Spacing * grid.Spacing / (2.0 * halfThickness);
  const double disc = M_PI * deepest2 * grid.Spacing * grid.Spacing;
  if (count == 0 || area > 1.5 * disc)
  {
    return p;
  }
  const Point3 centroid = sum / static_cast<double>(count);
  return centroid - (centroid - p).dot(tangent) * tangent;
}

} // namespace

CenterlineExtraction ExtractCenterlines(vtkPolyData* surface, const OpeningsResult& openings, std::size_t inlet,
  double voxelSize, const std::function<void(double)>& progress)
{
  auto report = [&progress](double f) {
    if (progress)
    {
      progress(f);
    }
  };
  CenterlineExtraction result;
  vtkSmartPointer<vtkPolyData> closed = CloseOpenings(surface, openings);

  // The grid, two voxels beyond the model on every side.
  VoxelModel model;
  Grid& grid = model.Voxels;
  double bounds[6];
  closed->GetBounds(bounds);
  grid.Spacing = voxelSize;
  double voxels = 1.0;
  for (int d = 0; d < 3; ++d)
  {
    grid.Origin[d] = bounds[2 * d] - 2.0 * voxelSize;
    grid.Dims[d] = static_cast<int>(std::ceil((bounds[2 * d + 1] - bounds[2 * d]) / voxelSize)) + 5;
    voxels *= grid.Dims[d];
  }
  if (voxels > 4.0e8)
  {
    result.Error = "VoxelSize " + std::to_string(voxelSize) + " would need " + std::to_string(voxels) +
      " voxels; use a larger VoxelSize.";
    return result;
  }
  model.Inside = Voxelize(closed, grid);
  report(0.2);

  // Where a voxel lies with respect to an opening: its height into the
  // vessel above the opening's plane, and its distance from the axis.
  std::vector<double> rimReach(openings.Openings.size(), 0.0);
  for (std::size_t o = 0; o < openings.Openings.size(); ++o)
  {
    for (vtkIdType id : openings.Openings[o].Rim.PointIds)
    {
      Point3 p;
      surface->GetPoint(id, p.data());
      rimReach[o] = std::max(rimReach[o], (p - openings.Openings[o].Rim.Centroid).norm());
    }
  }
  auto placeAt = [&](std::size_t o, std::size_t index, double& height, double& radial) {
    const Opening& opening = openings.Openings[o];
    const Point3 offset = grid.Center(index) - opening.Rim.Centroid;
    height = -offset.dot(opening.OutwardNormal);
    radial = (offset + height * opening.OutwardNormal).norm();
  };

  // The wall is what is outside, except just past an opening, where the
  // vessel would go on: the closing caps are no wall.
  std::vector<std::uint8_t> wall(model.Inside.size());
  for (std::size_t index = 0; index < wall.size(); ++index)
  {
    wall[index] = model.Inside[index] ? 0 : 1;
  }
  for (std::size_t o = 0; o < openings.Openings.size(); ++o)
  {
    const Point3 centre = openings.Openings[o].Rim.Centroid;
    const int reach = static_cast<int>(std::ceil(rimReach[o] / voxelSize)) + 1;
    int ci, cj, ck;
    grid.Ijk(NearestVoxel(grid, centre), ci, cj, ck);
    for (int k = ck - reach; k <= ck + reach; ++k)
      for (int j = cj - reach; j <= cj + reach; ++j)
        for (int i = ci - reach; i <= ci + reach; ++i)
        {
          if (!grid.Inside(i, j, k))
          {
            continue;
          }
          const std::size_t index = grid.Index(i, j, k);
          double height, radial;
          placeAt(o, index, height, radial);
          if (height <= 0.0 && height > -rimReach[o] && radial < rimReach[o])
          {
            wall[index] = 0;
          }
        }
  }
  model.Wall2 = SquaredWallDistance(wall, grid);
  report(0.35);

  // Seeds: the inside voxels within a voxel of the inlet's disc.
  const Opening& in = openings.Openings[inlet];
  std::vector<std::size_t> seeds;
  for (std::size_t index = 0; index < model.Inside.size(); ++index)
  {
    if (!model.Inside[index])
    {
      continue;
    }
    double height, radial;
    placeAt(inlet, index, height, radial);
    if (height <= voxelSize && radial <= rimReach[inlet] + voxelSize)
    {
      seeds.push_back(index);
    }
  }
  if (seeds.empty())
  {
    result.Error = "The inlet opening is too small for VoxelSize " + std::to_string(voxelSize) +
      "; use a smaller VoxelSize.";
    return result;
  }
  model.Arrival = MarchFrom(seeds, model.Inside, model.Wall2, grid);
  report(0.6);

  auto locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  locator->SetDataSet(surface);
  locator->BuildLocator();
  auto cell = vtkSmartPointer<vtkGenericCell>::New();
  auto wallDistance = [&](const Point3& p) {
    double closest[3];
    vtkIdType cellId = -1;
    int subId = 0;
    double distance2 = 0.0;
    locator->FindClosestPoint(p.data(), closest, cell, cellId, subId, distance2);
    return std::sqrt(distance2);
  };

  for (std::size_t o = 0; o < openings.Openings.size(); ++o)
  {
    if (o == inlet)
    {
      continue;
    }
    const Opening& out = openings.Openings[o];
    // Start from the reached voxel nearest to a point just inside the outlet.
    const Point3 probe = out.Rim.Centroid - voxelSize * out.OutwardNormal;
    std::size_t start = NearestVoxel(grid, probe);
    double bestDistance = std::numeric_limits<double>::infinity();
    int si, sj, sk;
    grid.Ijk(start, si, sj, sk);
    bool found = false;
    for (int dk = -3; dk <= 3; ++dk)
      for (int dj = -3; dj <= 3; ++dj)
        for (int di = -3; di <= 3; ++di)
        {
          if (!grid.Inside(si + di, sj + dj, sk + dk))
          {
            continue;
          }
          const std::size_t index = grid.Index(si + di, sj + dj, sk + dk);
          const double d = (grid.Center(index) - probe).norm();
          if (model.Arrival[index] != Infinity && d < bestDistance)
          {
            bestDistance = d;
            start = index;
            found = true;
          }
        }
    if (!found)
    {
      result.Error = "Outlet " + std::to_string(o) + " is not reached from the inlet at VoxelSize " +
        std::to_string(voxelSize) + "; use a smaller VoxelSize.";
      result.Paths.clear();
      return result;
    }
    const std::vector<std::size_t> descent = DescendToInlet(model, start);

    // Control points every two voxels along the minimal path, from the
    // inlet's centroid to the outlet's.
    std::vector<Point3> control{ in.Rim.Centroid };
    for (std::size_t i = descent.size(); i-- > 0;)
    {
      const Point3 p = grid.Center(descent[i]);
      if ((p - control.back()).norm() >= 2.0 * voxelSize && (p - out.Rim.Centroid).norm() >= 2.0 * voxelSize)
      {
        control.push_back(p);
      }
    }
    control.push_back(out.Rim.Centroid);

    // Centre every control point in its cross-section, three times (each
    // pass with the tangents of the last), by at most a third of the local
    // radius at a time.
    for (int pass = 0; pass < 3; ++pass)
    {
      std::vector<Point3> centred = control;
      for (std::size_t i = 1; i + 1 < control.size(); ++i)
      {
        const double radius = std::sqrt(model.Wall2[NearestVoxel(grid, control[i])]) * voxelSize;
        // The tangent over a chord of about a radius, so that the voxel
        // steps of the path do not tilt the section.
        const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(radius / (4.0 * voxelSize)), 1, 10);
        const Point3 chord = control[std::min(i + k, control.size() - 1)] - control[i >= k ? i - k : 0];
        const Point3 c = CrossSectionCentre(model, control[i], chord.normalized(), 1.6 * radius + 2.0 * voxelSize);
        const Point3 move = c - control[i];
        centred[i] = control[i] + std::min(1.0, radius / 3.0 / std::max(move.norm(), 1e-300)) * move;
      }
      control = std::move(centred);
    }

    CenterlinePath smooth;
    smooth.Points = SampleCubicBSpline(control, 8 * control.size());
    CenterlinePath path = ResamplePath(smooth, voxelSize);
    path.Radii.resize(path.Points.size());
    for (std::size_t i = 0; i < path.Points.size(); ++i)
    {
      path.Radii[i] = wallDistance(path.Points[i]);
    }
    result.Paths.push_back(std::move(path));
    report(0.6 + 0.4 * result.Paths.size() / (openings.Openings.size() - 1));
  }
  return result;
}

} // namespace vi
