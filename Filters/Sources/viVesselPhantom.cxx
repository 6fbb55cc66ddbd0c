#include "viVesselPhantom.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace vi
{
namespace
{
constexpr double Degree = Pi / 180.0;

double Gaussian(double s, double center, double sigma)
{
  const double x = (s - center) / sigma;
  return std::exp(-0.5 * x * x);
}

// Reproducible across platforms: std::mt19937's sequence is fixed by the
// standard, unlike the standard distributions.
class Perturbation
{
public:
  explicit Perturbation(unsigned int seed)
    : Enabled(seed != 0)
    , Engine(seed)
  {
  }
  double Uniform() // in [-1, 1], 0 when disabled
  {
    return Enabled ? 2.0 * (Engine() / 4294967295.0) - 1.0 : 0.0;
  }
  Point3 Vector() { return Point3(Uniform(), Uniform(), Uniform()); }

private:
  bool Enabled;
  std::mt19937 Engine;
};

// How a branch is described before sampling, in millimetres.
struct BranchSpec
{
  std::function<Point3(double)> Curve;   // u in [0, 1]; u = 0 is the start
  std::function<double(double)> Radius;  // of the arc length from the start
  int Parent = -1;
  double ParentAbscissa = 0.0;           // where on the parent's inside part it starts
  bool EndsAtOpening = true;
};

struct LandmarkSpec
{
  std::string Name;
  int Branch;
  double Abscissa; // along the branch's inside part
};

struct ModelSpec
{
  std::vector<BranchSpec> Branches;
  std::vector<LandmarkSpec> Landmarks;
  double ReferenceRadius;
};

// A circular arc in the x-z plane followed by a straight segment along its
// end tangent: the shape of an aortic arch with the descending aorta.
std::function<Point3(double)> ArchThenStraight(double arcRadius, double startAngle, double endAngle, double straight)
{
  const double arcLength = arcRadius * (endAngle - startAngle);
  const double total = arcLength + straight;
  return [=](double u) {
    const double s = u * total;
    if (s <= arcLength)
    {
      const double a = startAngle + s / arcRadius;
      return Point3(arcRadius * std::cos(a), 0.0, arcRadius * std::sin(a));
    }
    const Point3 end(arcRadius * std::cos(endAngle), 0.0, arcRadius * std::sin(endAngle));
    const Point3 tangent(-std::sin(endAngle), 0.0, std::cos(endAngle));
    return Point3(end + (s - arcLength) * tangent);
  };
}

// A straight segment from the origin along `direction` that bows sideways
// by `bow` in its middle.
std::function<Point3(double)> BowedSegment(Point3 direction, double length, Point3 bow)
{
  direction.normalize();
  return [=](double u) { return Point3(u * length * direction + std::sin(Pi * u) * bow); };
}

ModelSpec SpecifyModel(PhantomModel model)
{
  ModelSpec spec;
  switch (model)
  {
    case PhantomModel::Tube:
    {
      // A 4 mm radius vessel bent gently over 105 mm.
      const double bend = 150.0;
      spec.Branches.push_back({ [=](double u) {
                                 const double a = 0.7 * u;
                                 return Point3(bend * std::sin(a), 0.0, bend * (1.0 - std::cos(a)));
                               },
        [](double) { return 4.0; } });
      spec.Landmarks = { { "ProximalPoint", 0, 30.0 }, { "DistalPoint", 0, 75.0 } };
      spec.ReferenceRadius = 4.0;
      break;
    }
    case PhantomModel::ThoracicAneurysm:
    {
      // Arch (35 mm bend, 150 degrees) and 200 mm of descending aorta with a
      // fusiform aneurysm, 22 mm radius at its widest, 175 mm from the inlet.
      spec.Branches.push_back({ ArchThenStraight(35.0, 30.0 * Degree, 180.0 * Degree, 200.0),
        [](double s) { return 12.0 - 0.007 * s + 10.0 * Gaussian(s, 175.0, 13.0); } });
      spec.Landmarks = { { "ProximalPoint", 0, 125.0 }, { "DistalPoint", 0, 225.0 },
        { "LesionPoint", 0, 175.0 } };
      spec.ReferenceRadius = 12.0;
      break;
    }
    case PhantomModel::Coarctation:
    {
      // Narrowing to 40 % of the diameter at the isthmus, 105 mm from the inlet.
      spec.Branches.push_back({ ArchThenStraight(32.0, 30.0 * Degree, 180.0 * Degree, 160.0),
        [](double s) { return (10.0 - 0.008 * s) * (1.0 - 0.6 * Gaussian(s, 105.0, 5.0)); } });
      spec.Landmarks = { { "ProximalPoint", 0, 75.0 }, { "DistalPoint", 0, 135.0 },
        { "LesionPoint", 0, 105.0 } };
      spec.ReferenceRadius = 10.0;
      break;
    }
    case PhantomModel::AbdominalAneurysm:
    {
      // Infrarenal aorta with an aneurysm (24 mm radius) ending just above
      // the iliac bifurcation; the iliacs leave at 17 and 20 degrees.
      spec.Branches.push_back({ BowedSegment(Point3(0, 0, -1), 150.0, Point3(0, 4.0, 0)),
        [](double s) { return 10.0 - 2.0 * std::max(0.0, s - 120.0) / 30.0 + 14.0 * Gaussian(s, 92.0, 15.0); },
        -1, 0.0, false });
      auto iliacRadius = [](double s) { return 5.5 + 2.0 * std::max(0.0, 1.0 - s / 20.0); };
      spec.Branches.push_back({ BowedSegment(Point3(std::sin(17 * Degree), 0, -std::cos(17 * Degree)), 80.0,
                                 Point3(2.0, 0, 0)),
        iliacRadius, 0, 150.0 });
      spec.Branches.push_back({ BowedSegment(Point3(-std::sin(20 * Degree), 0, -std::cos(20 * Degree)), 80.0,
                                 Point3(-2.0, 0, 0)),
        iliacRadius, 0, 150.0 });
      spec.Landmarks = { { "ProximalPoint", 0, 35.0 }, { "DistalPoint1", 1, 45.0 },
        { "DistalPoint2", 2, 45.0 }, { "LesionPoint", 0, 92.0 }, { "BifurcationPoint", 0, 150.0 } };
      spec.ReferenceRadius = 10.0;
      break;
    }
    case PhantomModel::CoronaryStenosis:
    {
      // A 3 mm coronary artery with a 70 % (diameter) stenosis 18 mm from
      // its ostium and a 2 mm side branch leaving at 60 degrees 6 mm later.
      const double bend = 60.0;
      spec.Branches.push_back({ [=](double u) {
                                 const double a = 0.8 * u;
                                 return Point3(bend * std::sin(a), bend * (1.0 - std::cos(a)), 0.0);
                               },
        [](double s) { return (1.5 - 0.004 * s) * (1.0 - 0.7 * Gaussian(s, 18.0, 1.5)); } });
      // The main vessel's tangent at 24 mm, turned by 60 degrees in its plane
      // away from the centre of the bend.
      const double a = 24.0 / bend;
      const Point3 tangent(std::cos(a), std::sin(a), 0.0);
      const Point3 outward(std::sin(a), -std::cos(a), 0.0);
      const Point3 side = std::cos(60 * Degree) * tangent + std::sin(60 * Degree) * outward;
      spec.Branches.push_back({ BowedSegment(side, 20.0, Point3(0, 0, 0.5)),
        [](double s) { return 1.0 - 0.005 * s; }, 0, 24.0 });
      spec.Landmarks = { { "ProximalPoint", 0, 10.0 }, { "DistalPoint", 0, 34.0 },
        { "SideBranchPoint", 1, 8.0 }, { "LesionPoint", 0, 18.0 }, { "BifurcationPoint", 0, 24.0 } };
      spec.ReferenceRadius = 1.5;
      break;
    }
    case PhantomModel::CoronaryTree:
    {
      // A left coronary tree as angiography shows it: a 4.5 mm left main
      // dividing into the LAD and the circumflex at right angles, two
      // diagonals and two marginals whose outlets go down to 0.4 mm across,
      // and a 60 % (diameter) stenosis in the proximal LAD.
      auto turned = [](const Point3& axis, double degrees) {
        const double a = degrees * Degree;
        return Point3(std::cos(a) * axis.x() - std::sin(a) * axis.y(), std::sin(a) * axis.x() + std::cos(a) * axis.y(),
          axis.z());
      };
      const Point3 leftMain(1, 0, 0);
      const Point3 lad = turned(leftMain, 40.0);
      const Point3 circumflex = turned(leftMain, -50.0);
      spec.Branches.push_back({ BowedSegment(leftMain, 10.0, Point3(0, 0, 0.3)),
        [](double s) { return 2.25 - 0.01 * s; }, -1, 0.0, false });
      spec.Branches.push_back({ BowedSegment(lad, 48.0, Point3(0, 1.5, 1.0)),
        [](double s) { return (1.6 - 0.014 * s) * (1.0 - 0.6 * Gaussian(s, 14.0, 1.5)); }, 0, 10.0 });
      spec.Branches.push_back({ BowedSegment(circumflex, 32.0, Point3(0, 0, -1.0)),
        [](double s) { return 1.4 - 0.015 * s; }, 0, 10.0 });
      spec.Branches.push_back({ BowedSegment(turned(lad, 45.0), 15.0, Point3(0, 0, 0.5)),
        [](double s) { return 0.75 - 0.02 * s; }, 1, 30.0 });   // first diagonal
      spec.Branches.push_back({ BowedSegment(turned(lad, 40.0), 10.0, Point3(0, 0, 0.3)),
        [](double s) { return 0.42 - 0.022 * s; }, 1, 40.0 });  // second diagonal, 0.4 mm outlet
      spec.Branches.push_back({ BowedSegment(turned(circumflex, -45.0), 14.0, Point3(0, 0, -0.4)),
        [](double s) { return 0.7 - 0.02 * s; }, 2, 12.0 });    // first marginal
      spec.Branches.push_back({ BowedSegment(turned(circumflex, -40.0), 10.0, Point3(0, 0, -0.3)),
        [](double s) { return 0.4 - 0.02 * s; }, 2, 24.0 });    // second marginal, 0.4 mm outlet
      spec.Landmarks = { { "ProximalPoint", 1, 8.0 }, { "DistalPoint", 1, 20.0 }, { "SideBranchPoint", 3, 5.0 },
        { "LesionPoint", 1, 14.0 }, { "BifurcationPoint", 0, 10.0 } };
      spec.ReferenceRadius = 1.5;
      break;
    }
  }
  return spec;
}

// Samples a branch densely by arc length. The wobble vanishes at both ends,
// so that children stay attached and openings stay where specified.
CenterlinePath SampleBranch(const BranchSpec& spec, const Point3& origin, Perturbation& perturbation,
  double referenceRadius)
{
  const Point3 wobble1 = 0.3 * referenceRadius * perturbation.Vector();
  const Point3 wobble2 = 0.15 * referenceRadius * perturbation.Vector();
  const double radiusScale = 1.0 + 0.06 * perturbation.Uniform();
  CenterlinePath dense;
  const int samples = 4000;
  const Point3 start = spec.Curve(0.0);
  for (int i = 0; i <= samples; ++i)
  {
    const double u = static_cast<double>(i) / samples;
    dense.Points.push_back(
      origin + spec.Curve(u) - start + std::sin(Pi * u) * wobble1 + std::sin(2 * Pi * u) * wobble2);
  }
  // A sphere every eighth of the local radius: the scallops between
  // neighbours are then 1/500 of the radius deep.
  const std::vector<double> s = ArcLengths(dense.Points);
  CenterlinePath branch;
  double last = 0.0;
  for (std::size_t i = 0; i < dense.Points.size(); ++i)
  {
    const bool isEnd = i == 0 || i + 1 == dense.Points.size();
    if (isEnd || s[i] - last >= spec.Radius(s[i]) / 8.0)
    {
      branch.Points.push_back(dense.Points[i]);
      branch.Radii.push_back(radiusScale * spec.Radius(s[i]));
      last = s[i];
    }
  }
  return branch;
}

// Straight continuation past an opening, 1.5 radii long, so that the flat
// cut there meets a clean cylinder.
void Extend(CenterlinePath& path, bool atStart)
{
  const std::vector<Point3> tangents = Tangents(path.Points);
  const std::size_t i = atStart ? 0 : path.Points.size() - 1;
  const Point3 direction = atStart ? Point3(-tangents.front()) : tangents.back();
  const Point3 origin = path.Points[i];
  const double radius = path.Radii[i];
  const double step = (path.Points[1] - path.Points[0]).norm();
  const int count = static_cast<int>(std::ceil(1.5 * radius / step));
  for (int k = 1; k <= count; ++k)
  {
    const Point3 p = origin + (k * step) * direction;
    if (atStart)
    {
      path.Points.insert(path.Points.begin(), p);
      path.Radii.insert(path.Radii.begin(), radius);
    }
    else
    {
      path.Points.push_back(p);
      path.Radii.push_back(radius);
    }
  }
}

std::size_t IndexAtAbscissa(const PhantomBranch& branch, double abscissa)
{
  std::size_t best = branch.FirstInside;
  double walked = 0.0;
  for (std::size_t i = branch.FirstInside; i < branch.LastInside; ++i)
  {
    const double step = (branch.Curve.Points[i + 1] - branch.Curve.Points[i]).norm();
    if (walked + 0.5 * step > abscissa)
    {
      break;
    }
    walked += step;
    best = i + 1;
  }
  return best;
}

} // namespace

PhantomDescription DescribePhantom(PhantomModel model, unsigned int seed, double unitScale)
{
  const ModelSpec spec = SpecifyModel(model);
  Perturbation perturbation(seed);
  PhantomDescription description;
  description.ReferenceRadius = spec.ReferenceRadius;

  for (const BranchSpec& branchSpec : spec.Branches)
  {
    PhantomBranch branch;
    branch.Parent = branchSpec.Parent;
    branch.EndsAtOpening = branchSpec.EndsAtOpening;
    Point3 origin = Point3::Zero();
    if (branch.Parent >= 0)
    {
      const PhantomBranch& parent = description.Branches[branch.Parent];
      branch.ParentPoint = IndexAtAbscissa(parent, branchSpec.ParentAbscissa);
      origin = parent.Curve.Points[branch.ParentPoint];
    }
    branch.Curve = SampleBranch(branchSpec, origin, perturbation, spec.ReferenceRadius);
    const std::size_t before = branch.Curve.Points.size();
    if (branch.Parent < 0)
    {
      Extend(branch.Curve, true);
    }
    branch.FirstInside = branch.Curve.Points.size() - before;
    branch.LastInside = branch.Curve.Points.size() - 1;
    if (branch.EndsAtOpening)
    {
      Extend(branch.Curve, false);
    }
    description.Branches.push_back(std::move(branch));
  }

  // Openings: the root's start is the inlet, then every branch end.
  const PhantomBranch& root = description.Branches.front();
  const std::vector<Point3> rootTangents = Tangents(root.Curve.Points);
  description.Openings.push_back({ root.Curve.Points[root.FirstInside], rootTangents[root.FirstInside],
    root.Curve.Radii[root.FirstInside] });
  for (const PhantomBranch& branch : description.Branches)
  {
    if (branch.EndsAtOpening)
    {
      const std::vector<Point3> tangents = Tangents(branch.Curve.Points);
      description.Openings.push_back({ branch.Curve.Points[branch.LastInside],
        Point3(-tangents[branch.LastInside]), branch.Curve.Radii[branch.LastInside] });
    }
  }
  for (const LandmarkSpec& landmark : spec.Landmarks)
  {
    const PhantomBranch& branch = description.Branches[landmark.Branch];
    description.Landmarks.push_back({ landmark.Name, branch.Curve.Points[IndexAtAbscissa(branch, landmark.Abscissa)] });
  }

  // Everything above is in millimetres.
  for (PhantomBranch& branch : description.Branches)
  {
    for (Point3& p : branch.Curve.Points)
    {
      p *= unitScale;
    }
    for (double& r : branch.Curve.Radii)
    {
      r *= unitScale;
    }
  }
  for (PhantomOpening& opening : description.Openings)
  {
    opening.Center *= unitScale;
    opening.Radius *= unitScale;
  }
  for (PhantomLandmark& landmark : description.Landmarks)
  {
    landmark.Position *= unitScale;
  }
  description.ReferenceRadius *= unitScale;
  return description;
}

double DefaultPhantomVoxelSize(const PhantomDescription& description)
{
  double smallestOpening = std::numeric_limits<double>::infinity();
  for (const PhantomOpening& opening : description.Openings)
  {
    smallestOpening = std::min(smallestOpening, opening.Radius);
  }
  return std::min(description.ReferenceRadius / 8.0, smallestOpening);
}

namespace
{
struct Ball
{
  Point3 Center; // relative to the ray origin
  double Radius;
};

// How far a ray from the origin along unit `u` runs inside the union of
// `balls` before it first leaves it.
double ExitAlong(const std::vector<Ball>& balls, const Point3& u, std::vector<std::pair<double, double>>& spans)
{
  spans.clear();
  for (const Ball& ball : balls)
  {
    const double along = ball.Center.dot(u);
    const double half2 = ball.Radius * ball.Radius - (ball.Center.squaredNorm() - along * along);
    if (half2 > 0.0)
    {
      const double half = std::sqrt(half2);
      if (along + half > 0.0)
      {
        spans.emplace_back(along - half, along + half);
      }
    }
  }
  std::sort(spans.begin(), spans.end());
  double exit = 0.0;
  for (const auto& [enter, leave] : spans)
  {
    if (enter > exit)
    {
      break; // a gap: the ray has left the union
    }
    exit = std::max(exit, leave);
  }
  return exit;
}

// Distance from `p` (inside) to the boundary of the union of all branch
// spheres: the shortest exit over 400 near-uniform directions, at most
// 0.1 % too long from the angular sampling. Near a junction it exceeds the
// radius of every single sphere.
double DistanceToUnionBoundary(const std::vector<PhantomBranch>& branches, const Point3& p)
{
  std::vector<Ball> all;
  for (const PhantomBranch& b : branches)
  {
    for (std::size_t i = 0; i < b.Curve.Points.size(); ++i)
    {
      all.push_back({ b.Curve.Points[i] - p, b.Curve.Radii[i] });
    }
  }
  // The exits along the axes bound the distance from above; balls that do
  // not come that near cannot change the shortest exit.
  std::vector<std::pair<double, double>> spans;
  double upperBound = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis)
  {
    upperBound = std::min(upperBound, ExitAlong(all, Point3::Unit(axis), spans));
    upperBound = std::min(upperBound, ExitAlong(all, -Point3::Unit(axis), spans));
  }
  std::vector<Ball> near;
  for (const Ball& ball : all)
  {
    if (ball.Center.norm() - ball.Radius < upperBound)
    {
      near.push_back(ball);
    }
  }
  const int directions = 400;
  const double golden = Pi * (3.0 - std::sqrt(5.0));
  double best = upperBound;
  for (int k = 0; k < directions; ++k)
  {
    const double z = 1.0 - (2.0 * k + 1.0) / directions;
    const double ring = std::sqrt(1.0 - z * z);
    best = std::min(best, ExitAlong(near, Point3(ring * std::cos(golden * k), ring * std::sin(golden * k), z), spans));
  }
  return best;
}
} // namespace

std::vector<double> BranchWallDistances(
  const PhantomBranch& branch, const Point3& origin, const std::vector<Point3>& directions)
{
  // Rays from inside a tube leave it within about its largest radius;
  // spheres farther than twice that cannot touch them.
  const double reach = 2.0 * *std::max_element(branch.Curve.Radii.begin(), branch.Curve.Radii.end());
  std::vector<Ball> near;
  for (std::size_t i = 0; i < branch.Curve.Points.size(); ++i)
  {
    const Point3 center = branch.Curve.Points[i] - origin;
    if (center.norm() - branch.Curve.Radii[i] < reach)
    {
      near.push_back({ center, branch.Curve.Radii[i] });
    }
  }
  std::vector<std::pair<double, double>> spans;
  std::vector<double> distances;
  distances.reserve(directions.size());
  for (const Point3& u : directions)
  {
    distances.push_back(ExitAlong(near, u, spans));
  }
  return distances;
}

std::vector<CenterlinePath> PhantomCenterlinePaths(const PhantomDescription& description)
{
  const auto& branches = description.Branches;

  std::vector<CenterlinePath> paths;
  for (std::size_t leaf = 0; leaf < branches.size(); ++leaf)
  {
    if (!branches[leaf].EndsAtOpening)
    {
      continue; // a trunk that ends at a bifurcation
    }
    // Walk up to the root, then lay the branches end to end.
    std::vector<std::size_t> chain{ leaf };
    while (branches[chain.back()].Parent >= 0)
    {
      chain.push_back(static_cast<std::size_t>(branches[chain.back()].Parent));
    }
    std::reverse(chain.begin(), chain.end());
    CenterlinePath path;
    for (std::size_t c = 0; c < chain.size(); ++c)
    {
      const PhantomBranch& b = branches[chain[c]];
      const std::size_t first = c == 0 ? b.FirstInside : 1; // index 0 repeats the parent's point
      const std::size_t last = c + 1 < chain.size() ? branches[chain[c + 1]].ParentPoint : b.LastInside;
      for (std::size_t i = first; i <= last; ++i)
      {
        path.Points.push_back(b.Curve.Points[i]);
      }
    }
    for (const Point3& p : path.Points)
    {
      path.Radii.push_back(DistanceToUnionBoundary(branches, p));
    }
    paths.push_back(std::move(path));
  }
  return paths;
}

} // namespace vi
