// vtkFlowDomain and its cores: every opening of the phantoms capped flat
// and labelled (the inlet first, one label per outlet), watertight, caps
// of the openings' areas; caps the input has kept; flow extensions where
// they should be; TetGen's and Gmsh's volume meshes with every boundary
// face labelled, the labelled areas and the volume of the surface, the
// same between the two; Gmsh's refinement at the wall; bad input.
#include "viBoundaryLoops.h"
#include "viFlowDomain.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"
#include "viVesselPhantom.h"

#include <vtkFlowDomain.h>
#include <vtkVesselPhantomSource.h>

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkStaticPointLocator.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <set>

namespace
{
using vi::Pi;

struct DomainRun
{
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkUnstructuredGrid> Volume;
  std::vector<std::string> Errors;
  double Seconds = 0.0;
};

// `configure` sets what the test is about on a filter at its defaults.
DomainRun RunFlowDomain(vtkPolyData* input, const std::function<void(vtkFlowDomain*)>& configure)
{
  vtkNew<vtkFlowDomain> filter;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(filter);
  filter->SetInputData(input);
  configure(filter);
  const auto start = std::chrono::steady_clock::now();
  filter->Update();
  DomainRun run;
  run.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.Surface = vitest::Copy(filter->GetOutput());
  run.Volume = vtkSmartPointer<vtkUnstructuredGrid>::New();
  run.Volume->DeepCopy(filter->GetVolumeMesh());
  run.Errors = messages->Errors;
  return run;
}

DomainRun RunFlowDomain(vtkPolyData* input, double extension = 0.0, bool volume = false,
  const vi::Point3* inlet = nullptr, const char* tetgen = "tetgen")
{
  return RunFlowDomain(input, [&](vtkFlowDomain* filter) {
    filter->SetFlowExtensionLength(extension);
    filter->SetGenerateVolumeMesh(volume);
    filter->SetTetGenExecutable(tetgen);
    if (inlet)
    {
      filter->SetInletPoint(inlet->x(), inlet->y(), inlet->z());
      filter->UseInletPointOn();
    }
  });
}

DomainRun RunGmsh(vtkPolyData* input, double extension, double wallRefinement = 0.0, const char* gmsh = "gmsh")
{
  return RunFlowDomain(input, [&](vtkFlowDomain* filter) {
    filter->SetFlowExtensionLength(extension);
    filter->GenerateVolumeMeshOn();
    filter->SetVolumeMesherToGmsh();
    filter->SetGmshExecutable(gmsh);
    filter->SetWallRefinement(wallRefinement);
  });
}

bool GmshIsInstalled()
{
  return std::system("command -v gmsh > /dev/null 2>&1") == 0;
}

std::vector<int> CellLabels(vtkDataSet* data, const char* name)
{
  std::vector<int> labels;
  vtkDataArray* array = data->GetCellData()->GetArray(name);
  for (vtkIdType c = 0; array && c < data->GetNumberOfCells(); ++c)
  {
    labels.push_back(static_cast<int>(array->GetTuple1(c)));
  }
  return labels;
}

double TriangleArea(vtkDataSet* data, vtkIdType cell)
{
  vtkCell* triangle = data->GetCell(cell);
  double a[3], b[3], c[3];
  triangle->GetPoints()->GetPoint(0, a);
  triangle->GetPoints()->GetPoint(1, b);
  triangle->GetPoints()->GetPoint(2, c);
  return 0.5 * vi::TriangleNormal(vi::Point3(a), vi::Point3(b), vi::Point3(c)).norm();
}

// The area of every label on the triangles of `data` (other cells skipped).
std::map<int, double> LabelledAreas(vtkDataSet* data)
{
  std::map<int, double> areas;
  const std::vector<int> labels = CellLabels(data, "ModelFaceID");
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
  {
    if (data->GetCellType(c) == VTK_TRIANGLE)
    {
      areas[labels[c]] += TriangleArea(data, c);
    }
  }
  return areas;
}

vi::Point3 FieldTuple(vtkPolyData* data, const char* name, vtkIdType cap)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  vi::Point3 value = vi::Point3::Zero();
  for (int k = 0; array && k < array->GetNumberOfComponents(); ++k)
  {
    value[k] = array->GetComponent(cap, k);
  }
  return value;
}

// Every edge of the triangles is shared by exactly two of them, used once
// each way.
void ExpectWatertight(vtkPolyData* surface)
{
  const vi::TriangleSurface triangles = vi::ToTriangleSurface(surface);
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  for (const vi::Triangle& t : triangles.Triangles)
  {
    for (int e = 0; e < 3; ++e)
    {
      ++directed[{ t[e], t[(e + 1) % 3] }];
    }
  }
  std::size_t bad = 0;
  for (const auto& [edge, count] : directed)
  {
    const auto reverse = directed.find({ edge.second, edge.first });
    bad += count != 1 || reverse == directed.end() || reverse->second != 1 ? 1 : 0;
  }
  EXPECT_EQ(bad, 0u) << "edges not shared by two consistently oriented triangles";
  EXPECT_TRUE(vi::ExtractBoundaryLoops(triangles).empty());
}

// The largest distance of a vertex of the cap labelled `label` from its
// plane (CapCenter, CapNormal), over its radius.
double CapFlatness(vtkPolyData* surface, int label)
{
  const std::vector<int> labels = CellLabels(surface, "ModelFaceID");
  const vi::Point3 centre = FieldTuple(surface, "CapCenter", label - 2);
  const vi::Point3 normal = FieldTuple(surface, "CapNormal", label - 2);
  const double radius = FieldTuple(surface, "CapEquivalentRadius", label - 2)[0];
  double largest = 0.0;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    if (labels[c] != label)
    {
      continue;
    }
    for (vtkIdType v : vitest::CellPoints(surface, c))
    {
      largest = std::max(largest, std::abs(normal.dot(vitest::PointOf(surface, v) - centre)));
    }
  }
  return largest / radius;
}

} // namespace

class FlowDomainOfPhantom : public testing::TestWithParam<int>
{
};

TEST_P(FlowDomainOfPhantom, CapsEveryOpeningFlatAndLabelsIt)
{
  const int model = GetParam();
  const vitest::Phantom phantom = vitest::MakePhantom(model);
  const vi::PhantomDescription description = vi::DescribePhantom(static_cast<vi::PhantomModel>(model));
  const std::size_t openings = description.Openings.size();
  const vi::Point3 inlet = description.Openings[0].Center;
  const DomainRun run = RunFlowDomain(phantom.Surface, 0.0, false, &inlet);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  ExpectWatertight(run.Surface);
  vitest::ExpectOneCleanManifold(run.Surface); // no cap folds over itself
  // The input's triangles first, as they were, all wall.
  const std::vector<int> labels = CellLabels(run.Surface, "ModelFaceID");
  for (vtkIdType c = 0; c < phantom.Surface->GetNumberOfCells(); ++c)
  {
    ASSERT_EQ(labels[c], 1);
  }
  EXPECT_EQ(CellLabels(run.Surface, "CellEntityIds"), labels);
  // One label per opening, the inlet's 2, outlets 3 .. openings + 1.
  const std::set<int> distinct(labels.begin(), labels.end());
  EXPECT_EQ(distinct.size(), openings + 1);
  EXPECT_EQ(*distinct.rbegin(), static_cast<int>(openings) + 1);
  ASSERT_EQ(run.Surface->GetFieldData()->GetArray("CapArea")->GetNumberOfTuples(), static_cast<vtkIdType>(openings));
  EXPECT_LT((FieldTuple(run.Surface, "CapCenter", 0) - inlet).norm(), 0.05 * description.Openings[0].Radius);
  // Each cap flat, facing out, of its rim's area (and pi r^2 where the
  // phantom resolves the opening); the labelled areas
  // are those of the field data.
  const std::map<int, double> areas = LabelledAreas(run.Surface);
  const std::vector<vi::BoundaryLoop> rims = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(phantom.Surface));
  ASSERT_EQ(rims.size(), openings);
  for (std::size_t k = 0; k < openings; ++k)
  {
    const int label = static_cast<int>(k) + 2;
    const vi::Point3 centre = FieldTuple(run.Surface, "CapCenter", static_cast<vtkIdType>(k));
    const vi::PhantomOpening* nearest = &description.Openings[0];
    for (const vi::PhantomOpening& opening : description.Openings)
    {
      nearest = (opening.Center - centre).norm() < (nearest->Center - centre).norm() ? &opening : nearest;
    }
    const double area = FieldTuple(run.Surface, "CapArea", static_cast<vtkIdType>(k))[0];
    const double expected = Pi * nearest->Radius * nearest->Radius;
    std::cout << vitest::ModelName(model) << " cap " << label << ": area " << area << ", pi r^2 " << expected
              << " (" << 100.0 * (area / expected - 1.0) << " %), flatness " << CapFlatness(run.Surface, label)
              << "\n";
    // The phantom's rim is a few voxels across at the smallest outlets
    // (0.4 mm): its area is the segmentation's there, not pi r^2.
    if (nearest->Radius >= 3.0 * phantom.VoxelSize)
    {
      EXPECT_NEAR(area, expected, 0.02 * expected);
    }
    EXPECT_NEAR(areas.at(label), area, 1e-9 * area);
    EXPECT_LT(CapFlatness(run.Surface, label), 1e-6);
    const vi::BoundaryLoop* rim = &rims[0];
    for (const vi::BoundaryLoop& loop : rims)
    {
      rim = (loop.Centroid - centre).norm() < (rim->Centroid - centre).norm() ? &loop : rim;
    }
    EXPECT_NEAR(area, rim->Area, 1e-6 * rim->Area);
    EXPECT_GT(FieldTuple(run.Surface, "CapNormal", static_cast<vtkIdType>(k)).dot(-nearest->InwardNormal), 0.999);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, FlowDomainOfPhantom,
  testing::Values(vtkVesselPhantomSource::TUBE, vtkVesselPhantomSource::COARCTATION,
    vtkVesselPhantomSource::CORONARY_STENOSIS, vtkVesselPhantomSource::ABDOMINAL_ANEURYSM,
    vtkVesselPhantomSource::CORONARY_TREE),
  [](const testing::TestParamInfo<int>& info) { return vitest::ModelName(info.param); });

TEST(FlowDomain, TheLargestOpeningIsTheInletByDefault)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS);
  const vi::PhantomDescription description = vi::DescribePhantom(vi::PhantomModel::CoronaryStenosis);
  const DomainRun byArea = RunFlowDomain(phantom.Surface);
  ASSERT_TRUE(byArea.Errors.empty());
  EXPECT_LT((FieldTuple(byArea.Surface, "CapCenter", 0) - description.Openings[0].Center).norm(), 0.1);
  // The side branch's outlet, asked for, becomes the inlet (label 2).
  const vi::Point3 side = description.Openings[2].Center;
  const DomainRun byPoint = RunFlowDomain(phantom.Surface, 0.0, false, &side);
  ASSERT_TRUE(byPoint.Errors.empty());
  EXPECT_LT((FieldTuple(byPoint.Surface, "CapCenter", 0) - side).norm(), 0.1);
}

TEST(FlowDomain, KeepsTheCapsItIsGiven)
{
  vitest::PhantomMesh capped;
  capped.Capped = true;
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS, 1.0, 0, 1.0, capped);
  const DomainRun run = RunFlowDomain(phantom.Surface);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  ASSERT_EQ(run.Surface->GetNumberOfCells(), phantom.Surface->GetNumberOfCells());
  ASSERT_EQ(run.Surface->GetNumberOfPoints(), phantom.Surface->GetNumberOfPoints());
  ExpectWatertight(run.Surface);
  // The phantom's labels are the inlet first, then the outlets largest
  // first: the same.
  EXPECT_EQ(CellLabels(run.Surface, "ModelFaceID"), CellLabels(phantom.Surface, "ModelFaceID"));
  for (vtkIdType v = 0; v < run.Surface->GetNumberOfPoints(); ++v)
  {
    ASSERT_TRUE(vitest::SameBits(vitest::PointOf(run.Surface, v), vitest::PointOf(phantom.Surface, v)));
  }
}

TEST(FlowDomain, FlowExtensionsLengthenEveryOpening)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS);
  const DomainRun plain = RunFlowDomain(phantom.Surface);
  const double radii = 5.0;
  const DomainRun extended = RunFlowDomain(phantom.Surface, radii);
  ASSERT_TRUE(plain.Errors.empty() && extended.Errors.empty());
  ExpectWatertight(extended.Surface);
  vitest::ExpectOneCleanManifold(extended.Surface);
  const std::vector<int> labels = CellLabels(extended.Surface, "ModelFaceID");
  const std::vector<int> entities = CellLabels(extended.Surface, "CellEntityIds");
  const std::set<int> distinct(labels.begin(), labels.end());
  EXPECT_EQ(distinct, (std::set<int>{ 1, 2, 3, 4, 5, 6, 7 })); // wall, 3 caps, 3 extensions
  for (std::size_t c = 0; c < labels.size(); ++c)
  {
    ASSERT_EQ(entities[c], labels[c] > 4 ? 1 : labels[c]);
  }
  double added = 0.0;
  for (vtkIdType k = 0; k < 3; ++k)
  {
    // The cap moved out along its normal by five of its radii, and is round.
    const double radius = FieldTuple(plain.Surface, "CapEquivalentRadius", k)[0];
    const vi::Point3 moved =
      FieldTuple(extended.Surface, "CapCenter", k) - FieldTuple(plain.Surface, "CapCenter", k);
    const vi::Point3 normal = FieldTuple(plain.Surface, "CapNormal", k);
    std::cout << "cap " << k + 2 << ": moved " << moved.norm() << " along its normal by " << moved.dot(normal)
              << " (" << radii * radius << " expected)\n";
    EXPECT_NEAR(moved.dot(normal), radii * radius, 0.03 * radii * radius);
    EXPECT_LT((moved - moved.dot(normal) * normal).norm(), 0.05 * radius);
    EXPECT_NEAR(FieldTuple(extended.Surface, "CapArea", k)[0], FieldTuple(plain.Surface, "CapArea", k)[0],
      0.03 * FieldTuple(plain.Surface, "CapArea", k)[0]);
    EXPECT_LT(CapFlatness(extended.Surface, k + 2), 1e-9);
    added += Pi * radius * radius * radii * radius;
  }
  // The extensions add their cylinders' volume.
  const double before = vitest::EnclosedVolume(plain.Surface), after = vitest::EnclosedVolume(extended.Surface);
  std::cout << "volume " << before << " -> " << after << " (cylinders " << added << ")\n";
  EXPECT_NEAR(after - before, added, 0.05 * added);
}

namespace
{
// The volume mesh's promises: every boundary face of the tetrahedra is one
// of its labelled triangles, each label covering the surface's area.
void ExpectLabelledVolumeMesh(const DomainRun& run)
{
  vtkUnstructuredGrid* volume = run.Volume;
  ASSERT_GT(volume->GetNumberOfCells(), 0);
  const std::vector<int> labels = CellLabels(volume, "CellEntityIds");
  std::map<std::array<vtkIdType, 3>, int> faceUse;
  std::set<std::array<vtkIdType, 3>> labelled;
  std::size_t tetrahedra = 0;
  double tetVolume = 0.0;
  for (vtkIdType c = 0; c < volume->GetNumberOfCells(); ++c)
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    volume->GetCellPoints(c, count, ids);
    if (volume->GetCellType(c) == VTK_TETRA)
    {
      ++tetrahedra;
      ASSERT_EQ(labels[c], 0);
      const int faces[4][3] = { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } };
      for (const auto& f : faces)
      {
        std::array<vtkIdType, 3> key = { ids[f[0]], ids[f[1]], ids[f[2]] };
        std::sort(key.begin(), key.end());
        ++faceUse[key];
      }
      double p[4][3];
      for (int k = 0; k < 4; ++k)
      {
        volume->GetPoint(ids[k], p[k]);
      }
      const vi::Point3 a(p[0]), b(p[1]), cc(p[2]), d(p[3]);
      const double signedVolume = (b - a).cross(cc - a).dot(d - a) / 6.0; // VTK's order: positive
      ASSERT_GT(signedVolume, 0.0) << "tetrahedron " << c;
      tetVolume += signedVolume;
    }
    else
    {
      ASSERT_EQ(volume->GetCellType(c), VTK_TRIANGLE);
      ASSERT_GT(labels[c], 0) << "an unlabelled boundary face";
      std::array<vtkIdType, 3> key = { ids[0], ids[1], ids[2] };
      std::sort(key.begin(), key.end());
      labelled.insert(key);
    }
  }
  std::size_t boundary = 0, missing = 0;
  for (const auto& [face, uses] : faceUse)
  {
    if (uses == 1)
    {
      ++boundary;
      missing += labelled.count(face) ? 0 : 1;
    }
  }
  EXPECT_EQ(missing, 0u) << "boundary faces of the tetrahedra without a label";
  EXPECT_EQ(boundary, labelled.size());
  const std::map<int, double> surfaceAreas = LabelledAreas(run.Surface), meshAreas = LabelledAreas(volume);
  ASSERT_EQ(surfaceAreas.size(), meshAreas.size());
  for (const auto& [label, area] : surfaceAreas)
  {
    std::cout << "label " << label << ": surface " << area << ", volume mesh " << meshAreas.at(label) << "\n";
    EXPECT_NEAR(meshAreas.at(label), area, 0.01 * area);
  }
  const double enclosed = vitest::EnclosedVolume(run.Surface);
  std::cout << tetrahedra << " tetrahedra, " << boundary << " boundary faces; volume " << tetVolume
            << " (surface encloses " << enclosed << ")\n";
  EXPECT_NEAR(tetVolume, enclosed, 1e-6 * enclosed);
}
} // namespace

TEST(FlowDomain, TetGenVolumeMeshOfTheTube)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::TUBE, 2.0);
  const DomainRun run = RunFlowDomain(phantom.Surface, 0.0, true);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  ExpectLabelledVolumeMesh(run);
}

TEST(FlowDomain, TetGenVolumeMeshOfTheExtendedCoronaryStenosis)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS, 1.5);
  const DomainRun run = RunFlowDomain(phantom.Surface, 3.0, true);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  ExpectLabelledVolumeMesh(run);
  const std::vector<int> labels = CellLabels(run.Volume, "ModelFaceID");
  EXPECT_EQ(std::set<int>(labels.begin(), labels.end()), (std::set<int>{ 0, 1, 2, 3, 4, 5, 6, 7 }));
}

namespace
{
struct TetrahedronSizes
{
  std::size_t Count = 0;
  double Volume = 0.0;
  // Mean volume of the tetrahedra whose centroid lies nearer the wall
  // than `layer`, and of the others.
  double MeanNearWall = 0.0, MeanInCore = 0.0;
};

TetrahedronSizes MeasureTetrahedra(vtkUnstructuredGrid* volume, double layer)
{
  // The wall's vertices, dense enough on the phantoms (edges well under
  // `layer`) to stand for the wall.
  const std::vector<int> labels = CellLabels(volume, "ModelFaceID");
  vtkNew<vtkPoints> wall;
  for (vtkIdType c = 0; c < volume->GetNumberOfCells(); ++c)
  {
    if (volume->GetCellType(c) == VTK_TRIANGLE && labels[c] == 1)
    {
      vtkIdType count = 0;
      const vtkIdType* ids = nullptr;
      volume->GetCellPoints(c, count, ids);
      for (vtkIdType k = 0; k < count; ++k)
      {
        wall->InsertNextPoint(volume->GetPoint(ids[k]));
      }
    }
  }
  vtkNew<vtkPolyData> wallPoints;
  wallPoints->SetPoints(wall);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(wallPoints);
  locator->BuildLocator();
  TetrahedronSizes sizes;
  double nearSum = 0.0, coreSum = 0.0;
  std::size_t nearCount = 0, coreCount = 0;
  for (vtkIdType c = 0; c < volume->GetNumberOfCells(); ++c)
  {
    if (volume->GetCellType(c) != VTK_TETRA)
    {
      continue;
    }
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    volume->GetCellPoints(c, count, ids);
    const vi::Point3 a(volume->GetPoint(ids[0])), b(volume->GetPoint(ids[1])), cc(volume->GetPoint(ids[2])),
      d(volume->GetPoint(ids[3]));
    const double tetVolume = std::abs((b - a).cross(cc - a).dot(d - a)) / 6.0;
    const vi::Point3 centroid = 0.25 * (a + b + cc + d);
    const vtkIdType nearest = locator->FindClosestPoint(centroid.data());
    const bool nearWall = (vi::Point3(wall->GetPoint(nearest)) - centroid).norm() < layer;
    (nearWall ? nearSum : coreSum) += tetVolume;
    ++(nearWall ? nearCount : coreCount);
    sizes.Volume += tetVolume;
    ++sizes.Count;
  }
  sizes.MeanNearWall = nearCount ? nearSum / static_cast<double>(nearCount) : 0.0;
  sizes.MeanInCore = coreCount ? coreSum / static_cast<double>(coreCount) : 0.0;
  return sizes;
}
} // namespace

TEST(FlowDomain, GmshVolumeMeshOfTheTube)
{
  if (!GmshIsInstalled())
  {
    GTEST_SKIP() << "the gmsh program is not installed (Debian: gmsh)";
  }
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::TUBE, 2.0);
  const DomainRun run = RunGmsh(phantom.Surface, 0.0);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  ExpectLabelledVolumeMesh(run);
  // The surface's own triangles, not a remeshed boundary.
  EXPECT_EQ(LabelledAreas(run.Volume).size(), 3u);
  std::size_t triangles = 0;
  for (vtkIdType c = 0; c < run.Volume->GetNumberOfCells(); ++c)
  {
    triangles += run.Volume->GetCellType(c) == VTK_TRIANGLE ? 1 : 0;
  }
  EXPECT_EQ(triangles, static_cast<std::size_t>(run.Surface->GetNumberOfCells()));
  EXPECT_EQ(run.Volume->GetFieldData()->GetArray("CapArea")->GetNumberOfTuples(), 2);
}

// The same extended CoronaryStenosis domain by both meshers: each label's
// area and the whole volume within 1 % of each other, one outlet label
// per opening but the inlet.
TEST(FlowDomain, TetGenAndGmshMeshTheSameDomain)
{
  if (!GmshIsInstalled())
  {
    GTEST_SKIP() << "the gmsh program is not installed (Debian: gmsh)";
  }
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS, 1.5);
  const std::size_t openings = vi::DescribePhantom(vi::PhantomModel::CoronaryStenosis).Openings.size();
  const DomainRun tetgen = RunFlowDomain(phantom.Surface, 3.0, true);
  const DomainRun gmsh = RunGmsh(phantom.Surface, 3.0);
  ASSERT_TRUE(tetgen.Errors.empty()) << tetgen.Errors.front();
  ASSERT_TRUE(gmsh.Errors.empty()) << gmsh.Errors.front();
  ExpectLabelledVolumeMesh(gmsh);
  const std::map<int, double> tetgenAreas = LabelledAreas(tetgen.Volume), gmshAreas = LabelledAreas(gmsh.Volume);
  ASSERT_EQ(tetgenAreas.size(), gmshAreas.size());
  std::size_t outlets = 0;
  for (const auto& [label, area] : tetgenAreas)
  {
    std::cout << "label " << label << ": TetGen " << area << ", Gmsh " << gmshAreas.at(label) << " ("
              << 100.0 * (gmshAreas.at(label) / area - 1.0) << " %)\n";
    EXPECT_NEAR(gmshAreas.at(label), area, 0.01 * area);
    outlets += label > vi::InletFaceId && label <= static_cast<int>(openings) + 1 ? 1 : 0;
  }
  EXPECT_EQ(outlets, openings - 1);
  const TetrahedronSizes a = MeasureTetrahedra(tetgen.Volume, 0.0), b = MeasureTetrahedra(gmsh.Volume, 0.0);
  std::cout << "TetGen: " << a.Count << " tetrahedra, volume " << a.Volume << ", " << tetgen.Seconds
            << " s; Gmsh: " << b.Count << " tetrahedra, volume " << b.Volume << ", " << gmsh.Seconds << " s\n";
  EXPECT_NEAR(b.Volume, a.Volume, 0.01 * a.Volume);
}

// Near the wall (within a fifth of the tube's 4 mm radius) the tetrahedra
// are less than half the core's with WallRefinement 3 over the default
// 0.3 radii, and without it their share of the core's is more than twice
// that. The default voxel: Gmsh 4.8 refines a layer only some two surface
// edges thick or more, and at twice the voxel it is about one.
TEST(FlowDomain, GmshRefinesAtTheWall)
{
  if (!GmshIsInstalled())
  {
    GTEST_SKIP() << "the gmsh program is not installed (Debian: gmsh)";
  }
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  const double layer = 0.2 * 4.0;
  const DomainRun plain = RunGmsh(phantom.Surface, 0.0);
  const DomainRun refined = RunGmsh(phantom.Surface, 0.0, 3.0);
  ASSERT_TRUE(plain.Errors.empty()) << plain.Errors.front();
  ASSERT_TRUE(refined.Errors.empty()) << refined.Errors.front();
  ExpectLabelledVolumeMesh(refined);
  const TetrahedronSizes off = MeasureTetrahedra(plain.Volume, layer), on = MeasureTetrahedra(refined.Volume, layer);
  std::cout << "off: " << off.Count << " tetrahedra, mean volume " << off.MeanNearWall << " near the wall, "
            << off.MeanInCore << " in the core; on: " << on.Count << ", " << on.MeanNearWall << ", " << on.MeanInCore
            << "\n";
  EXPECT_LT(on.MeanNearWall, 0.5 * on.MeanInCore);
  EXPECT_GT(off.MeanNearWall / off.MeanInCore, 2.0 * on.MeanNearWall / on.MeanInCore);
}

TEST(FlowDomain, BadInputGetsOneErrorAndEmptyOutputs)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE, 2.0);
  struct Case
  {
    vtkPolyData* Input;
    double Extension;
    bool Volume;
    const char* TetGen;
    const char* Mentions;
  };
  vtkNew<vtkSphereSource> sphere; // closed, nothing to cap
  sphere->Update();
  vtkNew<vtkPolyData> empty;
  const Case cases[] = { { tube.Surface, -1.0, false, "tetgen", "FlowExtensionLength" },
    { tube.Surface, 0.0, true, "/nonexistent/tetgen", "TetGenExecutable" },
    { sphere->GetOutput(), 0.0, false, "tetgen", "open it" }, { empty, 0.0, false, "tetgen", "" } };
  const auto expectOneError = [](const DomainRun& run, const std::vector<std::string>& mentions) {
    ASSERT_EQ(run.Errors.size(), 1u) << mentions.front();
    for (const std::string& mention : mentions)
    {
      EXPECT_NE(run.Errors[0].find(mention), std::string::npos) << run.Errors[0];
    }
    EXPECT_EQ(run.Surface->GetNumberOfPoints(), 0);
    EXPECT_EQ(run.Volume->GetNumberOfPoints(), 0);
  };
  for (const Case& c : cases)
  {
    expectOneError(RunFlowDomain(c.Input, c.Extension, c.Volume, nullptr, c.TetGen), { c.Mentions });
  }
  // A missing program names itself, its Debian package and the other
  // mesher.
  expectOneError(RunFlowDomain(tube.Surface, 0.0, true, nullptr, "/nonexistent/tetgen"), { "Debian: tetgen", "Gmsh" });
  expectOneError(RunGmsh(tube.Surface, 0.0, 0.0, "/nonexistent/gmsh"), { "GmshExecutable", "Debian: gmsh", "TetGen" });
  expectOneError(RunFlowDomain(tube.Surface,
                   [](vtkFlowDomain* filter) {
                     filter->GenerateVolumeMeshOn();
                     filter->SetVolumeMesher(7);
                   }),
    { "VolumeMesher" });
  expectOneError(RunGmsh(tube.Surface, 0.0, 0.5), { "WallRefinement" });
  expectOneError(RunGmsh(tube.Surface, 0.0, -1.0), { "WallRefinement" });
  expectOneError(RunFlowDomain(tube.Surface,
                   [](vtkFlowDomain* filter) {
                     filter->GenerateVolumeMeshOn();
                     filter->SetVolumeMesherToGmsh();
                     filter->SetWallRefinement(2.0);
                     filter->SetWallRefinementThickness(0.0);
                   }),
    { "WallRefinementThickness" });
}
