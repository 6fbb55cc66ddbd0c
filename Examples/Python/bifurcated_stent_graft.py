"""A bifurcated stent graft in the AbdominalAneurysm phantom (case 2, the
paper's Fig. 10(b)): the aneurysm sac and the bifurcation cut out between
the phantom's ProximalPoint, DistalPoint1 and DistalPoint2 landmarks and
closed by the bisected device. Writes the result and a picture of before
(the cut points marked) and after (coloured by InterventionRegion).

    xvfb-run -a /usr/bin/python3 bifurcated_stent_graft.py [output directory] [picture.png]
"""
import os
import sys

import vtk

import virtualintervention as vi
from pictures import add_ball, add_caption, add_surface, before_and_after_window, save_window

POINTS = ("ProximalPoint", "DistalPoint1", "DistalPoint2")


def render(before, after, points, path):
    window, renderers = before_and_after_window(1000, 900)
    # Translucent, so that the points on the centerline show.
    add_surface(renderers[0], before, opacity=0.45)
    for point in points:
        add_ball(renderers[0], point, 0.012 * before.GetLength())
    add_surface(renderers[1], after)
    add_caption(renderers[0], "before: the cuts at the three points")
    add_caption(renderers[1], "after: wall, transition, device")
    # The phantom's aorta runs down -z and its iliacs part in x: seen from
    # the front, both views share one camera.
    camera = renderers[0].GetActiveCamera()
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetPosition(0.0, -1.0, 0.0)
    camera.SetViewUp(0.0, 0.0, 1.0)
    renderers[0].ResetCamera()
    camera.Zoom(1.5)
    renderers[1].SetActiveCamera(camera)
    save_window(window, path)


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else "out"
    picture = sys.argv[2] if len(sys.argv) > 2 else os.path.join(out_dir, "bifurcated.png")
    os.makedirs(out_dir, exist_ok=True)

    phantom = vi.vtkVesselPhantomSource()
    phantom.SetModelToAbdominalAneurysm()
    phantom.Update()
    surface = phantom.GetOutput(0)
    points = [surface.GetFieldData().GetArray(name).GetTuple3(0) for name in POINTS]

    graft = vi.vtkVirtualBifurcatedStentGraft()
    graft.SetInputData(surface)
    graft.SetCenterlineData(phantom.GetOutput(1))
    for name, point in zip(POINTS, points):
        getattr(graft, "Set" + name)(point)
    graft.Update()
    result = graft.GetOutput()
    if result.GetNumberOfPoints() == 0:
        print("the bifurcated stent graft failed; see the error above")
        return 1
    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputData(result)
    integrity.Update()
    regions = result.GetCellData().GetArray("InterventionRegion")
    device = sum(1 for i in range(regions.GetNumberOfTuples()) if regions.GetValue(i) == 2)
    print("%d triangles before, %d after (%d of the device), %d openings, %d self-intersections, %s" % (
        surface.GetNumberOfCells(), result.GetNumberOfCells(), device, integrity.GetNumberOfBoundaryLoops(),
        integrity.GetNumberOfSelfIntersections(), "clean" if integrity.IsClean() else "NOT clean"))

    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetInputData(result)
    writer.SetFileName(os.path.join(out_dir, "bifurcated.vtp"))
    writer.Write()
    render(surface, result, points, picture)
    print("wrote", writer.GetFileName(), "and", picture)
    return 0 if integrity.IsClean() else 1


if __name__ == "__main__":
    sys.exit(main())
