"""Split the real thoracic aorta across its descending segment, as the
first step of a stent graft (the paper's Fig. 11(b)), and render the two
parts pulled apart along the plane's normal, with a close-up of the mesh at
the contour.

    xvfb-run -a /usr/bin/python3 split_vessel.py [Testing/Data] [picture.png]
"""
import os
import sys

import vtk

import virtualintervention as vi
from pictures import add_caption, add_tube, save_window


def read(path):
    # VTK's reader only warns about a missing file and hands back an empty
    # surface, on which the centerline lookup below would crash.
    if not os.path.isfile(path):
        sys.exit("%s does not exist; give the folder with the test data (Testing/Data) as the first argument." % path)
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def shifted(data, offset):
    transform = vtk.vtkTransform()
    transform.Translate(offset)
    moved = vtk.vtkTransformPolyDataFilter()
    moved.SetInputData(data)
    moved.SetTransform(transform)
    moved.Update()
    return moved.GetOutput()


def add_surface(renderer, data, color, edges):
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(data)
    mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(color)
    if edges:
        actor.GetProperty().EdgeVisibilityOn()
        actor.GetProperty().SetEdgeColor(0.15, 0.15, 0.15)
    renderer.AddActor(actor)


def main():
    data_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "Testing", "Data")
    picture = sys.argv[2] if len(sys.argv) > 2 else "split.png"
    surface = read(os.path.join(data_dir, "thoracic_aorta_arch.vtp"))
    centerline = read(os.path.join(data_dir, "thoracic_aorta_arch_centerlines.vtp"))

    # A point a fifth along a path from the inlet at the top of the
    # descending aorta; the centerline's tangent there starts the search for
    # the plane of least area.
    ids = vtk.vtkIdList()
    centerline.GetCellPoints(1, ids)
    origin = centerline.GetPoint(ids.GetId(ids.GetNumberOfIds() // 5))
    split = vi.vtkSplitByPlane()
    split.SetInputData(surface)
    split.SetCenterlineData(centerline)
    split.SetOrigin(origin)
    split.Update()
    normal = split.GetNormalUsed()
    print("plane point %s, normal %s, area %.1f (from %.1f), %d vertices moved, %d edges split, %d flipped" % (
        tuple(round(x, 2) for x in split.GetPlanePoint()), tuple(round(x, 3) for x in normal),
        split.GetCrossSectionArea(), split.GetInitialCrossSectionArea(), split.GetNumberOfMovedVertices(),
        split.GetNumberOfSplitEdges(), split.GetNumberOfFlippedEdges()))

    gap = 0.04 * surface.GetLength()
    behind = shifted(split.GetOutput(0), [-gap * n for n in normal])
    front = shifted(split.GetOutput(1), [gap * n for n in normal])
    contour = split.GetOutput(2)

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(1400, 700)
    views = []
    for index, (xmin, xmax) in enumerate(((0.0, 0.5), (0.5, 1.0))):
        renderer = vtk.vtkRenderer()
        renderer.SetViewport(xmin, 0.0, xmax, 1.0)
        renderer.SetBackground(1.0, 1.0, 1.0)
        window.AddRenderer(renderer)
        views.append(renderer)
    overview, closeup = views
    add_surface(overview, behind, (0.85, 0.4, 0.35), False)
    add_surface(overview, front, (0.35, 0.5, 0.85), False)
    add_surface(closeup, split.GetOutput(0), (0.85, 0.4, 0.35), True)
    add_surface(closeup, split.GetOutput(1), (0.35, 0.5, 0.85), True)
    add_tube(closeup, contour, 0.0006 * surface.GetLength(), (1.0, 0.85, 0.1))

    overview.ResetCamera()
    overview.GetActiveCamera().Elevation(-80)
    overview.ResetCamera()
    overview.GetActiveCamera().Zoom(1.3)
    camera = closeup.GetActiveCamera()
    center = split.GetPlanePoint()
    bounds = contour.GetBounds()
    size = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
    side = [normal[1], -normal[0], 0.0] if abs(normal[2]) < 0.9 else [0.0, normal[2], -normal[1]]
    camera.SetFocalPoint(*[(bounds[2 * k] + bounds[2 * k + 1]) / 2 for k in range(3)])
    camera.SetPosition(*[(bounds[2 * k] + bounds[2 * k + 1]) / 2 + 3.0 * size * side[k] for k in range(3)])
    camera.SetViewUp(*normal)
    closeup.ResetCameraClippingRange()
    for renderer, label in ((overview, "the two parts, pulled apart along the normal"),
                            (closeup, "the contour: vertices moved onto the plane")):
        add_caption(renderer, label)
    save_window(window, picture)
    print("wrote", picture, "; center", center)
    return 0


if __name__ == "__main__":
    sys.exit(main())
