#include "viCenterlineExtraction.h"

#include <vtkCellArray.h>
#include <vtkPolyData.h>
#include <vtkPoints.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>

namespace vi
{

double MeanEdgeLength(vtkPolyData* surface)
{
  double sum = 0.0;
  vtkIdType count = 0;
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  vtkPoints* points = surface->GetPoints();
  vtkCellArray* polys = surface->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    for (vtkIdType k = 0; k < npts; ++k)
    {
      Point3 a, b;
      points->GetPoint(pts[k], a.data());
      points->GetPoint(pts[(k + 1) % npts], b.data());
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
constexpr std::size_t None = std::numeric_limits<std::size_t>::max();
// Stored voxels have 32-bit indices, below the fast-marching sentinels.
constexpr std::size_t MarchStateLimit = std::numeric_limits<std::uint32_t>::max() - 2;
using Voxel = std::array<int, 3>;

// Grid coordinates put voxel (i, j, k) at the point (i, j, k), two voxels
// inside the grid's corner. Every grid decision is taken there, in voxels,
// so that the same surface in other units gives the same voxels and the
// same path, and lengths go back to the input's units only at the end.
// Coordinates are rounded to 2^-20 voxel: the units' rounding (about 1e-13
// voxel) then leaves them as they are, and a point that lies on a voxel
// plane in one unit, as flat ends cut square to an axis do at the
// bounding box, lies on it in every unit, instead of falling to either
// side by the rounding.
struct GridFrame
{
  static constexpr double Margin = 2.0; // voxels of wall around the model
  Point3 Corner = Point3::Zero();       // the model's bounding-box minimum
  double Spacing = 1.0;
  static double Snap(double x, double quantum) { return std::round(x / quantum) * quantum; }
  Point3 ToGrid(const Point3& p) const
  {
    const Point3 g = (p - Corner) / Spacing + Point3::Constant(Margin);
    return Point3(Snap(g.x(), Quantum), Snap(g.y(), Quantum), Snap(g.z(), Quantum));
  }
  Point3 ToWorld(const Point3& g) const { return Corner + (g - Point3::Constant(Margin)) * Spacing; }
  static constexpr double Quantum = 1.0 / (1 << 20);
};

// Flags of a stored voxel; a voxel that is not stored is wall.
constexpr std::uint8_t Open = 1;  // no wall: the lumen, or just past an opening
constexpr std::uint8_t Lumen = 2; // inside the closed surface

// The voxelized model. The lumen fills a few percent of its bounding box
// (3 % for the thoracic aorta), and on a virtual machine the page faults of
// dense grids took a third of the time, so values are stored only in the
// bricks of 8 x 8 x 8 voxels that hold a voxel that is not wall; a brick
// also keeps neighbouring voxels in neighbouring memory.
struct VoxelModel
{
  static constexpr int BrickBits = 3;
  static constexpr int BrickSide = 1 << BrickBits;
  static constexpr int BrickVoxels = BrickSide * BrickSide * BrickSide;
  static constexpr std::uint32_t NoBrick = std::numeric_limits<std::uint32_t>::max();

  int Dims[3] = { 0, 0, 0 };
  int Bricks[3] = { 0, 0, 0 };
  std::vector<std::uint32_t> BrickAt; // per brick of the grid: its stored brick, or NoBrick
  std::vector<Voxel> BrickOrigin;     // per stored brick: its first voxel
  // Per stored voxel: brick * BrickVoxels + i + 8 * (j + 8 * k) within it.
  std::vector<std::uint8_t> Flags;
  std::vector<float> Wall2;   // squared distance to the wall, in voxels
  std::vector<float> Arrival; // minimal-cost arrival time from the inlet

  std::size_t Stored() const { return Flags.size(); }
  bool InGrid(const Voxel& v) const
  {
    return v[0] >= 0 && v[1] >= 0 && v[2] >= 0 && v[0] < Dims[0] && v[1] < Dims[1] && v[2] < Dims[2];
  }
  std::size_t BrickIndex(const Voxel& v) const
  {
    return static_cast<std::size_t>(v[0] >> BrickBits) +
      static_cast<std::size_t>(Bricks[0]) *
      (static_cast<std::size_t>(v[1] >> BrickBits) + static_cast<std::size_t>(Bricks[1]) * (v[2] >> BrickBits));
  }
  std::size_t Find(const Voxel& v) const
  {
    if (!InGrid(v))
    {
      return None;
    }
    const std::uint32_t brick = BrickAt[BrickIndex(v)];
    if (brick == NoBrick)
    {
      return None;
    }
    constexpr int mask = BrickSide - 1;
    return static_cast<std::size_t>(brick) * BrickVoxels +
      ((v[0] & mask) | ((v[1] & mask) << BrickBits) | ((v[2] & mask) << (2 * BrickBits)));
  }
  Voxel At(std::size_t s) const
  {
    const Voxel& origin = BrickOrigin[s / BrickVoxels];
    const int local = static_cast<int>(s % BrickVoxels);
    constexpr int mask = BrickSide - 1;
    return { origin[0] + (local & mask), origin[1] + ((local >> BrickBits) & mask), origin[2] + (local >> (2 * BrickBits)) };
  }
  bool InLumen(std::size_t s) const { return s != None && (Flags[s] & Lumen); }
  float Wall2At(const Voxel& v) const
  {
    const std::size_t s = Find(v);
    return s == None ? 0.0f : Wall2[s];
  }
  float ArrivalAt(const Voxel& v) const
  {
    const std::size_t s = Find(v);
    return s == None ? Infinity : Arrival[s];
  }
};

Voxel NearestVoxel(const VoxelModel& model, const Point3& g)
{
  Voxel v;
  for (int d = 0; d < 3; ++d)
  {
    v[d] = std::clamp(static_cast<int>(std::lround(g[d])), 0, model.Dims[d] - 1);
  }
  return v;
}

// The heights, in grid coordinates, where rays along z through the voxel
// columns cross the closed surface, sorted: a voxel centre is inside
// between alternate crossings. A column through an edge or vertex is counted
// by exactly one of the triangles there (half-open edge rule), so a
// watertight surface gives an even number of crossings.
std::vector<std::vector<double>> ColumnCrossings(vtkPolyData* closed, const GridFrame& frame, const int dims[3])
{
  const int nx = dims[0], ny = dims[1];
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
      v[k] = frame.ToGrid(v[k]);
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
  for (std::vector<double>& z : crossings)
  {
    std::sort(z.begin(), z.end());
  }
  return crossings;
}

// The bricks and flags: the lumen between alternate crossings, and `open`
// voxels past the openings. False when the bricks are too many to index.
bool StoreVoxels(VoxelModel& model, const std::vector<std::vector<double>>& crossings, const std::vector<Voxel>& open)
{
  const int nx = model.Dims[0], nz = model.Dims[2];
  auto eachRun = [&](std::size_t c, auto&& visit) {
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
  };
  std::size_t bricks = 1;
  for (int d = 0; d < 3; ++d)
  {
    model.Bricks[d] = (model.Dims[d] + VoxelModel::BrickSide - 1) / VoxelModel::BrickSide;
    bricks *= model.Bricks[d];
  }
  std::vector<std::uint8_t> used(bricks, 0);
  for (std::size_t c = 0; c < crossings.size(); ++c)
  {
    eachRun(c, [&](int i, int j, int k0, int k1) {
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
  const std::size_t stored = std::count(used.begin(), used.end(), 1);
  if (stored * VoxelModel::BrickVoxels >= MarchStateLimit)
  {
    return false;
  }
  model.BrickAt.assign(bricks, VoxelModel::NoBrick);
  model.BrickOrigin.clear();
  model.BrickOrigin.reserve(stored);
  for (std::size_t b = 0; b < bricks; ++b)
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
    eachRun(c, [&](int i, int j, int k0, int k1) {
      for (int k = k0; k <= k1; ++k)
      {
        model.Flags[model.Find({ i, j, k })] = Open | Lumen;
      }
    });
  }
  for (const Voxel& v : open)
  {
    model.Flags[model.Find(v)] |= Open;
  }
  return true;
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

struct LineScratch
{
  std::vector<double> F, D, Z, Sheet;
  std::vector<std::size_t> V;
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

// Runs body(item, scratch) for items 0 to count - 1 on two threads, each
// with a Scratch of its own.
template <typename Scratch, typename Body>
void OnTwoThreads(std::size_t count, const Body& body)
{
  std::atomic<std::size_t> next{ 0 };
  auto worker = [&] {
    Scratch scratch;
    for (std::size_t item; (item = next++) < count;)
    {
      body(item, scratch);
    }
  };
  std::thread other(worker);
  worker();
  other.join();
}

// Squared distance, in voxels, from every stored voxel to the nearest wall
// voxel centre (0 on the wall): the exact separable transform, one pass per
// axis. The values are integers (or "far") and exact in float, so the
// storage does not change them.
std::vector<float> SquaredWallDistance(const VoxelModel& model)
{
  const float far = 1.0e10f; // beyond any squared distance on a grid of 1e4 voxels a side
  std::vector<float> field(model.Stored());
  for (std::size_t s = 0; s < field.size(); ++s)
  {
    field[s] = (model.Flags[s] & Open) ? far : 0.0f;
  }
  constexpr int side = VoxelModel::BrickSide;
  for (int axis = 0; axis < 3; ++axis)
  {
    // A row of bricks along the axis at a time: its 8 x 8 lines copied
    // into a dense buffer from the first stored brick to the last (with
    // the wall voxel beyond each), transformed, copied back. Bricks not
    // stored are wall.
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    const int length = model.Dims[axis];
    OnTwoThreads<LineScratch>(static_cast<std::size_t>(model.Bricks[u]) * model.Bricks[w], [&](std::size_t row, LineScratch& scratch) {
      Voxel corner;
      corner[u] = static_cast<int>(row % model.Bricks[u]) * side;
      corner[w] = static_cast<int>(row / model.Bricks[u]) * side;
      std::vector<std::size_t> bricks; // stored bricks of the row, in order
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
    });
  }
  return field;
}

// The fast-marching state of a stored voxel, together so that a visit to
// a neighbour costs one cache line.
struct MarchState
{
  static constexpr std::uint32_t Unreached = std::numeric_limits<std::uint32_t>::max();
  static constexpr std::uint32_t Known = Unreached - 1;
  static constexpr std::uint32_t Excluded = Unreached - 2; // not in the lumen
  float Time = Infinity;
  std::uint32_t Slot = Unreached; // else the voxel's position in the heap
};

// A binary min-heap of voxels by arrival time that knows where each voxel
// sits in it, so that a lowered time moves the voxel up instead of adding a
// stale second entry. The times are copied into the entries, so that the
// sifting compares neighbouring memory.
class ArrivalHeap
{
public:
  explicit ArrivalHeap(std::vector<MarchState>& state)
    : State(state)
  {
  }
  bool Empty() const { return this->Heap.empty(); }
  // `v`, with its time set, is not in the heap yet.
  void Push(std::uint32_t v)
  {
    this->Heap.push_back({ this->State[v].Time, v });
    this->Up(this->Heap.size() - 1);
  }
  // `v`, in the heap, has a lower time now.
  void Lowered(std::uint32_t v)
  {
    const std::size_t at = this->State[v].Slot;
    this->Heap[at].Time = this->State[v].Time;
    this->Up(at);
  }
  std::uint32_t Pop()
  {
    const std::uint32_t top = this->Heap.front().Voxel;
    this->State[top].Slot = MarchState::Known;
    const Entry last = this->Heap.back();
    this->Heap.pop_back();
    if (!this->Heap.empty())
    {
      this->Down(last);
    }
    return top;
  }

private:
  struct Entry
  {
    float Time;
    std::uint32_t Voxel;
  };
  void Up(std::size_t at)
  {
    const Entry e = this->Heap[at];
    while (at > 0)
    {
      const std::size_t parent = (at - 1) / 2;
      if (!(e.Time < this->Heap[parent].Time))
      {
        break;
      }
      this->Place(this->Heap[parent], at);
      at = parent;
    }
    this->Place(e, at);
  }
  // Sifts `e` down from the top.
  void Down(const Entry& e)
  {
    const std::size_t n = this->Heap.size();
    std::size_t at = 0;
    for (;;)
    {
      std::size_t child = 2 * at + 1;
      if (child >= n)
      {
        break;
      }
      if (child + 1 < n && this->Heap[child + 1].Time < this->Heap[child].Time)
      {
        ++child;
      }
      if (!(this->Heap[child].Time < e.Time))
      {
        break;
      }
      this->Place(this->Heap[child], at);
      at = child;
    }
    this->Place(e, at);
  }
  void Place(const Entry& e, std::size_t at)
  {
    this->Heap[at] = e;
    this->State[e.Voxel].Slot = static_cast<std::uint32_t>(at);
  }

  std::vector<MarchState>& State;
  std::vector<Entry> Heap;
};

// First-order fast marching of the arrival time from the seeded voxels
// through the lumen. The front moves at the squared wall distance (at least
// a quarter voxel squared), so it runs fastest along the middle of the
// lumen, and the minimal paths keep to it.
std::vector<float> MarchFrom(const std::vector<std::size_t>& seeds, const VoxelModel& model)
{
  std::vector<MarchState> state(model.Stored());
  for (std::size_t s = 0; s < state.size(); ++s)
  {
    if (!(model.Flags[s] & Lumen))
    {
      state[s].Slot = MarchState::Excluded;
    }
  }
  ArrivalHeap trial(state);
  for (std::size_t s : seeds)
  {
    state[s].Time = 0.0f;
    trial.Push(static_cast<std::uint32_t>(s));
  }
  auto known = [&](const Voxel& v) {
    const std::size_t s = model.Find(v);
    return s != None && state[s].Slot == MarchState::Known ? state[s].Time : Infinity;
  };
  while (!trial.Empty())
  {
    const std::uint32_t popped = trial.Pop();
    const float poppedTime = state[popped].Time;
    const Voxel at = model.At(popped);
    for (int axis = 0; axis < 3; ++axis)
    {
      for (int step : { -1, 1 })
      {
        Voxel next = at;
        next[axis] += step;
        const std::size_t n = model.Find(next);
        if (n == None || state[n].Slot == MarchState::Known || state[n].Slot == MarchState::Excluded)
        {
          continue;
        }
        // The smallest known value along each axis, in increasing order;
        // along `axis`, the popped voxel is one of the two.
        float a[3];
        for (int b = 0; b < 3; ++b)
        {
          Voxel side = next;
          side[b] += b == axis ? step : -1;
          a[b] = known(side);
          if (b == axis)
          {
            a[b] = std::min(a[b], poppedTime);
          }
          else
          {
            side[b] += 2;
            a[b] = std::min(a[b], known(side));
          }
        }
        std::sort(a, a + 3);
        // Solve sum (T - a_i)^2 = (1 / speed)^2 over the a_i below T.
        const float h = 1.0f / std::max(model.Wall2[n], 0.25f);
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
        if (value < state[n].Time)
        {
          state[n].Time = value;
          if (state[n].Slot == MarchState::Unreached)
          {
            trial.Push(static_cast<std::uint32_t>(n));
          }
          else
          {
            trial.Lowered(static_cast<std::uint32_t>(n));
          }
        }
      }
    }
  }
  std::vector<float> arrival(state.size());
  for (std::size_t s = 0; s < state.size(); ++s)
  {
    arrival[s] = state[s].Time;
  }
  return arrival;
}

// The voxel offsets of the 26-neighbourhood.
const std::vector<Voxel>& Neighbourhood26()
{
  static const std::vector<Voxel> offsets = [] {
    std::vector<Voxel> o;
    for (int k = -1; k <= 1; ++k)
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i)
          if (i || j || k)
            o.push_back({ i, j, k });
    return o;
  }();
  return offsets;
}

Voxel Add(const Voxel& v, const Voxel& o)
{
  return { v[0] + o[0], v[1] + o[1], v[2] + o[2] };
}

Point3 Centre(const Voxel& v)
{
  return Point3(v[0], v[1], v[2]);
}

// Steepest descent of the arrival time from `start` to the inlet: the
// minimal path, which keeps to the middle of the lumen.
std::vector<Voxel> DescendToInlet(const VoxelModel& model, const Voxel& start)
{
  std::vector<Voxel> voxels{ start };
  Voxel current = start;
  float arrival = model.ArrivalAt(current);
  while (arrival > 0.0f)
  {
    Voxel next = current;
    for (const Voxel& o : Neighbourhood26())
    {
      const Voxel n = Add(current, o);
      const float time = model.ArrivalAt(n);
      if (time < arrival)
      {
        next = n;
        arrival = time;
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
// `tangent` (the piece connected to p), projected onto that plane; p itself
// when the section is no disc: larger than the disc of its deepest point's
// wall distance, as where it takes in two branches. In grid coordinates.
//
// The voxels within a voxel of the plane are weighted by 1 - distance: the
// weights add up to about one per voxel column through the plane at any
// tilt, whereas a plain slab of voxels takes in part of a neighbouring layer
// on one side when tilted, which pulled the centroid by up to a voxel. The
// disc test counts the voxels within 0.75 voxels of the plane, as it was
// tuned to.
struct WalkScratch
{
  std::vector<std::uint32_t> VisitedBy; // per stored voxel: the walk that last tested it
  std::uint32_t Walk = 0;
  std::vector<std::pair<Voxel, std::size_t>> Stack;
};

Point3 CrossSectionCentre(
  const VoxelModel& model, const Point3& p, const Point3& tangent, double reach, WalkScratch& scratch)
{
  const Voxel start = NearestVoxel(model, p);
  const std::size_t first = model.Find(start);
  if (!model.InLumen(first))
  {
    return p;
  }
  std::vector<std::uint32_t>& visitedBy = scratch.VisitedBy;
  if (visitedBy.size() != model.Stored())
  {
    visitedBy.assign(model.Stored(), 0);
  }
  const std::uint32_t walk = ++scratch.Walk;
  const double reach2 = reach * reach;
  visitedBy[first] = walk;
  std::vector<std::pair<Voxel, std::size_t>>& stack = scratch.Stack;
  stack.assign(1, { start, first });
  Point3 sum = Point3::Zero();
  double weights = 0.0;
  std::size_t slab = 0;
  float deepest2 = 0.0f;
  // A voxel belongs when in the lumen, within a voxel of the plane and
  // within reach: tested from its own centre, so the same whichever
  // neighbour comes to it, and geometry first, before the lookup.
  const double level = p.dot(tangent);
  auto height = [&](const Voxel& v) { return v[0] * tangent[0] + v[1] * tangent[1] + v[2] * tangent[2] - level; };
  while (!stack.empty())
  {
    const auto [voxel, stored] = stack.back();
    stack.pop_back();
    const double h = std::abs(height(voxel));
    const double weight = std::max(0.0, 1.0 - h);
    sum += weight * Centre(voxel);
    weights += weight;
    slab += h <= 0.75 ? 1 : 0;
    deepest2 = std::max(deepest2, model.Wall2[stored]);
    for (const Voxel& o : Neighbourhood26())
    {
      const Voxel n = Add(voxel, o);
      if (!(std::abs(height(n)) < 1.0) || (Centre(n) - p).squaredNorm() > reach2)
      {
        continue;
      }
      const std::size_t s = model.Find(n);
      if (s == None || visitedBy[s] == walk)
      {
        continue;
      }
      visitedBy[s] = walk;
      if (model.Flags[s] & Lumen)
      {
        stack.emplace_back(n, s);
      }
    }
  }
  // The slab holds about 1.5 voxel layers.
  const double area = slab / 1.5;
  const double disc = M_PI * deepest2;
  if (!(weights > 0.0) || area > 1.5 * disc)
  {
    return p;
  }
  const Point3 centroid = sum / weights;
  return centroid - (centroid - p).dot(tangent) * tangent;
}

// Exact distances from points to the surface's triangles, in grid
// coordinates. The triangles go into cells of four voxels (each into every
// cell its bounding box meets); a query tests the cells within its bound
// and, in them, the triangles whose bounding sphere comes nearer than the
// nearest so far. From the middle of a lumen most triangles of a ring
// around the point are about equally near, so the bound matters most; a
// VTK cell locator took four times as long. Read-only once built.
class SurfaceDistance
{
public:
  SurfaceDistance(vtkPolyData* surface, const GridFrame& frame, const int dims[3])
  {
    for (int d = 0; d < 3; ++d)
    {
      this->Cells[d] = dims[d] / CellSize + 1;
    }
    vtkPoints* points = surface->GetPoints();
    this->Points.resize(points->GetNumberOfPoints());
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      Point3 p;
      points->GetPoint(i, p.data());
      this->Points[i] = frame.ToGrid(p);
    }
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    vtkCellArray* polys = surface->GetPolys();
    this->Triangles.reserve(polys->GetNumberOfCells());
    for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
    {
      if (npts != 3)
      {
        continue;
      }
      Triangle t;
      Point3 centre = Point3::Zero();
      for (int k = 0; k < 3; ++k)
      {
        t.Vertex[k] = static_cast<std::uint32_t>(pts[k]);
        centre += this->Points[pts[k]] / 3.0;
      }
      double radius2 = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        radius2 = std::max(radius2, (this->Points[pts[k]] - centre).squaredNorm());
      }
      // In float, widened past its rounding, so that the sphere still
      // holds the triangle.
      for (int d = 0; d < 3; ++d)
      {
        t.Centre[d] = static_cast<float>(centre[d]);
      }
      const Point3 rounded(t.Centre[0], t.Centre[1], t.Centre[2]);
      t.Radius = static_cast<float>((std::sqrt(radius2) + (rounded - centre).norm()) * (1.0 + 1e-6) + 1e-6);
      this->Triangles.push_back(t);
    }
    // Counting sort of the triangles into the cells they meet.
    const std::size_t cells = static_cast<std::size_t>(this->Cells[0]) * this->Cells[1] * this->Cells[2];
    this->CellStart.assign(cells + 1, 0);
    auto eachCell = [this](const Triangle& t, auto&& visit) {
      const Point3& a = this->Points[t.Vertex[0]];
      const Point3& b = this->Points[t.Vertex[1]];
      const Point3& c = this->Points[t.Vertex[2]];
      int lo[3], hi[3];
      for (int d = 0; d < 3; ++d)
      {
        lo[d] = this->CellOf(std::min({ a[d], b[d], c[d] }), d);
        hi[d] = this->CellOf(std::max({ a[d], b[d], c[d] }), d);
      }
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
          for (int i = lo[0]; i <= hi[0]; ++i)
            visit(this->CellIndex(i, j, k));
    };
    for (const Triangle& t : this->Triangles)
    {
      eachCell(t, [this](std::size_t c) { ++this->CellStart[c + 1]; });
    }
    for (std::size_t c = 0; c < cells; ++c)
    {
      this->CellStart[c + 1] += this->CellStart[c];
    }
    this->CellTriangles.resize(this->CellStart.back());
    std::vector<std::size_t> fill(this->CellStart.begin(), this->CellStart.end() - 1);
    for (std::size_t t = 0; t < this->Triangles.size(); ++t)
    {
      eachCell(this->Triangles[t], [&](std::size_t c) { this->CellTriangles[fill[c]++] = static_cast<std::uint32_t>(t); });
    }
  }

  // The distance from `p` to the nearest triangle: searched within
  // `bound` first, and everywhere when nothing lies within it.
  double To(const Point3& p, double bound) const
  {
    double best2 = this->Search(p, bound);
    if (!(best2 < Unbounded))
    {
      best2 = this->Search(p, Unbounded);
    }
    return std::sqrt(best2);
  }

private:
  static constexpr int CellSize = 4;
  static constexpr double Unbounded = std::numeric_limits<double>::infinity();
  struct Triangle
  {
    std::uint32_t Vertex[3];
    float Centre[3]; // of a sphere holding the triangle
    float Radius;
  };

  int CellOf(double x, int d) const
  {
    return std::clamp(static_cast<int>(std::floor(x / CellSize)), 0, this->Cells[d] - 1);
  }
  std::size_t CellIndex(int i, int j, int k) const
  {
    return static_cast<std::size_t>(i) +
      static_cast<std::size_t>(this->Cells[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(this->Cells[1]) * k);
  }

  static double SquaredDistanceToSegment(const Point3& p, const Point3& a, const Point3& b)
  {
    const Point3 ab = b - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).squaredNorm();
  }
  // To the point of the triangle's plane when it projects inside the
  // triangle, else to the nearest edge.
  static double SquaredDistanceToTriangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c)
  {
    const Point3 normal = (b - a).cross(c - a);
    const double normal2 = normal.squaredNorm();
    if (normal2 > 0.0)
    {
      const double height = (p - a).dot(normal);
      const Point3 q = p - (height / normal2) * normal;
      if ((b - a).cross(q - a).dot(normal) >= 0.0 && (c - b).cross(q - b).dot(normal) >= 0.0 &&
        (a - c).cross(q - c).dot(normal) >= 0.0)
      {
        return height * height / normal2;
      }
    }
    return std::min(
      { SquaredDistanceToSegment(p, a, b), SquaredDistanceToSegment(p, b, c), SquaredDistanceToSegment(p, c, a) });
  }

  // The squared distance to the nearest triangle within `bound`, or
  // infinity.
  double Search(const Point3& p, double bound) const
  {
    double best2 = Unbounded;
    double best = bound;
    int lo[3], hi[3];
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = std::isfinite(bound) ? this->CellOf(p[d] - bound, d) : 0;
      hi[d] = std::isfinite(bound) ? this->CellOf(p[d] + bound, d) : this->Cells[d] - 1;
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
        {
          const std::size_t c = this->CellIndex(i, j, k);
          if (this->CellStart[c] == this->CellStart[c + 1])
          {
            continue;
          }
          // The distance from p to the cell's box.
          const int ijk[3] = { i, j, k };
          double box2 = 0.0;
          for (int d = 0; d < 3; ++d)
          {
            const double below = ijk[d] * CellSize - p[d], above = p[d] - (ijk[d] + 1) * CellSize;
            const double gap = std::max({ below, above, 0.0 });
            box2 += gap * gap;
          }
          if (box2 > best * best)
          {
            continue;
          }
          for (std::size_t e = this->CellStart[c]; e < this->CellStart[c + 1]; ++e)
          {
            const Triangle& t = this->Triangles[this->CellTriangles[e]];
            const double reach = best + t.Radius;
            const Point3 offset(p[0] - t.Centre[0], p[1] - t.Centre[1], p[2] - t.Centre[2]);
            if (offset.squaredNorm() > reach * reach)
            {
              continue;
            }
            const double d2 = SquaredDistanceToTriangle(
              p, this->Points[t.Vertex[0]], this->Points[t.Vertex[1]], this->Points[t.Vertex[2]]);
            if (d2 < best2 && d2 <= bound * bound)
            {
              best2 = d2;
              best = std::sqrt(d2);
            }
          }
        }
    return best2;
  }

  int Cells[3] = { 0, 0, 0 };
  std::vector<Point3> Points;
  std::vector<Triangle> Triangles;
  std::vector<std::size_t> CellStart;
  std::vector<std::uint32_t> CellTriangles;
};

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
  GridFrame frame;
  double bounds[6];
  closed->GetBounds(bounds);
  frame.Corner = Point3(bounds[0], bounds[2], bounds[4]);
  frame.Spacing = voxelSize;
  double voxels = 1.0;
  for (int d = 0; d < 3; ++d)
  {
    model.Dims[d] = static_cast<int>(std::ceil((bounds[2 * d + 1] - bounds[2 * d]) / voxelSize)) + 5;
    voxels *= model.Dims[d];
  }
  if (voxels > 4.0e8)
  {
    result.Error = "VoxelSize " + std::to_string(voxelSize) + " would need " + std::to_string(voxels) +
      " voxels; use a larger VoxelSize.";
    return result;
  }
  const std::vector<std::vector<double>> crossings = ColumnCrossings(closed, frame, model.Dims);

  // The openings in grid coordinates, and where a voxel lies with respect
  // to one: its height into the vessel above the opening's plane, and its
  // distance from the axis.
  struct GridOpening
  {
    Point3 Centroid;
    Point3 OutwardNormal;
    double Reach = 0.0; // of the rim from the centroid
  };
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
      Point3 p;
      surface->GetPoint(id, p.data());
      ends[o].Reach = std::max(ends[o].Reach, (frame.ToGrid(p) - ends[o].Centroid).norm());
    }
  }
  auto placeAt = [&ends](std::size_t o, const Voxel& v, double& height, double& radial) {
    const Point3 offset = Centre(v) - ends[o].Centroid;
    height = -offset.dot(ends[o].OutwardNormal);
    radial = (offset + height * ends[o].OutwardNormal).norm();
  };

  // The wall is what is outside, except just past an opening, where the
  // vessel would go on: the closing caps are no wall.
  std::vector<Voxel> open;
  for (std::size_t o = 0; o < ends.size(); ++o)
  {
    const int reach = static_cast<int>(std::ceil(ends[o].Reach)) + 1;
    const Voxel c = NearestVoxel(model, ends[o].Centroid);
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
          placeAt(o, v, height, radial);
          if (height <= 0.0 && height > -ends[o].Reach && radial < ends[o].Reach)
          {
            open.push_back(v);
          }
        }
  }
  if (!StoreVoxels(model, crossings, open))
  {
    result.Error = "VoxelSize " + std::to_string(voxelSize) + " would need " + std::to_string(voxels) +
      " voxels; use a larger VoxelSize.";
    return result;
  }
  report(0.2);
  model.Wall2 = SquaredWallDistance(model);
  report(0.35);

  // Seeds: the lumen voxels within a voxel of the inlet's disc.
  std::vector<std::size_t> seeds;
  for (std::size_t s = 0; s < model.Stored(); ++s)
  {
    if (!(model.Flags[s] & Lumen))
    {
      continue;
    }
    double height, radial;
    placeAt(inlet, model.At(s), height, radial);
    if (height <= 1.0 && radial <= ends[inlet].Reach + 1.0)
    {
      seeds.push_back(s);
    }
  }
  if (seeds.empty())
  {
    result.Error = "The inlet opening is too small for VoxelSize " + std::to_string(voxelSize) +
      "; use a smaller VoxelSize.";
    return result;
  }
  model.Arrival = MarchFrom(seeds, model);
  report(0.6);

  const SurfaceDistance wall(surface, frame, model.Dims);

  // One path per outlet; they are independent, so two threads share them.
  const GridOpening& in = ends[inlet];
  std::vector<std::size_t> outlets;
  for (std::size_t o = 0; o < ends.size(); ++o)
  {
    if (o != inlet)
    {
      outlets.push_back(o);
    }
  }
  std::vector<CenterlinePath> paths(outlets.size());
  std::vector<char> reached(outlets.size(), 0);
  OnTwoThreads<WalkScratch>(outlets.size(), [&](std::size_t item, WalkScratch& scratch) {
    const GridOpening& out = ends[outlets[item]];
    // Start from the reached voxel nearest to a point just inside the outlet.
    const Point3 probe = out.Centroid - out.OutwardNormal;
    const Voxel near = NearestVoxel(model, probe);
    Voxel start = near;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int dk = -3; dk <= 3; ++dk)
      for (int dj = -3; dj <= 3; ++dj)
        for (int di = -3; di <= 3; ++di)
        {
          const Voxel v = Add(near, { di, dj, dk });
          if (!model.InGrid(v))
          {
            continue;
          }
          const double d = (Centre(v) - probe).norm();
          if (model.ArrivalAt(v) != Infinity && d < bestDistance)
          {
            bestDistance = d;
            start = v;
            reached[item] = 1;
          }
        }
    if (!reached[item])
    {
      return;
    }
    const std::vector<Voxel> descent = DescendToInlet(model, start);

    // Control points more than two voxels apart along the minimal path,
    // from the inlet's centroid to the outlet's.
    std::vector<Point3> control{ in.Centroid };
    for (std::size_t i = descent.size(); i-- > 0;)
    {
      const Point3 p = Centre(descent[i]);
      if ((p - control.back()).norm() > 2.0 && (p - out.Centroid).norm() >= 2.0)
      {
        control.push_back(p);
      }
    }
    control.push_back(out.Centroid);

    // Centre every control point in its cross-section, three times (each
    // pass with the tangents of the last), by at most a third of the local
    // radius at a time.
    for (int pass = 0; pass < 3; ++pass)
    {
      std::vector<Point3> centred = control;
      for (std::size_t i = 1; i + 1 < control.size(); ++i)
      {
        const double radius = std::sqrt(model.Wall2At(NearestVoxel(model, control[i])));
        // The tangent over a chord of about a radius, so that the voxel
        // steps of the path do not tilt the section.
        const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(radius / 4.0), 1, 10);
        const Point3 chord = control[std::min(i + k, control.size() - 1)] - control[i >= k ? i - k : 0];
        const Point3 c = CrossSectionCentre(model, control[i], chord.normalized(), 1.6 * radius + 2.0, scratch);
        const Point3 move = c - control[i];
        centred[i] = control[i] + std::min(1.0, radius / 3.0 / std::max(move.norm(), 1e-300)) * move;
      }
      control = std::move(centred);
    }

    CenterlinePath smooth;
    smooth.Points = SampleCubicBSpline(control, 8 * control.size());
    CenterlinePath& path = paths[item];
    path = ResamplePath(smooth, 1.0);
    path.Radii.resize(path.Points.size());
    for (std::size_t i = 0; i < path.Points.size(); ++i)
    {
      // The wall voxels are outside the surface, so the nearest one bounds
      // the search (with a voxel to spare for the point's offset from its
      // voxel); so does the last point's distance plus the step, the
      // distance changing no faster than the point moves.
      double bound = std::sqrt(model.Wall2At(NearestVoxel(model, path.Points[i]))) + 2.0;
      if (i > 0)
      {
        bound = std::min(bound, path.Radii[i - 1] + (path.Points[i] - path.Points[i - 1]).norm() + 1e-6);
      }
      path.Radii[i] = wall.To(path.Points[i], bound);
    }
    for (std::size_t i = 0; i < path.Points.size(); ++i)
    {
      path.Points[i] = frame.ToWorld(path.Points[i]);
      path.Radii[i] *= voxelSize;
    }
    // Exactly at the centroids, not at their round trip through the grid.
    path.Points.front() = openings.Openings[inlet].Rim.Centroid;
    path.Points.back() = openings.Openings[outlets[item]].Rim.Centroid;
  });
  for (std::size_t item = 0; item < outlets.size(); ++item)
  {
    if (!reached[item])
    {
      result.Error = "Outlet " + std::to_string(outlets[item]) + " is not reached from the inlet at VoxelSize " +
        std::to_string(voxelSize) + "; use a smaller VoxelSize.";
      return result;
    }
  }
  result.Paths = std::move(paths);
  report(1.0);
  return result;
}

} // namespace vi
