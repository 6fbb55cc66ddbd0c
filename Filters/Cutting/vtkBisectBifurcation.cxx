#include "vtkBisectBifurcation.h"

#include "viBisectBifurcation.h"
#include "viCenterlineGeometry.h"
#include "viFilterInput.h"
#include "viTriangleSurface.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkBisectBifurcation);

vtkBisectBifurcation::vtkBisectBifurcation()
  : vtkVesselEditAlgorithm(1)
{
}

namespace
{
// The two parent-to-child paths of a Y given as three polylines (the
// parent's axis and two limbs, in any order and direction) or as two.
std::array<std::vector<vi::Point3>, 2> FullPaths(const std::vector<vi::CenterlinePath>& lines)
{
  std::array<std::vector<vi::Point3>, 2> paths;
  if (lines.size() == 2)
  {
    paths = { lines[0].Points, lines[1].Points };
    return paths;
  }
  // The parent's axis is the one with an end that both others come
  // nearest to (the branch point).
  double best = 1e300;
  for (std::size_t p = 0; p < 3; ++p)
  {
    for (int end = 0; end < 2; ++end)
    {
      const vi::Point3 branch = end == 0 ? lines[p].Points.front() : lines[p].Points.back();
      double gap = 0.0;
      std::array<std::vector<vi::Point3>, 2> candidate;
      int limb = 0;
      for (std::size_t q = 0; q < 3; ++q)
      {
        if (q == p)
        {
          continue;
        }
        std::vector<vi::Point3> line = lines[q].Points;
        if ((line.back() - branch).norm() < (line.front() - branch).norm())
        {
          std::reverse(line.begin(), line.end());
        }
        gap += (line.front() - branch).norm();
        std::vector<vi::Point3> full = lines[p].Points;
        if (end == 0)
        {
          std::reverse(full.begin(), full.end());
        }
        full.insert(full.end(), line.begin() + 1, line.end());
        candidate[limb++] = full;
      }
      if (gap < best)
      {
        best = gap;
        paths = candidate;
      }
    }
  }
  return paths;
}
} // namespace

void vtkBisectBifurcation::EditSurface(
  vtkPolyData* triangles, vtkPolyData* centerline, vtkInformationVector* outputVector)
{
  const vi::TriangleSurface surface = vi::ToTriangleSurface(triangles);
  const std::vector<std::vector<vtkIdType>> contours = vi::MarkedContours(triangles, surface);
  if (contours.size() != 3)
  {
    vtkErrorMacro("The surface has " << contours.size()
                                     << " cut contours (open loops marked by the point array CutContour); bisection "
                                        "needs exactly three, the parent's and the two children's.");
    return;
  }
  if (!std::isfinite(this->MainRadius) || !std::isfinite(this->LimbRadius1) || !std::isfinite(this->LimbRadius2))
  {
    vtkErrorMacro("MainRadius, LimbRadius1 and LimbRadius2 must be finite (0: from the contours).");
    return;
  }
  vi::BisectionParameters parameters;
  parameters.BisectionPosition = this->BisectionPosition;
  parameters.MainRadius = this->MainRadius;
  parameters.LimbRadii = { this->LimbRadius1, this->LimbRadius2 };
  if (centerline && centerline->GetNumberOfPoints() > 0)
  {
    std::vector<vi::CenterlinePath> lines;
    for (const vi::CenterlinePath& line : vi::ReadCenterlinePaths(centerline))
    {
      if (line.Points.size() >= 2)
      {
        lines.push_back(line);
      }
    }
    if (lines.size() != 2 && lines.size() != 3)
    {
      vtkErrorMacro("The device centerline on port 1 has " << lines.size()
                                                           << " polylines; give three (the parent's axis and both "
                                                              "limbs') or two (parent to each child), or disconnect "
                                                              "port 1 for a default Y.");
      return;
    }
    parameters.Paths = FullPaths(lines);
  }
  const vi::BisectedSurface bisected = vi::BisectCutContours(surface, contours, parameters);
  if (!bisected.Error.empty())
  {
    vtkErrorMacro(<< bisected.Error);
    return;
  }
  if (!bisected.Device.Warning.empty())
  {
    vtkWarningMacro(<< bisected.Device.Warning);
  }
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(vi::MakeEditedSurface(triangles, bisected, bisected.Region));
  this->UpdateProgress(1.0);
}

void vtkBisectBifurcation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BisectionPosition: " << this->BisectionPosition << "\n";
  os << indent << "MainRadius: " << this->MainRadius << "\n";
  os << indent << "LimbRadius1: " << this->LimbRadius1 << "\n";
  os << indent << "LimbRadius2: " << this->LimbRadius2 << "\n";
}
