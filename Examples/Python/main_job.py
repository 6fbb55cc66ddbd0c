"""The main job: a virtual stent on a bundled vessel. A vessel phantom as a
segmentation gives it (ThoracicAneurysm by default) gets a stent graft
between its ProximalPoint and DistalPoint landmarks (Coarctation: a 9 mm
stent that opens the narrowing); before and after are checked for volume
meshing, written as .vtp and rendered to PNGs.

    /usr/bin/python3 main_job.py [output directory] [model]
"""
import os
import sys

import vtk

import virtualintervention as vi
from pictures import REGION_COLOURS, add_caption, add_tube, colour_by_region, save_window


def render(surface, centerline, path, title):
    """Writes a picture of the surface (translucent) with its centerline;
    InterventionRegion, where present, colours the wall (red), the
    transitions (orange) and the device (grey)."""
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)

    surface_mapper = vtk.vtkPolyDataMapper()
    surface_mapper.SetInputData(surface)
    surface_mapper.ScalarVisibilityOff()
    colour_by_region(surface_mapper, surface)
    surface_actor = vtk.vtkActor()
    surface_actor.SetMapper(surface_mapper)
    surface_actor.GetProperty().SetColor(REGION_COLOURS[0])
    surface_actor.GetProperty().SetOpacity(0.6)
    renderer.AddActor(surface_actor)

    add_tube(renderer, centerline, 0.004 * surface.GetLength(), (0.1, 0.2, 0.7), sides=12)

    add_caption(renderer, title)

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(900, 900)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Elevation(-60)
    renderer.GetActiveCamera().Zoom(1.1)
    renderer.ResetCameraClippingRange()
    save_window(window, path)


def check(surface):
    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputData(surface)
    integrity.Update()
    return integrity


def summary_of(integrity, what):
    return "%s: %d triangles, %d openings,\n%d self-intersections, minimum angle %.1f deg, %s" % (
        what, integrity.GetOutput().GetNumberOfCells(), integrity.GetNumberOfBoundaryLoops(),
        integrity.GetNumberOfSelfIntersections(), integrity.GetMinimumAngle(),
        "clean" if integrity.IsClean() else "NOT clean")


def write(data, path):
    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetInputData(data)
    writer.SetFileName(path)
    writer.Write()


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else "out"
    model = sys.argv[2] if len(sys.argv) > 2 else "ThoracicAneurysm"
    os.makedirs(out_dir, exist_ok=True)

    phantom = vi.vtkVesselPhantomSource()
    getattr(phantom, "SetModelTo" + model)()
    phantom.Update()
    surface = phantom.GetOutput(0)
    centerline = phantom.GetOutput(1)
    before = check(surface)
    print(summary_of(before, model + " phantom").replace("\n", " "))

    field = surface.GetFieldData()
    stent = vi.vtkVirtualStent()
    stent.SetInputData(surface)
    stent.SetCenterlineData(centerline)
    stent.SetProximalPoint(field.GetArray("ProximalPoint").GetTuple3(0))
    distal = field.GetArray("DistalPoint") or field.GetArray("DistalPoint1")
    stent.SetDistalPoint(distal.GetTuple3(0))
    if model == "Coarctation":
        stent.SetStentRadius(9.0)
    stent.Update()
    stented = stent.GetOutput()
    if stented.GetNumberOfPoints() == 0:
        print("the virtual stent failed; see the error above")
        return 1
    after = check(stented)
    print(summary_of(after, "with the stent").replace("\n", " "))

    write(surface, os.path.join(out_dir, "phantom.vtp"))
    write(centerline, os.path.join(out_dir, "phantom_centerline.vtp"))
    write(stented, os.path.join(out_dir, "stented.vtp"))
    render(surface, centerline, os.path.join(out_dir, "before.png"), summary_of(before, model + ", before"))
    render(stented, centerline, os.path.join(out_dir, "after.png"), summary_of(after, "after: wall, transition, device"))
    print("wrote", os.path.join(out_dir, "stented.vtp"), "and", os.path.join(out_dir, "before.png"), "and",
          os.path.join(out_dir, "after.png"))
    return 0 if before.IsClean() and after.IsClean() else 1


if __name__ == "__main__":
    sys.exit(main())
