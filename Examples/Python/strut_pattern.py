"""Struts on a stent graft (section 9, the paper's Fig. 10): a stent graft
across the ThoracicAneurysm phantom's aneurysm (vtkVirtualStent at the
phantom's landmarks), an open-cell pattern of zigzag rings rolled onto it
(vtkStrutPatternSource, vtkStrutMap) and pressed 0.3 mm into the lumen.
Writes the result and a picture: the pattern image, and a close-up of the
struts on the device, coloured by StrutDepth.

    xvfb-run -a /usr/bin/python3 strut_pattern.py [output directory] [picture.png]
"""
import os
import sys

import vtk

import virtualintervention as vi
from pictures import add_caption, before_and_after_window, save_window


def render(pattern, struts, path):
    window, renderers = before_and_after_window(1400, 700)
    # Left: the image as it is, x around the stent and y along it.
    image_actor = vtk.vtkImageActor()
    image_actor.GetMapper().SetInputData(pattern)
    image_actor.GetProperty().SetColorWindow(1.0)
    image_actor.GetProperty().SetColorLevel(0.5)
    renderers[0].AddActor(image_actor)
    renderers[0].ResetCamera()
    add_caption(renderers[0], "the pattern: zigzag rings, every second crown bridged")
    # Right: the device, its wall grey where flat and dark where struts sit.
    depth_range = struts.GetPointData().GetArray("StrutDepth").GetRange()
    colours = vtk.vtkLookupTable()
    colours.SetHueRange(0.0, 0.0)
    colours.SetSaturationRange(0.0, 0.0)
    colours.SetValueRange(0.85, 0.25)
    colours.Build()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(struts)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("StrutDepth")
    mapper.SetLookupTable(colours)
    mapper.SetScalarRange(depth_range)
    mapper.ScalarVisibilityOn()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    renderers[1].AddActor(actor)
    add_caption(renderers[1], "struts pressed 0.3 mm into the stent graft (darker: deeper)")
    # Close up on the device's middle, seen from the side: its points'
    # centre, its long axis (the largest extent of their box) and a
    # direction square to it.
    region = struts.GetCellData().GetArray("InterventionRegion")
    corners = vtk.vtkIdList()
    device = vtk.vtkPoints()
    for c in range(struts.GetNumberOfCells()):
        if region.GetValue(c) == 2:
            struts.GetCellPoints(c, corners)
            device.InsertNextPoint(struts.GetPoint(corners.GetId(0)))
    bounds = device.GetBounds()
    centre = [0.5 * (bounds[2 * k] + bounds[2 * k + 1]) for k in range(3)]
    extents = [bounds[2 * k + 1] - bounds[2 * k] for k in range(3)]
    along = extents.index(max(extents))
    across = [k for k in range(3) if k != along]
    radius = 0.5 * max(extents[k] for k in across)
    side = [0.0, 0.0, 0.0]
    side[across[0]] = 1.0
    up = [0.0, 0.0, 0.0]
    up[across[1]] = 1.0
    camera = renderers[1].GetActiveCamera()
    camera.SetFocalPoint(centre)
    camera.SetPosition(centre[0] + 7.0 * radius * side[0], centre[1] + 7.0 * radius * side[1],
                       centre[2] + 7.0 * radius * side[2])
    camera.SetViewUp(up)
    camera.SetViewAngle(30.0)
    renderers[1].ResetCameraClippingRange()
    save_window(window, path)


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else "out"
    picture = sys.argv[2] if len(sys.argv) > 2 else os.path.join(out_dir, "struts.png")
    os.makedirs(out_dir, exist_ok=True)

    phantom = vi.vtkVesselPhantomSource()
    phantom.SetModelToThoracicAneurysm()
    phantom.Update()
    surface = phantom.GetOutput(0)

    stent = vi.vtkVirtualStent()
    stent.SetInputConnection(phantom.GetOutputPort(0))
    stent.SetCenterlineConnection(phantom.GetOutputPort(1))
    stent.SetProximalPoint(surface.GetFieldData().GetArray("ProximalPoint").GetTuple3(0))
    stent.SetDistalPoint(surface.GetFieldData().GetArray("DistalPoint").GetTuple3(0))

    pattern = vi.vtkStrutPatternSource()
    pattern.SetPatternToZigzagRings()
    pattern.SetDimensions(640, 640)
    pattern.SetCellsAround(8)
    pattern.SetCellsAlong(8)
    pattern.SetStrutWidth(12)

    struts = vi.vtkStrutMap()
    struts.SetInputConnection(stent.GetOutputPort())
    struts.SetCenterlineConnection(phantom.GetOutputPort(1))
    struts.SetPatternConnection(pattern.GetOutputPort())
    struts.SetStrutDepth(0.3)
    struts.SetRefinementSteps(4)
    struts.SetSmoothingIterations(1)

    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputConnection(struts.GetOutputPort())
    integrity.Update()
    result = integrity.GetOutput()
    if result.GetNumberOfPoints() == 0:
        print("the strut map failed; see the error above")
        return 1
    print("%d triangles with the stent, %d with its struts; %d openings, %d self-intersections, %s" % (
        stent.GetOutput().GetNumberOfCells(), result.GetNumberOfCells(), integrity.GetNumberOfBoundaryLoops(),
        integrity.GetNumberOfSelfIntersections(), "clean" if integrity.IsClean() else "NOT clean"))

    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetInputData(result)
    writer.SetFileName(os.path.join(out_dir, "struts.vtp"))
    writer.Write()
    render(pattern.GetOutput(), result, picture)
    print("wrote", writer.GetFileName(), "and", picture)
    return 0 if integrity.IsClean() else 1


if __name__ == "__main__":
    sys.exit(main())
