// Every public filter on corrupted copies of the real abdominal aorta and of
// the ThoracicAneurysm phantom: duplicate points, a flipped triangle, a
// hole, a non-manifold edge, a zero-area triangle, the model scaled by 1e6
// and by 1e-6, an empty input, a single triangle, NaN in a point array and
// NaN in a coordinate. Each corruption is made where the filter works (the
// wall next to the cut, the transition, the contour). Every run must return
// within a time bound, and either report an error with every output empty,
// or report none and give finite coordinates (and, from a filter that edits
// a 2-manifold, a 2-manifold). A result on the unscaled model must also be
// found on the scaled ones. The bisection, the bifurcated graft and the
// join (of a side-branch tube) run on the real aorta only: the phantom here
// does not divide.
#include "viCenterlineGeometry.h"
#include "viDefaultLocations.h"
#include "viMeshIntegrity.h"
#include "viBranchTube.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkBisectBifurcation.h>
#include <vtkBridgeTube.h>
#include <vtkJoinBranch.h>
#include <vtkMorphTransition.h>
#include <vtkSplitByPlane.h>
#include <vtkSurfaceIntegrity.h>
#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualBifurcatedStentGraft.h>
#include <vtkVirtualSideBranchStent.h>
#include <vtkVirtualStent.h>

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace
{
using vitest::Copy;
using vitest::Split;
using vitest::PointOf;

// No filter may take longer on any of these inputs; the slowest clean run
// (the centerline of the phantom) takes well under a second in Release.
// VI_TIME_LIMIT_SCALE multiplies it for builds that run many times slower
// (scripts/test-sanitized.sh sets 20: ASan and UBSan on a loaded machine
// took over 60 s for the phantom's centerline).
double TimeLimit()
{
  const char* scale = std::getenv("VI_TIME_LIMIT_SCALE");
  const double factor = scale ? std::atof(scale) : 1.0;
  return 60.0 * (factor > 0.0 ? factor : 1.0);
}
const double TimeLimitSeconds = TimeLimit();

// A run that does not return at all cannot be timed: this watchdog ends
// the test process with the case's name once the limit has passed.
class HangGuard
{
public:
  HangGuard(const std::string& what, double seconds)
    : Watchdog([this, what, seconds] {
      std::unique_lock<std::mutex> lock(this->Mutex);
      if (!this->Done.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return this->Finished; }))
      {
        std::cerr << what << " has not returned after " << seconds << " s: a hang\n";
        std::_Exit(EXIT_FAILURE);
      }
    })
  {
  }
  ~HangGuard()
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Finished = true;
    }
    this->Done.notify_one();
    this->Watchdog.join();
  }

private:
  std::mutex Mutex;
  std::condition_variable Done;
  bool Finished = false;
  std::thread Watchdog; // last: starts once the members it reads exist
};

// A triangle surface taken apart for editing: every point and triangle
// remembers which input point or cell its data come from, so that the
// rebuilt polydata's point and cell data stay consistent with it.
struct EditableSurface
{
  vtkSmartPointer<vtkPolyData> Source;
  std::vector<vi::Point3> Points;
  std::vector<vtkIdType> PointSource;
  std::vector<std::array<vtkIdType, 3>> Triangles;
  std::vector<vtkIdType> TriangleSource;
};

EditableSurface TakeApart(vtkPolyData* surface)
{
  EditableSurface edit;
  edit.Source = surface;
  for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
  {
    edit.Points.push_back(PointOf(surface, v));
    edit.PointSource.push_back(v);
  }
  // The inputs here are triangles only, so that cell ids are polygon ids.
  EXPECT_EQ(surface->GetNumberOfCells(), surface->GetNumberOfPolys());
  for (vtkIdType cell = 0; cell < surface->GetNumberOfPolys(); ++cell)
  {
    edit.Triangles.push_back(vitest::CellPoints(surface, cell));
    edit.TriangleSource.push_back(cell);
  }
  return edit;
}

vtkSmartPointer<vtkPolyData> Rebuild(const EditableSurface& edit)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const vi::Point3& p : edit.Points)
  {
    points->InsertNextPoint(p.data());
  }
  result->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  for (const auto& t : edit.Triangles)
  {
    polys->InsertNextCell({ t[0], t[1], t[2] });
  }
  result->SetPolys(polys);
  vtkPointData* sourcePoints = edit.Source->GetPointData();
  result->GetPointData()->CopyAllocate(sourcePoints, static_cast<vtkIdType>(edit.Points.size()));
  for (std::size_t v = 0; v < edit.Points.size(); ++v)
  {
    result->GetPointData()->CopyData(sourcePoints, edit.PointSource[v], static_cast<vtkIdType>(v));
  }
  vtkCellData* sourceCells = edit.Source->GetCellData();
  result->GetCellData()->CopyAllocate(sourceCells, static_cast<vtkIdType>(edit.Triangles.size()));
  for (std::size_t t = 0; t < edit.Triangles.size(); ++t)
  {
    result->GetCellData()->CopyData(sourceCells, edit.TriangleSource[t], static_cast<vtkIdType>(t));
  }
  result->GetFieldData()->DeepCopy(edit.Source->GetFieldData());
  return result;
}

vtkIdType NearestVertex(const EditableSurface& edit, const vi::Point3& site)
{
  vtkIdType nearest = 0;
  for (std::size_t v = 0; v < edit.Points.size(); ++v)
  {
    if ((edit.Points[v] - site).squaredNorm() < (edit.Points[nearest] - site).squaredNorm())
    {
      nearest = static_cast<vtkIdType>(v);
    }
  }
  return nearest;
}

// Indices of the triangles that use vertex `v`.
std::vector<std::size_t> Star(const EditableSurface& edit, vtkIdType v)
{
  std::vector<std::size_t> star;
  for (std::size_t t = 0; t < edit.Triangles.size(); ++t)
  {
    const auto& tri = edit.Triangles[t];
    if (tri[0] == v || tri[1] == v || tri[2] == v)
    {
      star.push_back(t);
    }
  }
  return star;
}

enum class Corruption
{
  None,
  DuplicatePoints,
  FlippedTriangle,
  Hole,
  NonManifoldEdge,
  ZeroAreaTriangle,
  ScaledUp,
  ScaledDown,
  Empty,
  SingleTriangle,
  NaNPointData,
  NaNCoordinate
};

std::string CorruptionName(Corruption corruption)
{
  switch (corruption)
  {
    case Corruption::None: return "None";
    case Corruption::DuplicatePoints: return "DuplicatePoints";
    case Corruption::FlippedTriangle: return "FlippedTriangle";
    case Corruption::Hole: return "Hole";
    case Corruption::NonManifoldEdge: return "NonManifoldEdge";
    case Corruption::ZeroAreaTriangle: return "ZeroAreaTriangle";
    case Corruption::ScaledUp: return "ScaledUp";
    case Corruption::ScaledDown: return "ScaledDown";
    case Corruption::Empty: return "Empty";
    case Corruption::SingleTriangle: return "SingleTriangle";
    case Corruption::NaNPointData: return "NaNPointData";
    case Corruption::NaNCoordinate: return "NaNCoordinate";
  }
  return "?";
}

double ScaleOf(Corruption corruption)
{
  return corruption == Corruption::ScaledUp ? 1e6 : corruption == Corruption::ScaledDown ? 1e-6 : 1.0;
}

// Whether the three points are exactly collinear (or repeated), as the
// integrity check decides it.
bool IsDegenerate(const vi::Point3& a, const vi::Point3& b, const vi::Point3& c)
{
  vi::TriangleSurface one;
  one.Points = { a, b, c };
  one.Triangles = { vi::Triangle{ 0, 1, 2 } };
  return vi::CheckSurfaceIntegrity(one).NumberOfDegenerateTriangles == 1;
}

// `surface` corrupted next to `site` (in the surface's own units, before
// any scaling).
vtkSmartPointer<vtkPolyData> Corrupt(vtkPolyData* surface, const vi::Point3& site, Corruption corruption)
{
  EditableSurface edit = TakeApart(surface);
  const vtkIdType v = NearestVertex(edit, site);
  const std::vector<std::size_t> star = Star(edit, v);
  EXPECT_GE(star.size(), 1u); // one or two on a contour
  switch (corruption)
  {
    case Corruption::None:
      break;
    case Corruption::DuplicatePoints:
    {
      // The star and the ring of triangles around it get their own copies
      // of their vertices (as an STL whose points were never merged): a
      // patch held to the rest only by coincident points.
      std::set<vtkIdType> starVertices;
      for (std::size_t t : star)
      {
        starVertices.insert(edit.Triangles[t].begin(), edit.Triangles[t].end());
      }
      std::vector<std::size_t> patch;
      for (std::size_t t = 0; t < edit.Triangles.size(); ++t)
      {
        const auto& tri = edit.Triangles[t];
        if (starVertices.count(tri[0]) || starVertices.count(tri[1]) || starVertices.count(tri[2]))
        {
          patch.push_back(t);
        }
      }
      std::map<vtkIdType, vtkIdType> copyOf;
      for (std::size_t t : patch)
      {
        for (vtkIdType& corner : edit.Triangles[t])
        {
          auto found = copyOf.find(corner);
          if (found == copyOf.end())
          {
            found = copyOf.emplace(corner, static_cast<vtkIdType>(edit.Points.size())).first;
            edit.Points.push_back(edit.Points[corner]);
            edit.PointSource.push_back(edit.PointSource[corner]);
          }
          corner = found->second;
        }
      }
      break;
    }
    case Corruption::FlippedTriangle:
      std::swap(edit.Triangles[star[0]][1], edit.Triangles[star[0]][2]);
      break;
    case Corruption::Hole:
      for (auto t = star.rbegin(); t != star.rend(); ++t)
      {
        edit.Triangles.erase(edit.Triangles.begin() + static_cast<std::ptrdiff_t>(*t));
        edit.TriangleSource.erase(edit.TriangleSource.begin() + static_cast<std::ptrdiff_t>(*t));
      }
      break;
    case Corruption::NonManifoldEdge:
    {
      // A fin standing outward on an edge of the star: its third triangle.
      const auto tri = edit.Triangles[star[0]];
      const vi::Point3 a = edit.Points[tri[0]], b = edit.Points[tri[1]], c = edit.Points[tri[2]];
      const vi::Point3 normal = (b - a).cross(c - a).normalized();
      edit.Points.push_back(0.5 * (a + b) + (b - a).norm() * normal);
      edit.PointSource.push_back(edit.PointSource[tri[0]]);
      edit.Triangles.push_back({ tri[1], tri[0], static_cast<vtkIdType>(edit.Points.size() - 1) });
      edit.TriangleSource.push_back(edit.TriangleSource[star[0]]);
      break;
    }
    case Corruption::ZeroAreaTriangle:
    {
      // Edge (a, b) of triangle (a, b, c) gets a vertex m on it, exactly on
      // the line: (a, b, c) becomes (a, m, c) and (m, b, c), and the flat
      // triangle (m, a, b) closes the gap against the other side's (b, a, d),
      // consistently oriented and still a 2-manifold.
      // The triangles nearest to the site first, until an edge's rounded
      // midpoint lies exactly on it.
      std::vector<std::size_t> nearFirst(edit.Triangles.size());
      for (std::size_t t = 0; t < nearFirst.size(); ++t)
      {
        nearFirst[t] = t;
      }
      auto distance = [&](std::size_t t) { return (edit.Points[edit.Triangles[t][0]] - site).squaredNorm(); };
      std::partial_sort(nearFirst.begin(), nearFirst.begin() + std::min<std::ptrdiff_t>(200, nearFirst.size()),
        nearFirst.end(), [&](std::size_t p, std::size_t q) { return distance(p) < distance(q); });
      nearFirst.resize(std::min<std::size_t>(200, nearFirst.size()));
      bool made = false;
      for (std::size_t t : nearFirst)
      {
        for (int k = 0; k < 3 && !made; ++k)
        {
          const auto tri = edit.Triangles[t];
          const vtkIdType a = tri[k], b = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
          const vi::Point3 m = 0.5 * (edit.Points[a] + edit.Points[b]);
          if (!IsDegenerate(edit.Points[a], m, edit.Points[b]))
          {
            continue; // rounding put the midpoint off the line
          }
          const vtkIdType mid = static_cast<vtkIdType>(edit.Points.size());
          edit.Points.push_back(m);
          edit.PointSource.push_back(edit.PointSource[a]);
          edit.Triangles[t] = { a, mid, c };
          edit.Triangles.push_back({ mid, b, c });
          edit.TriangleSource.push_back(edit.TriangleSource[t]);
          edit.Triangles.push_back({ mid, a, b });
          edit.TriangleSource.push_back(edit.TriangleSource[t]);
          made = true;
        }
        if (made)
        {
          break;
        }
      }
      EXPECT_TRUE(made) << "no edge near the site has its midpoint exactly on it";
      break;
    }
    case Corruption::ScaledUp:
    case Corruption::ScaledDown:
      for (vi::Point3& p : edit.Points)
      {
        p *= ScaleOf(corruption);
      }
      break;
    case Corruption::Empty:
      return vtkSmartPointer<vtkPolyData>::New();
    case Corruption::SingleTriangle:
    {
      const auto tri = edit.Triangles[star[0]];
      EditableSurface one;
      one.Source = edit.Source;
      for (vtkIdType corner : tri)
      {
        one.Points.push_back(edit.Points[corner]);
        one.PointSource.push_back(corner);
      }
      one.Triangles = { { 0, 1, 2 } };
      one.TriangleSource = { edit.TriangleSource[star[0]] };
      return Rebuild(one);
    }
    case Corruption::NaNPointData:
    {
      vtkSmartPointer<vtkPolyData> result = Rebuild(edit);
      vtkNew<vtkDoubleArray> thickness;
      thickness->SetName("WallThickness");
      thickness->SetNumberOfTuples(result->GetNumberOfPoints());
      thickness->Fill(1.0);
      thickness->SetValue(v, std::numeric_limits<double>::quiet_NaN());
      result->GetPointData()->AddArray(thickness);
      return result;
    }
    case Corruption::NaNCoordinate:
      edit.Points[v].x() = std::numeric_limits<double>::quiet_NaN();
      break;
  }
  return Rebuild(edit);
}

// A centerline in other units: points and lengths scaled alike.
vtkSmartPointer<vtkPolyData> ScaleCenterline(vtkPolyData* centerline, double scale)
{
  vtkSmartPointer<vtkPolyData> scaled = Copy(centerline);
  for (vtkIdType v = 0; v < scaled->GetNumberOfPoints(); ++v)
  {
    const vi::Point3 p = scale * PointOf(scaled, v);
    scaled->GetPoints()->SetPoint(v, p.data());
  }
  for (const char* name : { "MaximumInscribedSphereRadius", "Abscissa" })
  {
    if (vtkDataArray* lengths = scaled->GetPointData()->GetArray(name))
    {
      for (vtkIdType v = 0; v < lengths->GetNumberOfTuples(); ++v)
      {
        lengths->SetTuple1(v, scale * lengths->GetTuple1(v));
      }
    }
  }
  return scaled;
}

// A model with what each filter takes: the whole surface, its centerline
// and the stent's ends (path 0); the part upstream of a split at Proximal
// (the morph's input); the vessel with the segment from Proximal to Distal
// removed (the bridge's). A model with a bifurcation also has the
// bifurcated graft's three points and the bisection's input: the outer
// parts of the cuts there; and a side branch for the join, a tube from
// the centerline out through the wall.
struct Model
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPolyData> Centerlines;
  vi::Point3 Proximal, Distal;
  vi::Point3 InTransition; // one vessel radius upstream of Proximal
  double TransitionLength = 0.0;
  vtkSmartPointer<vtkPolyData> UpstreamPart;
  vtkSmartPointer<vtkPolyData> RemovedSegment;
  bool Bifurcates = false;
  vi::Point3 GraftProximal, GraftDistal1, GraftDistal2;
  // The side-branch stent at its default points: an iliac as the side branch.
  std::array<vi::Point3, 3> SideBranchPoints;
  vtkSmartPointer<vtkPolyData> BifurcationCuts;
  vitest::BranchPlace Branch;
  double BranchRadius = 0.0;
};

Model MakeModel(const std::string& name)
{
  Model model;
  model.Name = name;
  std::vector<vi::CenterlinePath> paths;
  if (name == "RealAbdominalAorta")
  {
    model.Surface = vitest::ReadTestSurface("abdominal_aorta_open_ends.stl");
    vtkNew<vtkVesselCenterline> centerline;
    centerline->SetInputData(model.Surface);
    centerline->Update();
    model.Centerlines = Copy(centerline->GetOutput());
    paths = vi::ReadCenterlinePaths(model.Centerlines);
    // The infrarenal stent of TestVirtualStent: between 0.3 and 0.65 of
    // the way from the inlet to where the iliac paths part.
    const std::vector<double> arc = vi::ArcLengths(paths[0].Points);
    const double parting = vitest::PartingAbscissa(paths);
    model.Proximal = vi::LocateAbscissa(paths[0].Points, arc, 0.3 * parting).Point;
    model.Distal = vi::LocateAbscissa(paths[0].Points, arc, 0.65 * parting).Point;
    model.TransitionLength = 7.0;
    // The graft of TestVirtualBifurcatedStentGraft: six radii above where
    // the iliac paths part, two into each iliac.
    const double radius = vi::InterpolateAt(paths[0].Radii, vi::LocateAbscissa(paths[0].Points, arc, parting));
    model.Bifurcates = true;
    model.GraftProximal = vi::LocateAbscissa(paths[0].Points, arc, parting - 6.0 * radius).Point;
    model.GraftDistal1 = vi::LocateAbscissa(paths[0].Points, arc, parting + 2.0 * radius).Point;
    model.GraftDistal2 =
      vi::LocateAbscissa(paths[1].Points, vi::ArcLengths(paths[1].Points), parting + 2.0 * radius).Point;
    vtkNew<vtkAppendPolyData> cuts;
    cuts->AddInputData(Split(model.Surface, model.Centerlines, model.GraftProximal, 0));
    cuts->AddInputData(Split(model.Surface, model.Centerlines, model.GraftDistal1, 1));
    cuts->AddInputData(Split(model.Surface, model.Centerlines, model.GraftDistal2, 1));
    cuts->Update();
    model.BifurcationCuts = Copy(cuts->GetOutput());
    const auto sideBranch = vi::DefaultSideBranchPlacements({ model.Surface, model.Centerlines }, paths);
    EXPECT_FALSE(sideBranch.empty());
    if (!sideBranch.empty())
    {
      model.SideBranchPoints = sideBranch.front();
    }
    // Halfway down the infrarenal aorta, at 75 degrees to it, a third of
    // its radius across.
    model.Branch = vitest::PlaceBranch(paths[0], 0.45 * parting, 75.0, vi::Point3::UnitX());
    model.BranchRadius = model.Branch.VesselRadius / 3.0;
  }
  else
  {
    const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::THORACIC_ANEURYSM);
    model.Surface = phantom.Surface;
    model.Centerlines = phantom.Centerlines;
    paths = vi::ReadCenterlinePaths(model.Centerlines);
    model.Proximal = vitest::Landmark(phantom.Surface, "ProximalPoint");
    model.Distal = vitest::Landmark(phantom.Surface, "DistalPoint");
  }
  const vi::PolylineLocation atProximal = vi::ClosestPointOnPolyline(paths[0].Points, model.Proximal);
  const double radius = vi::InterpolateAt(paths[0].Radii, atProximal);
  model.InTransition =
    vi::LocateAbscissa(paths[0].Points, vi::ArcLengths(paths[0].Points), atProximal.Abscissa - radius).Point;
  model.UpstreamPart = Split(model.Surface, model.Centerlines, model.Proximal, 0);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(model.UpstreamPart);
  append->AddInputData(Split(Split(model.Surface, model.Centerlines, model.Proximal, 1), model.Centerlines,
    model.Distal, 1));
  append->Update();
  model.RemovedSegment = Copy(append->GetOutput());
  return model;
}

struct FilterRun
{
  std::vector<std::string> Errors;
  std::vector<vtkSmartPointer<vtkPolyData>> Outputs;
  double Seconds = 0.0;
};

FilterRun Run(vtkPolyDataAlgorithm* filter, const std::string& what)
{
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(filter);
  FilterRun run;
  const auto start = std::chrono::steady_clock::now();
  {
    HangGuard guard(what, TimeLimitSeconds);
    filter->Update();
  }
  run.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.Errors = messages->Errors;
  for (int port = 0; port < filter->GetNumberOfOutputPorts(); ++port)
  {
    run.Outputs.push_back(Copy(vtkPolyData::SafeDownCast(filter->GetOutputDataObject(port))));
  }
  return run;
}

enum class FilterKind
{
  Integrity,
  Centerline,
  Split,
  Morph,
  Bridge,
  Stent,
  Bisect,
  Graft,
  Join,
  SideBranch
};
const std::vector<FilterKind> AllFilters = { FilterKind::Integrity, FilterKind::Centerline, FilterKind::Split,
  FilterKind::Morph, FilterKind::Bridge, FilterKind::Stent, FilterKind::Bisect, FilterKind::Graft, FilterKind::Join,
  FilterKind::SideBranch };

bool NeedsABifurcation(FilterKind kind)
{
  return kind == FilterKind::Bisect || kind == FilterKind::Graft || kind == FilterKind::Join ||
    kind == FilterKind::SideBranch;
}

std::string FilterName(FilterKind kind)
{
  switch (kind)
  {
    case FilterKind::Integrity: return "vtkSurfaceIntegrity";
    case FilterKind::Centerline: return "vtkVesselCenterline";
    case FilterKind::Split: return "vtkSplitByPlane";
    case FilterKind::Morph: return "vtkMorphTransition";
    case FilterKind::Bridge: return "vtkBridgeTube";
    case FilterKind::Stent: return "vtkVirtualStent";
    case FilterKind::Bisect: return "vtkBisectBifurcation";
    case FilterKind::Graft: return "vtkVirtualBifurcatedStentGraft";
    case FilterKind::Join: return "vtkJoinBranch";
    case FilterKind::SideBranch: return "vtkVirtualSideBranchStent";
  }
  return "?";
}

// What the filter is given, corrupted where it works.
vtkSmartPointer<vtkPolyData> InputOf(const Model& model, FilterKind kind, Corruption corruption)
{
  switch (kind)
  {
    case FilterKind::Morph: return Corrupt(model.UpstreamPart, model.InTransition, corruption);
    case FilterKind::Bridge: return Corrupt(model.RemovedSegment, model.Proximal, corruption);
    case FilterKind::Bisect: return Corrupt(model.BifurcationCuts, model.GraftProximal, corruption);
    case FilterKind::Graft: return Corrupt(model.Surface, model.GraftProximal, corruption);
    case FilterKind::SideBranch: return Corrupt(model.Surface, model.SideBranchPoints[2], corruption);
    case FilterKind::Join:
      // Where the branch leaves through the wall.
      return Corrupt(model.Surface,
        model.Branch.Start + model.Branch.VesselRadius * model.Branch.Axis, corruption);
    default: return Corrupt(model.Surface, model.Proximal, corruption);
  }
}

FilterRun RunFilter(const Model& model, FilterKind kind, Corruption corruption, vtkPolyData* input)
{
  const double scale = ScaleOf(corruption);
  const vtkSmartPointer<vtkPolyData> centerlines = ScaleCenterline(model.Centerlines, scale);
  const vi::Point3 proximal = scale * model.Proximal, distal = scale * model.Distal;
  const std::string what = model.Name + ", " + CorruptionName(corruption) + ", " + FilterName(kind);
  switch (kind)
  {
    case FilterKind::Integrity:
    {
      vtkNew<vtkSurfaceIntegrity> integrity;
      integrity->SetInputData(input);
      return Run(integrity, what);
    }
    case FilterKind::Centerline:
    {
      vtkNew<vtkVesselCenterline> centerline;
      centerline->SetInputData(input);
      return Run(centerline, what);
    }
    case FilterKind::Split:
    {
      vtkNew<vtkSplitByPlane> split;
      split->SetInputData(input);
      split->SetCenterlineData(centerlines);
      split->SetOrigin(proximal.data());
      return Run(split, what);
    }
    case FilterKind::Morph:
    {
      vtkNew<vtkMorphTransition> morph;
      morph->SetInputData(input);
      morph->SetCenterlineData(centerlines);
      morph->SetTransitionLength(scale * model.TransitionLength);
      return Run(morph, what);
    }
    case FilterKind::Bridge:
    {
      vtkNew<vtkBridgeTube> bridge;
      bridge->SetInputData(input);
      return Run(bridge, what);
    }
    case FilterKind::Stent:
    {
      vtkNew<vtkVirtualStent> stent;
      stent->SetInputData(input);
      stent->SetCenterlineData(centerlines);
      stent->SetProximalPoint(proximal.data());
      stent->SetDistalPoint(distal.data());
      stent->SetTransitionLength(scale * model.TransitionLength);
      return Run(stent, what);
    }
    case FilterKind::Bisect:
    {
      vtkNew<vtkBisectBifurcation> bisect;
      bisect->SetInputData(input);
      return Run(bisect, what);
    }
    case FilterKind::Graft:
    {
      vtkNew<vtkVirtualBifurcatedStentGraft> graft;
      graft->SetInputData(input);
      graft->SetCenterlineData(centerlines);
      graft->SetProximalPoint((scale * model.GraftProximal).eval().data());
      graft->SetDistalPoint1((scale * model.GraftDistal1).eval().data());
      graft->SetDistalPoint2((scale * model.GraftDistal2).eval().data());
      return Run(graft, what);
    }
    case FilterKind::Join:
    {
      vtkNew<vtkJoinBranch> join;
      join->SetInputData(input);
      join->SetBranchData(vi::ToPolyData(vitest::MakeBranchTube(scale * model.Branch.Start, model.Branch.Axis,
        scale * model.BranchRadius, scale * 3.0 * model.Branch.VesselRadius)));
      return Run(join, what);
    }
    case FilterKind::SideBranch:
    {
      vtkNew<vtkVirtualSideBranchStent> stent;
      stent->SetInputData(input);
      stent->SetCenterlineData(centerlines);
      stent->SetProximalPoint((scale * model.SideBranchPoints[0]).eval().data());
      stent->SetDistalPoint((scale * model.SideBranchPoints[1]).eval().data());
      stent->SetSideBranchPoint((scale * model.SideBranchPoints[2]).eval().data());
      return Run(stent, what);
    }
  }
  return {};
}

bool AllFinite(vtkPolyData* data)
{
  for (vtkIdType v = 0; v < data->GetNumberOfPoints(); ++v)
  {
    if (!PointOf(data, v).allFinite())
    {
      return false;
    }
  }
  return true;
}

bool IsManifold(vtkPolyData* surface)
{
  return AllFinite(surface) &&
    vi::CheckSurfaceIntegrity(vi::ToTriangleSurface(surface)).NumberOfNonManifoldEdges == 0;
}

// (a) one or more errors and every output empty, or (b) no error, a
// non-empty result with finite coordinates, and from an editing filter a
// 2-manifold where the input was one.
void ExpectErrorOrSoundResult(const FilterRun& run, FilterKind kind, vtkPolyData* input, const std::string& what)
{
  EXPECT_LT(run.Seconds, TimeLimitSeconds) << what;
  if (!run.Errors.empty())
  {
    for (std::size_t port = 0; port < run.Outputs.size(); ++port)
    {
      EXPECT_EQ(run.Outputs[port]->GetNumberOfPoints(), 0) << what << ": output " << port << " after an error";
      EXPECT_EQ(run.Outputs[port]->GetNumberOfCells(), 0) << what << ": output " << port << " after an error";
    }
    std::cout << what << ": error (" << run.Seconds << " s): "
              << vi::MessageCapture::Sentence(run.Errors.front()) << "\n";
    return;
  }
  ASSERT_GT(run.Outputs[0]->GetNumberOfPoints(), 0) << what << ": no error, and no result";
  for (std::size_t port = 0; port < run.Outputs.size(); ++port)
  {
    EXPECT_TRUE(AllFinite(run.Outputs[port])) << what << ": NaN or infinite coordinates in output " << port;
  }
  if (kind == FilterKind::Centerline)
  {
    vtkDataArray* radius = run.Outputs[0]->GetPointData()->GetArray("MaximumInscribedSphereRadius");
    ASSERT_NE(radius, nullptr) << what;
    for (vtkIdType v = 0; v < radius->GetNumberOfTuples(); ++v)
    {
      ASSERT_TRUE(std::isfinite(radius->GetTuple1(v))) << what << ": radius " << v << " is not finite";
    }
  }
  const bool edits = kind != FilterKind::Integrity && kind != FilterKind::Centerline;
  if (edits && IsManifold(input))
  {
    const int surfaces = kind == FilterKind::Split ? 2 : 1; // the split's third output is the contour
    for (int port = 0; port < surfaces; ++port)
    {
      EXPECT_TRUE(IsManifold(run.Outputs[port])) << what << ": output " << port << " is not a 2-manifold";
    }
  }
  std::cout << what << ": result (" << run.Seconds << " s), " << run.Outputs[0]->GetNumberOfCells() << " cells\n";
}

const Model& CachedModel(const std::string& name)
{
  static std::map<std::string, Model> models;
  auto found = models.find(name);
  if (found == models.end())
  {
    found = models.emplace(name, MakeModel(name)).first;
  }
  return found->second;
}

// The corruption really is what it says, on the whole surface.
void ExpectCorrupted(const Model& model, Corruption corruption, vtkPolyData* corrupted)
{
  if (corruption == Corruption::Empty || corruption == Corruption::SingleTriangle ||
    corruption == Corruption::NaNCoordinate || corruption == Corruption::NaNPointData || corruption == Corruption::None)
  {
    return;
  }
  const vi::IntegrityReport before = vi::CheckSurfaceIntegrity(vi::ToTriangleSurface(model.Surface));
  const vi::IntegrityReport after = vi::CheckSurfaceIntegrity(vi::ToTriangleSurface(corrupted));
  switch (corruption)
  {
    case Corruption::DuplicatePoints:
      EXPECT_GT(corrupted->GetNumberOfPoints(), model.Surface->GetNumberOfPoints());
      EXPECT_GT(after.NumberOfBoundaryLoops, before.NumberOfBoundaryLoops);
      break;
    case Corruption::FlippedTriangle:
      EXPECT_TRUE(before.IsConsistentlyOriented());
      EXPECT_FALSE(after.IsConsistentlyOriented());
      break;
    case Corruption::Hole:
      EXPECT_EQ(after.NumberOfBoundaryLoops, before.NumberOfBoundaryLoops + 1);
      break;
    case Corruption::NonManifoldEdge:
      EXPECT_EQ(after.NumberOfNonManifoldEdges, before.NumberOfNonManifoldEdges + 1);
      break;
    case Corruption::ZeroAreaTriangle:
      EXPECT_EQ(after.NumberOfDegenerateTriangles, before.NumberOfDegenerateTriangles + 1);
      EXPECT_EQ(after.NumberOfNonManifoldEdges, before.NumberOfNonManifoldEdges);
      EXPECT_TRUE(after.IsConsistentlyOriented());
      break;
    default:
      break;
  }
}

} // namespace

class CorruptedInput : public ::testing::TestWithParam<std::tuple<std::string, Corruption>>
{
};

TEST_P(CorruptedInput, EveryFilterGivesAnErrorOrASoundResult)
{
  const Model& model = CachedModel(std::get<0>(GetParam()));
  const Corruption corruption = std::get<1>(GetParam());
  ExpectCorrupted(model, corruption, Corrupt(model.Surface, model.Proximal, corruption));
  for (FilterKind kind : AllFilters)
  {
    if (NeedsABifurcation(kind) && !model.Bifurcates)
    {
      continue;
    }
    const std::string what = model.Name + ", " + CorruptionName(corruption) + ", " + FilterName(kind);
    const vtkSmartPointer<vtkPolyData> input = InputOf(model, kind, corruption);
    const FilterRun run = RunFilter(model, kind, corruption, input);
    ExpectErrorOrSoundResult(run, kind, input, what);
    if (corruption == Corruption::None)
    {
      // The uncorrupted model is what every filter is made for.
      EXPECT_TRUE(run.Errors.empty()) << what << ": " << (run.Errors.empty() ? "" : run.Errors.front());
    }
    if (corruption == Corruption::NaNCoordinate || corruption == Corruption::Empty)
    {
      EXPECT_FALSE(run.Errors.empty()) << what << ": no error";
    }
    if (ScaleOf(corruption) != 1.0)
    {
      // Units must not matter: what works unscaled works scaled, and its
      // result is the unscaled one's, scaled.
      const vtkSmartPointer<vtkPolyData> unscaledInput = InputOf(model, kind, Corruption::None);
      const FilterRun unscaled = RunFilter(model, kind, Corruption::None, unscaledInput);
      if (unscaled.Errors.empty() && run.Errors.empty())
      {
        double bounds[6], unscaledBounds[6];
        run.Outputs[0]->GetBounds(bounds);
        unscaled.Outputs[0]->GetBounds(unscaledBounds);
        const double scale = ScaleOf(corruption);
        const double size = scale * unscaled.Outputs[0]->GetLength();
        for (int k = 0; k < 6; ++k)
        {
          EXPECT_NEAR(bounds[k], scale * unscaledBounds[k], 1e-6 * size) << what << ": bound " << k;
        }
      }
      EXPECT_TRUE(!unscaled.Errors.empty() || run.Errors.empty())
        << what << ": works unscaled, but scaled: " << (run.Errors.empty() ? "" : run.Errors.front());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, CorruptedInput,
  ::testing::Combine(::testing::Values(std::string("RealAbdominalAorta"), std::string("ThoracicAneurysmPhantom")),
    ::testing::Values(Corruption::None, Corruption::DuplicatePoints, Corruption::FlippedTriangle, Corruption::Hole,
      Corruption::NonManifoldEdge, Corruption::ZeroAreaTriangle, Corruption::ScaledUp, Corruption::ScaledDown,
      Corruption::Empty, Corruption::SingleTriangle, Corruption::NaNPointData, Corruption::NaNCoordinate)),
  [](const ::testing::TestParamInfo<std::tuple<std::string, Corruption>>& info) {
    return std::get<0>(info.param) + "_" + CorruptionName(std::get<1>(info.param));
  });
