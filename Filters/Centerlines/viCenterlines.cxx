#include "viCenterlines.h"

#include "viCenterlineExtraction.h"
#include "viMeshIntegrity.h"
#include "viOpenings.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace vi
{
namespace
{
// The sentences are the filter's (README lists them); numbers are written
// as a VTK error message writes them.
std::string CheckInput(const TriangleSurface& surface, const CenterlineOptions& options)
{
  std::ostringstream error;
  if (!std::isfinite(options.VoxelSize) || options.VoxelSize < 0.0)
  {
    error << "VoxelSize is " << options.VoxelSize
          << "; set it to a positive size, or 0 for a size chosen from the mesh and its smallest opening.";
    return error.str();
  }
  if (!(options.MaximumVoxels >= 1.0))
  {
    error << "MaximumVoxels is " << options.MaximumVoxels << "; set it to a positive count, such as 3e7.";
    return error.str();
  }
  const vtkIdType parts = CountConnectedComponents(surface);
  if (parts != 1)
  {
    error << "The surface has " << parts
          << " disconnected parts; keep the vessel alone, for example with "
             "vtkPolyDataConnectivityFilter's largest region.";
  }
  return error.str();
}

// The index of the inlet among the openings, or the error sentence.
std::size_t ChooseInlet(const OpeningsResult& openings, const std::optional<Point3>& point, std::string& error)
{
  std::size_t inlet = 0; // the largest opening
  if (!point)
  {
    return inlet;
  }
  for (std::size_t o = 1; o < openings.Openings.size(); ++o)
  {
    if ((openings.Openings[o].Rim.Centroid - *point).norm() < (openings.Openings[inlet].Rim.Centroid - *point).norm())
    {
      inlet = o;
    }
  }
  const BoundaryLoop& rim = openings.Openings[inlet].Rim;
  const double distance = (rim.Centroid - *point).norm();
  if (!(distance <= 2.0 * rim.MeanRadius))
  {
    std::ostringstream sentence;
    sentence << "InletPoint is " << distance << " from the nearest opening, whose radius is " << rim.MeanRadius
             << "; place it at an inlet or outlet, or turn UseInletPoint off.";
    error = sentence.str();
  }
  return inlet;
}

// The sentence for an outlet that the front never reached at `voxelSize`.
// `atMemoryBound`: set when the automatic refinement stopped there, true at
// MaximumVoxels, false at a quarter of the mean edge.
std::string UnreachedOutlet(const OpeningsResult& openings, std::size_t outlet, double voxelSize,
  std::optional<bool> atMemoryBound, double maximumVoxels)
{
  std::ostringstream sentence;
  sentence << "Outlet " << outlet << " (" << 2.0 * openings.Openings[outlet].Rim.MeanRadius
           << " across) is not reached from the inlet ";
  if (atMemoryBound && *atMemoryBound)
  {
    sentence << "even at VoxelSize " << voxelSize << ", the finest that " << maximumVoxels
             << " voxels of lumen allow (the automatic choice's bound on memory and time); somewhere on its way "
                "the lumen is narrower than that resolves: set VoxelSize to "
             << 0.5 * voxelSize << " or smaller, which is used as given, or cut that branch off the surface.";
  }
  else if (atMemoryBound)
  {
    sentence << "even at VoxelSize " << voxelSize
             << ", a quarter of the mean edge, finer than the mesh itself resolves; the lumen is closed or "
                "the mesh broken on its way (check it with vtkSurfaceIntegrity), or set VoxelSize to "
             << 0.5 * voxelSize << " or smaller, which is used as given.";
  }
  else
  {
    sentence << "at VoxelSize " << voxelSize
             << "; somewhere on its way the lumen is narrower than that resolves: set VoxelSize to "
             << 0.5 * voxelSize << " or smaller, or to 0 to have it refined until every outlet is reached.";
  }
  return sentence.str();
}
} // namespace

double AutomaticVoxelSize(double meanEdgeLength, const OpeningsResult& openings)
{
  double smallest = std::numeric_limits<double>::infinity();
  for (const Opening& opening : openings.Openings)
  {
    smallest = std::min(smallest, 2.0 * opening.Rim.MeanRadius);
  }
  return std::min(meanEdgeLength, smallest / VoxelsAcrossSmallestOpening);
}

Centerlines ComputeCenterlines(
  const TriangleSurface& surface, const CenterlineOptions& options, const ProgressCallback& progress)
{
  Centerlines result;
  result.Error = CheckInput(surface, options);
  if (!result.Error.empty())
  {
    return result;
  }
  const OpeningsResult openings = FindOpenings(surface, options.ModelFaceIds);
  if (!openings.Error.empty())
  {
    result.Error = openings.Error;
    return result;
  }
  if (openings.Openings.size() < 2)
  {
    result.Error = "The surface has a single opening; a centerline needs an inlet and at least one outlet.";
    return result;
  }
  const std::size_t inlet = ChooseInlet(openings, options.InletPoint, result.Error);
  if (!result.Error.empty())
  {
    return result;
  }
  // Refined by halving: each try costs about a sixth of the next (time
  // goes with voxel size^-2.5), so the tries before the last add a fifth.
  const bool automatic = options.VoxelSize == 0.0;
  // Voxels finer than a quarter of the mean edge resolve nothing that the
  // mesh does (an opening smaller than that is a fin of a broken mesh), and
  // the memory bound; a VoxelSize given is used as given and needs neither.
  double meshFloor = 0.0, memoryFloor = 0.0;
  double voxelSize = options.VoxelSize;
  if (automatic)
  {
    const double meanEdge = MeanEdgeLength(surface);
    meshFloor = 0.25 * meanEdge;
    memoryFloor = std::cbrt(std::abs(SignedVolume(CloseOpenings(surface, openings))) / options.MaximumVoxels);
    voxelSize = std::max(AutomaticVoxelSize(meanEdge, openings), std::max(meshFloor, memoryFloor));
  }
  const double finest = std::max(meshFloor, memoryFloor);
  for (;;)
  {
    result.VoxelSizeUsed = voxelSize;
    CenterlineExtraction extraction = ExtractCenterlines(surface, openings, inlet, voxelSize, progress);
    if (extraction.Unreached.empty())
    {
      result.Paths = std::move(extraction.Paths);
      result.Error = std::move(extraction.Error);
      break;
    }
    if (!automatic || voxelSize <= finest)
    {
      result.Error = UnreachedOutlet(openings, extraction.Unreached.front(), voxelSize,
        automatic ? std::optional<bool>(memoryFloor >= meshFloor) : std::nullopt, options.MaximumVoxels);
      break;
    }
    voxelSize = std::max(0.5 * voxelSize, finest);
  }
  return result;
}

} // namespace vi
