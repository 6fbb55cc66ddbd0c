"""The main job, today: a vessel phantom as a segmentation gives it, checked
for volume meshing, written as .vtp and rendered to a PNG.

    /usr/bin/python3 main_job.py [output directory] [model]
"""
import os
import sys

import vtk

import virtualintervention as vi


def render(surface, centerline, path, title):
    """Writes a picture of the surface (translucent) with its centerline."""
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)

    surface_mapper = vtk.vtkPolyDataMapper()
    surface_mapper.SetInputData(surface)
    surface_mapper.ScalarVisibilityOff()
    surface_actor = vtk.vtkActor()
    surface_actor.SetMapper(surface_mapper)
    surface_actor.GetProperty().SetColor(0.85, 0.35, 0.3)
    surface_actor.GetProperty().SetOpacity(0.55)
    renderer.AddActor(surface_actor)

    edges = vtk.vtkActor()
    edges_mapper = vtk.vtkPolyDataMapper()
    edges_mapper.SetInputData(surface)
    edges_mapper.ScalarVisibilityOff()
    edges.SetMapper(edges_mapper)
    edges.GetProperty().SetRepresentationToWireframe()
    edges.GetProperty().SetColor(0.4, 0.1, 0.1)
    edges.GetProperty().SetOpacity(0.15)
    renderer.AddActor(edges)

    tube = vtk.vtkTubeFilter()
    tube.SetInputData(centerline)
    tube.SetRadius(0.004 * surface.GetLength())
    tube.SetNumberOfSides(12)
    line_mapper = vtk.vtkPolyDataMapper()
    line_mapper.SetInputConnection(tube.GetOutputPort())
    line_mapper.ScalarVisibilityOff()
    line_actor = vtk.vtkActor()
    line_actor.SetMapper(line_mapper)
    line_actor.GetProperty().SetColor(0.1, 0.2, 0.7)
    renderer.AddActor(line_actor)

    text = vtk.vtkTextActor()
    text.SetInput(title)
    text.GetTextProperty().SetFontSize(18)
    text.GetTextProperty().SetColor(0.1, 0.1, 0.1)
    text.SetPosition(10, 10)
    renderer.AddActor2D(text)

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(900, 900)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Elevation(-60)
    renderer.GetActiveCamera().Zoom(1.1)
    renderer.ResetCameraClippingRange()
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtk.vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else "out"
    model = sys.argv[2] if len(sys.argv) > 2 else "ThoracicAneurysm"
    os.makedirs(out_dir, exist_ok=True)

    phantom = vi.vtkVesselPhantomSource()
    getattr(phantom, "SetModelTo" + model)()
    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputConnection(phantom.GetOutputPort(0))
    integrity.Update()
    surface = integrity.GetOutput()
    centerline = phantom.GetOutput(1)

    summary = "%s phantom: %d triangles, %d openings,\n%d self-intersections, minimum angle %.1f deg, %s" % (
        model, surface.GetNumberOfCells(), integrity.GetNumberOfBoundaryLoops(),
        integrity.GetNumberOfSelfIntersections(), integrity.GetMinimumAngle(),
        "clean" if integrity.IsClean() else "NOT clean")
    print(summary.replace("\n", " "))

    for data, name in ((surface, "phantom.vtp"), (centerline, "phantom_centerline.vtp")):
        writer = vtk.vtkXMLPolyDataWriter()
        writer.SetInputData(data)
        writer.SetFileName(os.path.join(out_dir, name))
        writer.Write()
    picture = os.path.join(out_dir, "phantom.png")
    render(surface, centerline, picture, summary)
    print("wrote", os.path.join(out_dir, "phantom.vtp"), "and", picture)
    return 0 if integrity.IsClean() else 1


if __name__ == "__main__":
    sys.exit(main())
