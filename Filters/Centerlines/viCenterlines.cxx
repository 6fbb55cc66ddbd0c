#include "viCenterlines.h"

#include "viCenterlineExtraction.h"
#include "viMeshIntegrity.h"
#include "viOpenings.h"

#include <cmath>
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
    error << "VoxelSize is " << options.VoxelSize << "; set it to a positive size, or 0 for the mean edge length.";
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
} // namespace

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
  const double voxelSize = options.VoxelSize > 0.0 ? options.VoxelSize : MeanEdgeLength(surface);
  result.VoxelSizeUsed = voxelSize;
  CenterlineExtraction extraction = ExtractCenterlines(surface, openings, inlet, voxelSize, progress);
  result.Paths = std::move(extraction.Paths);
  result.Error = std::move(extraction.Error);
  return result;
}

} // namespace vi
