#include "viCenterlineExtraction.h"

#include "viCenterlinePaths.h"
#include "viClosestTriangleSearch.h"
#include "viDistanceTransform.h"
#include "viFastMarching.h"
#include "viVoxelModel.h"

namespace vi
{
namespace
{
// The lumen voxels within a voxel of the inlet's disc.
std::vector<std::size_t> InletSeeds(const VoxelModel& model, const GridOpening& inlet)
{
  std::vector<std::size_t> seeds;
  for (std::size_t s = 0; s < model.Stored(); ++s)
  {
    if (!(model.Flags[s] & VoxelModel::Lumen))
    {
      continue;
    }
    double height, radial;
    inlet.Place(model.At(s), height, radial);
    if (height <= 1.0 && radial <= inlet.Reach + 1.0)
    {
      seeds.push_back(s);
    }
  }
  return seeds;
}

// The input surface in grid coordinates, for the exact wall distances;
// cells of four voxels.
ClosestTriangleSearch WallSearch(const TriangleSurface& surface, const VoxelModel& model)
{
  std::vector<Point3> points(surface.Points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    points[i] = model.Frame.ToGrid(surface.Points[i]);
  }
  const Point3 high(model.Dims[0], model.Dims[1], model.Dims[2]);
  return ClosestTriangleSearch(std::move(points), surface.Triangles, Point3::Zero(), high, 4.0);
}

// The traced paths back in the input's units, ending exactly at the
// centroids rather than at their round trip through the grid.
void ToWorld(const VoxelModel& model, const Point3& inlet, const Point3& outlet, CenterlinePath& path)
{
  for (std::size_t i = 0; i < path.Points.size(); ++i)
  {
    path.Points[i] = model.Frame.ToWorld(path.Points[i]);
    path.Radii[i] *= model.Frame.Spacing;
  }
  path.Points.front() = inlet;
  path.Points.back() = outlet;
}
} // namespace

CenterlineExtraction ExtractCenterlines(const TriangleSurface& surface, const OpeningsResult& openings,
  std::size_t inlet, double voxelSize, const ProgressCallback& progress)
{
  auto report = [&progress](double f) {
    if (progress)
    {
      progress(f);
    }
  };
  CenterlineExtraction result;
  const TriangleSurface closed = CloseOpenings(surface, openings);
  VoxelModel model;
  if (!PlaceGrid(closed, voxelSize, model, result.Error))
  {
    return result;
  }
  const std::vector<GridOpening> ends = OpeningsOnGrid(surface, openings, model.Frame);
  if (!StoreVoxels(closed, ends, model, result.Error))
  {
    return result;
  }
  report(0.2);
  model.Wall2 = SquaredWallDistance(model);
  report(0.35);
  const std::vector<std::size_t> seeds = InletSeeds(model, ends[inlet]);
  if (seeds.empty())
  {
    result.Error = "The inlet opening is too small for VoxelSize " + std::to_string(voxelSize) +
      "; use a smaller VoxelSize.";
    return result;
  }
  model.Arrival = MarchFrom(seeds, model);
  report(0.6);

  std::vector<std::size_t> outlets;
  for (std::size_t o = 0; o < ends.size(); ++o)
  {
    if (o != inlet)
    {
      outlets.push_back(o);
    }
  }
  std::vector<CenterlinePath> paths;
  std::vector<char> reached;
  TraceCenterlinePaths(model, ends, inlet, outlets, WallSearch(surface, model), paths, reached);
  for (std::size_t item = 0; item < outlets.size(); ++item)
  {
    if (!reached[item])
    {
      result.Unreached.push_back(outlets[item]);
    }
    else
    {
      ToWorld(model, openings.Openings[inlet].Rim.Centroid, openings.Openings[outlets[item]].Rim.Centroid, paths[item]);
    }
  }
  if (!result.Unreached.empty())
  {
    return result;
  }
  result.Paths = std::move(paths);
  report(1.0);
  return result;
}

} // namespace vi
