// viDefaultLocations, where filters put the points nobody gave them: field
// landmarks read only when they are one finite 3-vector; the longest
// branch-free stretch of a Y and of a path whose branch joins from the
// side; branch tests between two points; the device ends taken from the
// landmarks only without a branch between them, else at the thirds of the
// stretch; a cut at the lesion with the centerline's tangent, else in the
// middle.
#include "viDefaultLocations.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{

// A straight path along x from 0 to `length`, radius `radius`, a point
// every millimetre.
vi::CenterlinePath Straight(const vi::Point3& start, const vi::Point3& direction, double length, double radius)
{
  vi::CenterlinePath path;
  for (int k = 0; k <= static_cast<int>(length); ++k)
  {
    path.Points.push_back(start + k * direction.normalized());
    path.Radii.push_back(radius);
  }
  return path;
}

// A Y: the trunk from x = 0 to 100 (radius 2) and a branch that follows
// it to x = 40 and then leaves at 90 degrees for 30 (VMTK's layout: every
// path from the inlet).
std::vector<vi::CenterlinePath> YPaths()
{
  vi::CenterlinePath trunk = Straight(vi::Point3::Zero(), vi::Point3::UnitX(), 100.0, 2.0);
  vi::CenterlinePath branch = Straight(vi::Point3::Zero(), vi::Point3::UnitX(), 40.0, 2.0);
  const vi::CenterlinePath side = Straight(vi::Point3(40, 0, 0), vi::Point3::UnitY(), 30.0, 1.0);
  branch.Points.insert(branch.Points.end(), side.Points.begin() + 1, side.Points.end());
  branch.Radii.insert(branch.Radii.end(), side.Radii.begin() + 1, side.Radii.end());
  return { branch, trunk };
}

void AddLandmark(vtkPolyData* data, const char* name, int components, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  std::vector<double> tuple(components, value);
  array->InsertNextTuple(tuple.data());
  data->GetFieldData()->AddArray(array);
}

} // namespace

TEST(DefaultLocations, LandmarksAreOneFiniteThreeVector)
{
  vtkNew<vtkPolyData> data;
  AddLandmark(data, "Good", 3, 2.5);
  AddLandmark(data, "Scalar", 1, 1.0);
  AddLandmark(data, "NotANumber", 3, std::numeric_limits<double>::quiet_NaN());
  vtkNew<vtkDoubleArray> twoTuples;
  twoTuples->SetName("TwoTuples");
  twoTuples->SetNumberOfComponents(3);
  twoTuples->InsertNextTuple3(1, 2, 3);
  twoTuples->InsertNextTuple3(4, 5, 6);
  data->GetFieldData()->AddArray(twoTuples);

  ASSERT_TRUE(vi::ReadLandmark(data, "Good"));
  EXPECT_EQ(*vi::ReadLandmark(data, "Good"), vi::Point3(2.5, 2.5, 2.5));
  EXPECT_FALSE(vi::ReadLandmark(data, "Scalar"));
  EXPECT_FALSE(vi::ReadLandmark(data, "NotANumber"));
  EXPECT_FALSE(vi::ReadLandmark(data, "TwoTuples"));
  EXPECT_FALSE(vi::ReadLandmark(data, "Missing"));
  EXPECT_FALSE(vi::ReadLandmark(nullptr, "Good"));

  // The first source that has it, nulls skipped.
  vtkNew<vtkPolyData> other;
  AddLandmark(other, "Good", 3, 7.0);
  EXPECT_EQ(*vi::FindLandmark({ nullptr, other, data }, "Good"), vi::Point3(7, 7, 7));
  EXPECT_EQ(*vi::FindLandmark({ data, other }, "Good"), vi::Point3(2.5, 2.5, 2.5));
}

TEST(DefaultLocations, LongestStretchOfAYIsTheTrunkBeyondTheBranch)
{
  const std::vector<vi::CenterlinePath> paths = YPaths();
  const std::optional<vi::PathStretch> stretch = vi::LongestBranchFreeStretch(paths);
  ASSERT_TRUE(stretch);
  EXPECT_EQ(stretch->Path, 1u); // the trunk, 100 long, not the branch (70)
  // The branch's last point within the trunk's radius (2) projects to 40.
  EXPECT_NEAR(stretch->From, 40.0, 1e-9);
  EXPECT_DOUBLE_EQ(stretch->To, 100.0);

  const vi::PathPoint third = vi::PointAlongStretch(paths, *stretch, 1.0 / 3.0);
  EXPECT_NEAR(third.Point.x(), stretch->From + (100.0 - stretch->From) / 3.0, 1e-9);
  EXPECT_NEAR(third.Tangent.dot(vi::Point3::UnitX()), 1.0, 1e-12);

  // Without paths of two points there is none.
  EXPECT_FALSE(vi::LongestBranchFreeStretch({}));
  EXPECT_FALSE(vi::LongestBranchFreeStretch({ vi::CenterlinePath{ { vi::Point3::Zero() }, { 1.0 } } }));
}

TEST(DefaultLocations, APathJoiningFromTheSideBreaksTheStretchToo)
{
  // The side path comes in along y and runs with the trunk from x = 70 on.
  vi::CenterlinePath trunk = Straight(vi::Point3::Zero(), vi::Point3::UnitX(), 100.0, 2.0);
  vi::CenterlinePath side = Straight(vi::Point3(70, -30, 0), vi::Point3::UnitY(), 30.0, 1.0);
  const vi::CenterlinePath rest = Straight(vi::Point3(70, 0, 0), vi::Point3::UnitX(), 30.0, 2.0);
  side.Points.insert(side.Points.end(), rest.Points.begin() + 1, rest.Points.end());
  side.Radii.insert(side.Radii.end(), rest.Radii.begin() + 1, rest.Radii.end());
  const std::optional<vi::PathStretch> stretch = vi::LongestBranchFreeStretch({ trunk, side });
  ASSERT_TRUE(stretch);
  EXPECT_EQ(stretch->Path, 0u);
  EXPECT_DOUBLE_EQ(stretch->From, 0.0);
  EXPECT_NEAR(stretch->To, 70.0, 1e-9);
}

TEST(DefaultLocations, BranchBetweenTwoPoints)
{
  const std::vector<vi::CenterlinePath> paths = YPaths();
  EXPECT_TRUE(vi::NoBranchBetween(paths, vi::Point3(10, 0.5, 0), vi::Point3(30, 0, 0.5)));
  EXPECT_TRUE(vi::NoBranchBetween(paths, vi::Point3(90, 0, 0), vi::Point3(60, 0, 0)));
  EXPECT_FALSE(vi::NoBranchBetween(paths, vi::Point3(30, 0, 0), vi::Point3(60, 0, 0)));
  // A point on the branch, off the longest path.
  EXPECT_FALSE(vi::NoBranchBetween(paths, vi::Point3(40, 20, 0), vi::Point3(41, 0, 0)));
  EXPECT_FALSE(vi::NoBranchBetween({}, vi::Point3(10, 0, 0), vi::Point3(30, 0, 0)));
}

TEST(DefaultLocations, DeviceEndsAreTheLandmarksUnlessABranchLeavesBetween)
{
  const std::vector<vi::CenterlinePath> paths = YPaths();
  vtkNew<vtkPolyData> across;
  vtkNew<vtkDoubleArray> proximal;
  proximal->SetName("ProximalPoint");
  proximal->SetNumberOfComponents(3);
  proximal->InsertNextTuple3(20, 0, 0);
  across->GetFieldData()->AddArray(proximal);
  vtkNew<vtkDoubleArray> distal;
  distal->SetName("DistalPoint");
  distal->SetNumberOfComponents(3);
  distal->InsertNextTuple3(80, 0, 0);
  across->GetFieldData()->AddArray(distal);

  // 20 and 80 straddle the branch at 40: the thirds of [40, 100] instead.
  std::optional<std::pair<vi::Point3, vi::Point3>> ends = vi::DefaultDeviceEnds({ across }, paths);
  ASSERT_TRUE(ends);
  const vi::PathStretch stretch = *vi::LongestBranchFreeStretch(paths);
  EXPECT_NEAR(ends->first.x(), stretch.From + (100.0 - stretch.From) / 3.0, 1e-9);
  EXPECT_NEAR(ends->second.x(), stretch.From + 2.0 * (100.0 - stretch.From) / 3.0, 1e-9);

  // Both beyond it: the landmarks themselves, also without paths.
  distal->SetTuple3(0, 95, 0, 0);
  proximal->SetTuple3(0, 50, 0, 0);
  ends = vi::DefaultDeviceEnds({ nullptr, across }, paths);
  ASSERT_TRUE(ends);
  EXPECT_EQ(ends->first, vi::Point3(50, 0, 0));
  EXPECT_EQ(ends->second, vi::Point3(95, 0, 0));
  EXPECT_TRUE(vi::DefaultDeviceEnds({ across }, {}));

  // Neither landmarks nor paths: nothing.
  vtkNew<vtkPolyData> bare;
  EXPECT_FALSE(vi::DefaultDeviceEnds({ bare }, {}));
}

TEST(DefaultLocations, CutPlaceIsTheLesionOrTheMiddle)
{
  const std::vector<vi::CenterlinePath> paths = YPaths();
  vtkNew<vtkPolyData> bare;
  std::optional<vi::CutPlace> place = vi::DefaultCutPlace({ bare }, paths);
  ASSERT_TRUE(place);
  const vi::PathStretch stretch = *vi::LongestBranchFreeStretch(paths);
  EXPECT_NEAR(place->Origin.x(), 0.5 * (stretch.From + stretch.To), 1e-9);
  ASSERT_TRUE(place->Normal);
  EXPECT_NEAR(std::abs(place->Normal->x()), 1.0, 1e-12);

  // The lesion on the branch: the branch's tangent there.
  vtkNew<vtkPolyData> lesion;
  AddLandmark(lesion, "LesionPoint", 3, 0.0);
  lesion->GetFieldData()->GetArray("LesionPoint")->SetTuple3(0, 40.2, 15, 0);
  place = vi::DefaultCutPlace({ lesion }, paths);
  ASSERT_TRUE(place);
  EXPECT_EQ(place->Origin, vi::Point3(40.2, 15, 0));
  ASSERT_TRUE(place->Normal);
  EXPECT_NEAR(std::abs(place->Normal->y()), 1.0, 1e-12);
  // Without paths, the lesion without a normal.
  place = vi::DefaultCutPlace({ lesion }, {});
  ASSERT_TRUE(place);
  EXPECT_FALSE(place->Normal);
  EXPECT_FALSE(vi::DefaultCutPlace({ bare }, {}));
}
