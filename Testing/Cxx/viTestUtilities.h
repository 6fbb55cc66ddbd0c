// Helpers shared by the C++ tests.
#ifndef viTestUtilities_h
#define viTestUtilities_h

#include "viBisectBifurcation.h"
#include "viCenterlineGeometry.h"
#include "viMeshIntegrity.h"
#include "viMessageCapture.h"
#include "viTypes.h"

#include <vtkSmartPointer.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

class vtkObject;
class vtkPolyData;
class vtkStaticCellLocator;
class vtkVesselPhantomSource;

namespace vitest
{

// A point of `data`, as the cores' point type.
vi::Point3 PointOf(vtkPolyData* data, vtkIdType id);

// Equal to the last bit (untouched vertices keep their coordinates exactly).
bool SameBits(const vi::Point3& a, const vi::Point3& b);

// A phantom's landmark: the field-data array `name` (ProximalPoint, ...).
vi::Point3 Landmark(vtkPolyData* surface, const char* name);

// The three point ids of triangle `cell` of `data`'s polygons.
std::array<vtkIdType, 3> CellPoints(vtkPolyData* data, vtkIdType cell);

// The integrity measures of `surface`, after expecting one connected,
// consistently oriented 2-manifold without degenerate triangles or
// self-intersections (openings are the caller's to check).
vi::IntegrityReport ExpectOneCleanManifold(vtkPolyData* surface);

// Expects the boundary loops of `output` to be those of `input`: as many,
// each made of input points (vtkOriginalPointIds) at their coordinates bit
// for bit, forming one of the input's loops.
void ExpectOpeningsKept(vtkPolyData* input, vtkPolyData* output);

// A deep copy, so that a filter's output outlives the filter.
vtkSmartPointer<vtkPolyData> Copy(vtkPolyData* data);

// Part `part` (0 behind, 1 in front) of vtkSplitByPlane at `origin`, the
// normal from `centerlines`.
vtkSmartPointer<vtkPolyData> Split(vtkPolyData* surface, vtkPolyData* centerlines, const vi::Point3& origin, int part);

// The abscissa along paths[0] where paths[1] leaves it by more than the
// local radius (where two branches part), or the path's end.
double PartingAbscissa(const std::vector<vi::CenterlinePath>& paths);

// A surface from Testing/Data (.vtp or .stl).
vtkSmartPointer<vtkPolyData> ReadTestSurface(const std::string& fileName);

struct Phantom
{
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPolyData> Centerlines;
  double VoxelSize = 0.0;
};
// How the phantom is meshed (vtkVesselPhantomSource's Triangulation,
// LoftAspect and Capped), so that a test can run on every triangulation.
struct PhantomMesh
{
  int Triangulation = 0; // vtkVesselPhantomSource::SEGMENTATION
  bool Capped = false;
  double LoftAspect = 3.0;
};
// The triangulations a test ranges over: [0, NumberOfPhantomTriangulations).
constexpr int NumberOfPhantomTriangulations = 2;
// Segmentation or Lofted, as vtkVesselPhantomSource spells it.
std::string TriangulationName(int triangulation);

// `voxelFactor` multiplies the model's default voxel size.
Phantom MakePhantom(
  int model, double voxelFactor = 1.0, int seed = 0, double unitScale = 1.0, const PhantomMesh& mesh = {});

// The CoronaryTree phantom decimated (vtkQuadricDecimation, rims
// included) to a mean edge 1.8 times its smallest outlet's diameter, as on a
// real left coronary tree from angiography (0.72 mm edges, outlets down to
// 0.4 mm across), with the phantom's field-data landmarks.
vtkSmartPointer<vtkPolyData> CoarseCoronaryTree();

// TetGen (tetgen -pq1.414, with a time limit: its refinement runs without
// end on some surfaces) meshes the surface, closed at each opening (a flat
// polygon facet, which TetGen triangulates itself, or a fan), without
// complaint; `name` names its scratch directory.
bool TetGenMeshes(vtkPolyData* surface, const std::string& name);

// `surface` closed at its openings by vtkFillHolesFilter, triangulated and
// consistently oriented (vtkPolyDataNormals without splitting), as users
// cap a segmentation.
vtkSmartPointer<vtkPolyData> FillHoles(vtkPolyData* surface);
// The same closed by vtkFillHolesFilter alone, as ParaView's "Fill Holes"
// leaves it for the next filter: its caps face against the wall (the
// filters' input check turns them).
vtkSmartPointer<vtkPolyData> FillHolesAlone(vtkPolyData* surface);

// The phantom model's name, as vtkVesselPhantomSource spells it.
std::string ModelName(int model);

// How many models vtkVesselPhantomSource has: tests over every phantom
// range over [0, NumberOfPhantomModels).
constexpr int NumberOfPhantomModels = 6;

// Distance from `p` to the wall of `surface` (located by `locator`), and
// whether p is inside the lumen: the wall's outward normal at the closest
// point faces away from p. `facing` is -1 for inward-facing triangles.
struct WallProbe
{
  double Distance;
  bool Inside;
};
WallProbe ProbeWall(vtkStaticCellLocator* locator, vtkPolyData* surface, const double p[3], double facing = 1.0);

// The smallest angle of the triangle (a, b, c), in degrees.
double MinimumAngle(const vi::Point3& a, const vi::Point3& b, const vi::Point3& c);

// The volume a surface encloses, closed at its openings (FillHoles) when
// it has any.
double EnclosedVolume(vtkPolyData* surface);

// The largest distance from a vertex of either surface to the other.
double VertexHausdorff(vtkPolyData* a, vtkPolyData* b);

// The diagonal of the surface's bounding box: the model's size.
double ModelSize(vtkPolyData* surface);

// The angle (degrees) between the two limbs of a bisected device, each
// limb's axis (its ring centres) fitted by a line over the middle half of
// the stretch where it runs free (BisectionResult::LimbFreeStretch), and
// the angle between the device centerline's limbs (BisectionResult::Paths)
// fitted over the same stretch (from where the first ring centre fitted
// projects onto them to where the last does). Zero both when a stretch
// holds fewer than two rings.
struct LimbAngles
{
  double Device = 0.0, Centerline = 0.0;
  std::array<std::size_t, 2> Rings{}; // fitted on each limb
};
LimbAngles MeasureLimbAngles(const vi::BisectionResult& device);

// The angle (degrees) at which a bisected device's limbs part just past
// the septum, where short limbs (no free stretch) are measured too: each
// limb's ring centres from `from` to `to` limb radii past Pi3 (a limb
// radius and a half: two rings of a lofted mesh's) along its
// axis fitted by a line, against the device centerline's limbs
// (BisectionResult::Paths, as given) fitted over the same stretch (from
// where the first ring centre fitted projects onto them to where the last
// does). Zero both when a stretch holds fewer than two rings. From two
// radii on: a limb leaves Pi3 square to the septum (its first ring is the
// septum's, and the next must not fold against it) and turns onto its
// path no tighter than its rings allow, which for a 60-degree Y takes
// about 2.4 limb radii.
LimbAngles MeasureLimbPartingAngles(const vi::BisectionResult& device, double from = 2.0, double to = 3.5);

// The same over each limb's last `radii` limb radii before its child's
// contour.
LimbAngles MeasureLimbEndAngles(const vi::BisectionResult& device, double radii = 1.0);

// Records the error and warning messages an algorithm emits, instead of
// printing them: the suite's own capture.
using MessageCapture = vi::MessageCapture;

} // namespace vitest

#endif
