"""Pressure and FFR before and after a planned stent: the CoronaryStenosis
phantom's 70 % stenosis, vtkVirtualStent over it (from 5 mm before the
lesion to 3.5 mm after it, short of the side branch), and
vtkCenterlineHemodynamics on both surfaces at a hyperaemic 1.5 ml/s.
Prints a before/after table (pressure drop and lowest FFR per outlet),
plots pressure and FFR along the main vessel (matplotlib) and renders both
surfaces coloured by the pressure of their nearest centerline point.

    xvfb-run -a /usr/bin/python3 stent_hemodynamics.py [output directory]
"""
import os
import sys

import vtk

import virtualintervention as vi
from pictures import add_caption, before_and_after_window, save_window

INFLOW = 1.5e-6  # m^3/s
MMHG = 133.322


def hemodynamics(surface, centerline):
    model = vi.vtkCenterlineHemodynamics()
    model.SetInputData(surface)
    model.SetCenterlineData(centerline)
    model.SetInflowRate(INFLOW)
    model.Update()
    result = vtk.vtkPolyData()
    result.DeepCopy(model.GetOutput())
    return result


def profile(result, name, path=0):
    """Abscissa and `name` along one path of the model's output."""
    ids = vtk.vtkIdList()
    result.GetCellPoints(path, ids)
    abscissa = result.GetPointData().GetArray("Abscissa")
    values = result.GetPointData().GetArray(name)
    points = [ids.GetId(k) for k in range(ids.GetNumberOfIds())]
    return [abscissa.GetTuple1(p) for p in points], [values.GetTuple1(p) for p in points]


def stent_over_lesion(surface, centerline):
    path = vtk.vtkPolyData()
    path.DeepCopy(centerline)
    lesion = surface.GetFieldData().GetArray("LesionPoint").GetTuple3(0)
    locator = vtk.vtkPointLocator()
    locator.SetDataSet(path)
    locator.BuildLocator()
    abscissa = path.GetPointData().GetArray("Abscissa")
    at = abscissa.GetTuple1(locator.FindClosestPoint(lesion))
    ids = vtk.vtkIdList()
    path.GetCellPoints(0, ids)

    def point_at(s):
        nearest = min(range(ids.GetNumberOfIds()), key=lambda k: abs(abscissa.GetTuple1(ids.GetId(k)) - s))
        return path.GetPoint(ids.GetId(nearest))

    stent = vi.vtkVirtualStent()
    stent.SetInputData(surface)
    stent.SetCenterlineData(centerline)
    stent.SetProximalPoint(point_at(at - 5.0))
    stent.SetDistalPoint(point_at(at + 3.5))
    stent.Update()
    return stent.GetOutput()


def pressure_on_surface(surface, result):
    """The surface with point data Pressure (mmHg) from the nearest
    centerline point."""
    coloured = vtk.vtkPolyData()
    coloured.DeepCopy(surface)
    locator = vtk.vtkPointLocator()
    locator.SetDataSet(result)
    locator.BuildLocator()
    source = result.GetPointData().GetArray("Pressure")
    pressure = vtk.vtkDoubleArray()
    pressure.SetName("Pressure")
    for p in range(coloured.GetNumberOfPoints()):
        pressure.InsertNextValue(source.GetTuple1(locator.FindClosestPoint(coloured.GetPoint(p))) / MMHG)
    coloured.GetPointData().SetScalars(pressure)
    return coloured


def render(surfaces, captions, path, pressure_range):
    window, renderers = before_and_after_window(1200, 600)
    colours = vtk.vtkLookupTable()
    colours.SetHueRange(0.667, 0.0)
    colours.SetTableRange(*pressure_range)
    colours.Build()
    for renderer, surface, caption in zip(renderers, surfaces, captions):
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputData(surface)
        mapper.SetLookupTable(colours)
        mapper.SetScalarRange(*pressure_range)
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        renderer.AddActor(actor)
        add_caption(renderer, caption)
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(colours)
    bar.SetTitle("mmHg")
    bar.SetNumberOfLabels(5)
    bar.GetTitleTextProperty().SetColor(0.1, 0.1, 0.1)
    bar.GetLabelTextProperty().SetColor(0.1, 0.1, 0.1)
    bar.SetPosition(0.86, 0.1)
    bar.SetWidth(0.12)
    renderers[1].AddActor2D(bar)
    renderers[0].ResetCamera()
    renderers[0].GetActiveCamera().Zoom(1.1)
    renderers[1].SetActiveCamera(renderers[0].GetActiveCamera())
    save_window(window, path)


def plot(before, after, path):
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot

    figure, (top, bottom) = pyplot.subplots(2, 1, sharex=True, figsize=(7, 5.5))
    for result, label, style in ((before, "before", "-"), (after, "after the stent", "--")):
        s, p = profile(result, "Pressure")
        _, ffr = profile(result, "FFR")
        top.plot(s, [x / MMHG for x in p], style, label=label)
        bottom.plot(s, ffr, style, label=label)
    top.set_ylabel("pressure (mmHg)")
    bottom.set_ylabel("FFR")
    bottom.set_xlabel("distance along the main vessel (mm)")
    bottom.axhline(0.8, color="grey", linewidth=0.8)
    top.legend()
    top.set_title("CoronaryStenosis phantom, %.1f ml/s" % (INFLOW * 1e6))
    figure.tight_layout()
    figure.savefig(path, dpi=100)


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else "out"
    os.makedirs(out_dir, exist_ok=True)
    phantom = vi.vtkVesselPhantomSource()
    phantom.SetModelToCoronaryStenosis()
    phantom.Update()
    surface, centerline = phantom.GetOutput(0), phantom.GetOutput(1)
    stented = stent_over_lesion(surface, centerline)
    before = hemodynamics(surface, centerline)
    after = hemodynamics(stented, centerline)

    print("%-10s %22s %22s" % ("outlet", "pressure drop (mmHg)", "lowest FFR"))
    drops = [r.GetFieldData().GetArray("TotalPressureDrop") for r in (before, after)]
    lowest = [r.GetFieldData().GetArray("MinimumFFR") for r in (before, after)]
    for path in range(drops[0].GetNumberOfTuples()):
        print("%-10s %10.1f -> %-9.1f %10.2f -> %-9.2f" % (
            "main" if path == 0 else "branch %d" % path, drops[0].GetTuple1(path) / MMHG,
            drops[1].GetTuple1(path) / MMHG, lowest[0].GetTuple1(path), lowest[1].GetTuple1(path)))

    plot(before, after, os.path.join(out_dir, "stent_ffr.png"))
    pressures = [pressure_on_surface(surface, before), pressure_on_surface(stented, after)]
    low = min(s.GetPointData().GetScalars().GetRange()[0] for s in pressures)
    render(pressures, ["before", "after the stent"], os.path.join(out_dir, "stent_pressure.png"), (low, 100.0))


if __name__ == "__main__":
    main()
