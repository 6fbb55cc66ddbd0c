// vtkVesselCenterline against the phantoms' true centerlines, on the real
// meshes (against VMTK's centerlines of the thoracic aorta), across units,
// on capped input and on bad input.
#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viCenterlines.h"
#include "viOpenings.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>

#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkPlane.h>
#include <vtkCutter.h>
#include <vtkSphereSource.h>
#include <vtkStaticCellLocator.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
vtkSmartPointer<vtkPolyData> Centerline(vtkPolyData* surface)
{
  vtkNew<vtkVesselCenterline> filter;
  filter->SetInputData(surface);
  filter->Update();
  return filter->GetOutput();
}

// Distance from p to the nearest true path, and the true radius there.
std::pair<double, double> ToTrue(const std::vector<vi::CenterlinePath>& truth, const vi::Point3& p)
{
  const vi::CenterlineLocation at = vi::ProjectOntoCenterlines(truth, p);
  return { at.Location.Distance, vi::InterpolateAt(truth[at.Path].Radii, at.Location) };
}

} // namespace

class CenterlineOfPhantom : public ::testing::TestWithParam<int>
{
};

TEST_P(CenterlineOfPhantom, FollowsTheTrueCenterline)
{
  const int model = GetParam();
  const vitest::Phantom phantom = vitest::MakePhantom(model);
  const std::vector<vi::CenterlinePath> truth = vi::ReadCenterlinePaths(phantom.Centerlines);
  vtkNew<vtkVesselCenterline> filter;
  filter->SetInputData(phantom.Surface);
  filter->Update();
  vtkPolyData* output = filter->GetOutput();
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(output);
  ASSERT_EQ(paths.size(), truth.size()) << "one path per outlet";
  ASSERT_NE(output->GetCellData()->GetArray("CenterlineIds"), nullptr);
  ASSERT_NE(output->GetPointData()->GetArray("Abscissa"), nullptr);

  // Bifurcations: where the true paths part; the radius is the parent's.
  std::vector<std::pair<vi::Point3, double>> bifurcations;
  for (std::size_t a = 0; a < truth.size(); ++a)
  {
    for (std::size_t b = a + 1; b < truth.size(); ++b)
    {
      std::size_t shared = 0;
      while (shared + 1 < std::min(truth[a].Points.size(), truth[b].Points.size()) &&
        truth[a].Points[shared + 1] == truth[b].Points[shared + 1])
      {
        ++shared;
      }
      bifurcations.emplace_back(truth[a].Points[shared], truth[a].Radii[shared]);
    }
  }
  // Errors in local radii, but no finer than the two grids resolve them:
  // a 0.2 mm outlet of the tree is only a few voxels of either across.
  const double resolution = std::max(phantom.VoxelSize, filter->GetVoxelSizeUsed());
  double sum = 0.0;
  std::size_t count = 0;
  double worstFar = 0.0, worstNear = 0.0, worstRadius = 0.0;
  for (const vi::CenterlinePath& path : paths)
  {
    for (std::size_t i = 0; i < path.Points.size(); ++i)
    {
      const auto [distance, radius] = ToTrue(truth, path.Points[i]);
      // Near a bifurcation, in the parent's radius: a thin branch's path
      // leaves its parent's axis there.
      double unit = std::max(radius, resolution / 0.15);
      bool near = false;
      for (const auto& [point, parentRadius] : bifurcations)
      {
        if ((path.Points[i] - point).norm() < 2.0 * parentRadius)
        {
          near = true;
          unit = std::max(unit, parentRadius);
        }
      }
      const double error = distance / unit;
      sum += error;
      ++count;
      (near ? worstNear : worstFar) = std::max(near ? worstNear : worstFar, error);
      if (!near)
      {
        // As for the phantom's own centerline: the wall is only as true as
        // half a voxel of the phantom.
        const double tolerance = std::max(0.1 * radius, resolution);
        worstRadius = std::max(worstRadius, std::abs(path.Radii[i] - radius) / tolerance);
      }
    }
  }
  EXPECT_LT(sum / count, 0.05) << "mean distance to the true centerline, in local radii";
  EXPECT_LT(worstFar, 0.15) << "farther than two radii from a bifurcation";
  EXPECT_LT(worstNear, 0.50) << "nearer than two radii to a bifurcation";
  EXPECT_LT(worstRadius, 1.0) << "MaximumInscribedSphereRadius against the true radius, in tolerances";
  std::cout << vitest::ModelName(model) << ": mean " << sum / count << ", max " << worstFar << " (far), " << worstNear
            << " (near a bifurcation) of the local radius; radius error " << worstRadius << " of its tolerance\n";
}

TEST_P(CenterlineOfPhantom, EndsExactlyAtTheOpeningCentroids)
{
  const vitest::Phantom phantom = vitest::MakePhantom(GetParam());
  const std::vector<vi::BoundaryLoop> loops = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(phantom.Surface));
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(Centerline(phantom.Surface));
  const double size = phantom.Surface->GetLength();
  std::vector<bool> used(loops.size(), false);
  for (const auto& path : paths)
  {
    for (const vi::Point3& end : { path.Points.front(), path.Points.back() })
    {
      double best = std::numeric_limits<double>::infinity();
      std::size_t which = 0;
      for (std::size_t l = 0; l < loops.size(); ++l)
      {
        if ((loops[l].Centroid - end).norm() < best)
        {
          best = (loops[l].Centroid - end).norm();
          which = l;
        }
      }
      EXPECT_LT(best, 1e-6 * size);
      used[which] = true;
    }
    EXPECT_EQ(path.Points.front(), paths.front().Points.front()) << "all paths start at the inlet";
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), true), static_cast<long>(loops.size())) << "every opening is an end";
}

INSTANTIATE_TEST_SUITE_P(AllModels, CenterlineOfPhantom, ::testing::Range(0, vitest::NumberOfPhantomModels),
  [](const ::testing::TestParamInfo<int>& info) { return vitest::ModelName(info.param); });

TEST(VesselCenterline, RealMeshesGiveOnePathPerOutletInsideTheLumen)
{
  struct RealMesh
  {
    const char* File;
    std::size_t Outlets;
  };
  for (const RealMesh& mesh : { RealMesh{ "thoracic_aorta_arch.vtp", 5 }, RealMesh{ "abdominal_aorta_open_ends.stl", 2 } })
  {
    vtkSmartPointer<vtkPolyData> surface = vitest::ReadTestSurface(mesh.File);
    const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(Centerline(surface));
    ASSERT_EQ(paths.size(), mesh.Outlets) << mesh.File;
    vtkNew<vtkStaticCellLocator> locator;
    locator->SetDataSet(surface);
    locator->BuildLocator();
    const double facing = vi::FindOpenings(vi::ToTriangleSurface(surface), nullptr).InwardOriented ? -1.0 : 1.0;
    int outside = 0;
    for (const auto& path : paths)
    {
      for (std::size_t i = 1; i + 1 < path.Points.size(); ++i)
      {
        outside += vitest::ProbeWall(locator, surface, path.Points[i].data(), facing).Inside ? 0 : 1;
      }
    }
    EXPECT_EQ(outside, 0) << mesh.File;
  }
}

TEST(VesselCenterline, AbdominalPathsPartAtTheAorticBifurcation)
{
  // The anatomical bifurcation, from the surface alone: walking down the
  // aorta, the first section square to the trunk that falls apart into two
  // loops (the iliacs) lies just past the crotch. Our two paths must part
  // within a trunk radius of there.
  vtkSmartPointer<vtkPolyData> surface = vitest::ReadTestSurface("abdominal_aorta_open_ends.stl");
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(Centerline(surface));
  ASSERT_EQ(paths.size(), 2u);
  const std::vector<double> arc = vi::ArcLengths(paths[0].Points);
  const std::vector<vi::Point3> tangents = vi::Tangents(paths[0].Points);
  std::size_t parting = 0;
  while (parting < paths[0].Points.size() &&
    vi::ClosestPointOnPolyline(paths[1].Points, paths[0].Points[parting]).Distance < 0.5 * paths[0].Radii[parting])
  {
    ++parting;
  }
  ASSERT_LT(parting, paths[0].Points.size());
  double crotch = -1.0;
  for (std::size_t i = 0; i < paths[0].Points.size() && crotch < 0.0; ++i)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(paths[0].Points[i].data());
    plane->SetNormal(tangents[i].data());
    vtkNew<vtkCutter> cutter;
    cutter->SetInputData(surface);
    cutter->SetCutFunction(plane);
    vtkNew<vtkPolyDataConnectivityFilter> loops;
    loops->SetInputConnection(cutter->GetOutputPort());
    loops->SetExtractionModeToAllRegions();
    loops->Update();
    // Loops within three trunk radii of the trunk's centerline point.
    int near = 0;
    vtkNew<vtkPolyDataConnectivityFilter> each;
    for (int region = 0; region < loops->GetNumberOfExtractedRegions(); ++region)
    {
      each->SetInputConnection(cutter->GetOutputPort());
      each->SetExtractionModeToSpecifiedRegions();
      each->InitializeSpecifiedRegionList();
      each->AddSpecifiedRegion(region);
      each->Update();
      double bounds[6];
      each->GetOutput()->GetBounds(bounds);
      const vi::Point3 center(0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
      near += (center - paths[0].Points[i]).norm() < 3.0 * paths[0].Radii[0] ? 1 : 0;
    }
    if (i > 0 && near >= 2)
    {
      crotch = arc[i];
    }
  }
  ASSERT_GT(crotch, 0.0) << "the sections never fall apart into two loops";
  const double trunkRadius = paths[0].Radii[parting];
  std::cout << "paths part at " << arc[parting] << ", sections fall apart at " << crotch << " (trunk radius "
            << trunkRadius << ")\n";
  EXPECT_LT(std::abs(arc[parting] - crotch), 1.5 * trunkRadius);
}

TEST(VesselCenterline, MatchesVmtkOnTheThoracicAorta)
{
  vtkSmartPointer<vtkPolyData> surface = vitest::ReadTestSurface("thoracic_aorta_arch.vtp");
  const std::vector<vi::CenterlinePath> vmtk =
    vi::ReadCenterlinePaths(vitest::ReadTestSurface("thoracic_aorta_arch_centerlines.vtp"));
  vtkNew<vtkVesselCenterline> filter;
  filter->SetInputData(surface);
  filter->SetInletPoint(vmtk.front().Points.front().data());
  filter->UseInletPointOn();
  filter->Update();
  const std::vector<vi::CenterlinePath> ours = vi::ReadCenterlinePaths(filter->GetOutput());
  ASSERT_EQ(ours.size(), 5u);
  // VMTK's paths were made on another version of this surface (their ends
  // lie up to 15 mm from its openings) and cover four of our five outlets:
  // compare where both are, inside this surface, away from its openings
  // and from the ends of VMTK's paths.
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  const vi::OpeningsResult openings = vi::FindOpenings(vi::ToTriangleSurface(surface), nullptr);
  const double facing = openings.InwardOriented ? -1.0 : 1.0;
  double sum = 0.0, worst = 0.0;
  std::size_t count = 0;
  for (const auto& path : vmtk)
  {
    const std::vector<double> s = vi::ArcLengths(path.Points);
    for (std::size_t i = 0; i < path.Points.size(); ++i)
    {
      bool nearAnOpening = s.back() - s[i] < 4.0 * path.Radii.back();
      for (const vi::Opening& opening : openings.Openings)
      {
        // Near it, or past it, where VMTK's surface went on.
        const vi::Point3 offset = path.Points[i] - opening.Rim.Centroid;
        nearAnOpening = nearAnOpening || offset.norm() < 2.0 * opening.Rim.MeanRadius ||
          (offset.dot(opening.OutwardNormal) > 0.0 && offset.norm() < 5.0 * opening.Rim.MeanRadius);
      }
      if (nearAnOpening || !vitest::ProbeWall(locator, surface, path.Points[i].data(), facing).Inside)
      {
        continue;
      }
      const double d = vi::ProjectOntoCenterlines(ours, path.Points[i]).Location.Distance;
      sum += d;
      worst = std::max(worst, d);
      ++count;
      EXPECT_LT(d, path.Radii[i]) << "VMTK's point " << i << " is more than a radius from ours";
    }
  }
  std::cout << "distance from VMTK's centerline to ours: mean " << sum / count << " mm, max " << worst << " mm\n";
  EXPECT_LT(sum / count, 2.0);
  // Each bifurcation is where VMTK has it: the points where our paths part
  // lie within a radius of VMTK's.
  auto partingPoint = [](const vi::CenterlinePath& a, const vi::CenterlinePath& b) {
    for (std::size_t i = 0; i < a.Points.size(); ++i)
    {
      if (vi::ClosestPointOnPolyline(b.Points, a.Points[i]).Distance > 0.5 * a.Radii[i])
      {
        return i;
      }
    }
    return a.Points.size() - 1;
  };
  for (std::size_t p = 1; p < vmtk.size(); ++p)
  {
    const vi::Point3 vmtkParting = vmtk[p].Points[partingPoint(vmtk[p], vmtk[p - 1])];
    // Our two paths nearest to these VMTK outlets.
    auto nearestPath = [&ours](const vi::Point3& end) {
      std::size_t best = 0;
      for (std::size_t q = 1; q < ours.size(); ++q)
      {
        if ((ours[q].Points.back() - end).norm() < (ours[best].Points.back() - end).norm())
        {
          best = q;
        }
      }
      return best;
    };
    const std::size_t a = nearestPath(vmtk[p].Points.back());
    const std::size_t b = nearestPath(vmtk[p - 1].Points.back());
    ASSERT_NE(a, b);
    const std::size_t at = partingPoint(ours[a], ours[b]);
    EXPECT_LT((ours[a].Points[at] - vmtkParting).norm(), ours[a].Radii[at] + 0.5 * vmtk[p].Radii.front())
      << "paths " << p - 1 << " and " << p;
  }
}

TEST(VesselCenterline, UnitsScaleTheCenterline)
{
  // The extraction works in voxels counted from the bounding box, so the
  // same surface in cm, m or inches gives the same centerline, scaled, to
  // rounding: point for point, with and without a bifurcation.
  for (const int model : { vtkVesselPhantomSource::THORACIC_ANEURYSM, vtkVesselPhantomSource::ABDOMINAL_ANEURYSM })
  {
    const vitest::Phantom phantom = vitest::MakePhantom(model);
    const std::vector<vi::CenterlinePath> reference = vi::ReadCenterlinePaths(Centerline(phantom.Surface));
    for (double scale : { 0.1, 0.001, 25.4 })
    {
      vtkNew<vtkPolyData> scaled;
      scaled->DeepCopy(phantom.Surface);
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      points->SetNumberOfPoints(phantom.Surface->GetNumberOfPoints());
      for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
      {
        vi::Point3 p;
        phantom.Surface->GetPoint(i, p.data());
        p *= scale;
        points->SetPoint(i, p.data());
      }
      scaled->SetPoints(points);
      const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(Centerline(scaled));
      ASSERT_EQ(paths.size(), reference.size()) << vitest::ModelName(model) << ", scale " << scale;
      double worst = 0.0, worstRadius = 0.0;
      for (std::size_t p = 0; p < paths.size(); ++p)
      {
        ASSERT_EQ(paths[p].Points.size(), reference[p].Points.size()) << vitest::ModelName(model) << ", scale " << scale;
        for (std::size_t i = 0; i < paths[p].Points.size(); ++i)
        {
          const double radius = reference[p].Radii[i];
          worst = std::max(worst, (paths[p].Points[i] / scale - reference[p].Points[i]).norm() / radius);
          worstRadius = std::max(worstRadius, std::abs(paths[p].Radii[i] / scale - radius) / radius);
        }
      }
      // Measured: below 1e-12.
      EXPECT_LT(worst, 1e-9) << vitest::ModelName(model) << ", scale " << scale << ", in local radii";
      EXPECT_LT(worstRadius, 1e-9) << vitest::ModelName(model) << ", scale " << scale;
    }
  }
}

TEST(VesselCenterline, PhantomsMadeInOtherUnitsGiveTheSameCenterline)
{
  // Made in cm or m, the phantom's surface is not the mm surface scaled:
  // its distance field is float, so its vertices differ by up to 4e-5 mm
  // on a 12 mm vessel, and the centerline follows them as closely.
  const int model = vtkVesselPhantomSource::THORACIC_ANEURYSM;
  const std::vector<vi::CenterlinePath> reference =
    vi::ReadCenterlinePaths(Centerline(vitest::MakePhantom(model, 1.0, 0, 1.0).Surface));
  for (double scale : { 0.1, 0.001 }) // cm, m
  {
    const std::vector<vi::CenterlinePath> paths =
      vi::ReadCenterlinePaths(Centerline(vitest::MakePhantom(model, 1.0, 0, scale).Surface));
    ASSERT_EQ(paths.size(), reference.size());
    for (std::size_t p = 0; p < paths.size(); ++p)
    {
      double worst = 0.0;
      for (const vi::Point3& q : paths[p].Points)
      {
        const vi::PolylineLocation at = vi::ClosestPointOnPolyline(reference[p].Points, q / scale);
        worst = std::max(worst, at.Distance / vi::InterpolateAt(reference[p].Radii, at));
      }
      // Measured: below 1e-6.
      EXPECT_LT(worst, 1e-4) << "scale " << scale << ", in local radii";
    }
  }
}

TEST(VesselCenterline, CappedSurfacesWork)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM);
  const vi::TriangleSurface triangles = vi::ToTriangleSurface(phantom.Surface);
  const vi::OpeningsResult openings = vi::FindOpenings(triangles, nullptr);
  const vi::TriangleSurface closed = vi::CloseOpenings(triangles, openings);
  vtkSmartPointer<vtkPolyData> capped =
    vi::MakeSurfacePart(phantom.Surface, closed, std::vector<char>(closed.Triangles.size(), 1));
  const std::vector<vi::CenterlinePath> open = vi::ReadCenterlinePaths(Centerline(phantom.Surface));
  // Planar caps, then the same caps marked with SimVascular's ModelFaceID.
  for (bool withFaceIds : { false, true })
  {
    vtkNew<vtkPolyData> input;
    input->DeepCopy(capped);
    if (withFaceIds)
    {
      vtkNew<vtkIntArray> ids;
      ids->SetName("ModelFaceID");
      ids->SetNumberOfValues(input->GetNumberOfCells());
      vtkIdType cell = 0;
      for (; cell < phantom.Surface->GetNumberOfCells(); ++cell)
      {
        ids->SetValue(cell, 1);
      }
      for (std::size_t o = 0; o < openings.Openings.size(); ++o)
      {
        for (std::size_t k = 0; k < openings.Openings[o].Rim.PointIds.size(); ++k)
        {
          ids->SetValue(cell++, static_cast<int>(2 + o));
        }
      }
      input->GetCellData()->AddArray(ids);
    }
    const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(Centerline(input));
    ASSERT_EQ(paths.size(), open.size()) << (withFaceIds ? "ModelFaceID" : "planar caps");
    for (std::size_t p = 0; p < paths.size(); ++p)
    {
      EXPECT_LT((paths[p].Points.front() - open[p].Points.front()).norm(), 1e-9);
      EXPECT_LT((paths[p].Points.back() - open[p].Points.back()).norm(), 1e-9);
    }
  }
}

TEST(VesselCenterline, BadInputGivesOneErrorAndAnEmptyOutput)
{
  vtkNew<vtkSphereSource> sphere; // closed, no planar faces
  sphere->SetThetaResolution(40);
  sphere->SetPhiResolution(40);
  sphere->Update();
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  vtkNew<vtkTransform> shift;
  shift->Translate(0, 50, 0);
  vtkNew<vtkTransformPolyDataFilter> shifted;
  shifted->SetInputData(tube.Surface);
  shifted->SetTransform(shift);
  vtkNew<vtkAppendPolyData> two;
  two->AddInputData(tube.Surface);
  two->AddInputConnection(shifted->GetOutputPort());
  two->Update();

  vtkNew<vtkPolyData> empty;
  struct Case
  {
    vtkPolyData* Input;
    bool UseInletPoint;
    const char* Expected;
  };
  for (const Case& c : { Case{ sphere->GetOutput(), false, "no caps" }, Case{ two->GetOutput(), false, "2 disconnected parts" },
         Case{ tube.Surface, true, "InletPoint" }, Case{ empty, false, "empty" } })
  {
    vtkNew<vtkVesselCenterline> filter;
    vtkNew<vitest::MessageCapture> messages;
    messages->Watch(filter);
    filter->SetInputData(c.Input);
    filter->SetUseInletPoint(c.UseInletPoint);
    filter->SetInletPoint(1000.0, 1000.0, 1000.0);
    filter->Update();
    ASSERT_EQ(messages->Errors.size(), 1u) << c.Expected;
    EXPECT_NE(messages->Errors[0].find(c.Expected), std::string::npos) << messages->Errors[0];
    EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0) << c.Expected;
  }
}

namespace
{
// Expects one path per outlet of `surface` (which has `openings` openings),
// every node but the ends inside the lumen, and the ends exactly at the
// openings' centroids (each opening an end).
void ExpectPathsThroughTheLumen(vtkPolyData* surface, const std::vector<vi::CenterlinePath>& paths, std::size_t openings)
{
  const vi::OpeningsResult found = vi::FindOpenings(vi::ToTriangleSurface(surface), nullptr);
  ASSERT_EQ(found.Openings.size(), openings);
  ASSERT_EQ(paths.size(), openings - 1) << "one path per outlet";
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  const double facing = found.InwardOriented ? -1.0 : 1.0;
  int outside = 0;
  std::vector<bool> used(openings, false);
  for (const auto& path : paths)
  {
    for (std::size_t i = 1; i + 1 < path.Points.size(); ++i)
    {
      outside += vitest::ProbeWall(locator, surface, path.Points[i].data(), facing).Inside ? 0 : 1;
    }
    for (const vi::Point3& end : { path.Points.front(), path.Points.back() })
    {
      for (std::size_t o = 0; o < openings; ++o)
      {
        if ((found.Openings[o].Rim.Centroid - end).norm() < 1e-9 * surface->GetLength())
        {
          used[o] = true;
        }
      }
    }
  }
  EXPECT_EQ(outside, 0) << "path nodes outside the lumen";
  EXPECT_EQ(std::count(used.begin(), used.end(), true), static_cast<long>(openings)) << "every opening is an end";
}

double SmallestOpening(vtkPolyData* surface)
{
  double smallest = std::numeric_limits<double>::infinity();
  for (const vi::Opening& o : vi::FindOpenings(vi::ToTriangleSurface(surface), nullptr).Openings)
  {
    smallest = std::min(smallest, 2.0 * o.Rim.MeanRadius);
  }
  return smallest;
}
} // namespace

TEST(VesselCenterline, CoarseCoronaryTreeReachesEveryOutletWithDefaults)
{
  // Edges longer than the smallest outlets are wide, as on a real tree from
  // angiography: a voxel of the mean edge does not resolve them.
  vtkSmartPointer<vtkPolyData> tree = vitest::CoarseCoronaryTree();
  const double meanEdge = vi::MeanEdgeLength(vi::ToTriangleSurface(tree));
  const double smallest = SmallestOpening(tree);
  ASSERT_GT(meanEdge, 1.5 * smallest);
  {
    vtkNew<vtkVesselCenterline> atMeanEdge;
    vtkNew<vitest::MessageCapture> messages;
    messages->Watch(atMeanEdge);
    atMeanEdge->SetInputData(tree);
    atMeanEdge->SetVoxelSize(meanEdge);
    atMeanEdge->Update();
    ASSERT_EQ(messages->Errors.size(), 1u) << "the mean edge was enough: this tree tests nothing";
    EXPECT_NE(messages->Errors[0].find("is not reached from the inlet at VoxelSize"), std::string::npos)
      << messages->Errors[0];
    EXPECT_NE(messages->Errors[0].find("or to 0"), std::string::npos) << messages->Errors[0];
  }
  vtkNew<vtkVesselCenterline> filter;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(filter);
  filter->SetInputData(tree);
  filter->Update();
  EXPECT_TRUE(messages->Errors.empty()) << messages->Errors.front();
  ExpectPathsThroughTheLumen(tree, vi::ReadCenterlinePaths(filter->GetOutput()), 7);
  EXPECT_LT(filter->GetVoxelSizeUsed(), meanEdge) << "refined below the mean edge";
  std::cout << tree->GetNumberOfCells() << " triangles, mean edge " << meanEdge << ", smallest outlet " << smallest
            << " across: VoxelSize " << filter->GetVoxelSizeUsed() << "\n";
}

TEST(VesselCenterline, AtTheVoxelBoundTheErrorNamesAFinerVoxelSize)
{
  vtkSmartPointer<vtkPolyData> tree = vitest::CoarseCoronaryTree();
  const vi::TriangleSurface surface = vi::ToTriangleSurface(tree);
  vi::CenterlineOptions options;
  // So few voxels that the finest size they allow is the mean edge, which
  // misses the smallest outlets (see above).
  const vi::OpeningsResult openings = vi::FindOpenings(surface, nullptr);
  const double lumen = std::abs(vi::SignedVolume(vi::CloseOpenings(surface, openings)));
  const double meanEdge = vi::MeanEdgeLength(surface);
  options.MaximumVoxels = lumen / std::pow(meanEdge, 3);
  const vi::Centerlines bounded = vi::ComputeCenterlines(surface, options);
  ASSERT_FALSE(bounded.Error.empty());
  EXPECT_TRUE(bounded.Paths.empty());
  ASSERT_TRUE(bounded.VoxelSizeUsed.has_value());
  EXPECT_NEAR(*bounded.VoxelSizeUsed, meanEdge, 1e-9 * meanEdge);
  EXPECT_NE(bounded.Error.find("is not reached from the inlet even at VoxelSize"), std::string::npos) << bounded.Error;
  // The sentence names the size to set, finer than the bound's.
  const std::string tail = bounded.Error.substr(bounded.Error.find("set VoxelSize to ") + 17);
  const double named = std::stod(tail);
  EXPECT_LT(named, *bounded.VoxelSizeUsed);
  std::cout << bounded.Error << "\n";
  // Given, that size is used as given, past the bound.
  options.VoxelSize = named;
  const vi::Centerlines given = vi::ComputeCenterlines(surface, options);
  ASSERT_TRUE(given.VoxelSizeUsed.has_value());
  EXPECT_EQ(*given.VoxelSizeUsed, named);
}

TEST(VesselCenterline, RealMeshesCappedByFillHolesHaveOnePathPerOutlet)
{
  // The thoracic aorta's descending end is cut 3 % of its radius out of
  // one plane: the hole filler's slivers there tilt by up to 80 degrees,
  // and the cap is still one. The abdominal aorta's marching-cubes wall has
  // flat patches that are no caps.
  for (const char* file : { "thoracic_aorta_arch.vtp", "abdominal_aorta_open_ends.stl" })
  {
    SCOPED_TRACE(file);
    vtkSmartPointer<vtkPolyData> open = vitest::ReadTestSurface(file);
    const std::vector<vi::BoundaryLoop> rims = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(open));
    vtkSmartPointer<vtkPolyData> capped = vitest::FillHoles(open);
    ASSERT_EQ(vi::ExtractBoundaryLoops(vi::ToTriangleSurface(capped)).size(), 0u) << "not closed";
    // Each cap is found where a rim was, about as large.
    for (const vi::Opening& cap : vi::FindOpenings(vi::ToTriangleSurface(capped), nullptr).Openings)
    {
      const auto rim = std::min_element(rims.begin(), rims.end(), [&](const auto& a, const auto& b) {
        return (a.Centroid - cap.Rim.Centroid).norm() < (b.Centroid - cap.Rim.Centroid).norm();
      });
      EXPECT_LT((rim->Centroid - cap.Rim.Centroid).norm(), 0.05 * rim->MeanRadius);
      EXPECT_NEAR(cap.Rim.Area, rim->Area, 0.02 * rim->Area);
    }
    ExpectPathsThroughTheLumen(capped, vi::ReadCenterlinePaths(Centerline(capped)), rims.size());
  }
}

TEST(VesselCenterline, PhantomsCappedByFillHolesHaveOnePathPerOutlet)
{
  for (int model = 0; model < vitest::NumberOfPhantomModels; ++model)
  {
    SCOPED_TRACE(vitest::ModelName(model));
    const vitest::Phantom phantom = vitest::MakePhantom(model);
    const std::size_t openings = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(phantom.Surface)).size();
    vtkSmartPointer<vtkPolyData> capped = vitest::FillHoles(phantom.Surface);
    ExpectPathsThroughTheLumen(capped, vi::ReadCenterlinePaths(Centerline(capped)), openings);
  }
}

TEST(VesselCenterline, PartsOfASplitCappedVesselHaveCapsAndACut)
{
  // Each part of a capped aneurysm cut across its neck has its caps and the
  // open cut contour: all are openings.
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM);
  vtkSmartPointer<vtkPolyData> capped = vitest::FillHoles(phantom.Surface);
  const vi::Point3 origin = vitest::Landmark(phantom.Surface, "ProximalPoint");
  for (int part : { 0, 1 })
  {
    SCOPED_TRACE(part == 0 ? "behind the cut (the inlet)" : "in front of it (the iliacs)");
    vtkSmartPointer<vtkPolyData> piece = vitest::Split(capped, phantom.Centerlines, origin, part);
    ASSERT_EQ(vi::ExtractBoundaryLoops(vi::ToTriangleSurface(piece)).size(), 1u) << "one open cut";
    ExpectPathsThroughTheLumen(piece, vi::ReadCenterlinePaths(Centerline(piece)), part == 0 ? 2 : 3);
  }
}
