// vtkMorphTransition on parts of vtkSplitByPlane: the Tube, ThoracicAneurysm
// and Coarctation phantoms on both sides of a cut, with the contour's own
// radius and with a narrower one, and the real abdominal aorta. Each result
// is checked for what the filter promises: the contour on its circle, every
// blended vertex moved along its ray from the centerline by the paper's
// formula with a weight linear between the two planes, the second plane
// TransitionLength along the centerline, everything on and beyond it bit
// for bit, InterventionRegion 1 exactly on the triangles that moved, the
// input's data passed through, and a manifold without self-intersections.
// Bad input: no cut contour, or two; transitions that cannot be made.
#include "SyntheticTube.h"
#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viMeshIntegrity.h"
#include "viTestUtilities.h"
#include "viTransitionMorph.h"
#include "viTriangleSurface.h"

#include <vtkMorphTransition.h>
#include <vtkSplitByPlane.h>
#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/QR>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using vitest::PointOf;
using vitest::SameBits;
using vitest::Landmark;


constexpr double Pi = 3.14159265358979323846;
// The morph tilts its second plane at most this far from square to the
// centerline (viTransitionMorph.cxx).
constexpr double MaximumSecondPlaneTilt = 20.0 * Pi / 180.0;

// The surface with a point and a cell array whose values say which input
// element they belong to, so that a pass-through can be checked exactly.
vtkSmartPointer<vtkPolyData> WithTracerData(vtkPolyData* surface)
{
  auto traced = vtkSmartPointer<vtkPolyData>::New();
  traced->DeepCopy(surface);
  vtkNew<vtkDoubleArray> pointValues;
  pointValues->SetName("PointTracer");
  pointValues->SetNumberOfComponents(2);
  for (vtkIdType v = 0; v < traced->GetNumberOfPoints(); ++v)
  {
    pointValues->InsertNextTuple2(0.5 * static_cast<double>(v), -static_cast<double>(v));
  }
  traced->GetPointData()->AddArray(pointValues);
  vtkNew<vtkIdTypeArray> cellValues;
  cellValues->SetName("CellTracer");
  for (vtkIdType c = 0; c < traced->GetNumberOfCells(); ++c)
  {
    cellValues->InsertNextValue(7 * c + 3);
  }
  traced->GetCellData()->AddArray(cellValues);
  return traced;
}

struct SplitParts
{
  vtkSmartPointer<vtkPolyData> Parts[2];
  vi::Point3 Normal = vi::Point3::Zero(); // points into part 1
};

SplitParts SplitAt(vtkPolyData* surface, vtkPolyData* centerlines, const vi::Point3& origin)
{
  vtkNew<vtkSplitByPlane> split;
  split->SetInputData(surface);
  split->SetCenterlineData(centerlines);
  split->SetOrigin(origin.data());
  split->Update();
  SplitParts parts;
  for (int k = 0; k < 2; ++k)
  {
    parts.Parts[k] = vtkSmartPointer<vtkPolyData>::New();
    parts.Parts[k]->DeepCopy(split->GetOutput(k));
  }
  parts.Normal = vi::Point3(split->GetNormalUsed());
  return parts;
}

// A part to morph and what the test knows about it independently of the
// filter.
struct MorphCase
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Part;
  vtkSmartPointer<vtkPolyData> Centerlines;
  vi::Point3 IntoPart = vi::Point3::Zero(); // the cut's normal, towards the part
  double TransitionLength = 0.0;           // as set on the filter (0: one diameter)
  double RadiusFactor = 0.0;               // Radius = this times the contour's (0: leave Radius at 0)
  // How exactly the paper's blend formula must hold (turn shares, the
  // weight's linearity), relative to the radius.
  double FormulaTolerance = 1e-6;
};

MorphCase PhantomCase(
  int model, int triangulation, const char* landmark, int part, double transitionLength, double radiusFactor)
{
  const vitest::Phantom phantom = vitest::MakePhantom(model, 1.0, 0, 1.0, { triangulation });
  const vtkSmartPointer<vtkPolyData> traced = WithTracerData(phantom.Surface);
  const SplitParts split = SplitAt(traced, phantom.Centerlines, Landmark(phantom.Surface, landmark));
  MorphCase c;
  std::ostringstream name;
  name << vitest::ModelName(model) << " (" << vitest::TriangulationName(triangulation) << ") at " << landmark << ", part " << part << ", length " << transitionLength
       << ", radius x" << radiusFactor;
  c.Name = name.str();
  c.Part = split.Parts[part];
  c.Centerlines = phantom.Centerlines;
  c.IntoPart = part == 1 ? split.Normal : vi::Point3(-split.Normal);
  c.TransitionLength = transitionLength;
  c.RadiusFactor = radiusFactor;
  return c;
}

// The centerline point a vertex was blended from: the one nearest to it
// before; where two segments are nearest to rounding (a lofted ring lies
// in the plane that bisects a joint of the centerline), either is nearest,
// (the morph breaks such ties at 1e-9 of the radius), and the one on
// whose ray the vertex stayed is the one the morph took.
vi::PolylineLocation BlendedFrom(const std::vector<vi::Point3>& line, const vi::Point3& before, const vi::Point3& after)
{
  const vi::PolylineLocation nearest = vi::ClosestPointOnPolyline(line, before);
  vi::PolylineLocation best = nearest;
  double bestTurn = 10.0;
  double abscissa = 0.0;
  for (std::size_t k = 0; k + 1 < line.size(); ++k)
  {
    vi::PolylineLocation at = vi::ClosestPointOnPolyline({ line[k], line[k + 1] }, before);
    if (at.Distance <= nearest.Distance * (1.0 + 2e-9))
    {
      const double turn = std::acos(std::clamp((after - at.Point).normalized().dot((before - at.Point).normalized()), -1.0, 1.0));
      if (turn < bestTurn)
      {
        at.Segment = k;
        at.Abscissa += abscissa;
        best = at;
        bestTurn = turn;
      }
    }
    abscissa += (line[k + 1] - line[k]).norm();
  }
  return best;
}

// The part's cut contour (the vertices CutContour marks), in input ids.
std::vector<vtkIdType> ContourOf(vtkPolyData* part)
{
  std::vector<vtkIdType> contour;
  vtkDataArray* marks = part->GetPointData()->GetArray("CutContour");
  for (vtkIdType v = 0; marks && v < part->GetNumberOfPoints(); ++v)
  {
    if (marks->GetTuple1(v) != 0.0)
    {
      contour.push_back(v);
    }
  }
  return contour;
}

vtkSmartPointer<vtkPolyData> RunMorph(const MorphCase& c, double radius, std::vector<std::string>& errors)
{
  vtkNew<vtkMorphTransition> morph;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(morph);
  morph->SetInputData(c.Part);
  morph->SetCenterlineData(c.Centerlines);
  morph->SetTransitionLength(c.TransitionLength);
  morph->SetRadius(radius);
  morph->Update();
  errors = messages->Errors;
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->DeepCopy(morph->GetOutput());
  return output;
}

// Everything the morph promises, for one part.
void CheckMorph(const MorphCase& c)
{
  SCOPED_TRACE(c.Name);
  vtkPolyData* input = c.Part;
  ASSERT_GT(input->GetNumberOfCells(), 0) << "the split failed";
  const std::vector<vtkIdType> contour = ContourOf(input);
  ASSERT_GE(contour.size(), 3u);

  // The contour as the morph measures it: vertex mean, mean distance from
  // it, and its plane (the split's, to 1e-12 of the model).
  vi::Point3 center = vi::Point3::Zero();
  for (vtkIdType v : contour)
  {
    center += PointOf(input, v);
  }
  center /= static_cast<double>(contour.size());
  double contourRadius = 0.0;
  for (vtkIdType v : contour)
  {
    contourRadius += (PointOf(input, v) - center).norm();
  }
  contourRadius /= static_cast<double>(contour.size());
  const vi::Point3 normal = c.IntoPart.normalized();
  const double radius = c.RadiusFactor > 0.0 ? c.RadiusFactor * contourRadius : contourRadius;
  const double length = c.TransitionLength > 0.0 ? c.TransitionLength : 2.0 * contourRadius;

  std::vector<std::string> errors;
  const vtkSmartPointer<vtkPolyData> output = RunMorph(c, c.RadiusFactor > 0.0 ? radius : 0.0, errors);
  ASSERT_TRUE(errors.empty()) << errors.front();
  ASSERT_EQ(output->GetNumberOfCells(), input->GetNumberOfCells()) << "the morph moves vertices, it adds none";
  ASSERT_EQ(output->GetNumberOfPoints(), input->GetNumberOfPoints());
  auto* pointIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("vtkOriginalPointIds"));
  auto* cellIds = vtkIdTypeArray::SafeDownCast(output->GetCellData()->GetArray("vtkOriginalCellIds"));
  ASSERT_TRUE(pointIds && cellIds);
  std::vector<vtkIdType> outputOf(input->GetNumberOfPoints(), -1);
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    const vtkIdType original = pointIds->GetValue(v);
    ASSERT_TRUE(original >= 0 && original < input->GetNumberOfPoints());
    outputOf[original] = v;
  }
  double meanEdge = 0.0;
  for (std::size_t k = 0; k < contour.size(); ++k)
  {
    meanEdge += (PointOf(input, contour[k]) - PointOf(input, contour[(k + 1) % contour.size()])).norm();
  }
  meanEdge /= static_cast<double>(contour.size());

  // The contour on its circle: at the radius from the centroid, in the cut
  // plane, evenly spaced (sorted by angle, a step of 2 pi / n apart), each
  // vertex turned from where it was by less than a tenth of a turn.
  double largestTurn = 0.0;
  const vi::Point3 ex = (PointOf(output, outputOf[contour[0]]) - center).normalized(), ey = normal.cross(ex);
  std::vector<double> angles;
  for (vtkIdType v : contour)
  {
    const vi::Point3 before = PointOf(input, v), after = PointOf(output, outputOf[v]);
    EXPECT_NEAR((after - center).norm(), radius, 1e-9 * radius) << "contour vertex " << v << " off the circle";
    EXPECT_NEAR(normal.dot(after - center), 0.0, 1e-9 * radius) << "contour vertex " << v << " off the cut plane";
    angles.push_back(std::atan2((after - center).dot(ey), (after - center).dot(ex)));
    vi::Point3 out = before - center;
    out -= normal * normal.dot(out);
    const double turn = std::acos(std::clamp(out.normalized().dot((after - center) / radius), -1.0, 1.0));
    EXPECT_LT(turn, 0.2 * Pi) << "contour vertex " << v << " turned too far";
    largestTurn = std::max(largestTurn, turn);
  }
  std::sort(angles.begin(), angles.end());
  angles.push_back(angles.front() + 2.0 * Pi);
  for (std::size_t k = 0; k + 1 < angles.size(); ++k)
  {
    EXPECT_NEAR(angles[k + 1] - angles[k], 2.0 * Pi / static_cast<double>(contour.size()), 1e-9)
      << "the contour is unevenly spaced";
  }

  // Which vertices moved, and where each blended one went. The blend takes
  // a vertex p from the centerline point a nearest to it to the distance
  // w |p - a| + (1 - w) radius, w = d1 / (d1 + d2) by its distances to the
  // two planes, and turns its ray from a about the centerline by (1 - w)
  // of the contour's turn there (at most the largest).
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(c.Centerlines);
  const vi::CenterlineLocation cut = vi::ProjectOntoCenterlines(paths, center);
  const std::vector<vi::Point3>& line = paths[cut.Path].Points;
  const double direction = vi::TangentAt(line, cut.Location).dot(normal) > 0.0 ? 1.0 : -1.0;
  auto alongFromCut = [&](const vi::PolylineLocation& at) { return direction * (at.Abscissa - cut.Location.Abscissa); };
  std::set<vtkIdType> contourSet(contour.begin(), contour.end());
  std::vector<char> moved(input->GetNumberOfPoints(), 0);
  std::vector<vi::Point3> fitPoints;
  std::vector<double> fitDistances; // d2 = d1 (1 - w) / w
  double farthestMoved = 0.0;
  int blended = 0;
  for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
  {
    const vi::Point3 before = PointOf(input, v), after = PointOf(output, outputOf[v]);
    moved[v] = SameBits(before, after) ? 0 : 1;
    if (!moved[v] || contourSet.count(v))
    {
      continue;
    }
    ++blended;
    const double d1 = normal.dot(before - center);
    EXPECT_GT(d1, 0.0) << "vertex " << v << " behind the cut plane moved";
    const vi::PolylineLocation at = BlendedFrom(line, before, after);
    const double along = alongFromCut(at);
    farthestMoved = std::max(farthestMoved, along);
    if (!(along > 0.0))
    {
      continue; // nearest to the centerline behind the cut: the morph's axis ends there
    }
    const vi::Point3 a = at.Point;
    const double turn = std::acos(std::clamp((after - a).normalized().dot((before - a).normalized()), -1.0, 1.0));
    const double fullMove = (before - a).norm() - radius, remaining = (after - a).norm() - radius;
    if (std::abs(fullMove) < 1e-6 * radius)
    {
      EXPECT_LE(turn, largestTurn + 1e-9) << "vertex " << v << " turned further than the contour";
      continue;
    }
    const double w = remaining / fullMove;
    EXPECT_LE(turn, (1.0 - w) * largestTurn + c.FormulaTolerance) << "vertex " << v << " turned further than its share";
    EXPECT_GT(w, 0.0) << "vertex " << v << " strictly between the planes moved all the way to the circle";
    EXPECT_LT(w, 1.0) << "vertex " << v << " moved away from the circle";
    if (w > 1e-3 && w < 1.0 && std::abs(fullMove) > 1e-3 * radius)
    {
      fitPoints.push_back(before);
      fitDistances.push_back(d1 * (1.0 - w) / w);
    }
  }
  EXPECT_GT(blended, 0) << "no vertex beyond the contour was blended";

  // A linear weight means d2 is an affine function of the position whose
  // gradient has unit length: the distance to a plane. Fit it.
  ASSERT_GE(fitPoints.size(), 20u);
  Eigen::MatrixXd rows(fitPoints.size(), 4);
  Eigen::VectorXd rhs(fitPoints.size());
  for (std::size_t k = 0; k < fitPoints.size(); ++k)
  {
    rows.row(static_cast<Eigen::Index>(k)) << 1.0, fitPoints[k].x(), fitPoints[k].y(), fitPoints[k].z();
    rhs[static_cast<Eigen::Index>(k)] = fitDistances[k];
  }
  const Eigen::Vector4d plane = rows.colPivHouseholderQr().solve(rhs);
  const double worstResidual = (rows * plane - rhs).lpNorm<Eigen::Infinity>();
  EXPECT_LT(worstResidual, c.FormulaTolerance * radius) << "the weight is not linear between two planes";
  const vi::Point3 gradient(plane[1], plane[2], plane[3]);
  EXPECT_NEAR(gradient.norm(), 1.0, c.FormulaTolerance) << "the weight's second distance is not a distance to a plane";
  auto beyondSecondPlane = [&](const vi::Point3& p) { return plane[0] + gradient.dot(p) <= 1e-9 * radius; };

  // The second plane crosses the centerline TransitionLength from the cut,
  // give or take the wall vertex it passes through (within an edge of the
  // square plane there) and its tilt (at most 20 degrees across a radius a
  // third larger than the contour's).
  const vi::Point3 secondNormal = -gradient.normalized();
  const std::vector<double> arc = vi::ArcLengths(line);
  double crossing = -1.0;
  for (double s = 0.0; s <= 3.0 * length; s += 1e-3 * contourRadius)
  {
    const vi::PolylineLocation at = vi::LocateAbscissa(line, arc, cut.Location.Abscissa + direction * s);
    if (beyondSecondPlane(at.Point))
    {
      crossing = s;
      const vi::Point3 tangent = direction * vi::TangentAt(line, at);
      EXPECT_GT(secondNormal.dot(tangent), std::cos(MaximumSecondPlaneTilt + 1e-6)) << "plane 2 tilted too far";
      break;
    }
  }
  const double slack = meanEdge + 1.34 * contourRadius * std::tan(MaximumSecondPlaneTilt);
  EXPECT_NEAR(crossing, length, slack) << "plane 2 is not TransitionLength along the centerline";
  EXPECT_GT(farthestMoved, length - slack - meanEdge) << "the transition ends short of TransitionLength";

  // Untouched means untouched: every vertex on or beyond plane 2, or far
  // beyond TransitionLength, or behind the cut, bit for bit; every moved
  // vertex between the planes.
  for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
  {
    const vi::Point3 before = PointOf(input, v);
    const bool far = alongFromCut(vi::ClosestPointOnPolyline(line, before)) > length + slack + meanEdge;
    const bool behind = !contourSet.count(v) && normal.dot(before - center) < 0.0;
    if (beyondSecondPlane(before) || far || behind)
    {
      EXPECT_FALSE(moved[v]) << "vertex " << v << " outside the transition moved: beyond plane 2 "
                             << beyondSecondPlane(before) << ", far " << far << ", d1 "
                             << normal.dot(before - center) << ", d2 " << plane[0] + gradient.dot(before);
    }
  }

  // InterventionRegion 1 on exactly the triangles with a moved vertex.
  auto* region = vtkUnsignedCharArray::SafeDownCast(output->GetCellData()->GetArray("InterventionRegion"));
  ASSERT_NE(region, nullptr) << "no unsigned char InterventionRegion";
  vtkIdType transitionCells = 0;
  for (vtkIdType cell = 0; cell < output->GetNumberOfCells(); ++cell)
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    output->GetPolys()->GetCellAtId(cell, count, ids);
    ASSERT_EQ(count, 3);
    bool touched = false;
    for (int k = 0; k < 3; ++k)
    {
      touched = touched || moved[pointIds->GetValue(ids[k])];
    }
    EXPECT_EQ(region->GetValue(cell), touched ? 1 : 0) << "cell " << cell;
    transitionCells += touched ? 1 : 0;
  }
  EXPECT_GT(transitionCells, 0);

  // The input's data on every point and cell, exactly.
  for (const char* name : { "PointTracer", "CutContour" })
  {
    vtkDataArray* before = input->GetPointData()->GetArray(name);
    vtkDataArray* after = output->GetPointData()->GetArray(name);
    ASSERT_TRUE(before && after) << name;
    ASSERT_EQ(after->GetNumberOfComponents(), before->GetNumberOfComponents());
    for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
    {
      for (int k = 0; k < before->GetNumberOfComponents(); ++k)
      {
        EXPECT_EQ(after->GetComponent(v, k), before->GetComponent(pointIds->GetValue(v), k)) << name;
      }
    }
  }
  vtkDataArray* cellsBefore = input->GetCellData()->GetArray("CellTracer");
  vtkDataArray* cellsAfter = output->GetCellData()->GetArray("CellTracer");
  ASSERT_TRUE(cellsBefore && cellsAfter);
  for (vtkIdType cell = 0; cell < output->GetNumberOfCells(); ++cell)
  {
    EXPECT_EQ(cellsAfter->GetTuple1(cell), cellsBefore->GetTuple1(cellIds->GetValue(cell)));
  }

  // A manifold without self-intersections, open where the part was.
  const vi::TriangleSurface before = vi::ToTriangleSurface(input), after = vi::ToTriangleSurface(output);
  const vi::IntegrityReport inputReport = vi::CheckSurfaceIntegrity(before);
  const vi::IntegrityReport report = vi::CheckSurfaceIntegrity(after);
  EXPECT_EQ(report.NumberOfNonManifoldEdges, 0);
  EXPECT_EQ(report.NumberOfSelfIntersections, 0);
  EXPECT_LE(report.NumberOfDegenerateTriangles, inputReport.NumberOfDegenerateTriangles);
  EXPECT_TRUE(report.IsConsistentlyOriented());
  EXPECT_EQ(report.NumberOfConnectedComponents, inputReport.NumberOfConnectedComponents);
  std::set<std::set<vtkIdType>> inputLoops;
  for (const vi::BoundaryLoop& loop : vi::ExtractBoundaryLoops(before))
  {
    inputLoops.insert(std::set<vtkIdType>(loop.PointIds.begin(), loop.PointIds.end()));
  }
  const std::vector<vi::BoundaryLoop> outputLoops = vi::ExtractBoundaryLoops(after);
  EXPECT_EQ(outputLoops.size(), inputLoops.size());
  for (const vi::BoundaryLoop& loop : outputLoops)
  {
    std::set<vtkIdType> originals;
    for (vtkIdType v : loop.PointIds)
    {
      originals.insert(pointIds->GetValue(v));
    }
    EXPECT_TRUE(inputLoops.count(originals)) << "a boundary loop changed";
  }
  std::cout << c.Name << ": " << blended << " vertices blended, " << transitionCells
            << " transition triangles, plane 2 at " << crossing << " for " << length << ", weight fit "
            << worstResidual / radius << " of the radius\n";
}

} // namespace

// Each phantom case on both triangulations: a segmentation's and a lofted
// model's (long axial edges).
class MorphOfPhantom : public ::testing::TestWithParam<int>
{
};

TEST_P(MorphOfPhantom, TubeOnBothSidesOfACut)
{
  for (int part : { 0, 1 })
  {
    // A lofted tube is already its own circle: with its own radius nothing
    // would be blended and the blend could not be measured.
    const double ownRadius = GetParam() == vtkVesselPhantomSource::LOFTED ? 0.9 : 0.0;
    CheckMorph(PhantomCase(vtkVesselPhantomSource::TUBE, GetParam(), "ProximalPoint", part, 0.0, ownRadius));
    CheckMorph(PhantomCase(vtkVesselPhantomSource::TUBE, GetParam(), "DistalPoint", part, 10.0, 0.8));
  }
}

TEST_P(MorphOfPhantom, ThoracicAneurysmTowardsTheArchAndIntoTheAneurysm)
{
  for (int part : { 0, 1 })
  {
    CheckMorph(PhantomCase(vtkVesselPhantomSource::THORACIC_ANEURYSM, GetParam(), "ProximalPoint", part, 0.0, 0.0));
    CheckMorph(PhantomCase(vtkVesselPhantomSource::THORACIC_ANEURYSM, GetParam(), "ProximalPoint", part, 15.0, 0.75));
  }
}

TEST_P(MorphOfPhantom, CoarctationTowardsTheNarrowing)
{
  // Downstream of ProximalPoint the lumen narrows: a transition long enough
  // to reach into the narrowing, and a wider circle than the contour.
  CheckMorph(PhantomCase(vtkVesselPhantomSource::COARCTATION, GetParam(), "ProximalPoint", 1, 20.0, 0.0));
  CheckMorph(PhantomCase(vtkVesselPhantomSource::COARCTATION, GetParam(), "ProximalPoint", 1, 20.0, 1.1));
  CheckMorph(PhantomCase(vtkVesselPhantomSource::COARCTATION, GetParam(), "DistalPoint", 0, 0.0, 0.9));
}

INSTANTIATE_TEST_SUITE_P(Triangulations, MorphOfPhantom, ::testing::Range(0, vitest::NumberOfPhantomTriangulations),
  [](const ::testing::TestParamInfo<int>& info) { return vitest::TriangulationName(info.param); });

TEST(MorphTransition, RealAbdominalAortaInfrarenalCut)
{
  vtkSmartPointer<vtkPolyData> surface = WithTracerData(vitest::ReadTestSurface("abdominal_aorta_open_ends.stl"));
  vtkNew<vtkVesselCenterline> centerline;
  centerline->SetInputData(surface);
  centerline->Update();
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(centerline->GetOutput());
  ASSERT_GE(paths.size(), 2u);
  // A third of the way from the inlet to where the iliac paths part.
  const std::vector<double> arc = vi::ArcLengths(paths[0].Points);
  const double parting = vitest::PartingAbscissa(paths);
  const vi::Point3 origin = vi::LocateAbscissa(paths[0].Points, arc, 0.35 * parting).Point;
  const SplitParts split = SplitAt(surface, centerline->GetOutput(), origin);
  for (int part : { 0, 1 })
  {
    for (double factor : { 0.0, 0.85 })
    {
      MorphCase c;
      c.Name = "abdominal aorta, part " + std::to_string(part) + (factor > 0.0 ? ", radius x0.85" : "");
      c.Part = split.Parts[part];
      c.Centerlines = centerline->GetOutput();
      c.IntoPart = part == 1 ? split.Normal : vi::Point3(-split.Normal);
      c.TransitionLength = 7.0;
      c.RadiusFactor = factor;
      CheckMorph(c);
    }
  }
}

namespace
{
// One error, the whole sentence of the README's table, and an empty output.
void ExpectContourCountError(vtkPolyData* surface, vtkPolyData* centerlines, int contours)
{
  vtkNew<vtkMorphTransition> morph;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(morph);
  morph->SetInputData(surface);
  morph->SetCenterlineData(centerlines);
  morph->Update();
  ASSERT_EQ(messages->Errors.size(), 1u);
  const std::string sentence = "The part has " + std::to_string(contours) +
    " cut contours (open loops marked by the point array CutContour); connect one part of vtkSplitByPlane, which "
    "has exactly one, or choose one with ContourPoint and UseContourPoint.";
  EXPECT_NE(messages->Errors[0].find(sentence), std::string::npos) << messages->Errors[0];
  EXPECT_EQ(morph->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(morph->GetOutput()->GetNumberOfCells(), 0);
}
} // namespace

TEST(MorphTransition, ASurfaceWithoutACutContourGetsOneErrorAndAnEmptyOutput)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  ExpectContourCountError(tube.Surface, tube.Centerlines, 0);
  // CutContour present but marking no whole loop: still none.
  vtkNew<vtkPolyData> marked;
  marked->DeepCopy(tube.Surface);
  vtkNew<vtkUnsignedCharArray> marks;
  marks->SetName("CutContour");
  marks->SetNumberOfTuples(marked->GetNumberOfPoints());
  marks->FillValue(0);
  marks->SetValue(0, 1);
  marked->GetPointData()->AddArray(marks);
  ExpectContourCountError(marked, tube.Centerlines, 0);
}

TEST(MorphTransition, TwoCutContoursGetOneErrorUnlessOneIsChosen)
{
  // Both sides of a removed segment in one surface (as the bridge takes
  // them): the part upstream of ProximalPoint and the part downstream of
  // DistalPoint.
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  const vi::Point3 proximal = Landmark(tube.Surface, "ProximalPoint"), distal = Landmark(tube.Surface, "DistalPoint");
  const SplitParts first = SplitAt(tube.Surface, tube.Centerlines, proximal);
  const SplitParts second = SplitAt(first.Parts[1], tube.Centerlines, distal);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(first.Parts[0]);
  append->AddInputData(second.Parts[1]);
  append->Update();
  vtkPolyData* sides = append->GetOutput();
  ASSERT_EQ(ContourOf(sides).size(), ContourOf(first.Parts[0]).size() + ContourOf(second.Parts[1]).size());
  ExpectContourCountError(sides, tube.Centerlines, 2);

  // With ContourPoint the one nearer to it is morphed, the other side left
  // alone.
  vtkNew<vtkMorphTransition> morph;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(morph);
  morph->SetInputData(sides);
  morph->SetCenterlineData(tube.Centerlines);
  morph->SetContourPoint(distal.data());
  morph->UseContourPointOn();
  morph->Update();
  EXPECT_TRUE(messages->Errors.empty());
  vtkPolyData* output = morph->GetOutput();
  ASSERT_EQ(output->GetNumberOfPoints(), sides->GetNumberOfPoints());
  auto* pointIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("vtkOriginalPointIds"));
  ASSERT_NE(pointIds, nullptr);
  const vtkIdType upstreamPoints = first.Parts[0]->GetNumberOfPoints();
  int movedDownstream = 0;
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    const vtkIdType original = pointIds->GetValue(v);
    const vi::Point3 before = PointOf(sides, original), after = PointOf(output, v);
    if (original < upstreamPoints)
    {
      EXPECT_TRUE(SameBits(before, after)) << "a vertex of the other side moved";
    }
    else if (!SameBits(before, after))
    {
      ++movedDownstream;
    }
  }
  EXPECT_GT(movedDownstream, 0);
}

TEST(MorphTransition, ImpossibleTransitionsGetOneErrorAndAnEmptyOutput)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  const SplitParts split = SplitAt(tube.Surface, tube.Centerlines, Landmark(tube.Surface, "ProximalPoint"));
  struct BadParameters
  {
    double TransitionLength;
    double Radius;
    std::string Mentions;
  };
  // Longer than the vessel beyond the cut, negative, or not finite.
  const std::vector<BadParameters> cases = { { 1000.0, 0.0, "reaches an opening of the vessel" },
    { -1.0, 0.0, "TransitionLength must be 0" }, { 0.0, std::nan(""), "Radius finite" } };
  for (const BadParameters& bad : cases)
  {
    SCOPED_TRACE(bad.Mentions);
    vtkNew<vtkMorphTransition> morph;
    vtkNew<vitest::MessageCapture> messages;
    messages->Watch(morph);
    morph->SetInputData(split.Parts[1]);
    morph->SetCenterlineData(tube.Centerlines);
    morph->SetTransitionLength(bad.TransitionLength);
    morph->SetRadius(bad.Radius);
    morph->Update();
    ASSERT_EQ(messages->Errors.size(), 1u);
    EXPECT_NE(messages->Errors[0].find(bad.Mentions), std::string::npos) << messages->Errors[0];
    EXPECT_EQ(morph->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(morph->GetOutput()->GetNumberOfCells(), 0);
  }
}

// Evening the circle moves contour vertices along it by up to several
// edges where the cut crossed the mesh unevenly; the wall next to the
// contour must turn with them (when the bridge evened the contour after
// the morph, the tubular stent refused valid placements as folded). A tube
// whose columns bunch on two sides, its first ring just beyond the cut:
// the contour comes out evenly spaced, no triangle turns over and none
// intersects another.
TEST(MorphTransition, EvensAnUnevenContourWithoutFoldingTheWallNextToIt)
{
  const int columns = 48, rings = 40;
  const double radius = 4.0, spacing = 0.5;
  vitest::SyntheticTube tube = vitest::MakeSyntheticTube(columns, rings, radius, spacing);
  for (vi::Point3& p : tube.Points)
  {
    const double angle = std::atan2(p.y(), p.x());
    // Up to two columns off, still in order, and bunched on opposite sides
    // alike so that the contour's centroid stays on the axis.
    const double bunched = angle + 0.25 * std::sin(2.0 * angle);
    // The first ring just beyond the cut, as where the split moved the
    // vertices of short edges onto the plane.
    const double z = p.z() == spacing ? 0.02 * spacing : p.z();
    p = vi::Point3(radius * std::cos(bunched), radius * std::sin(bunched), z);
  }
  vi::TransitionParameters parameters;
  for (int i = 0; i < columns; ++i)
  {
    parameters.Contour.push_back(tube.Vertex(i, 0));
  }
  for (int j = 0; j < rings; ++j)
  {
    parameters.Centerline.emplace_back(0.0, 0.0, j * spacing);
  }
  parameters.TransitionLength = radius;
  std::vector<vi::Point3> points = tube.Points;
  const vi::TransitionResult morph = vi::MorphTransition(points, tube.Triangles, parameters);
  ASSERT_TRUE(morph.Error.empty()) << morph.Error;

  const double chord = 2.0 * radius * std::sin(Pi / columns);
  for (int i = 0; i < columns; ++i)
  {
    EXPECT_NEAR((points[tube.Vertex(i + 1, 0)] - points[tube.Vertex(i, 0)]).norm(), chord, 1e-9 * radius);
  }
  auto turnedOver = [&](const std::vector<vi::Point3>& moved) {
    int count = 0;
    for (const vi::Triangle& t : tube.Triangles)
    {
      const vi::Point3 before = (tube.Points[t[1]] - tube.Points[t[0]]).cross(tube.Points[t[2]] - tube.Points[t[0]]);
      const vi::Point3 after = (moved[t[1]] - moved[t[0]]).cross(moved[t[2]] - moved[t[0]]);
      count += before.dot(after) <= 0.0;
    }
    return count;
  };
  EXPECT_EQ(turnedOver(points), 0);
  vi::TriangleSurface morphed;
  morphed.Points = points;
  morphed.Triangles = tube.Triangles;
  EXPECT_EQ(vi::CountSelfIntersections(morphed), 0);

}
