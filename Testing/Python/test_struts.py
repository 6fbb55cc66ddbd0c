"""Strut patterns from Python: vtkStrutPatternSource as the third input of
vtkStrutMap behind vtkVirtualStent, in one ordinary pipeline."""
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import virtualintervention as vi


def stented_phantom():
    phantom = vi.vtkVesselPhantomSource()
    phantom.SetModelToThoracicAneurysm()
    phantom.Update()
    surface = phantom.GetOutput()
    stent = vi.vtkVirtualStent()
    stent.SetInputConnection(phantom.GetOutputPort(0))
    stent.SetCenterlineConnection(phantom.GetOutputPort(1))
    stent.SetProximalPoint(surface.GetFieldData().GetArray("ProximalPoint").GetTuple3(0))
    stent.SetDistalPoint(surface.GetFieldData().GetArray("DistalPoint").GetTuple3(0))
    return phantom, stent


def test_pattern_source_makes_a_periodic_float_image():
    source = vi.vtkStrutPatternSource()
    source.SetPatternToHelix()
    source.SetDimensions(240, 120)
    source.SetCellsAround(3)
    source.SetCellsAlong(2)
    source.Update()
    image = source.GetOutput()
    assert image.GetDimensions() == (240, 120, 1)
    values = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(120, 240)
    assert set(values.ravel().tolist()) == {0.0, 1.0}
    assert 0.1 < values.mean() < 0.4
    # Three helical struts cross every row, none broken at the image's edge
    # (the row read from a strut-free column onwards, once around).
    for row in values:
        start = int((row == 0).argmax())
        turned = list(row[start:]) + list(row[:start])
        runs = sum(1 for a, b in zip(turned, turned[1:]) if a == 0 and b == 1)
        assert runs == 3


def test_strut_map_presses_struts_into_the_stented_wall(messages):
    phantom, stent = stented_phantom()
    pattern = vi.vtkStrutPatternSource()
    struts = messages.watch(vi.vtkStrutMap())
    struts.SetInputConnection(stent.GetOutputPort())
    struts.SetCenterlineConnection(phantom.GetOutputPort(1))
    struts.SetPatternConnection(pattern.GetOutputPort())
    struts.SetStrutDepth(0.2)
    struts.SetSmoothingIterations(0)
    struts.Update()
    assert messages.errors == []
    stent_output = stent.GetOutput()
    output = struts.GetOutput()
    assert output.GetNumberOfCells() > 2 * stent_output.GetNumberOfCells()
    depth = vtk_to_numpy(output.GetPointData().GetArray("StrutDepth"))
    assert abs(depth.max() - 0.2) < 1e-9
    region = vtk_to_numpy(output.GetCellData().GetArray("InterventionRegion"))
    assert (region == 2).sum() > (vtk_to_numpy(stent_output.GetCellData().GetArray("InterventionRegion")) == 2).sum()
    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputData(output)
    integrity.Update()
    fields = integrity.GetOutput().GetFieldData()
    assert fields.GetArray("NumberOfSelfIntersections").GetTuple1(0) == 0
    assert fields.GetArray("NumberOfNonManifoldEdges").GetTuple1(0) == 0


def test_strut_map_without_a_pattern_says_so(messages):
    phantom, stent = stented_phantom()
    struts = messages.watch(vi.vtkStrutMap())
    struts.SetInputConnection(stent.GetOutputPort())
    struts.Update()
    assert len(messages.errors) == 1
    assert "port 2" in messages.errors[0]
    assert struts.GetOutput().GetNumberOfPoints() == 0
