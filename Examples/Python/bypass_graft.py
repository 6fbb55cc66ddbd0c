"""A bypass graft around the CoronaryStenosis phantom's stenosis (case 4,
the paper's Fig. 16): the vessel keeps every triangle of the stenosis, and a
graft tube runs from the phantom's ProximalPoint landmark to its DistalPoint
(taken by the filter itself: no point is set), bowed away from the vessel
and united with its wall at both anastomoses. Every parameter is at its
default. Writes the result and a picture of before (the two anastomoses
marked) and after (coloured by InterventionRegion).

    xvfb-run -a /usr/bin/python3 bypass_graft.py [output directory] [picture.png]
"""
import os
import sys

import vtk

import virtualintervention as vi
from pictures import add_ball, add_caption, add_surface, before_and_after_window, save_window

POINTS = ("ProximalPoint", "DistalPoint")


def render(before, after, points, path):
    window, renderers = before_and_after_window(1200, 600)
    # Translucent, so that the points on the centerline show.
    add_surface(renderers[0], before, opacity=0.45)
    for point in points:
        add_ball(renderers[0], point, 0.45)
    add_surface(renderers[1], after)
    add_caption(renderers[0], "before: the stenosis and the two anastomosis points")
    add_caption(renderers[1], "after: wall, graft, junctions")
    # The phantom bends in the xy plane and the graft bows out of it, along
    # z: seen square to the chord between the anastomoses and to z, a little
    # from above, so that the bow, both anastomoses and the stenosis beside
    # the graft show; both views share one camera on the middle of the
    # graft's box.
    bounds = after.GetBounds()
    chord = [q - p for p, q in zip(points[0], points[1])]
    side = [-chord[1], chord[0], 0.0]
    norm = (side[0] ** 2 + side[1] ** 2) ** 0.5
    centre = [0.5 * (p + q) for p, q in zip(points[0], points[1])]
    centre[2] = 0.5 * (bounds[4] + bounds[5])
    camera = renderers[0].GetActiveCamera()
    camera.SetFocalPoint(centre)
    camera.SetPosition(centre[0] + 80.0 * side[0] / norm, centre[1] + 80.0 * side[1] / norm, centre[2] + 20.0)
    camera.SetViewUp(0.0, 0.0, 1.0)
    camera.SetViewAngle(30.0)
    camera.Zoom(1.5)
    renderers[0].ResetCameraClippingRange()
    renderers[1].SetActiveCamera(camera)
    save_window(window, path)


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else "out"
    picture = sys.argv[2] if len(sys.argv) > 2 else os.path.join(out_dir, "bypass.png")
    os.makedirs(out_dir, exist_ok=True)

    phantom = vi.vtkVesselPhantomSource()
    phantom.SetModelToCoronaryStenosis()
    phantom.Update()
    surface = phantom.GetOutput(0)

    graft = vi.vtkVirtualBypassGraft()
    graft.SetInputData(surface)
    graft.Update()
    result = graft.GetOutput()
    if result.GetNumberOfPoints() == 0:
        print("the bypass graft failed; see the error above")
        return 1
    points = [surface.GetFieldData().GetArray(name).GetTuple3(0) for name in POINTS]
    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputData(result)
    integrity.Update()
    regions = result.GetCellData().GetArray("InterventionRegion")
    counts = [0] * 5
    for i in range(regions.GetNumberOfTuples()):
        counts[regions.GetValue(i)] += 1
    print("%d triangles before, %d after (%d of the graft, %d at the junctions), %d openings, "
          "%d self-intersections, %s" % (
              surface.GetNumberOfCells(), result.GetNumberOfCells(), counts[3], counts[4],
              integrity.GetNumberOfBoundaryLoops(), integrity.GetNumberOfSelfIntersections(),
              "clean" if integrity.IsClean() else "NOT clean"))

    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetInputData(result)
    writer.SetFileName(os.path.join(out_dir, "bypass.vtp"))
    writer.Write()
    render(surface, result, points, picture)
    print("wrote", writer.GetFileName(), "and", picture)
    return 0 if integrity.IsClean() else 1


if __name__ == "__main__":
    sys.exit(main())
