// vtkVesselCenterline's DefaultInletPoint (where ParaView starts the
// InletPoint handle): the centroid of the largest opening, known after
// UpdateInformation() once the input has its data, where the computed
// centerline starts; not worked out while InletPoint is set.
#include "viCenterlineGeometry.h"
#include "viTestUtilities.h"

#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

TEST(InletDefault, IsTheCentroidOfTheLargestOpening)
{
  for (int model : { vtkVesselPhantomSource::THORACIC_ANEURYSM, vtkVesselPhantomSource::CORONARY_STENOSIS })
  {
    const vitest::Phantom phantom = vitest::MakePhantom(model);
    vtkNew<vtkVesselCenterline> centerline;
    centerline->SetInputData(phantom.Surface);
    centerline->UpdateInformation();
    const vi::Point3 inlet(centerline->GetDefaultInletPoint());
    // The phantom's inlet (its first path's start) is its largest opening.
    const vi::CenterlinePath truth = vi::ReadCenterlinePaths(phantom.Centerlines)[0];
    EXPECT_LT((inlet - truth.Points.front()).norm(), 0.05 * truth.Radii.front()) << vitest::ModelName(model);
    // The centerline computed without UseInletPoint starts there.
    centerline->Update();
    const vi::CenterlinePath computed = vi::ReadCenterlinePaths(centerline->GetOutput())[0];
    EXPECT_LT((inlet - computed.Points.front()).norm(), 1e-9) << vitest::ModelName(model);
  }

  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  vtkNew<vtkVesselCenterline> placed;
  placed->SetInputData(tube.Surface);
  placed->SetInletPoint(1.0, 2.0, 3.0);
  placed->UpdateInformation();
  EXPECT_EQ(vi::Point3(placed->GetDefaultInletPoint()), vi::Point3::Zero());
}
