"""pvbatch test: the flow proxies of the VirtualIntervention plugin, the 1D
model on the CoronaryStenosis phantom before and after a stent, and the
flow domain's volume mesh by each mesher.

    pvbatch test_flow.py <path to VirtualIntervention.so> <Testing/Data>
"""
import shutil
import sys

import vtk
from paraview import servermanager
from paraview.simple import LoadPlugin, OutputPort

plugin_path = sys.argv[1]
LoadPlugin(plugin_path, remote=False, ns=globals())
VesselPhantomSource = globals()["VesselPhantomSource"]
VirtualStent = globals()["VirtualStent"]
CenterlineHemodynamics = globals()["CenterlineHemodynamics"]
FlowDomain = globals()["FlowDomain"]


def check(condition, message):
    if not condition:
        print("FAILED: " + message)
        sys.exit(1)


def lowest(data, name):
    array = data.GetFieldData().GetArray(name)
    check(array is not None, "missing field array " + name)
    return min(array.GetTuple1(k) for k in range(array.GetNumberOfTuples()))


# The 1D model at a hyperaemic 1.5 ml/s: the lesion limits flow before
# the stent and not after (the stent's default points keep clear of the
# lesion, so they are set 5 mm before and 3.5 mm after its centre).
phantom = VesselPhantomSource(Model="CoronaryStenosis")
phantom.UpdatePipeline()
surface = servermanager.Fetch(phantom)
centerline = servermanager.Fetch(phantom, idx=1)
lesion = surface.GetFieldData().GetArray("LesionPoint").GetTuple3(0)
ids = centerline.GetCell(0).GetPointIds()
points = [centerline.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())]
arc = [0.0]
for a, b in zip(points, points[1:]):
    arc.append(arc[-1] + sum((a[i] - b[i]) ** 2 for i in range(3)) ** 0.5)
at = arc[min(range(len(points)), key=lambda k: sum((points[k][i] - lesion[i]) ** 2 for i in range(3)))]
point_at = lambda s: list(points[min(range(len(points)), key=lambda k: abs(arc[k] - s))])
stent = VirtualStent(Input=phantom, Centerline=OutputPort(phantom, 1),
                     ProximalPoint=point_at(at - 5.0), DistalPoint=point_at(at + 3.5))
ffr = {}
for name, source in (("before", phantom), ("after", stent)):
    model = CenterlineHemodynamics(Input=source, Centerline=OutputPort(phantom, 1), InflowRate=1.5e-6)
    model.UpdatePipeline()
    data = servermanager.Fetch(model)
    check(data.GetNumberOfCells() == 2, name + ": one centerline path per outlet")
    check(data.GetPointData().GetArray("FFR") is not None, name + ": FFR missing")
    ffr[name] = lowest(data, "MinimumFFR")
    print(name, "the stent: lowest FFR", ffr[name])
check(ffr["before"] < 0.75, "the lesion should limit flow before the stent")
check(ffr["after"] > 0.9, "the stent should restore flow")

# The domain, capped and labelled, and its volume mesh by each mesher.
for mesher, program in (("TetGen", "tetgen"), ("Gmsh", "gmsh")):
    if shutil.which(program) is None:
        print(mesher, "skipped: the", program, "program is not installed")
        continue
    domain = FlowDomain(Input=phantom, GenerateVolumeMesh=1, VolumeMesher=mesher)
    domain.UpdatePipeline()
    capped = servermanager.Fetch(domain)
    labels = capped.GetCellData().GetArray("ModelFaceID")
    check(labels is not None and labels.GetRange() == (1.0, 4.0), mesher + ": wall 1, inlet 2, outlets 3 and 4")
    mesh = servermanager.Fetch(domain, idx=1)
    tetrahedra = sum(1 for c in range(mesh.GetNumberOfCells()) if mesh.GetCellType(c) == vtk.VTK_TETRA)
    triangles = sum(1 for c in range(mesh.GetNumberOfCells()) if mesh.GetCellType(c) == vtk.VTK_TRIANGLE)
    check(tetrahedra > 10000, mesher + ": too few tetrahedra")
    check(triangles >= capped.GetNumberOfCells(), mesher + ": the boundary triangles are missing")
    check(mesh.GetCellData().GetArray("CellEntityIds") is not None, mesher + ": CellEntityIds missing")
    print(mesher, "ok:", tetrahedra, "tetrahedra,", triangles, "boundary triangles")
print("ok")
