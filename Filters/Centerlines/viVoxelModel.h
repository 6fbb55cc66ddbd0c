// The voxelized vessel the centerline extraction works on: the grid and
// where it lies (GridFrame), the openings in grid coordinates, and the
// voxels that are not wall, stored in bricks, with the fields the later
// stages compute on them (distance to the wall, arrival time).
#ifndef viVoxelModel_h
#define viVoxelModel_h

#include "viOpenings.h"
#include "viTriangleSurface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace vi
{

using Voxel = std::array<int, 3>;

inline Voxel Add(const Voxel& v, const Voxel& offset)
{
  return { v[0] + offset[0], v[1] + offset[1], v[2] + offset[2] };
}

// Voxel (i, j, k) is the point (i, j, k) of grid coordinates.
inline Point3 Centre(const Voxel& v)
{
  return Point3(v[0], v[1], v[2]);
}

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
  static constexpr double Quantum = 1.0 / (1 << 20);
  Point3 Corner = Point3::Zero(); // the model's bounding-box minimum
  double Spacing = 1.0;

  static double Snap(double x, double quantum) { return std::round(x / quantum) * quantum; }
  Point3 ToGrid(const Point3& p) const
  {
    const Point3 g = (p - Corner) / Spacing + Point3::Constant(Margin);
    return Point3(Snap(g.x(), Quantum), Snap(g.y(), Quantum), Snap(g.z(), Quantum));
  }
  Point3 ToWorld(const Point3& g) const { return Corner + (g - Point3::Constant(Margin)) * Spacing; }
};

// An opening in grid coordinates, and where a voxel lies with respect to
// it: its height into the vessel above the opening's plane, and its
// distance from the axis.
struct GridOpening
{
  Point3 Centroid = Point3::Zero();
  Point3 OutwardNormal = Point3::UnitZ();
  double Reach = 0.0; // of the rim from the centroid

  void Place(const Voxel& v, double& height, double& radial) const
  {
    const Point3 offset = Centre(v) - this->Centroid;
    height = -offset.dot(this->OutwardNormal);
    radial = (offset + height * this->OutwardNormal).norm();
  }
};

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
  static constexpr std::size_t NotStored = std::numeric_limits<std::size_t>::max();
  // Stored voxels have 32-bit indices, below the fast marching's sentinels.
  static constexpr std::size_t StoredLimit = std::numeric_limits<std::uint32_t>::max() - 2;
  // Flags of a stored voxel; a voxel that is not stored is wall.
  static constexpr std::uint8_t Open = 1;  // no wall: the lumen, or just past an opening
  static constexpr std::uint8_t Lumen = 2; // inside the closed surface

  GridFrame Frame;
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
  // The stored index of `v`, or NotStored (wall).
  std::size_t Find(const Voxel& v) const
  {
    if (!InGrid(v))
    {
      return NotStored;
    }
    const std::uint32_t brick = BrickAt[BrickIndex(v)];
    if (brick == NoBrick)
    {
      return NotStored;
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
  bool InLumen(std::size_t s) const { return s != NotStored && (Flags[s] & Lumen); }
  float Wall2At(const Voxel& v) const
  {
    const std::size_t s = Find(v);
    return s == NotStored ? 0.0f : Wall2[s];
  }
  float ArrivalAt(const Voxel& v) const
  {
    const std::size_t s = Find(v);
    return s == NotStored ? std::numeric_limits<float>::infinity() : Arrival[s];
  }
  // The grid voxel nearest to a point of grid coordinates.
  Voxel Nearest(const Point3& g) const
  {
    Voxel v;
    for (int d = 0; d < 3; ++d)
    {
      v[d] = std::clamp(static_cast<int>(std::lround(g[d])), 0, Dims[d] - 1);
    }
    return v;
  }
};

// The grid for `closed` at `voxelSize`, two voxels beyond the model on
// every side: the model's frame and dimensions, nothing stored yet. False,
// with the error sentence, when it would have too many voxels.
bool PlaceGrid(const TriangleSurface& closed, double voxelSize, VoxelModel& model, std::string& error);

// The openings of `surface` in the model's grid coordinates.
std::vector<GridOpening> OpeningsOnGrid(
  const TriangleSurface& surface, const OpeningsResult& openings, const GridFrame& frame);

// Stores the bricks and flags of the closed surface `closed`: the lumen
// inside it, and the voxels just past each opening, where the vessel would
// go on (its closing caps are no wall). False, with the error sentence,
// when the bricks are too many to index.
bool StoreVoxels(const TriangleSurface& closed, const std::vector<GridOpening>& openings, VoxelModel& model,
  std::string& error);

} // namespace vi

#endif
