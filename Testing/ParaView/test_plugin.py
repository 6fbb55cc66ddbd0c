"""pvbatch test: the VirtualIntervention plugin loads and its proxies run.

    pvbatch test_plugin.py <path to VirtualIntervention.so> <Testing/Data>
"""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, OpenDataFile, OutputPort

plugin_path, data_dir = sys.argv[1], sys.argv[2]
LoadPlugin(plugin_path, remote=False, ns=globals())
VesselPhantomSource = globals()["VesselPhantomSource"]
SurfaceIntegrity = globals()["SurfaceIntegrity"]
VesselCenterline = globals()["VesselCenterline"]
SplitByPlane = globals()["SplitByPlane"]
MorphTransition = globals()["MorphTransition"]
BridgeTube = globals()["BridgeTube"]
BisectBifurcation = globals()["BisectBifurcation"]
VirtualStent = globals()["VirtualStent"]
VirtualBifurcatedStentGraft = globals()["VirtualBifurcatedStentGraft"]
JoinBranch = globals()["JoinBranch"]
VirtualSideBranchStent = globals()["VirtualSideBranchStent"]
VirtualBypassGraft = globals()["VirtualBypassGraft"]


def field_value(data, name):
    array = data.GetFieldData().GetArray(name)
    assert array is not None, "missing field array " + name
    return array.GetTuple1(0)


def check(condition, message):
    if not condition:
        print("FAILED: " + message)
        sys.exit(1)


# Every phantom model through the integrity proxy.
expected_openings = {"Tube": 2, "ThoracicAneurysm": 2, "Coarctation": 2,
                     "AbdominalAneurysm": 3, "CoronaryStenosis": 3, "CoronaryTree": 7}
for model, openings in expected_openings.items():
    phantom = VesselPhantomSource(Model=model)
    integrity = SurfaceIntegrity(Input=phantom)
    integrity.UpdatePipeline()
    data = servermanager.Fetch(integrity)
    check(data.GetNumberOfCells() > 5000, model + ": too few triangles")
    check(field_value(data, "NumberOfBoundaryLoops") == openings, model + ": wrong number of openings")
    check(field_value(data, "NumberOfSelfIntersections") == 0, model + ": self-intersections")
    check(field_value(data, "NumberOfNonManifoldEdges") == 0, model + ": non-manifold edges")
    check(field_value(data, "IsConsistentlyOriented") == 1, model + ": inconsistent orientation")
    print(model, "ok:", data.GetNumberOfCells(), "triangles")

# The second output port is the centerline.
phantom = VesselPhantomSource(Model="AbdominalAneurysm")
phantom.UpdatePipeline()
centerline = servermanager.Fetch(phantom, idx=1)
check(centerline.GetNumberOfLines() == 2, "AbdominalAneurysm centerline should have 2 paths")
check(centerline.GetPointData().GetArray("MaximumInscribedSphereRadius") is not None, "radius array missing")

# A real mesh, read by ParaView's own reader.
reader = OpenDataFile(os.path.join(data_dir, "thoracic_aorta_arch.vtp"))
integrity = SurfaceIntegrity(Input=reader)
integrity.UpdatePipeline()
data = servermanager.Fetch(integrity)
check(field_value(data, "NumberOfBoundaryLoops") == 6, "thoracic aorta should have 6 openings")
check(field_value(data, "NumberOfSelfIntersections") == 0, "thoracic aorta should not self-intersect")
print("thoracic aorta ok")

# Centerlines of a phantom and of the real aorta, through the proxy.
phantom = VesselPhantomSource(Model="CoronaryStenosis")
lines = servermanager.Fetch(VesselCenterline(Input=phantom))
check(lines.GetNumberOfLines() == 2, "CoronaryStenosis should give 2 centerline paths")
check(lines.GetPointData().GetArray("MaximumInscribedSphereRadius") is not None, "radius array missing")
lines = servermanager.Fetch(VesselCenterline(Input=reader))
check(lines.GetNumberOfLines() == 5, "the thoracic aorta should give 5 centerline paths")
# An inlet point far from every opening: an error and an empty output.
far = VesselCenterline(Input=phantom, UseInletPoint=1, InletPoint=[1000, 1000, 1000])
check(servermanager.Fetch(far).GetNumberOfPoints() == 0, "a far inlet point should give an empty output")
print("centerlines ok")

# A split of the coarctation phantom at its lesion, with its centerline on
# the second input; then one of a real mesh.
phantom = VesselPhantomSource(Model="Coarctation")
phantom.UpdatePipeline()
lesion = servermanager.Fetch(phantom).GetFieldData().GetArray("LesionPoint").GetTuple3(0)
split = SplitByPlane(Input=phantom, Centerline=OutputPort(phantom, 1), Origin=list(lesion))
split.UpdatePipeline()
behind, front, contour = (servermanager.Fetch(split, idx=i) for i in range(3))
check(behind.GetNumberOfCells() > 1000 and front.GetNumberOfCells() > 1000, "both parts should be non-empty")
check(contour.GetNumberOfLines() == 1, "the contour should be one polyline")
check(front.GetPointData().GetArray("CutContour") is not None, "CutContour missing")
# Information-only properties are read from the server-manager proxy.
split.UpdatePropertyInformation()
area = split.SMProxy.GetProperty("CrossSectionArea").GetElement(0)
check(area > 0.0, "the cross-section area should be reported")
normal = [split.SMProxy.GetProperty("NormalUsed").GetElement(i) for i in range(3)]
check(abs(sum(n * n for n in normal) - 1.0) < 1e-9, "the normal used should be a unit vector")
bad = SplitByPlane(Input=phantom, Normal=[0, 0, 0])
check(servermanager.Fetch(bad).GetNumberOfPoints() == 0, "a zero normal should give empty outputs")
print("split ok")
# A stent graft in the thoracic aneurysm phantom, in one proxy and composed
# from split, morph and bridge; the points in either order.
phantom = VesselPhantomSource(Model="ThoracicAneurysm")
phantom.UpdatePipeline()
field = servermanager.Fetch(phantom).GetFieldData()
proximal = list(field.GetArray("ProximalPoint").GetTuple3(0))
distal = list(field.GetArray("DistalPoint").GetTuple3(0))
stent = VirtualStent(Input=phantom, Centerline=OutputPort(phantom, 1), ProximalPoint=distal, DistalPoint=proximal)
data = servermanager.Fetch(stent)
regions = data.GetCellData().GetArray("InterventionRegion")
check(regions is not None and regions.GetRange()[1] == 2, "the stent should carry InterventionRegion up to 2")
integrity = servermanager.Fetch(SurfaceIntegrity(Input=stent))
check(field_value(integrity, "NumberOfBoundaryLoops") == 2, "the stented phantom should keep its 2 openings")
check(field_value(integrity, "NumberOfSelfIntersections") == 0, "the stented phantom should not self-intersect")
first = SplitByPlane(Input=phantom, Centerline=OutputPort(phantom, 1), Origin=proximal)
second = SplitByPlane(Input=OutputPort(first, 1), Centerline=OutputPort(phantom, 1), Origin=distal)
upstream = MorphTransition(Input=OutputPort(first, 0), Centerline=OutputPort(phantom, 1))
downstream = MorphTransition(Input=OutputPort(second, 1), Centerline=OutputPort(phantom, 1))
from paraview.simple import AppendGeometry
bridge = BridgeTube(Input=AppendGeometry(Input=[upstream, downstream]))
integrity = servermanager.Fetch(SurfaceIntegrity(Input=bridge))
check(field_value(integrity, "NumberOfBoundaryLoops") == 2, "the composed stent should keep 2 openings")
check(field_value(integrity, "NumberOfNonManifoldEdges") == 0, "the composed stent should be manifold")
print("stent ok")

# The bisection's proxy runs the filter: a surface without three cut
# contours is refused with an empty output.
bisect = BisectBifurcation(Input=phantom)
check(bisect.BisectionPosition == 0.5, "BisectionPosition should default to 0.5")
check(servermanager.Fetch(bisect).GetNumberOfCells() == 0, "a surface without cut contours should give nothing")
print("bisection proxy ok")


def cells_in_region(data, what, region):
    """How many cells of `data` carry InterventionRegion `region`."""
    regions = data.GetCellData().GetArray("InterventionRegion")
    check(regions is not None, what + " should carry InterventionRegion")
    return sum(1 for i in range(regions.GetNumberOfTuples()) if regions.GetValue(i) == region)


def check_clean(proxy, what, openings):
    """The proxy's output is one manifold piece without self-intersections
    that has `openings` boundary loops."""
    integrity = servermanager.Fetch(SurfaceIntegrity(Input=proxy))
    check(field_value(integrity, "NumberOfConnectedComponents") == 1, what + " should be one piece")
    check(field_value(integrity, "NumberOfNonManifoldEdges") == 0, what + " should be manifold")
    check(field_value(integrity, "NumberOfBoundaryLoops") == openings, what + " should keep its %d openings" % openings)
    check(field_value(integrity, "NumberOfSelfIntersections") == 0, what + " should not self-intersect")


def point_along_path_past(centerline, point, length):
    """The point `length` farther along the centerline path that passes
    nearest to `point`."""
    abscissas = centerline.GetPointData().GetArray("Abscissa")
    nearest = None
    for cell in range(centerline.GetNumberOfCells()):
        ids = centerline.GetCell(cell).GetPointIds()
        path = [ids.GetId(k) for k in range(ids.GetNumberOfIds())]
        for k, i in enumerate(path):
            d = sum((a - b) ** 2 for a, b in zip(centerline.GetPoint(i), point))
            if nearest is None or d < nearest[0]:
                nearest = (d, path, k)
    _, path, k = nearest
    target = abscissas.GetValue(path[k]) + length
    return list(next(centerline.GetPoint(i) for i in path[k:] if abscissas.GetValue(i) >= target))


# A bifurcated stent graft in the abdominal aneurysm phantom at its
# landmarks: one clean manifold with the three openings and device cells.
phantom = VesselPhantomSource(Model="AbdominalAneurysm")
phantom.UpdatePipeline()
field = servermanager.Fetch(phantom).GetFieldData()
proximal, distal1, distal2 = (list(field.GetArray(name).GetTuple3(0))
                              for name in ("ProximalPoint", "DistalPoint1", "DistalPoint2"))
graft = VirtualBifurcatedStentGraft(Input=phantom, Centerline=OutputPort(phantom, 1), ProximalPoint=proximal,
                                    DistalPoint1=distal1, DistalPoint2=distal2)
check(graft.BisectionPosition == 0.5, "BisectionPosition should default to 0.5")
data = servermanager.Fetch(graft)
check(data.GetNumberOfCells() > 1000, "the grafted phantom should not be empty")
device_cells = cells_in_region(data, "the grafted phantom", 2)
check(device_cells > 100, "the grafted phantom should have device cells (InterventionRegion 2), has %d" % device_cells)
check_clean(graft, "the grafted phantom", 3)
# Both distal points on the first iliac: refused, with an empty output.
same_child = VirtualBifurcatedStentGraft(
    Input=phantom, Centerline=OutputPort(phantom, 1), ProximalPoint=proximal, DistalPoint1=distal1,
    DistalPoint2=point_along_path_past(servermanager.Fetch(phantom, idx=1), distal1, 15.0))
check(servermanager.Fetch(same_child).GetNumberOfCells() == 0, "both distal points on one child should give nothing")
print("bifurcated stent graft ok:", data.GetNumberOfCells(), "triangles,", device_cells, "of the device")

# A closed side-branch cylinder (1.5 across the 4 of the tube's radius) from
# the Tube phantom's axis at ProximalPoint out through its wall: one clean
# manifold with the tube's two openings and junction cells; moved clear of
# the tube, refused with an empty output.
tube = VesselPhantomSource(Model="Tube")
tube.UpdatePipeline()
px, py, pz = servermanager.Fetch(tube).GetFieldData().GetArray("ProximalPoint").GetTuple3(0)
cylinder = Cylinder(Center=[px, py + 4.0, pz], Height=8.0, Radius=1.5, Resolution=24, Capping=1)
# (vtkCylinderSource gives its caps their own points: merged by Clean.)
join = JoinBranch(Input=tube, Branch=Clean(Input=Triangulate(Input=cylinder)))
check(join.BooleanMethod == "Corefinement", "BooleanMethod should default to Corefinement")
joined = servermanager.Fetch(join)
check(joined.GetNumberOfCells() > servermanager.Fetch(tube).GetNumberOfCells(), "the join should add the branch")
junction_cells = cells_in_region(joined, "the join", 4)
check(junction_cells > 10, "the join should mark junction cells (InterventionRegion 4), has %d" % junction_cells)
check_clean(join, "the join", 2)
away = Cylinder(Center=[px, py + 40.0, pz], Height=8.0, Radius=1.5, Resolution=24, Capping=1)
missed = JoinBranch(Input=tube, Branch=Clean(Input=Triangulate(Input=away)))
check(servermanager.Fetch(missed).GetNumberOfCells() == 0, "a branch that misses should give nothing")
print("join ok:", joined.GetNumberOfCells(), "triangles,", junction_cells, "at the junction")

# A side-branch stent in the CoronaryStenosis phantom at its landmarks: one
# clean manifold with the phantom's three openings, device and junction
# cells; with SideBranchPoint on the main vessel (its lesion), refused with
# an empty output.
phantom = VesselPhantomSource(Model="CoronaryStenosis")
phantom.UpdatePipeline()
field = servermanager.Fetch(phantom).GetFieldData()
proximal, distal, side, lesion = (list(field.GetArray(name).GetTuple3(0))
                                  for name in ("ProximalPoint", "DistalPoint", "SideBranchPoint", "LesionPoint"))
side_stent = VirtualSideBranchStent(Input=phantom, Centerline=OutputPort(phantom, 1), ProximalPoint=proximal,
                                    DistalPoint=distal, SideBranchPoint=side)
check(side_stent.BooleanMethod == "Corefinement", "BooleanMethod should default to Corefinement")
data = servermanager.Fetch(side_stent)
check(data.GetNumberOfCells() > 1000, "the side-branch stent should not be empty")
device_cells = cells_in_region(data, "the side-branch stent", 2)
junction_cells = cells_in_region(data, "the side-branch stent", 4)
check(device_cells > 100, "the side-branch stent should have device cells (InterventionRegion 2), has %d" % device_cells)
check(junction_cells > 10, "the side-branch stent should have junction cells (InterventionRegion 4), has %d"
      % junction_cells)
check_clean(side_stent, "the side-branch stent", 3)
on_main = VirtualSideBranchStent(Input=phantom, Centerline=OutputPort(phantom, 1), ProximalPoint=proximal,
                                 DistalPoint=distal, SideBranchPoint=lesion)
check(servermanager.Fetch(on_main).GetNumberOfCells() == 0, "a SideBranchPoint on the main vessel should give nothing")
print("side-branch stent ok:", data.GetNumberOfCells(), "triangles,", device_cells, "of the devices,", junction_cells,
      "at the junction")
# A bypass graft around the CoronaryStenosis phantom's stenosis at its
# landmarks: one clean manifold with the phantom's three openings, graft and
# junction cells. The path port starts on the proxy list's polyline without
# points (no path); the list's other entry is ParaView's polyline source
# with its widget. A ProximalPoint far from the vessel: an empty output.
path = VirtualBypassGraft(Input=phantom).SMProxy.GetProperty("Path")
check(path.GetNumberOfProxies() == 1 and path.GetProxy(0).GetXMLName() == "VirtualBypassNoPath",
      "the bypass graft's path should start as no path")
paths = path.FindDomain("vtkSMProxyListDomain")
check(paths is not None and [paths.GetProxy(i).GetXMLName() for i in range(paths.GetNumberOfProxies())]
      == ["VirtualBypassNoPath", "PolyLineSource"], "the bypass graft's path should offer no path or a polyline")
bypass = VirtualBypassGraft(Input=phantom, ProximalPoint=proximal, DistalPoint=distal)
check(bypass.BooleanMethod == "Corefinement", "BooleanMethod should default to Corefinement")
check(bypass.AnastomosisAngle == 45.0, "AnastomosisAngle should default to 45 degrees")
data = servermanager.Fetch(bypass)
check(data.GetNumberOfCells() > 1000, "the bypass graft should not be empty")
graft_cells = cells_in_region(data, "the bypass graft", 3)
junction_cells = cells_in_region(data, "the bypass graft", 4)
check(graft_cells > 100, "the bypass graft should have graft cells (InterventionRegion 3), has %d" % graft_cells)
check(junction_cells > 10, "the bypass graft should have junction cells (InterventionRegion 4), has %d"
      % junction_cells)
check_clean(bypass, "the bypass graft", 3)
far = VirtualBypassGraft(Input=phantom, ProximalPoint=[proximal[0], proximal[1] + 40.0, proximal[2]],
                         DistalPoint=distal)
check(servermanager.Fetch(far).GetNumberOfCells() == 0, "a ProximalPoint far from the vessel should give nothing")
print("bypass graft ok:", data.GetNumberOfCells(), "triangles,", graft_cells, "of the graft,", junction_cells,
      "at the junctions")
print("1 passed, 0 failed")
