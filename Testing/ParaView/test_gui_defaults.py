"""ParaView GUI test: every proxy with a point handle starts it on the input.

Run by the real GUI (RunGuiTest.cmake checks what it prints):

    VI_PLUGIN=<VirtualIntervention.so> VI_DATA_DIR=<Testing/Data> VI_OUTPUT_DIR=<dir> \
        xvfb-run -a paraview --dr --script=test_gui_defaults.py --exit

paraview.simple creates each proxy the way the GUI's Add Filter does
(pqObjectBuilder::createFilter): vtkSMParaViewPipelineController's
PreInitializeProxy, the inputs, PostInitializeProxy, which updates the
pipeline information and resets every property nobody set to its domain
default, here the filter's Default... information property. So no point
property is set here: each must already be on the input when the proxy is
made, and Apply (Show and Render) must give a valid surface.
"""
import os
import traceback

from paraview import servermanager
from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetSources, Hide, LoadPlugin, OpenDataFile,
                             OutputPort, Render, ResetCamera, SaveScreenshot, SetActiveSource, Show)

checks = {"run": 0, "failed": 0}


def log(message):
    # fd 1 itself: the GUI sends Python's sys.stdout to its output window.
    os.write(1, (message + "\n").encode())


def check(condition, message):
    checks["run"] += 1
    if not condition:
        checks["failed"] += 1
        log("FAILED: " + message)


def distance(a, b):
    return sum((x - y) ** 2 for x, y in zip(a, b)) ** 0.5


def landmark(data, name):
    return list(data.GetFieldData().GetArray(name).GetTuple3(0))


def field_value(data, name):
    return data.GetFieldData().GetArray(name).GetTuple1(0)


def apply(proxy):
    """What the Apply button does for a new proxy: show it, render."""
    Show(proxy, view)
    Render(view)
    return servermanager.Fetch(proxy)


def check_surface(name, proxy, openings):
    """The output is non-empty, one clean manifold with the expected openings."""
    data = servermanager.Fetch(proxy)
    check(data.GetNumberOfCells() > 1000, name + ": the output is empty or nearly (%d cells)" % data.GetNumberOfCells())
    integrity = servermanager.Fetch(SurfaceIntegrity(Input=proxy))
    if integrity.GetNumberOfCells() == 0:
        check(False, name + ": nothing to measure")
        return data
    loops = field_value(integrity, "NumberOfBoundaryLoops")
    check(loops == openings, name + ": %d boundary loops, not %d" % (loops, openings))
    for measure in ("NumberOfNonManifoldEdges", "NumberOfSelfIntersections"):
        check(field_value(integrity, measure) == 0, name + ": " + measure + " is not 0")
    check(field_value(integrity, "IsConsistentlyOriented") == 1, name + ": inconsistently oriented")
    return data


def screenshot(proxy, name, array):
    for other in GetSources().values():
        Hide(other, view)
    SetActiveSource(proxy)
    display = Show(proxy, view)
    if array:
        ColorBy(display, ("CELLS", array))
    ResetCamera(view)
    Render(view)
    path = os.path.join(output_dir, "gui_defaults_%s.png" % name)
    SaveScreenshot(path, view, ImageResolution=[800, 600])
    log("saved " + path)


def path_point(line, fraction):
    """The point at `fraction` of the first polyline's length."""
    points = [line.GetPoint(i) for i in range(line.GetNumberOfPoints())]
    lengths = [0.0]
    for a, b in zip(points, points[1:]):
        lengths.append(lengths[-1] + distance(a, b))
    target = fraction * lengths[-1]
    for k in range(1, len(points)):
        if lengths[k] >= target:
            t = (target - lengths[k - 1]) / max(lengths[k] - lengths[k - 1], 1e-300)
            return [p + t * (q - p) for p, q in zip(points[k - 1], points[k])], lengths[-1]
    return list(points[-1]), lengths[-1]


def distance_to_line(line, point):
    return min(distance(line.GetPoint(i), point) for i in range(line.GetNumberOfPoints()))


def run():
    global view
    view = GetActiveViewOrCreate("RenderView")

    # VirtualStent on the tube phantom: the handles at its landmarks.
    tube = VesselPhantomSource(Model="Tube")
    tube_surface = apply(tube)
    stent = VirtualStent(Input=tube)
    # The XML default is 0 0 0: the landmark comes from the domain defaults
    # (the information property DefaultProximalPoint), as Reset does.
    probe = VirtualStent(Input=tube)
    probe.GetProperty("ProximalPoint").SMProperty.ResetToXMLDefaults()
    check(list(probe.ProximalPoint) == [0.0, 0.0, 0.0], "VirtualStent: the XML default is %s" % list(probe.ProximalPoint))
    probe.GetProperty("ProximalPoint").SMProperty.ResetToDefault()
    check(list(probe.ProximalPoint) == list(stent.ProximalPoint),
          "VirtualStent: ResetToDefault gives %s" % list(probe.ProximalPoint))
    check(distance(stent.ProximalPoint, landmark(tube_surface, "ProximalPoint")) < 1e-9,
          "VirtualStent: ProximalPoint %s is not the phantom's landmark" % list(stent.ProximalPoint))
    check(distance(stent.DistalPoint, landmark(tube_surface, "DistalPoint")) < 1e-9,
          "VirtualStent: DistalPoint %s is not the phantom's landmark" % list(stent.DistalPoint))
    data = apply(stent)
    check_surface("VirtualStent on Tube", stent, 2)
    regions = data.GetCellData().GetArray("InterventionRegion")
    check(regions is not None and regions.GetRange()[1] == 2, "VirtualStent on Tube: no device cells")
    # A point set on creation is kept (the defaults are only for unset ones).
    placed = VirtualStent(Input=tube, ProximalPoint=[1.0, 2.0, 3.0])
    check(list(placed.ProximalPoint) == [1.0, 2.0, 3.0], "VirtualStent: a ProximalPoint set on creation was replaced")
    screenshot(stent, "stent_tube", "InterventionRegion")

    # VirtualStent on a real aorta without landmarks: a third and two thirds
    # along the centerline (computed), in the descending aorta.
    aorta = OpenDataFile(os.path.join(data_dir, "thoracic_aorta_arch.vtp"))
    apply(aorta)
    real_stent = VirtualStent(Input=aorta)
    check(distance(real_stent.ProximalPoint, real_stent.DistalPoint) > 10.0,
          "VirtualStent on the real aorta: the points did not start apart: %s %s"
          % (list(real_stent.ProximalPoint), list(real_stent.DistalPoint)))
    apply(real_stent)
    check_surface("VirtualStent on the real aorta", real_stent, 6)
    screenshot(real_stent, "stent_real_aorta", "InterventionRegion")

    # VirtualBifurcatedStentGraft on the abdominal aneurysm phantom: the
    # three handles at its landmarks.
    abdominal = VesselPhantomSource(Model="AbdominalAneurysm")
    abdominal_surface = apply(abdominal)
    graft = VirtualBifurcatedStentGraft(Input=abdominal)
    for name in ("ProximalPoint", "DistalPoint1", "DistalPoint2"):
        check(distance(getattr(graft, name), landmark(abdominal_surface, name)) < 1e-9,
              "VirtualBifurcatedStentGraft: %s %s is not the phantom's landmark" % (name, list(getattr(graft, name))))
    data = apply(graft)
    check_surface("VirtualBifurcatedStentGraft on AbdominalAneurysm", graft, 3)
    regions = data.GetCellData().GetArray("InterventionRegion")
    check(regions is not None and regions.GetRange()[1] == 2, "VirtualBifurcatedStentGraft: no device cells")
    screenshot(graft, "bifurcated_abdominal", "InterventionRegion")

    # VirtualSideBranchStent on the coronary stenosis phantom: the three
    # handles at its landmarks.
    stenosis = VesselPhantomSource(Model="CoronaryStenosis")
    stenosis_surface = apply(stenosis)
    side_stent = VirtualSideBranchStent(Input=stenosis)
    for name in ("ProximalPoint", "DistalPoint", "SideBranchPoint"):
        check(distance(getattr(side_stent, name), landmark(stenosis_surface, name)) < 1e-9,
              "VirtualSideBranchStent: %s %s is not the phantom's landmark" % (name, list(getattr(side_stent, name))))
    data = apply(side_stent)
    check_surface("VirtualSideBranchStent on CoronaryStenosis", side_stent, 3)
    regions = data.GetCellData().GetArray("InterventionRegion")
    check(regions is not None and regions.GetRange()[1] == 4, "VirtualSideBranchStent: no junction cells")
    screenshot(side_stent, "sidebranch_coronary", "InterventionRegion")

    # VirtualBypassGraft on the same phantom: the two handles at its
    # landmarks; the path starts as no path.
    bypass = VirtualBypassGraft(Input=stenosis)
    for name in ("ProximalPoint", "DistalPoint"):
        check(distance(getattr(bypass, name), landmark(stenosis_surface, name)) < 1e-9,
              "VirtualBypassGraft: %s %s is not the phantom's landmark" % (name, list(getattr(bypass, name))))
    path = bypass.SMProxy.GetProperty("Path")
    check(path.GetNumberOfProxies() == 1 and path.GetProxy(0).GetXMLName() == "VirtualBypassNoPath",
          "VirtualBypassGraft: the path should start as no path")
    data = apply(bypass)
    check_surface("VirtualBypassGraft on CoronaryStenosis", bypass, 3)
    regions = data.GetCellData().GetArray("InterventionRegion")
    check(regions is not None and regions.GetRange()[1] == 4, "VirtualBypassGraft: no junction cells")
    # After Apply the panel can show the radius and bow that 0 stood for.
    bypass.SMProxy.UpdatePropertyInformation()
    used = {name: bypass.SMProxy.GetProperty(name).GetElement(0) for name in ("DefaultGraftRadius", "DefaultBow")}
    check(used["DefaultGraftRadius"] > 0.0 and used["DefaultBow"] > 0.0,
          "VirtualBypassGraft: DefaultGraftRadius and DefaultBow not reported after Apply: %s" % used)

    # VirtualBypassGraft on the real thoracic aorta (no landmarks): the
    # handles start apart on the vessel, a third and two thirds of the
    # centerline's longest branch-free stretch, and Apply gives a graft.
    real_bypass = VirtualBypassGraft(Input=aorta)
    check(distance(real_bypass.ProximalPoint, real_bypass.DistalPoint) > 10.0,
          "VirtualBypassGraft on the real aorta: the handles did not start apart: %s %s"
          % (list(real_bypass.ProximalPoint), list(real_bypass.DistalPoint)))
    apply(real_bypass)
    check_surface("VirtualBypassGraft on the real aorta", real_bypass, 6)
    screenshot(bypass, "bypass_coronary", "InterventionRegion")

    # SplitByPlane on the coarctation: the plane at the lesion, across the
    # vessel (the normal along the centerline).
    coarctation = VesselPhantomSource(Model="Coarctation")
    coarctation_surface = apply(coarctation)
    coarctation_line = servermanager.Fetch(coarctation, idx=1)
    split = SplitByPlane(Input=coarctation)
    lesion = landmark(coarctation_surface, "LesionPoint")
    check(distance(split.Origin, lesion) < 1e-9, "SplitByPlane: Origin %s is not the lesion" % list(split.Origin))
    nearest = min(range(coarctation_line.GetNumberOfPoints()),
                  key=lambda i: distance(coarctation_line.GetPoint(i), lesion))
    a = coarctation_line.GetPoint(max(nearest - 1, 0))
    b = coarctation_line.GetPoint(min(nearest + 1, coarctation_line.GetNumberOfPoints() - 1))
    tangent = [q - p for p, q in zip(a, b)]
    norm = sum(t * t for t in tangent) ** 0.5
    normal = list(split.Normal)
    cosine = abs(sum(t * n for t, n in zip(tangent, normal))) / norm
    check(cosine > 0.99, "SplitByPlane: Normal %s is not along the centerline (cos %.3f)" % (normal, cosine))
    apply(split)
    for port in (0, 1):
        check_surface("SplitByPlane part %d" % port, OutputPort(split, port), 2)
    contour = servermanager.Fetch(split, idx=2)
    check(contour.GetNumberOfLines() == 1, "SplitByPlane: the contour is not one polyline")
    screenshot(split, "split_coarctation", None)

    # SplitByPlane on the tube (no lesion landmark): the middle of the
    # centerline it computes.
    tube_line = servermanager.Fetch(tube, idx=1)
    middle, length = path_point(tube_line, 0.5)
    tube_split = SplitByPlane(Input=tube)
    check(distance(tube_split.Origin, middle) < 0.02 * length,
          "SplitByPlane on Tube: Origin %s is not the middle %s" % (list(tube_split.Origin), middle))
    apply(tube_split)
    for port in (0, 1):
        check_surface("SplitByPlane on Tube part %d" % port, OutputPort(tube_split, port), 2)

    # MorphTransition on the front part: ContourPoint at the cut contour.
    morph = MorphTransition(Input=OutputPort(split, 1))
    centre = [sum(contour.GetPoint(i)[k] for i in range(contour.GetNumberOfPoints())) / contour.GetNumberOfPoints()
              for k in range(3)]
    check(distance(morph.ContourPoint, centre) < 1.0,
          "MorphTransition: ContourPoint %s is not the contour's centre %s" % (list(morph.ContourPoint), centre))
    data = apply(morph)
    check_surface("MorphTransition", morph, 2)
    regions = data.GetCellData().GetArray("InterventionRegion")
    check(regions is not None and regions.GetRange()[1] == 1, "MorphTransition: no transition cells")
    screenshot(morph, "morph_coarctation", "InterventionRegion")

    # VesselCenterline on the coronary phantom: InletPoint at the largest
    # opening, where the phantom's own centerline starts; using it gives the
    # same centerline.
    coronary = VesselPhantomSource(Model="CoronaryStenosis")
    apply(coronary)
    truth = servermanager.Fetch(coronary, idx=1)
    centerline = VesselCenterline(Input=coronary)
    check(distance(centerline.InletPoint, truth.GetPoint(0)) < 0.1,
          "VesselCenterline: InletPoint %s is not the inlet %s" % (list(centerline.InletPoint), truth.GetPoint(0)))
    centerline.UseInletPoint = 1
    lines = apply(centerline)
    check(lines.GetNumberOfLines() == 2, "VesselCenterline: %d paths, not 2" % lines.GetNumberOfLines())
    check(lines.GetNumberOfPoints() > 0 and distance(lines.GetPoint(0), centerline.InletPoint) < 0.1,
          "VesselCenterline: the centerline does not start at InletPoint")
    screenshot(centerline, "centerline_coronary", None)


try:
    plugin = os.environ["VI_PLUGIN"]
    data_dir = os.environ["VI_DATA_DIR"]
    output_dir = os.environ["VI_OUTPUT_DIR"]
    LoadPlugin(plugin, remote=False, ns=globals())
    run()
except Exception:
    checks["failed"] += 1
    log("FAILED with an exception:\n" + traceback.format_exc())
log("VI GUI TEST: %d checks, %d failed" % (checks["run"], checks["failed"]))
if checks["failed"] == 0:
    log("VI GUI TEST PASSED")
