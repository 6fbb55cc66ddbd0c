"""The cases of a batch plan: reading and checking PLAN.json, expanding each
case's sweep into variants, and running one variant (the function the Dask
workers call).

A variant travels to a worker as a plain dict of strings and numbers: the
surface as its file's absolute path, never as a pickled VTK object, and
the worker writes its .vtp and picture into OUTDIR itself (see README,
Batch planning)."""
import collections
import itertools
import json
import math
import os
import re
import time

import vtk

import virtualintervention as vi

# Intervention name in a plan -> the filter class that does it.
INTERVENTIONS = {
    "none": None,
    "stent": "vtkVirtualStent",
    "bifurcated": "vtkVirtualBifurcatedStentGraft",
    "side_branch": "vtkVirtualSideBranchStent",
    "bypass": "vtkVirtualBypassGraft",
    "struts": "vtkStrutMap",
}
SURFACE_EXTENSIONS = (".vtp", ".stl", ".vtk")
CASE_KEYS = {"name", "surface", "centerline", "intervention", "parameters", "sweep", "flow", "picture", "pattern"}
# The struts intervention's pattern: vtkStrutPatternSource with the case's
# "pattern" object (its own parameters, e.g. {"Pattern": "ZigzagRings"}).
PATTERN_CLASS = "vtkStrutPatternSource"
FLOW_CLASS = "vtkCenterlineHemodynamics"

# results.csv: the columns before the variant's parameters and after them.
LEADING_COLUMNS = ["case", "variant", "intervention"]
TRAILING_COLUMNS = [
    "status", "error", "triangles", "non_manifold_edges", "self_intersections", "boundary_loops",
    "minimum_angle", "components", "pressure_drop_before", "pressure_drop_after", "min_ffr_before",
    "min_ffr_after", "filter_seconds", "seconds"]


class PlanError(Exception):
    """Every problem of a plan, one sentence each, found before any work."""

    def __init__(self, problems):
        super().__init__("\n".join(problems))
        self.problems = list(problems)


Variant = collections.namedtuple("Variant", "case variant task")


def load_plan(plan):
    """The plan's cases (a list of dicts) and the folder its paths are
    relative to; `plan` is a PLAN.json path or the list itself (paths then
    relative to the current folder)."""
    if isinstance(plan, (str, os.PathLike)):
        path = os.path.abspath(os.fspath(plan))
        try:
            with open(path) as stream:
                cases = json.load(stream)
        except OSError as error:
            raise PlanError(["The plan %s cannot be read (%s); give the path of an existing PLAN.json." % (
                path, error.strerror)])
        except ValueError as error:
            raise PlanError(["The plan %s is not valid JSON (%s); fix it there." % (path, error)])
        return cases, os.path.dirname(path)
    return plan, os.getcwd()


def filter_class(intervention):
    name = INTERVENTIONS.get(intervention)
    return getattr(vi, name, None) if name else None


def _setter_of(cls, parameter, value):
    """The call that sets `parameter` to `value` on an instance of cls, or
    None when cls has no such parameter. A string value of an enumerated
    parameter names its option: "BooleanMethod": "Nef" calls
    SetBooleanMethodToNef()."""
    # Only the filter's own parameters: not the pipeline's SetInputData & co.
    if not re.fullmatch(r"[A-Z][A-Za-z0-9]*", parameter) or hasattr(vtk.vtkPolyDataAlgorithm, "Set" + parameter):
        return None
    if not hasattr(cls, "Set" + parameter):
        return None
    if isinstance(value, str) and hasattr(cls, "Set%sTo%s" % (parameter, value)):
        return lambda instance: getattr(instance, "Set%sTo%s" % (parameter, value))()
    return lambda instance: getattr(instance, "Set" + parameter)(value)


def _check_value(cls, scratch, parameter, value):
    """One sentence when the value does not fit the parameter, else None."""
    setter = _setter_of(cls, parameter, value)
    if setter is None:
        return "not a parameter of %s" % cls.__name__
    if isinstance(value, bool) and not hasattr(cls, parameter + "On"):
        # Python takes True for 1.0; a flag given to a number is a slip.
        return "a true/false value for a number"
    try:
        setter(scratch)
    except (TypeError, ValueError) as error:
        return "a value of the wrong type (%s)" % str(error).split("\n")[0]
    return None


def _variant_name(values):
    """A file name from the swept values ("StentRadius-4.5_TransitionLength-10"),
    or "base" for a case without a sweep."""
    if not values:
        return "base"
    parts = []
    for name, value in values.items():
        if isinstance(value, (list, tuple)):
            value = ",".join("%g" % v if isinstance(v, float) else str(v) for v in value)
        elif isinstance(value, float):
            value = "%g" % value
        parts.append("%s-%s" % (name, value))
    return re.sub(r"[^A-Za-z0-9_.,+-]", "_", "_".join(parts))


def check_plan(cases, base_dir):
    """The plan's variants (case order, then the sweep's product in the order
    its lists are given); raises PlanError with every problem found."""
    problems = []
    if not isinstance(cases, list) or not cases:
        raise PlanError(["The plan is not a list of cases; write PLAN.json as [ {\"name\": ..., \"surface\": ...}, ... ]."])
    variants = []
    names = set()
    for index, case in enumerate(cases):
        where = "case %d" % (index + 1)
        if not isinstance(case, dict):
            problems.append("The plan's %s is not an object; give each case as {\"name\": ..., \"surface\": ...}." % where)
            continue
        name = case.get("name")
        if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9_.+-]+", name):
            problems.append("The plan's %s has no usable name (%r); give it a name of letters, digits, '_', '-' or '.'." % (
                where, name))
            name = where
        elif name in names:
            problems.append("Case name %s is given twice; give each case its own name." % name)
        names.add(name)
        for key in sorted(set(case) - CASE_KEYS):
            problems.append("Case %s has an unknown key %r; use only %s." % (name, key, ", ".join(sorted(CASE_KEYS))))

        paths = {}
        for key in ("surface", "centerline"):
            if case.get(key) is None:
                if key == "surface":
                    problems.append("Case %s has no surface; give the path of a .vtp, .stl or .vtk file." % name)
                continue
            path = os.path.normpath(os.path.join(base_dir, str(case[key])))
            if os.path.splitext(path)[1].lower() not in SURFACE_EXTENSIONS:
                problems.append("Case %s: the %s %s is not a .vtp, .stl or .vtk file; convert it to one of those." % (
                    name, key, case[key]))
            elif not os.path.isfile(path):
                problems.append("Case %s: the %s file %s does not exist; correct the path (relative to the plan)." % (
                    name, key, path))
            paths[key] = path

        intervention = case.get("intervention", "none")
        parameters = case.get("parameters", {}) or {}
        sweep = case.get("sweep", {}) or {}
        cls = None
        if intervention not in INTERVENTIONS:
            problems.append("Case %s: unknown intervention %r; use one of %s." % (
                name, intervention, ", ".join(INTERVENTIONS)))
        elif intervention != "none":
            cls = filter_class(intervention)
            if cls is None:
                problems.append("Case %s: the intervention %s needs vi.%s, which this build does not have; "
                                "use another intervention or a build with it." % (name, intervention, INTERVENTIONS[intervention]))
        if not isinstance(parameters, dict):
            problems.append("Case %s: parameters is not an object; give {\"Name\": value, ...}." % name)
            parameters = {}
        if not isinstance(sweep, dict):
            problems.append("Case %s: sweep is not an object; give {\"Name\": [value, ...], ...}." % name)
            sweep = {}
        if intervention == "none" and (parameters or sweep):
            problems.append("Case %s: the intervention none takes no parameters; remove them or name an intervention." % name)
        pattern = case.get("pattern", {})
        if "pattern" in case and intervention != "struts":
            problems.append("Case %s: pattern is for the struts intervention only; remove it." % name)
        elif not isinstance(pattern, dict):
            problems.append("Case %s: pattern is %r; give {\"CellsAround\": value, ...}." % (name, pattern))
            pattern = {}
        elif pattern and getattr(vi, PATTERN_CLASS, None) is not None:
            pattern_cls = getattr(vi, PATTERN_CLASS)
            pattern_scratch = pattern_cls()
            for parameter, value in pattern.items():
                why = _check_value(pattern_cls, pattern_scratch, parameter, value)
                if why:
                    problems.append("Case %s: pattern parameter %s is %s; correct it against %s's Set methods." % (
                        name, parameter, why, PATTERN_CLASS))
        if "picture" in case and not isinstance(case["picture"], bool):
            problems.append("Case %s: picture is %r; give true or false." % (name, case["picture"]))
        # flow: true, or the flow model's own parameters (InflowRate, ...).
        flow = case.get("flow", False)
        flow_parameters = flow if isinstance(flow, dict) else {}
        if not isinstance(flow, (bool, dict)):
            problems.append("Case %s: flow is %r; give true, false or {\"InflowRate\": value, ...}." % (name, flow))
        elif flow_parameters:
            flow_cls = getattr(vi, FLOW_CLASS, None)
            if flow_cls is None:
                problems.append("Case %s: flow has parameters but this build has no vi.%s; set flow to false "
                                "or use a build that has it." % (name, FLOW_CLASS))
            else:
                flow_scratch = flow_cls()
                for parameter, value in flow_parameters.items():
                    why = _check_value(flow_cls, flow_scratch, parameter, value)
                    if why:
                        problems.append("Case %s: flow parameter %s is %s; correct it against %s's Set methods." % (
                            name, parameter, why, FLOW_CLASS))

        if cls is not None:
            scratch = cls()
            for parameter, value in parameters.items():
                why = _check_value(cls, scratch, parameter, value)
                if why:
                    problems.append("Case %s: parameter %s is %s; correct it against %s's Set methods." % (
                        name, parameter, why, cls.__name__))
            for parameter, values in sweep.items():
                if parameter in parameters:
                    problems.append("Case %s: %s is both a parameter and swept; keep it in one of them." % (name, parameter))
                if not isinstance(values, list) or not values:
                    problems.append("Case %s: the sweep of %s is not a non-empty list; give [value, ...]." % (name, parameter))
                    continue
                for value in values:
                    why = _check_value(cls, scratch, parameter, value)
                    if why:
                        problems.append("Case %s: swept parameter %s (value %r) is %s; correct it against %s's Set methods." % (
                            name, parameter, value, why, cls.__name__))
                        break

        if problems:
            continue
        swept = list(sweep.items())
        for combination in itertools.product(*[values for _, values in swept]):
            values = collections.OrderedDict((parameter, value) for (parameter, _), value in zip(swept, combination))
            variant = _variant_name(values)
            full = dict(parameters)
            full.update(values)
            task = {
                "case": name,
                "variant": variant,
                "intervention": intervention,
                "surface": paths.get("surface"),
                "centerline": paths.get("centerline"),
                "parameters": full,
                "flow": flow is True or bool(flow_parameters),
                "flow_parameters": dict(flow_parameters),
                "pattern": dict(pattern) if intervention == "struts" else {},
                "picture": bool(case.get("picture", True)),
            }
            variants.append(Variant(name, variant, task))
    if problems:
        raise PlanError(problems)
    seen = set()
    for variant in variants:
        if (variant.case, variant.variant) in seen:
            raise PlanError(["Case %s has two variants named %s; make the swept values differ." % variant[:2]])
        seen.add((variant.case, variant.variant))
    return variants


def parameter_columns(variants):
    """Every parameter name of the plan, in the order they first appear."""
    columns = []
    for variant in variants:
        for parameter in variant.task["parameters"]:
            if parameter not in columns:
                columns.append(parameter)
    return columns


# ---- on the worker ---------------------------------------------------------

class _Errors:
    """The first error sentence VTK objects report (without VTK's "ERROR: In
    file, line" header); observing them also keeps them off the console."""

    def __init__(self):
        self.sentences = []

    def watch(self, obj):
        @vtk.calldata_type(vtk.VTK_STRING)
        def on_error(caller, event, text):
            self.sentences.append(_sentence_of(text))

        obj.AddObserver("ErrorEvent", on_error)
        obj.AddObserver("WarningEvent", lambda *args: None)
        return obj

    def first(self):
        return self.sentences[0] if self.sentences else None


def _sentence_of(message):
    text = message.strip()
    match = re.match(r"ERROR: In .*?, line \d+\s*\n\S+ \(0x[0-9a-fA-F]+\): (.*)", text, re.S)
    return " ".join((match.group(1) if match else text).split())


class VariantError(Exception):
    pass


def _read(path):
    extension = os.path.splitext(path)[1].lower()
    reader = {".vtp": vtk.vtkXMLPolyDataReader, ".stl": vtk.vtkSTLReader, ".vtk": vtk.vtkPolyDataReader}[extension]()
    errors = _Errors()
    errors.watch(reader)
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if errors.first() or data is None or data.GetNumberOfPoints() == 0:
        raise VariantError("%s could not be read (%s); check the file." % (path, errors.first() or "no points"))
    return data


# Per worker process: the inputs read and the filters made, per case, so that
# the variants of one case read its surface once and the filter's own
# centerline cache serves them all. Every variant of a case sets the same
# parameter names, so a kept filter carries nothing from one variant over to
# the next. Bounded, since one worker may see many cases.
_CACHE = collections.OrderedDict()
_CACHE_CASES = 4


def _case_inputs(task):
    files = [task["surface"], task["centerline"]]
    key = (task["case"], task["intervention"], tuple(sorted(task["parameters"])),
           tuple(sorted(task.get("flow_parameters", {}).items())), tuple(sorted(task.get("pattern", {}).items())),
           tuple((f, os.stat(f).st_mtime_ns, os.stat(f).st_size) if f else None for f in files))
    entry = _CACHE.get(key)
    if entry is None:
        entry = {
            "surface": _read(task["surface"]),
            "centerline": _read(task["centerline"]) if task["centerline"] else None,
            "filter": None,
            "flow_before": None,
        }
        _CACHE[key] = entry
        while len(_CACHE) > _CACHE_CASES:
            _CACHE.popitem(last=False)
    _CACHE.move_to_end(key)
    return entry


def apply_parameters(instance, parameters):
    for parameter, value in parameters.items():
        _setter_of(type(instance), parameter, value)(instance)


def strut_pattern(parameters):
    """The struts intervention's pattern image, made by vtkStrutPatternSource
    with `parameters` (its Set names)."""
    source = getattr(vi, PATTERN_CLASS)()
    apply_parameters(source, parameters)
    source.Update()
    image = vtk.vtkImageData()
    image.DeepCopy(source.GetOutput())
    return image


def run_intervention(intervention, surface, centerline, parameters, errors=None, pattern=None):
    """The edited surface (a new filter, as running it directly): the helper
    tests compare the runner against."""
    cls = filter_class(intervention)
    edit = cls()
    if errors is not None:
        errors.watch(edit)
    edit.SetInputData(surface)
    if centerline is not None:
        edit.SetCenterlineData(centerline)
    if intervention == "struts":
        edit.SetPatternData(strut_pattern(pattern or {}))
    apply_parameters(edit, parameters)
    edit.Update()
    return edit.GetOutput()


def _integrity(surface, row):
    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputData(surface)
    integrity.Update()
    row.update(
        non_manifold_edges=integrity.GetNumberOfNonManifoldEdges(),
        self_intersections=integrity.GetNumberOfSelfIntersections(),
        boundary_loops=integrity.GetNumberOfBoundaryLoops(),
        minimum_angle=integrity.GetMinimumAngle(),
        components=integrity.GetNumberOfConnectedComponents())


def _flow(surface, centerline, parameters):
    """(largest pressure drop of any path in Pa, smallest FFR) by the
    reduced-order model with `parameters` (its Set names); raises
    VariantError with its sentence."""
    cls = getattr(vi, FLOW_CLASS, None)
    if cls is None:
        raise VariantError("The flow model (vi.%s) is not available in this build; set flow to false "
                           "or use a build that has it." % FLOW_CLASS)
    errors = _Errors()
    model = errors.watch(cls())
    apply_parameters(model, parameters)
    model.SetInputData(surface)
    if centerline is not None:
        model.SetCenterlineData(centerline)
    model.Update()
    if errors.first() or model.GetOutput().GetNumberOfPoints() == 0:
        raise VariantError("The flow model failed: %s" % (errors.first() or "it gave no centerline."))
    if hasattr(model, "GetMaximumPressureDrop"):
        return model.GetMaximumPressureDrop(), model.GetMinimumFFR()
    fields = model.GetOutput().GetFieldData()
    drops, ffrs = fields.GetArray("TotalPressureDrop"), fields.GetArray("MinimumFFR")
    return (max(drops.GetTuple1(i) for i in range(drops.GetNumberOfTuples())),
            min(ffrs.GetTuple1(i) for i in range(ffrs.GetNumberOfTuples())))


def write_surface(surface, path):
    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetInputData(surface)
    writer.SetFileName(path)
    if not writer.Write():
        raise VariantError("%s could not be written; check that OUTDIR is writable from every worker." % path)


# Wall, transition, device, graft, junction: the InterventionRegion values
# 0 to 4 (a value maps to its own entry however many of them a surface has).
REGION_COLOURS = ((0.85, 0.35, 0.3), (0.95, 0.65, 0.2), (0.6, 0.6, 0.65), (0.45, 0.7, 0.45), (0.25, 0.45, 0.85))


def colour_mapper_by_region(mapper):
    """Sets the mapper to colour cells by their InterventionRegion, one of
    REGION_COLOURS per value (the examples' pictures use it too)."""
    colours = vtk.vtkLookupTable()
    colours.SetNumberOfTableValues(len(REGION_COLOURS))
    for value, colour in enumerate(REGION_COLOURS):
        colours.SetTableValue(value, *colour, 1.0)
    colours.SetTableRange(0, len(REGION_COLOURS) - 1)
    colours.Build()
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray("InterventionRegion")
    mapper.SetLookupTable(colours)
    mapper.SetScalarRange(0, len(REGION_COLOURS) - 1)
    mapper.SetColorModeToMapScalars()  # the unsigned chars are values, not colours


class _PictureWindow:
    """One off-screen window per worker process, kept: a window made and
    finalized per variant costs a second of GL set-up each, and under Xvfb
    the third or so failed to connect and aborted the process."""

    def __init__(self):
        self.mapper = vtk.vtkPolyDataMapper()
        colour_mapper_by_region(self.mapper)
        actor = vtk.vtkActor()
        actor.SetMapper(self.mapper)
        actor.GetProperty().SetColor(REGION_COLOURS[0])
        self.caption = vtk.vtkTextActor()
        self.caption.GetTextProperty().SetFontSize(16)
        self.caption.GetTextProperty().SetColor(0.1, 0.1, 0.1)
        self.caption.SetPosition(10, 10)
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetBackground(1.0, 1.0, 1.0)
        self.renderer.AddActor(actor)
        self.renderer.AddActor2D(self.caption)
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.AddRenderer(self.renderer)
        self.window.SetSize(600, 600)
        self.grab = vtk.vtkWindowToImageFilter()
        self.grab.SetInput(self.window)
        self.grab.ReadFrontBufferOff()
        self.writer = vtk.vtkPNGWriter()
        self.writer.SetInputConnection(self.grab.GetOutputPort())

    def draw(self, surface, path, caption):
        self.mapper.SetInputData(surface)
        self.mapper.SetScalarVisibility(surface.GetCellData().GetArray("InterventionRegion") is not None)
        self.caption.SetInput(caption)
        camera = self.renderer.GetActiveCamera()
        camera.SetPosition(0.0, 0.0, 1.0)
        camera.SetFocalPoint(0.0, 0.0, 0.0)
        camera.SetViewUp(0.0, 1.0, 0.0)
        self.renderer.ResetCamera()
        camera.Elevation(-60)
        camera.OrthogonalizeViewUp()
        self.renderer.ResetCameraClippingRange()
        self.window.Render()
        self.grab.Modified()
        self.writer.SetFileName(path)
        self.writer.Write()
        self.mapper.SetInputData(None)  # the kept window holds no surface


_WINDOW = None


def _picture(surface, path, caption):
    """An off-screen picture coloured by InterventionRegion; skipped (False)
    without an X display, where VTK's X window would abort the worker."""
    global _WINDOW
    if not os.environ.get("DISPLAY"):
        return False
    if _WINDOW is None:
        _WINDOW = _PictureWindow()
    _WINDOW.draw(surface, path, caption)
    return True


def empty_row(task):
    row = {column: "" for column in LEADING_COLUMNS + TRAILING_COLUMNS}
    row.update(case=task["case"], variant=task["variant"], intervention=task["intervention"])
    row.update(task["parameters"])
    return row


def run_variant(task, out_dir):
    """One variant, start to end, on a worker: a row of results.csv (a dict).
    Nothing it does raises: a failure is the row's status and sentence."""
    start = time.perf_counter()
    row = empty_row(task)
    try:
        entry = _case_inputs(task)
        surface, centerline = entry["surface"], entry["centerline"]
        errors = _Errors()
        filter_start = time.perf_counter()
        if task["intervention"] == "none":
            result = surface
        else:
            if entry["filter"] is None:
                entry["filter"] = errors.watch(filter_class(task["intervention"])())
                entry["filter"].SetInputData(surface)
                if centerline is not None:
                    entry["filter"].SetCenterlineData(centerline)
                if task["intervention"] == "struts":
                    entry["filter"].SetPatternData(strut_pattern(task["pattern"]))
            edit = entry["filter"]
            edit.RemoveObservers("ErrorEvent")
            edit.RemoveObservers("WarningEvent")
            errors.watch(edit)
            apply_parameters(edit, task["parameters"])
            edit.Update()
            result = vtk.vtkPolyData()
            result.ShallowCopy(edit.GetOutput())
            if errors.first() or result.GetNumberOfCells() == 0:
                raise VariantError(errors.first() or "%s gave an empty surface." % type(edit).__name__)
        row["filter_seconds"] = time.perf_counter() - filter_start
        row["triangles"] = result.GetNumberOfCells()
        _integrity(result, row)
        case_dir = os.path.join(out_dir, task["case"])
        os.makedirs(case_dir, exist_ok=True)
        write_surface(result, os.path.join(case_dir, task["variant"] + ".vtp"))
        if task["picture"]:
            _picture(result, os.path.join(case_dir, task["variant"] + ".png"),
                     "%s %s" % (task["case"], task["variant"]))
        if task["flow"]:
            if entry["flow_before"] is None:
                entry["flow_before"] = _flow(surface, centerline, task["flow_parameters"])
            row["pressure_drop_before"], row["min_ffr_before"] = entry["flow_before"]
            # A device runs along the vessel's centerline, which stays in the
            # new lumen; a bypass adds a path, so its centerline is computed.
            after_line = None if task["intervention"] == "bypass" else centerline
            row["pressure_drop_after"], row["min_ffr_after"] = _flow(result, after_line, task["flow_parameters"])
        row["status"] = "ok"
    except VariantError as error:
        row["status"], row["error"] = "error", str(error)
    except Exception as error:  # a bug or a broken file must still give a row
        row["status"], row["error"] = "error", "%s: %s" % (type(error).__name__, error)
    row["seconds"] = time.perf_counter() - start
    return row


def format_value(value):
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, float):
        return "" if math.isnan(value) else repr(value)
    if isinstance(value, (list, tuple)):
        return " ".join(format_value(v) for v in value)
    return str(value)
