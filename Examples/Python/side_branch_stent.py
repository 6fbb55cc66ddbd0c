"""A side-branch stent in the CoronaryStenosis phantom (case 3, the paper's
Fig. 12): the stenosis and the ostium of the side branch cut out between
the phantom's ProximalPoint, DistalPoint and SideBranchPoint landmarks
(taken by the filter itself: no point is set), the main vessel bridged by
the main stent, and a second stent carried from the side branch into it and
united with it at the junction. Writes the result and a picture of before
(the three cut points marked) and after (coloured by InterventionRegion).

    xvfb-run -a /usr/bin/python3 side_branch_stent.py [output directory] [picture.png]
"""
import os
import sys

import vtk

import virtualintervention as vi
from pictures import add_ball, add_caption, add_surface, before_and_after_window, save_window

POINTS = ("ProximalPoint", "DistalPoint", "SideBranchPoint")


def render(before, after, points, path):
    window, renderers = before_and_after_window(1200, 600)
    # Translucent, so that the points on the centerline show.
    add_surface(renderers[0], before, opacity=0.45)
    for point in points:
        add_ball(renderers[0], point, 0.45)
    add_surface(renderers[1], after)
    add_caption(renderers[0], "before: the cuts at the three points")
    add_caption(renderers[1], "after: wall, transition, stents, junction")
    # The phantom's main vessel bends in the xy plane and its side branch
    # leaves in that plane too, towards -y: seen from above and a little
    # from that side (so that the junction around the ostium shows), both
    # views share one camera centred on the three points.
    # (The middle of the points' box: the proximal transition is as far
    # to one side as the distal one and the side branch's are to the other.)
    centre = [0.5 * (min(p[k] for p in points) + max(p[k] for p in points)) for k in range(3)]
    camera = renderers[0].GetActiveCamera()
    camera.SetFocalPoint(centre)
    camera.SetPosition(centre[0], centre[1] - 45.0, centre[2] + 90.0)
    camera.SetViewUp(0.0, 1.0, 0.0)
    camera.SetViewAngle(30.0)
    camera.Zoom(1.3)
    renderers[0].ResetCameraClippingRange()
    renderers[1].SetActiveCamera(camera)
    save_window(window, path)


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else "out"
    picture = sys.argv[2] if len(sys.argv) > 2 else os.path.join(out_dir, "sidebranch.png")
    os.makedirs(out_dir, exist_ok=True)

    phantom = vi.vtkVesselPhantomSource()
    phantom.SetModelToCoronaryStenosis()
    phantom.Update()
    surface = phantom.GetOutput(0)

    stent = vi.vtkVirtualSideBranchStent()
    stent.SetInputData(surface)
    stent.SetCenterlineData(phantom.GetOutput(1))
    stent.Update()
    result = stent.GetOutput()
    if result.GetNumberOfPoints() == 0:
        print("the side-branch stent failed; see the error above")
        return 1
    points = [getattr(stent, "GetDefault" + name)() for name in POINTS]
    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputData(result)
    integrity.Update()
    regions = result.GetCellData().GetArray("InterventionRegion")
    counts = [0] * 5
    for i in range(regions.GetNumberOfTuples()):
        counts[regions.GetValue(i)] += 1
    print("%d triangles before, %d after (%d of the stents, %d at the junction), %d openings, "
          "%d self-intersections, %s" % (
              surface.GetNumberOfCells(), result.GetNumberOfCells(), counts[2], counts[4],
              integrity.GetNumberOfBoundaryLoops(), integrity.GetNumberOfSelfIntersections(),
              "clean" if integrity.IsClean() else "NOT clean"))

    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetInputData(result)
    writer.SetFileName(os.path.join(out_dir, "sidebranch.vtp"))
    writer.Write()
    render(surface, result, points, picture)
    print("wrote", writer.GetFileName(), "and", picture)
    return 0 if integrity.IsClean() else 1


if __name__ == "__main__":
    sys.exit(main())
