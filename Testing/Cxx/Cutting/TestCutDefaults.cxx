// Where ParaView starts the plane of vtkSplitByPlane and the ContourPoint of
// vtkMorphTransition: DefaultOrigin at the phantom's LesionPoint with the
// centerline's tangent as DefaultNormal, or, without the landmark, in the
// middle of the (computed) centerline; a split there gives two parts.
// DefaultContourPoint at the centre of the part's cut contour. Nothing is
// worked out for points that are set.
#include "viCenterlineGeometry.h"
#include "viTestUtilities.h"

#include <vtkMorphTransition.h>
#include <vtkSplitByPlane.h>
#include <vtkVesselPhantomSource.h>

#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>

TEST(CutDefaults, OriginAtTheLesionAcrossTheCenterline)
{
  const vitest::Phantom coarctation = vitest::MakePhantom(vtkVesselPhantomSource::COARCTATION);
  vtkNew<vtkSplitByPlane> split;
  split->SetInputData(coarctation.Surface);
  split->UpdateInformation(); // no centerline on port 1: one is computed
  EXPECT_EQ(vi::Point3(split->GetDefaultOrigin()), vitest::Landmark(coarctation.Surface, "LesionPoint"));
  const std::vector<vi::CenterlinePath> truth = vi::ReadCenterlinePaths(coarctation.Centerlines);
  const vi::CenterlineLocation at = vi::ProjectOntoCenterlines(truth, vi::Point3(split->GetDefaultOrigin()));
  const vi::Point3 tangent = vi::TangentAt(truth[at.Path].Points, at.Location);
  EXPECT_GT(std::abs(tangent.dot(vi::Point3(split->GetDefaultNormal()))), std::cos(5.0 * vi::Pi / 180.0));

  vtkNew<vtkSplitByPlane> placed;
  placed->SetInputData(coarctation.Surface);
  placed->SetOrigin(1.0, 0.0, 0.0);
  placed->UpdateInformation();
  EXPECT_EQ(vi::Point3(placed->GetDefaultOrigin()), vi::Point3::Zero());
}

TEST(CutDefaults, WithoutALesionTheMiddleOfTheCenterlineAndTheContoursCentre)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  vtkNew<vtkSplitByPlane> split;
  split->SetInputData(tube.Surface);
  split->SetCenterlineData(tube.Centerlines);
  split->UpdateInformation();
  const vi::Point3 origin(split->GetDefaultOrigin());
  const vi::CenterlinePath truth = vi::ReadCenterlinePaths(tube.Centerlines)[0];
  const double length = vi::ArcLengths(truth.Points).back();
  const vi::PolylineLocation at = vi::ClosestPointOnPolyline(truth.Points, origin);
  EXPECT_NEAR(at.Abscissa, 0.5 * length, 1e-6);
  EXPECT_LT(at.Distance, 1e-9);
  EXPECT_NEAR(std::abs(vi::TangentAt(truth.Points, at).dot(vi::Point3(split->GetDefaultNormal()))), 1.0, 1e-9);

  // Cut there, with the default normal.
  split->SetOrigin(split->GetDefaultOrigin());
  split->SetNormal(split->GetDefaultNormal());
  split->Update();
  ASSERT_GT(split->GetOutput(0)->GetNumberOfCells(), 0);
  ASSERT_GT(split->GetOutput(1)->GetNumberOfCells(), 0);
  const vi::Point3 plane(split->GetPlanePoint());

  // The front part's cut contour: ContourPoint starts at its centre.
  vtkNew<vtkMorphTransition> morph;
  morph->SetInputConnection(split->GetOutputPort(1));
  morph->UpdateInformation();
  const vi::Point3 contourPoint(morph->GetDefaultContourPoint());
  EXPECT_LT((contourPoint - origin).norm(), 0.1 * truth.Radii.front());
  EXPECT_LT(std::abs((contourPoint - plane).dot(vi::Point3(split->GetNormalUsed()))), 1e-6);
  morph->Update();
  EXPECT_GT(morph->GetOutput()->GetNumberOfCells(), 0);
}
