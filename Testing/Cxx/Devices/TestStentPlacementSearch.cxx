// The placement search: random tubular stents on every phantom and on both
// real meshes. Each placement (two points on one centerline path, a
// StentRadius of 0.8-1.2 times the vessel's radius there, a TransitionLength
// of 0.5-3 radii) either keeps every promise of the stent (StentChecks) or
// is refused with one error sentence that says what to change and which
// way. A placement a clinician would call valid (both points in one
// unbranched stretch, two diameters apart, the transitions clear of the
// openings and of side branches) is never refused. Each input prints its
// counts: valid kept / valid refused / invalid kept / invalid refused, by
// reason.
#include "StentChecks.h"
#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"
#include "viTubularStent.h"

#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualStent.h>

#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>
#include <vtkStaticPointLocator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <regex>
#include <sstream>

namespace
{
using stenttest::StentCase;

constexpr int PlacementsPerInput = 60;

// The phantoms' triangulations searched, each with what it sets on the
// source: a new triangulation is one more line here.
struct Triangulation
{
  std::string Name;
  vitest::PhantomMesh Mesh;
};
const std::vector<Triangulation>& Triangulations()
{
  static const std::vector<Triangulation> triangulations{
    { "Segmentation", { vtkVesselPhantomSource::SEGMENTATION } },
    { "Lofted", { vtkVesselPhantomSource::LOFTED } },
  };
  return triangulations;
}

// One path of the input with what the classification needs: arc length,
// and which of its points a placement's cuts and transitions must keep
// clear of (beside a side branch's ostium or the other limb of a
// bifurcation; at or beyond an opening).
struct SearchPath
{
  vi::CenterlinePath Path;
  std::vector<double> Arc;
  std::vector<char> Blocked;
};

// Surface vertices 1.5 to 3 local radii from the path and seen from it
// through the lumen are a branch leaving it (the path's own wall is about
// one radius away; farther vertices belong to vessels that have left, and
// a vessel running alongside is seen only through the wall): the path's
// points within a local radius, in arc length, of where such a vertex
// projects are blocked. An opening that
// the path passes through blocks the path from its rim on (a centerline
// may run on past its opening, as VMTK's do).
SearchPath DescribePath(const vi::CenterlinePath& path, vtkPolyData* surface,
  const std::vector<vi::BoundaryLoop>& openings)
{
  SearchPath described;
  described.Path = path;
  described.Arc = vi::ArcLengths(path.Points);
  const std::vector<double>& arc = described.Arc;
  const std::size_t n = path.Points.size();
  vtkNew<vtkPoints> points;
  for (const vi::Point3& p : path.Points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  vtkNew<vtkStaticCellLocator> walls;
  walls->SetDataSet(surface);
  walls->BuildLocator();
  std::vector<char> beside(n, 0);
  for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
  {
    const vi::Point3 x = vitest::PointOf(surface, v);
    const vtkIdType k = locator->FindClosestPoint(x.data());
    const vi::Point3 from = path.Points[k];
    const double distance = (x - from).norm();
    if (beside[k] || distance <= 1.5 * path.Radii[k] || distance >= 3.0 * path.Radii[k])
    {
      continue;
    }
    double t = 0.0, hit[3], parametric[3];
    int subId = 0;
    // Up to just short of the vertex, whose own triangles it would hit.
    const vi::Point3 to = from + 0.98 * (x - from);
    beside[k] = !walls->IntersectWithLine(from.data(), to.data(), 0.0, t, hit, parametric, subId);
  }
  described.Blocked.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k)
  {
    for (std::size_t j = 0; beside[k] && j < n; ++j)
    {
      described.Blocked[j] = described.Blocked[j] || std::abs(arc[j] - arc[k]) <= path.Radii[k];
    }
  }
  for (const vi::BoundaryLoop& opening : openings)
  {
    const vi::Point3 center = opening.Centroid;
    const vtkIdType k = locator->FindClosestPoint(center.data());
    if ((center - path.Points[k]).norm() > opening.MeanRadius + path.Radii[k])
    {
      continue; // not this path's opening
    }
    const bool atStart = arc[k] < 0.5 * arc.back();
    for (std::size_t j = 0; j < n; ++j)
    {
      described.Blocked[j] = described.Blocked[j] ||
        (atStart ? arc[j] <= arc[k] + opening.MeanRadius : arc[j] >= arc[k] - opening.MeanRadius);
    }
  }
  return described;
}

// The unblocked stretches of a path, for the log.
std::string ClearStretches(const SearchPath& path)
{
  std::ostringstream text;
  text << std::setprecision(4) << "length " << path.Arc.back() << ", clear";
  bool any = false;
  for (std::size_t k = 0; k < path.Arc.size(); ++k)
  {
    if (path.Blocked[k] || (k > 0 && !path.Blocked[k - 1]))
    {
      continue;
    }
    std::size_t last = k;
    while (last + 1 < path.Arc.size() && !path.Blocked[last + 1])
    {
      ++last;
    }
    text << " " << path.Arc[k] << "-" << path.Arc[last];
    any = true;
  }
  text << (any ? "" : " nowhere");
  return text.str();
}

struct Placement
{
  std::size_t Path = 0;
  double Proximal = 0.0, Distal = 0.0; // abscissae, Proximal < Distal
  double VesselRadius = 0.0;           // the mean of the radii at both points
  double RadiusFactor = 1.0, LengthFactor = 1.0;
  double StentRadius() const { return this->RadiusFactor * this->VesselRadius; }
  double TransitionLength() const { return this->LengthFactor * this->VesselRadius; }
};

std::string Describe(const Placement& p)
{
  std::ostringstream text;
  text << std::setprecision(4) << "path " << p.Path << ", abscissae " << p.Proximal << " to " << p.Distal
       << ", StentRadius " << p.StentRadius() << " (" << p.RadiusFactor << " of the vessel's " << p.VesselRadius
       << "), TransitionLength " << p.TransitionLength() << " (" << p.LengthFactor << " radii)";
  return text.str();
}

double RadiusAt(const SearchPath& path, double abscissa)
{
  return vi::InterpolateAt(path.Path.Radii, vi::LocateAbscissa(path.Path.Points, path.Arc, abscissa));
}

// A stent's ends land where the vessel is near the device's size: it is
// sized to its landing zones (oversized by 10-20 %), never landed in the
// narrowing it is to open. Half as large again, or a third smaller, is the
// most counted as a landing zone: a coarctation's neck of radius 4.1
// blended into a 7.8 device folded its transition, and would stretch the
// cut's edges to twice the wall's however long the transition.
constexpr double LandingZoneRatio = 1.5;

// Valid as a clinician sees it: two diameters apart, both ends in landing
// zones, and the stretch from where one transition ends to where the other
// ends, with half a radius more for plane 2's tilt, clear of branches and
// openings, and a radius short of the path's ends.
bool IsValid(const SearchPath& path, const Placement& p)
{
  const double ra = RadiusAt(path, p.Proximal), rb = RadiusAt(path, p.Distal);
  const double length = p.TransitionLength();
  for (double vessel : { ra, rb })
  {
    if (p.StentRadius() > LandingZoneRatio * vessel || p.StentRadius() * LandingZoneRatio < vessel)
    {
      return false;
    }
  }
  if (p.Distal - p.Proximal < 4.0 * std::max(ra, rb) || p.Proximal - length - ra < 0.0 ||
    p.Distal + length + rb > path.Arc.back())
  {
    return false;
  }
  const double from = p.Proximal - length - 0.5 * ra, to = p.Distal + length + 0.5 * rb;
  for (std::size_t k = 0; k < path.Arc.size(); ++k)
  {
    if (path.Blocked[k] && path.Arc[k] >= from && path.Arc[k] <= to)
    {
      return false;
    }
  }
  return true;
}

// Uniform in [0, 1) from the generator's exact output (the standard's
// distributions differ between libraries; mt19937's sequence does not).
double Uniform(std::mt19937& random)
{
  return static_cast<double>(random()) / 4294967296.0;
}

Placement Draw(const std::vector<SearchPath>& paths, std::mt19937& random)
{
  Placement p;
  p.Path = std::min(paths.size() - 1, static_cast<std::size_t>(Uniform(random) * static_cast<double>(paths.size())));
  const SearchPath& path = paths[p.Path];
  p.Proximal = Uniform(random) * path.Arc.back();
  p.Distal = Uniform(random) * path.Arc.back();
  if (p.Proximal > p.Distal)
  {
    std::swap(p.Proximal, p.Distal);
  }
  p.VesselRadius = 0.5 * (RadiusAt(path, p.Proximal) + RadiusAt(path, p.Distal));
  p.RadiusFactor = 0.8 + 0.4 * Uniform(random);
  p.LengthFactor = 0.5 + 2.5 * Uniform(random);
  return p;
}

// Every other placement is drawn until it is valid (where the input has a
// valid one at all), so that valid placements are many; the others fall
// anywhere.
Placement DrawValid(const std::vector<SearchPath>& paths, std::mt19937& random)
{
  Placement p;
  for (int attempt = 0; attempt < 2000; ++attempt)
  {
    p = Draw(paths, random);
    if (IsValid(paths[p.Path], p))
    {
      break;
    }
  }
  return p;
}

// The refusal's condition, numbers left out: the reason it is counted
// under.
std::string Reason(const std::string& error)
{
  static const std::regex number("[-+]?[0-9]*\\.?[0-9]+(e[-+]?[0-9]+)?");
  std::string reason = std::regex_replace(error, number, "#");
  // Past a prefix that says where ("At DistalPoint: "), up to the advice.
  static const std::regex where("^(At [A-Za-z]+|[A-Za-z]+ of the stent): ");
  std::smatch prefix;
  const std::size_t from = std::regex_search(reason, prefix, where) ? prefix.length(0) : 0;
  const std::size_t clause = reason.find_first_of(";(", from);
  return clause == std::string::npos ? reason : reason.substr(0, clause);
}

// One sentence that ends in a full stop and names which way to change
// something, not only what.
void ExpectOneSentenceWithADirection(const std::string& error)
{
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(error.back(), '.') << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  static const char* directions[] = { "shorten", "lengthen", "smaller", "larger", "further", "nearer", "closer",
    "away from", "apart", "in the vessel", "on one vessel", "onto the vessel", "across" };
  bool found = false;
  for (const char* direction : directions)
  {
    found = found || error.find(direction) != std::string::npos;
  }
  EXPECT_TRUE(found) << "no direction of change in: " << error;
}

// The filter refuses the same placement with the same single sentence and
// an empty output.
void ExpectTheFilterRefuses(const StentCase& c, const std::string& error)
{
  const stenttest::FilterRun run = stenttest::RunFilter(c);
  ASSERT_EQ(run.Errors.size(), 1u);
  EXPECT_EQ(vitest::MessageCapture::Sentence(run.Errors[0]), error);
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
}

int FailedParts()
{
  const ::testing::TestResult* result = ::testing::UnitTest::GetInstance()->current_test_info()->result();
  int failed = 0;
  for (int k = 0; k < result->total_part_count(); ++k)
  {
    failed += result->GetTestPartResult(k).failed();
  }
  return failed;
}

struct Counts
{
  int Tried = 0, ValidKept = 0, ValidRefused = 0, InvalidKept = 0, InvalidRefused = 0, BrokenPromises = 0;
  std::map<std::string, int> ValidReasons, InvalidReasons;
};

void Print(const std::string& name, const Counts& counts)
{
  std::cout << name << ": " << counts.Tried << " placements; valid " << counts.ValidKept << " kept, "
            << counts.ValidRefused << " refused; invalid " << counts.InvalidKept << " kept, " << counts.InvalidRefused
            << " refused; " << counts.BrokenPromises << " kept a broken promise\n";
  for (const auto& [reason, count] : counts.ValidReasons)
  {
    std::cout << "  valid refused " << count << ": " << reason << "\n";
  }
  for (const auto& [reason, count] : counts.InvalidReasons)
  {
    std::cout << "  invalid refused " << count << ": " << reason << "\n";
  }
}

// `validExists`: the input has room for a valid placement.
void SearchPlacements(const std::string& name, vtkPolyData* surface, vtkPolyData* centerlines, bool validExists = true)
{
  const vi::TriangleSurface input = vi::ToTriangleSurface(surface);
  const std::vector<vi::CenterlinePath> centerlinePaths = vi::ReadCenterlinePaths(centerlines);
  ASSERT_FALSE(centerlinePaths.empty());
  const std::vector<vi::BoundaryLoop> openings = vi::ExtractBoundaryLoops(input);
  std::vector<SearchPath> paths;
  for (const vi::CenterlinePath& path : centerlinePaths)
  {
    paths.push_back(DescribePath(path, surface, openings));
    std::cout << name << " path " << paths.size() - 1 << ": " << ClearStretches(paths.back()) << "\n";
  }
  std::mt19937 random(20240610u);
  Counts counts;
  for (int k = 0; k < PlacementsPerInput; ++k)
  {
    const Placement p = k % 2 == 0 ? DrawValid(paths, random) : Draw(paths, random);
    const bool valid = IsValid(paths[p.Path], p);
    SCOPED_TRACE(name + ", " + Describe(p) + (valid ? " (valid)" : " (invalid)"));
    StentCase c;
    c.Name = name;
    c.Surface = surface;
    c.Centerlines = centerlines;
    const SearchPath& path = paths[p.Path];
    c.Proximal = vi::LocateAbscissa(path.Path.Points, path.Arc, p.Proximal).Point;
    c.Distal = vi::LocateAbscissa(path.Path.Points, path.Arc, p.Distal).Point;
    c.StentRadius = p.StentRadius();
    c.TransitionLength = p.TransitionLength();
    vi::TubularStentParameters parameters;
    parameters.ProximalPoint = c.Proximal;
    parameters.DistalPoint = c.Distal;
    parameters.StentRadius = c.StentRadius;
    parameters.TransitionLength = c.TransitionLength;
    const vi::TubularStentResult stent = vi::PlaceTubularStent(input, centerlinePaths, parameters);
    ++counts.Tried;
    if (!stent.Error.empty())
    {
      ExpectOneSentenceWithADirection(stent.Error);
      ExpectTheFilterRefuses(c, stent.Error);
      ++(valid ? counts.ValidRefused : counts.InvalidRefused);
      ++(valid ? counts.ValidReasons : counts.InvalidReasons)[Reason(stent.Error)];
      EXPECT_FALSE(valid) << "a valid placement refused: " << stent.Error;
      continue;
    }
    const int failedBefore = FailedParts();
    const vtkSmartPointer<vtkPolyData> output =
      vi::MakeSurfacePart(surface, stent, std::vector<char>(stent.Triangles.size(), 1));
    stenttest::ExpectEveryPromiseKept(c, stent, output, false);
    if (FailedParts() > failedBefore)
    {
      ++counts.BrokenPromises;
    }
    ++(valid ? counts.ValidKept : counts.InvalidKept);
  }
  Print(name, counts);
  if (validExists)
  {
    EXPECT_GE(counts.ValidKept + counts.ValidRefused, PlacementsPerInput / 4) << "too few valid placements drawn";
  }
}

} // namespace

class StentPlacementSearch : public ::testing::TestWithParam<std::tuple<int, std::size_t>>
{
};

TEST_P(StentPlacementSearch, RefusesNoValidPlacementAndBreaksNoPromise)
{
  const auto [model, triangulation] = GetParam();
  const vitest::Phantom phantom = vitest::MakePhantom(model, 1.0, 0, 1.0, Triangulations()[triangulation].Mesh);
  SearchPlacements(vitest::ModelName(model) + Triangulations()[triangulation].Name, phantom.Surface,
    phantom.Centerlines);
}

INSTANTIATE_TEST_SUITE_P(Phantoms, StentPlacementSearch,
  ::testing::Combine(::testing::Range(0, vitest::NumberOfPhantomModels),
    ::testing::Range<std::size_t>(0, Triangulations().size())),
  [](const ::testing::TestParamInfo<std::tuple<int, std::size_t>>& info) {
    return vitest::ModelName(std::get<0>(info.param)) + Triangulations()[std::get<1>(info.param)].Name;
  });

TEST(StentPlacementSearch, RealThoracicAorta)
{
  SearchPlacements("thoracic", vitest::ReadTestSurface("thoracic_aorta_arch.vtp"),
    vitest::ReadTestSurface("thoracic_aorta_arch_centerlines.vtp"));
}

TEST(StentPlacementSearch, RealAbdominalAorta)
{
  const vtkSmartPointer<vtkPolyData> surface = vitest::ReadTestSurface("abdominal_aorta_open_ends.stl");
  vtkNew<vtkVesselCenterline> centerline;
  centerline->SetInputData(surface);
  centerline->Update();
  // Its aorta is under three diameters long from the inlet to the
  // bifurcation, its iliacs under five from the carina to the outlets: no
  // valid placement fits, the search checks the refusals and the results.
  SearchPlacements("abdominal", surface, centerline->GetOutput(), false);
}
