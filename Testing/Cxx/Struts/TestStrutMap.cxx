// vtkStrutMap on stents that vtkVirtualStent placed: the ThoracicAneurysm
// and CoronaryStenosis phantoms in both triangulations and the real
// thoracic aorta. One clean manifold with the input's openings; every
// vertex and cell outside the device as it was; refined cells keep their
// parent's cell data; depth and strut share as the pattern says; a
// computed centerline when none is connected; a bifurcated graft mapped
// limb by limb; UseAbscissaRange on a bare vessel; TetGen meshes the
// result; bad input gets one error and an empty output.
#include "viConventions.h"
#include "viStrutMap.h"
#include "viTriangleSurface.h"
#include "viTestUtilities.h"

#include <vtkStrutMap.h>
#include <vtkStrutPatternSource.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualBifurcatedStentGraft.h>
#include <vtkVirtualSideBranchStent.h>
#include <vtkVirtualStent.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace
{
using vitest::PointOf;
using vitest::SameBits;

struct Stented
{
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPolyData> Centerlines;
};

Stented StentPhantom(int model, int triangulation, double voxelFactor = 1.0)
{
  const vitest::Phantom phantom = vitest::MakePhantom(model, voxelFactor, 0, 1.0, { triangulation });
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputData(phantom.Surface);
  stent->SetCenterlineData(phantom.Centerlines);
  if (model == vtkVesselPhantomSource::CORONARY_STENOSIS)
  {
    // Across the stenosis, short of the side branch (as TestVirtualStent).
    const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(phantom.Centerlines);
    const std::vector<double> arc = vi::ArcLengths(paths[0].Points);
    stent->SetProximalPoint(vi::LocateAbscissa(paths[0].Points, arc, 12.0).Point.data());
    stent->SetDistalPoint(vi::LocateAbscissa(paths[0].Points, arc, 20.5).Point.data());
    stent->SetTransitionLength(1.5);
  }
  else
  {
    stent->SetProximalPoint(vitest::Landmark(phantom.Surface, "ProximalPoint").data());
    stent->SetDistalPoint(vitest::Landmark(phantom.Surface, "DistalPoint").data());
  }
  stent->Update();
  return { vitest::Copy(stent->GetOutput()), phantom.Centerlines };
}

vtkSmartPointer<vtkImageData> DiamondPattern()
{
  vtkNew<vtkStrutPatternSource> source;
  source->SetDimensions(480, 480);
  source->SetCellsAround(6);
  source->SetCellsAlong(4);
  source->SetStrutWidth(12.0);
  source->Update();
  vtkSmartPointer<vtkImageData> image = source->GetOutput();
  return image;
}

vi::StrutPattern DiamondPatternCore()
{
  vtkSmartPointer<vtkImageData> image = DiamondPattern();
  vi::StrutPattern pattern;
  pattern.Width = 480;
  pattern.Height = 480;
  for (vtkIdType k = 0; k < 480 * 480; ++k)
  {
    pattern.Intensity.push_back(image->GetPointData()->GetScalars()->GetComponent(k, 0));
  }
  return pattern;
}

double PatternShare(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkIdType struts = 0;
  for (vtkIdType k = 0; k < scalars->GetNumberOfTuples(); ++k)
  {
    struts += scalars->GetComponent(k, 0) != 0.0;
  }
  return static_cast<double>(struts) / scalars->GetNumberOfTuples();
}

// The area of the triangle where the linear interpolation of its corners'
// depths is at least `level`.
double AreaAtLeast(const vi::Point3 p[3], const double d[3], double level)
{
  std::vector<vi::Point3> clipped;
  for (int k = 0; k < 3; ++k)
  {
    const int n = (k + 1) % 3;
    if (d[k] >= level)
    {
      clipped.push_back(p[k]);
    }
    if ((d[k] >= level) != (d[n] >= level))
    {
      clipped.push_back(p[k] + (level - d[k]) / (d[n] - d[k]) * (p[n] - p[k]));
    }
  }
  double area = 0.0;
  for (std::size_t k = 1; k + 1 < clipped.size(); ++k)
  {
    area += 0.5 * vi::TriangleNormal(clipped[0], clipped[k], clipped[k + 1]).norm();
  }
  return area;
}

struct MapRun
{
  std::vector<std::string> Errors;
  vtkSmartPointer<vtkPolyData> Output;
  double Seconds = 0.0;
};

MapRun MapStruts(vtkPolyData* surface, vtkPolyData* centerlines, vtkImageData* pattern, double depth, int smoothing,
  const std::function<void(vtkStrutMap*)>& configure = {})
{
  vtkNew<vtkStrutMap> map;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(map);
  map->SetInputData(surface);
  if (centerlines)
  {
    map->SetCenterlineData(centerlines);
  }
  if (pattern)
  {
    map->SetPatternData(pattern);
  }
  map->SetStrutDepth(depth);
  map->SetSmoothingIterations(smoothing);
  if (configure)
  {
    configure(map);
  }
  const auto start = std::chrono::steady_clock::now();
  map->Update();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  return { messages->Errors, vitest::Copy(map->GetOutput()), elapsed.count() };
}

// Every promise of one result: returns the struts' share of the device's
// area (where the depth is at least half of StrutDepth).
double ExpectEveryPromiseKept(vtkPolyData* input, const MapRun& run, double depth)
{
  vtkPolyData* output = run.Output;
  EXPECT_TRUE(run.Errors.empty()) << (run.Errors.empty() ? "" : run.Errors[0]);
  if (output->GetNumberOfPoints() == 0)
  {
    ADD_FAILURE() << "empty output";
    return 0.0;
  }
  vitest::ExpectOneCleanManifold(output);
  vitest::ExpectOpeningsKept(input, output);
  auto* inputRegion = input->GetCellData()->GetArray(vi::InterventionRegionArray);
  auto* region = output->GetCellData()->GetArray(vi::InterventionRegionArray);
  auto* pointIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray(vi::OriginalPointIdsArray));
  auto* cellIds = vtkIdTypeArray::SafeDownCast(output->GetCellData()->GetArray(vi::OriginalCellIdsArray));
  vtkDataArray* depths = output->GetPointData()->GetArray("StrutDepth");
  EXPECT_NE(region, nullptr);
  EXPECT_NE(pointIds, nullptr);
  EXPECT_NE(cellIds, nullptr);
  EXPECT_NE(depths, nullptr);
  if (!region || !pointIds || !cellIds || !depths)
  {
    return 0.0;
  }
  EXPECT_GT(output->GetNumberOfCells(), input->GetNumberOfCells());
  // Cells off the device: the input's, in order, on the input's vertices
  // bit for bit; device cells keep region 2 (their parent's data).
  vtkIdType offDevice = 0, inputOffDevice = 0;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    inputOffDevice += inputRegion->GetTuple1(c) != 2.0;
  }
  for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
  {
    const vtkIdType source = cellIds->GetValue(c);
    if (region->GetTuple1(c) != 2.0)
    {
      ++offDevice;
      EXPECT_GE(source, 0);
      if (source < 0)
      {
        continue;
      }
      EXPECT_EQ(region->GetTuple1(c), inputRegion->GetTuple1(source));
      const std::array<vtkIdType, 3> corners = vitest::CellPoints(output, c);
      const std::array<vtkIdType, 3> inputCorners = vitest::CellPoints(input, source);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_EQ(pointIds->GetValue(corners[k]), inputCorners[k]);
        EXPECT_TRUE(SameBits(PointOf(output, corners[k]), PointOf(input, inputCorners[k])));
        EXPECT_EQ(depths->GetTuple1(corners[k]), 0.0);
      }
    }
  }
  EXPECT_EQ(offDevice, inputOffDevice);
  // Depths up to StrutDepth (intensity 1), and the share of the device's
  // area on struts.
  double strutArea = 0.0, area = 0.0, deepest = 0.0;
  for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
  {
    if (region->GetTuple1(c) != 2.0)
    {
      continue;
    }
    const std::array<vtkIdType, 3> corners = vitest::CellPoints(output, c);
    vi::Point3 p[3];
    double d[3];
    for (int k = 0; k < 3; ++k)
    {
      d[k] = depths->GetTuple1(corners[k]);
      deepest = std::max(deepest, d[k]);
      // The output's points, displaced: their area differs from the
      // wall's by about depth / radius (a percent at most here).
      p[k] = PointOf(output, corners[k]);
    }
    area += 0.5 * vi::TriangleNormal(p[0], p[1], p[2]).norm();
    strutArea += AreaAtLeast(p, d, 0.5 * depth);
  }
  EXPECT_NEAR(deepest, depth, 1e-9 * depth);
  return strutArea / area;
}

} // namespace

class StrutMapOfPhantom : public ::testing::TestWithParam<std::tuple<int, int>>
{
};

TEST_P(StrutMapOfPhantom, KeepsEveryPromise)
{
  const auto [model, triangulation] = GetParam();
  const Stented stented = StentPhantom(model, triangulation);
  ASSERT_GT(stented.Surface->GetNumberOfPoints(), 0);
  vtkSmartPointer<vtkImageData> pattern = DiamondPattern();
  // A strut a fiftieth of the radius deep: 0.05 on the coronary, 0.2 on the aorta.
  const double depth = model == vtkVesselPhantomSource::CORONARY_STENOSIS ? 0.03 : 0.2;
  const MapRun run = MapStruts(stented.Surface, stented.Centerlines, pattern, depth, 0);
  const double share = ExpectEveryPromiseKept(stented.Surface, run, depth);
  EXPECT_NEAR(share, PatternShare(pattern), 0.05 * PatternShare(pattern));
  std::cout << vitest::ModelName(model) << vitest::TriangulationName(triangulation) << ": "
            << stented.Surface->GetNumberOfCells() << " -> " << run.Output->GetNumberOfCells() << " triangles in "
            << run.Seconds << " s; strut share " << share << " (image " << PatternShare(pattern) << ")\n";
  // Smoothed: still one clean manifold, the wall outside untouched.
  const MapRun smooth = MapStruts(stented.Surface, stented.Centerlines, pattern, depth, 2);
  ExpectEveryPromiseKept(stented.Surface, smooth, depth);
}

INSTANTIATE_TEST_SUITE_P(Models, StrutMapOfPhantom,
  ::testing::Combine(
    ::testing::Values(vtkVesselPhantomSource::THORACIC_ANEURYSM, vtkVesselPhantomSource::CORONARY_STENOSIS),
    ::testing::Range(0, vitest::NumberOfPhantomTriangulations)),
  [](const ::testing::TestParamInfo<std::tuple<int, int>>& info) {
    return vitest::ModelName(std::get<0>(info.param)) + vitest::TriangulationName(std::get<1>(info.param));
  });

TEST(StrutMap, ComputesACenterlineWhenNoneIsConnected)
{
  const Stented stented = StentPhantom(vtkVesselPhantomSource::THORACIC_ANEURYSM, 0);
  vtkSmartPointer<vtkImageData> pattern = DiamondPattern();
  const MapRun run = MapStruts(stented.Surface, nullptr, pattern, 0.2, 0);
  const double share = ExpectEveryPromiseKept(stented.Surface, run, 0.2);
  EXPECT_NEAR(share, PatternShare(pattern), 0.05 * PatternShare(pattern));
}

TEST(StrutMap, RepeatsAndUnsignedCharPatterns)
{
  // One 80 x 120 cell of the diamonds as unsigned char 0 / 255, repeated
  // 6 x 4: the same struts as the whole float image.
  const Stented stented = StentPhantom(vtkVesselPhantomSource::THORACIC_ANEURYSM, 0);
  vtkSmartPointer<vtkImageData> whole = DiamondPattern();
  vtkNew<vtkImageData> cell;
  cell->SetDimensions(80, 120, 1);
  cell->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkDataArray* from = whole->GetPointData()->GetScalars();
  vtkDataArray* to = cell->GetPointData()->GetScalars();
  for (int j = 0; j < 120; ++j)
  {
    for (int i = 0; i < 80; ++i)
    {
      to->SetComponent(j * 80 + i, 0, from->GetComponent(j * 480 + i, 0) * 255.0);
    }
  }
  const MapRun tiled = MapStruts(stented.Surface, stented.Centerlines, cell, 0.2, 0,
    [](vtkStrutMap* map) { map->SetPatternRepeats(6.0, 4.0); });
  const MapRun plain = MapStruts(stented.Surface, stented.Centerlines, whole, 0.2, 0);
  ExpectEveryPromiseKept(stented.Surface, tiled, 0.2);
  ASSERT_EQ(tiled.Output->GetNumberOfPoints(), plain.Output->GetNumberOfPoints());
  for (vtkIdType v = 0; v < plain.Output->GetNumberOfPoints(); ++v)
  {
    ASSERT_NEAR((PointOf(tiled.Output, v) - PointOf(plain.Output, v)).norm(), 0.0, 1e-9);
  }
}

TEST(StrutMap, AbscissaRangeOnABareVessel)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(phantom.Centerlines);
  const double length = vi::ArcLengths(paths[0].Points).back();
  vtkSmartPointer<vtkImageData> pattern = DiamondPattern();
  const MapRun run = MapStruts(phantom.Surface, phantom.Centerlines, pattern, 0.2, 0, [length](vtkStrutMap* map) {
    map->UseAbscissaRangeOn();
    map->SetAbscissaRange(0.3 * length, 0.7 * length);
  });
  ASSERT_TRUE(run.Errors.empty());
  ASSERT_GT(run.Output->GetNumberOfCells(), phantom.Surface->GetNumberOfCells());
  vitest::ExpectOneCleanManifold(run.Output);
  vitest::ExpectOpeningsKept(phantom.Surface, run.Output);
  // The range is marked as the device, the rest left 0.
  vtkDataArray* region = run.Output->GetCellData()->GetArray(vi::InterventionRegionArray);
  ASSERT_NE(region, nullptr);
  vtkIdType device = 0;
  for (vtkIdType c = 0; c < run.Output->GetNumberOfCells(); ++c)
  {
    device += region->GetTuple1(c) == 2.0;
  }
  EXPECT_GT(device, run.Output->GetNumberOfCells() / 4);
}

TEST(StrutMap, RealThoracicAortaDescendingStent)
{
  vtkSmartPointer<vtkPolyData> surface = vitest::ReadTestSurface("thoracic_aorta_arch.vtp");
  vtkSmartPointer<vtkPolyData> centerlines = vitest::ReadTestSurface("thoracic_aorta_arch_centerlines.vtp");
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(centerlines);
  const double parting = vitest::PartingAbscissa(paths);
  const std::vector<double> arc = vi::ArcLengths(paths[0].Points);
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputData(surface);
  stent->SetCenterlineData(centerlines);
  stent->SetProximalPoint(vi::LocateAbscissa(paths[0].Points, arc, 0.25 * parting).Point.data());
  stent->SetDistalPoint(vi::LocateAbscissa(paths[0].Points, arc, 0.5 * parting).Point.data());
  stent->SetTransitionLength(10.0);
  stent->Update();
  vtkSmartPointer<vtkPolyData> stented = vitest::Copy(stent->GetOutput());
  ASSERT_GT(stented->GetNumberOfCells(), 0);
  vtkSmartPointer<vtkImageData> pattern = DiamondPattern();
  const MapRun run = MapStruts(stented, centerlines, pattern, 0.3, 0);
  const double share = ExpectEveryPromiseKept(stented, run, 0.3);
  EXPECT_NEAR(share, PatternShare(pattern), 0.05 * PatternShare(pattern));
  std::cout << "real thoracic aorta: " << stented->GetNumberOfCells() << " -> " << run.Output->GetNumberOfCells()
            << " triangles in " << run.Seconds << " s; strut share " << share << " (image " << PatternShare(pattern)
            << ")\n";
}

TEST(StrutMap, BadInputGetsOneErrorAndAnEmptyOutput)
{
  const Stented stented = StentPhantom(vtkVesselPhantomSource::TUBE, 0);
  vtkSmartPointer<vtkImageData> pattern = DiamondPattern();
  const vitest::Phantom bare = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(20, 20, 3);
  volume->AllocateScalars(VTK_FLOAT, 1);
  vtkNew<vtkImageData> negative;
  negative->SetDimensions(20, 20, 1);
  negative->AllocateScalars(VTK_FLOAT, 1);
  negative->GetPointData()->GetScalars()->Fill(-1.0);
  vtkSmartPointer<vtkPolyData> noDevice = vitest::Copy(stented.Surface);
  auto* region = vtkUnsignedCharArray::SafeDownCast(noDevice->GetCellData()->GetArray(vi::InterventionRegionArray));
  ASSERT_NE(region, nullptr);
  region->Fill(0);
  vtkNew<vtkPolyData> empty;
  struct Case
  {
    const char* What;
    vtkPolyData* Surface;
    vtkImageData* Pattern;
    std::function<void(vtkStrutMap*)> Configure;
  };
  const Case cases[] = {
    { "no pattern", stented.Surface, nullptr, {} },
    { "a 3D pattern", stented.Surface, volume, {} },
    { "negative intensities", stented.Surface, negative, {} },
    { "no InterventionRegion", bare.Surface, pattern, {} },
    { "no stented cells", noDevice, pattern, {} },
    { "an empty surface", empty, pattern, {} },
    { "negative steps", stented.Surface, pattern, [](vtkStrutMap* map) { map->SetRefinementSteps(-1); } },
    { "zero repeats", stented.Surface, pattern, [](vtkStrutMap* map) { map->SetPatternRepeats(0.0, 1.0); } },
    { "a range off the path", bare.Surface, pattern,
      [](vtkStrutMap* map) {
        map->UseAbscissaRangeOn();
        map->SetAbscissaRange(1e6, 2e6);
      } },
  };
  for (const Case& c : cases)
  {
    const MapRun run = MapStruts(c.Surface, stented.Centerlines, c.Pattern, 0.2, 0, c.Configure);
    EXPECT_EQ(run.Errors.size(), 1u) << c.What;
    EXPECT_EQ(run.Output->GetNumberOfPoints(), 0) << c.What;
    EXPECT_EQ(run.Output->GetNumberOfCells(), 0) << c.What;
    if (!run.Errors.empty())
    {
      std::cout << c.What << ": " << vitest::MessageCapture::Sentence(run.Errors[0]) << "\n";
    }
  }
}

TEST(StrutMap, BifurcatedGraftIsMappedPartByPart)
{
  // The AbdominalAneurysm's bifurcated graft at its landmarks: trunk and
  // first limb along path 0, the second limb along path 1, each its own
  // part (section 9.4). Every strut vertex moves towards its own limb's
  // axis: its distance to the nearest path shrinks by its depth.
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM);
  vtkNew<vtkVirtualBifurcatedStentGraft> graft;
  graft->SetInputData(phantom.Surface);
  graft->SetCenterlineData(phantom.Centerlines);
  graft->Update();
  vtkSmartPointer<vtkPolyData> grafted = vitest::Copy(graft->GetOutput());
  ASSERT_GT(grafted->GetNumberOfCells(), 0);
  vtkSmartPointer<vtkImageData> pattern = DiamondPattern();
  const MapRun run = MapStruts(grafted, phantom.Centerlines, pattern, 0.2, 0);
  const double share = ExpectEveryPromiseKept(grafted, run, 0.2);
  // The crotch's triangles, whose corners lie along both limbs, stay
  // plain: a little less strut than the image, within the 5 %.
  EXPECT_NEAR(share, PatternShare(pattern), 0.05 * PatternShare(pattern));
  std::cout << "bifurcated graft: " << grafted->GetNumberOfCells() << " -> " << run.Output->GetNumberOfCells()
            << " triangles; strut share " << share << " (image " << PatternShare(pattern) << ")\n";

  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(phantom.Centerlines);
  ASSERT_EQ(paths.size(), 2u);
  const vi::TriangleSurface surface = vi::ToTriangleSurface(grafted);
  vtkDataArray* region = grafted->GetCellData()->GetArray(vi::InterventionRegionArray);
  std::vector<char> stented(surface.Triangles.size(), 0);
  for (std::size_t t = 0; t < stented.size(); ++t)
  {
    stented[t] = region->GetTuple1(static_cast<vtkIdType>(t)) == 2.0;
  }
  vi::StrutMapParameters parameters;
  parameters.StrutDepth = 0.2;
  parameters.SmoothingIterations = 0;
  const vi::StrutMapResult result = vi::MapStruts(surface, stented, paths, DiamondPatternCore(), parameters);
  ASSERT_TRUE(result.Error.empty()) << result.Error;
  EXPECT_EQ(result.Parts.size(), 2u);
  std::array<int, 2> strutVertices{};
  double worst = 0.0;
  const double parting = vitest::PartingAbscissa(paths);
  int measured = 0;
  for (std::size_t v = 0; v < result.Points.size(); ++v)
  {
    if (result.Depth[v] < 0.5 * 0.2)
    {
      continue;
    }
    const vi::CenterlineLocation before = vi::ProjectOntoCenterlines(paths, result.RefinedPoints[v]);
    const double after = vi::ClosestPointOnPolyline(paths[before.Path].Points, result.Points[v]).Distance;
    // Around the crotch the limbs' axes are not what a vertex's nearest
    // path says (the mapping's limit the paper names): measured where the
    // wall is as far from the path as the vessel's radius says.
    const double radius = vi::InterpolateAt(paths[before.Path].Radii, before.Location);
    if (std::abs(before.Location.Abscissa - parting) > 2.0 * radius && before.Location.Distance > 0.75 * radius)
    {
      worst = std::max(worst, std::abs(before.Location.Distance - after - result.Depth[v]) / result.Depth[v]);
      ++measured;
    }
    // Which limb: beyond where the paths part, by the nearer path.
    const double fromPath0 = vi::ClosestPointOnPolyline(paths[0].Points, result.RefinedPoints[v]).Distance;
    const double fromPath1 = vi::ClosestPointOnPolyline(paths[1].Points, result.RefinedPoints[v]).Distance;
    if (std::abs(fromPath0 - fromPath1) > 0.5 * std::min(fromPath0, fromPath1))
    {
      ++strutVertices[fromPath0 < fromPath1 ? 0 : 1];
    }
  }
  EXPECT_LE(worst, 0.05);
  EXPECT_GT(measured, 10000);
  EXPECT_GT(strutVertices[0], 1000);
  EXPECT_GT(strutVertices[1], 1000);
  std::cout << "strut vertices along each limb alone: " << strutVertices[0] << ", " << strutVertices[1]
            << "; worst depth error towards the own axis " << worst << " over " << measured << "\n";
}

TEST(StrutMap, StrutsOfPhantomAreVolumeMeshedByTetGen)
{
  // Closed at its openings, the result is meshed by tetgen -pq1.414
  // without complaint: struts pressed in make no facet TetGen refuses.
  const Stented stented = StentPhantom(vtkVesselPhantomSource::THORACIC_ANEURYSM, vtkVesselPhantomSource::LOFTED);
  vtkSmartPointer<vtkImageData> pattern = DiamondPattern();
  const MapRun run = MapStruts(stented.Surface, stented.Centerlines, pattern, 0.2, 1);
  ASSERT_TRUE(run.Errors.empty());
  EXPECT_TRUE(vitest::TetGenMeshes(run.Output, "StrutsThoracicAneurysmLofted"));
}

TEST(StrutMap, AtThePapersScale)
{
  // Table 1 of the paper: a thoracic stent graft of about 52k triangles
  // goes to about 360k with struts. The ThoracicAneurysm phantom at 0.72
  // of its voxel size, stented at its landmarks, with 8 x 6 diamonds 14
  // pixels wide and four refinement steps (the benchmark's case).
  const Stented stented =
    StentPhantom(vtkVesselPhantomSource::THORACIC_ANEURYSM, vtkVesselPhantomSource::SEGMENTATION, 0.72);
  ASSERT_GT(stented.Surface->GetNumberOfPoints(), 0);
  vtkNew<vtkStrutPatternSource> source;
  source->SetDimensions(480, 480);
  source->SetCellsAround(8);
  source->SetCellsAlong(6);
  source->SetStrutWidth(14.0);
  source->Update();
  const MapRun run = MapStruts(stented.Surface, stented.Centerlines, source->GetOutput(), 0.2, 1,
    [](vtkStrutMap* map) { map->SetRefinementSteps(4); });
  const double share = ExpectEveryPromiseKept(stented.Surface, run, 0.2);
  const vtkIdType before = stented.Surface->GetNumberOfCells(), after = run.Output->GetNumberOfCells();
  std::cout << "paper's scale: " << before << " -> " << after << " triangles, strut share " << share << " (image "
            << PatternShare(source->GetOutput()) << ")\n";
  EXPECT_GT(before, 45000);
  EXPECT_LT(before, 60000);
  EXPECT_GT(after, 300000);
  EXPECT_LT(after, 420000);
  EXPECT_NEAR(share, PatternShare(source->GetOutput()), 0.05 * PatternShare(source->GetOutput()));
}

TEST(StrutMap, SideBranchStentIsMappedVesselByVessel)
{
  // A side branch at an arbitrary angle (section 9.4): the CoronaryStenosis
  // phantom's side-branch stent at its defaults, the main stent along the
  // main path and the side stent along the side branch's, the junction
  // (region 4) left plain.
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS);
  vtkNew<vtkVirtualSideBranchStent> stent;
  stent->SetInputData(phantom.Surface);
  stent->SetCenterlineData(phantom.Centerlines);
  stent->Update();
  vtkSmartPointer<vtkPolyData> stented = vitest::Copy(stent->GetOutput());
  ASSERT_GT(stented->GetNumberOfCells(), 0);
  vtkSmartPointer<vtkImageData> pattern = DiamondPattern();
  const MapRun run = MapStruts(stented, phantom.Centerlines, pattern, 0.03, 1);
  const double share = ExpectEveryPromiseKept(stented, run, 0.03);
  std::cout << "side-branch stent: " << stented->GetNumberOfCells() << " -> " << run.Output->GetNumberOfCells()
            << " triangles; strut share " << share << " (image " << PatternShare(pattern) << ")\n";
  EXPECT_NEAR(share, PatternShare(pattern), 0.05 * PatternShare(pattern));
}
