"""pvbatch test: the strut proxies of the VirtualIntervention plugin, the
pattern as a second source on Strut Map's third port.

    pvbatch test_struts.py <path to VirtualIntervention.so> <Testing/Data>
"""
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, OutputPort

plugin_path = sys.argv[1]
LoadPlugin(plugin_path, remote=False, ns=globals())
VesselPhantomSource = globals()["VesselPhantomSource"]
VirtualStent = globals()["VirtualStent"]
StrutPatternSource = globals()["StrutPatternSource"]
StrutMap = globals()["StrutMap"]
SurfaceIntegrity = globals()["SurfaceIntegrity"]


def check(condition, message):
    if not condition:
        print("FAILED: " + message)
        sys.exit(1)


pattern = StrutPatternSource(Pattern="ZigzagRings", CellsAround=6, CellsAlong=4, StrutWidth=12)
pattern.UpdatePipeline()
image = servermanager.Fetch(pattern)
check(image.GetDimensions() == (480, 480, 1), "pattern dimensions")

phantom = VesselPhantomSource(Model="ThoracicAneurysm")
stent = VirtualStent(Input=phantom, Centerline=OutputPort(phantom, 1))
struts = StrutMap(Input=stent, Centerline=OutputPort(phantom, 1), Pattern=pattern,
                  StrutDepth=0.2, SmoothingIterations=1)
integrity = SurfaceIntegrity(Input=struts)
integrity.UpdatePipeline()
stented = servermanager.Fetch(stent)
data = servermanager.Fetch(integrity)
check(data.GetNumberOfCells() > 2 * stented.GetNumberOfCells(), "struts refine the device")
check(data.GetPointData().GetArray("StrutDepth") is not None, "StrutDepth missing")
check(data.GetFieldData().GetArray("NumberOfSelfIntersections").GetTuple1(0) == 0, "self-intersections")
check(data.GetFieldData().GetArray("NumberOfNonManifoldEdges").GetTuple1(0) == 0, "non-manifold edges")
print("struts ok:", stented.GetNumberOfCells(), "->", data.GetNumberOfCells(), "triangles")
