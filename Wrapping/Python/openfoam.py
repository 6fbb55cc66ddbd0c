"""A steady laminar OpenFOAM run (simpleFoam) on vtkFlowDomain's volume mesh:
the check of the hand-off to a solver and of vtkCenterlineHemodynamics.

    domain = vi.vtkFlowDomain()
    domain.SetInputConnection(phantom.GetOutputPort())
    domain.GenerateVolumeMeshOn()
    domain.Update()
    result = openfoam.simulate(domain.GetVolumeMesh(), "case", inflow_rate=1e-6)
    result.pressure_drop          # Pa, inlet to each outlet
    result.wall                   # vtkPolyData, cell data Pressure (Pa)

The mesh goes to OpenFOAM as a Gmsh (2.2, ASCII) file that gmshToFoam reads,
its labelled boundary triangles (CellEntityIds: wall 1, inlet 2, outlets 3
and up) becoming the patches wall, inlet, outlet3, ...; the inlet gets a
parabolic (Poiseuille) profile of the inflow along its inward normal, the
outlets a fixed pressure of 0, the wall no slip. Lengths are converted to
metres (`unit_scale`: the length of one millimetre in the mesh's unit, as
vtkCenterlineHemodynamics has it); pressures come back in Pa (OpenFOAM's
incompressible solvers work in pressure over density).
"""

import glob
import math
import os
import re
import subprocess

__all__ = ["find_bashrc", "write_gmsh", "write_case", "run_case", "read_result", "simulate", "OpenFOAMResult"]

_BASHRC_PATTERNS = (
    "/usr/share/openfoam/etc/bashrc",
    "/usr/lib/openfoam/*/etc/bashrc",
    "/opt/openfoam*/etc/bashrc",
    "/usr/lib/openfoam/etc/bashrc",
)

_HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    object      {name};
}}
"""


def find_bashrc():
    """The environment file of an installed OpenFOAM, or None."""
    for pattern in _BASHRC_PATTERNS:
        for path in sorted(glob.glob(pattern)):
            if os.path.isfile(path):
                return path
    return None


class OpenFOAMResult:
    """What a run gives back: the pressure drop from the inlet to each
    outlet (Pa, by patch name), the inlet's mean pressure (Pa, outlets at
    0), the wall as vtkPolyData in the mesh's unit with cell data Pressure
    (Pa), the iterations run and the case directory."""

    def __init__(self, case_dir, inlet_pressure, outlet_pressures, iterations, wall=None):
        self.case_dir = case_dir
        self.inlet_pressure = inlet_pressure
        self.outlet_pressures = outlet_pressures
        self.pressure_drop = {name: inlet_pressure - p for name, p in outlet_pressures.items()}
        self.iterations = iterations
        self.wall = wall

    def __repr__(self):
        return "OpenFOAMResult(pressure_drop=%r, iterations=%d)" % (self.pressure_drop, self.iterations)


def _patch_name(entity):
    return {1: "wall", 2: "inlet"}.get(entity, "outlet%d" % entity)


def _write(path, cls, name, body):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as out:
        out.write(_HEADER.format(cls=cls, name=name))
        out.write(body)


def write_gmsh(mesh, path, unit_scale=1.0):
    """The tetrahedra (physical volume 'fluid') and labelled boundary
    triangles (physical surfaces wall, inlet, outlet3, ... by CellEntityIds)
    of vtkFlowDomain's volume mesh as a Gmsh 2.2 ASCII file in metres.
    Returns the patch names."""
    metre = 1e-3 / unit_scale
    import vtk

    entities = mesh.GetCellData().GetArray("CellEntityIds")
    if entities is None:
        raise ValueError("The volume mesh has no CellEntityIds; make it with vtkFlowDomain (GenerateVolumeMeshOn).")
    tetrahedra, triangles = [], []
    for c in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(c).GetPointIds()
        nodes = [ids.GetId(k) + 1 for k in range(ids.GetNumberOfIds())]
        kind = mesh.GetCellType(c)
        if kind == vtk.VTK_TETRA:
            tetrahedra.append(nodes)
        elif kind == vtk.VTK_TRIANGLE:
            triangles.append((int(entities.GetTuple1(c)), nodes))
    labels = sorted({label for label, _ in triangles})
    if 1 not in labels or 2 not in labels or len(labels) < 3 or not tetrahedra:
        raise ValueError("The volume mesh lacks a wall (1), an inlet (2) or an outlet (3 and up) among its "
                         "labelled triangles, or has no tetrahedra; make it with vtkFlowDomain.")
    fluid = max(labels) + 1
    with open(path, "w") as out:
        out.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n")
        out.write("$PhysicalNames\n%d\n" % (len(labels) + 1))
        for label in labels:
            out.write('2 %d "%s"\n' % (label, _patch_name(label)))
        out.write('3 %d "fluid"\n$EndPhysicalNames\n' % fluid)
        out.write("$Nodes\n%d\n" % mesh.GetNumberOfPoints())
        for v in range(mesh.GetNumberOfPoints()):
            x, y, z = mesh.GetPoint(v)
            out.write("%d %.17g %.17g %.17g\n" % (v + 1, x * metre, y * metre, z * metre))
        out.write("$EndNodes\n$Elements\n%d\n" % (len(triangles) + len(tetrahedra)))
        element = 1
        for label, nodes in triangles:
            out.write("%d 2 2 %d %d %s\n" % (element, label, label, " ".join(map(str, nodes))))
            element += 1
        for nodes in tetrahedra:
            out.write("%d 4 2 %d %d %s\n" % (element, fluid, fluid, " ".join(map(str, nodes))))
            element += 1
        out.write("$EndElements\n")
    return [_patch_name(label) for label in labels]


def _case_files(patches, nu, iterations, tolerance):
    """system/ and constant/ dictionaries, 0/p; 0/U is written after the mesh."""
    outlets = [p for p in patches if p.startswith("outlet")]
    averages = "".join(
        """    pressure_%s
    {
        type            surfaceFieldValue;
        libs            ("libfieldFunctionObjects.so");
        writeControl    timeStep;
        writeInterval   1;
        log             false;
        writeFields     false;
        regionType      patch;
        name            %s;
        operation       areaAverage;
        fields          (p);
    }
""" % (name, name) for name in ["inlet"] + outlets)
    files = {
        "system/controlDict": ("dictionary", """application     simpleFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         %d;
deltaT          1;
writeControl    timeStep;
writeInterval   %d;
purgeWrite      0;
writeFormat     ascii;
writePrecision  12;
writeCompression off;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
functions
{
%s}
""" % (iterations, iterations, averages)),
        "system/fvSchemes": ("dictionary", """ddtSchemes      { default steadyState; }
gradSchemes     { default Gauss linear; grad(U) cellLimited Gauss linear 1; }
divSchemes
{
    default         none;
    div(phi,U)      bounded Gauss linearUpwind grad(U);
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
"""),
        "system/fvSolution": ("dictionary", """solvers
{
    p
    {
        solver          GAMG;
        smoother        GaussSeidel;
        tolerance       1e-9;
        relTol          0.05;
    }
    U
    {
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-10;
        relTol          0.1;
    }
}
SIMPLE
{
    consistent      yes;
    nNonOrthogonalCorrectors 2;
    residualControl { p %g; U %g; }
}
relaxationFactors
{
    equations { U 0.9; }
}
""" % (tolerance, tolerance)),
        "constant/transportProperties": ("dictionary", "transportModel  Newtonian;\nnu              %.9g;\n" % nu),
        "constant/turbulenceProperties": ("dictionary", "simulationType  laminar;\n"),
    }
    boundary = "".join(
        "    %s\n    {\n        type            %s;\n    }\n"
        % (name, "fixedValue;\n        value           uniform 0" if name.startswith("outlet") else "zeroGradient")
        for name in patches)
    files["0/p"] = ("volScalarField", """dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{
%s}
""" % boundary)
    return files


def _read_list(text, start):
    """The entries of the OpenFOAM list that begins after `start` in text:
    its count, then '(' ... ')'."""
    match = re.compile(r"\n(\d+)\s*\n\(").search(text, start)
    count = int(match.group(1))
    body = text[match.end():]
    return count, body


def _inlet_face_centres(case_dir):
    """Centre and area of each face of the patch `inlet`, from the polyMesh."""
    mesh = os.path.join(case_dir, "constant", "polyMesh")
    with open(os.path.join(mesh, "boundary")) as f:
        boundary = f.read()
    inlet = re.search(r"\binlet\s*\{([^}]*)\}", boundary).group(1)
    n_faces = int(re.search(r"nFaces\s+(\d+);", inlet).group(1))
    start_face = int(re.search(r"startFace\s+(\d+);", inlet).group(1))
    with open(os.path.join(mesh, "points")) as f:
        text = f.read()
    count, body = _read_list(text, text.index("}"))
    numbers = re.findall(r"\(([^()]*)\)", body)
    points = [tuple(float(v) for v in entry.split()) for entry in numbers[:count]]
    with open(os.path.join(mesh, "faces")) as f:
        text = f.read()
    count, body = _read_list(text, text.index("}"))
    # Each face is n(v0 v1 ...), or, past ten vertices (polyDualMesh's
    # polygons), n on its own line and the vertices below it.
    tokens = iter(re.findall(r"\d+|[()]", body))
    faces = []
    for _ in range(start_face + n_faces):
        size = int(next(tokens))
        next(tokens)  # (
        faces.append([int(next(tokens)) for _ in range(size)])
        next(tokens)  # )
    centres = []
    for entry in faces[start_face:]:
        corners = [points[v] for v in entry]
        # A fan from the first corner, each triangle's area signed along
        # the face's normal: polyDualMesh's polygons around a cap's fan
        # centre are not convex, and unsigned areas would overlap there.
        a = corners[0]
        crosses = []
        for b, c in zip(corners[1:-1], corners[2:]):
            u = [b[k] - a[k] for k in range(3)]
            w = [c[k] - a[k] for k in range(3)]
            crosses.append(([u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]],
                            [(a[k] + b[k] + c[k]) / 3.0 for k in range(3)]))
        area_vector = [0.5 * sum(cross[k] for cross, _ in crosses) for k in range(3)]
        total = math.sqrt(sum(x * x for x in area_vector))
        normal = [x / total for x in area_vector]
        centre = [0.0, 0.0, 0.0]
        for cross, middle in crosses:
            signed = 0.5 * sum(cross[k] * normal[k] for k in range(3))
            for k in range(3):
                centre[k] += signed * middle[k]
        centres.append(([x / total for x in centre], total))
    return centres


def _write_velocity(case_dir, patches, inflow_rate, inlet_centre, inlet_normal, inlet_radius):
    """0/U: a Poiseuille profile on the inlet carrying exactly `inflow_rate`
    along -inlet_normal (the cap's outward normal), no slip on the wall,
    zero gradient at the outlets."""
    faces = _inlet_face_centres(case_dir)
    weights = []
    for centre, area in faces:
        offset = [centre[k] - inlet_centre[k] for k in range(3)]
        along = sum(offset[k] * inlet_normal[k] for k in range(3))
        radial2 = sum(x * x for x in offset) - along * along
        weights.append(max(0.0, 1.0 - radial2 / (inlet_radius * inlet_radius)))
    flux = sum(w * area for w, (_, area) in zip(weights, faces))
    scale = inflow_rate / flux
    inward = [-x for x in inlet_normal]
    values = "\n".join("(%.12g %.12g %.12g)" % tuple(scale * w * x for x in inward) for w in weights)
    boundary = ""
    for name in patches:
        if name == "wall":
            boundary += "    wall\n    {\n        type            noSlip;\n    }\n"
        elif name == "inlet":
            boundary += ("    inlet\n    {\n        type            fixedValue;\n        value           "
                         "nonuniform List<vector> %d\n(\n%s\n);\n    }\n" % (len(weights), values))
        else:
            boundary += "    %s\n    {\n        type            zeroGradient;\n    }\n" % name
    _write(os.path.join(case_dir, "0", "U"), "volVectorField", "U", """dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{
%s}
""" % boundary)


def _foam(case_dir, command, bashrc, timeout, log):
    script = 'source "%s" > /dev/null 2>&1; cd "%s" && %s > %s 2>&1' % (bashrc, case_dir, command, log)
    completed = subprocess.run(["bash", "-c", script], timeout=timeout)
    if completed.returncode != 0:
        raise RuntimeError("%s failed (exit %d); see %s" % (command.split()[0], completed.returncode,
                                                           os.path.join(case_dir, log)))


def write_case(mesh, case_dir, inflow_rate, viscosity=0.0035, density=1060.0, unit_scale=1.0, iterations=400,
               tolerance=1e-5, bashrc=None, timeout=600, dual=True):
    """A simpleFoam case in `case_dir` for the vtkUnstructuredGrid `mesh`
    (vtkFlowDomain's volume mesh, with its cap field data), meshed by
    gmshToFoam. Returns the patch names."""
    bashrc = bashrc or find_bashrc()
    if bashrc is None:
        raise RuntimeError("No OpenFOAM environment (etc/bashrc) was found; install OpenFOAM (Debian: openfoam) "
                           "or pass bashrc=.")
    if not inflow_rate > 0.0:
        raise ValueError("inflow_rate is not above 0; give the flow into the inlet in m^3/s.")
    metre = 1e-3 / unit_scale
    os.makedirs(case_dir, exist_ok=True)
    patches = write_gmsh(mesh, os.path.join(case_dir, "mesh.msh"), unit_scale)
    for path, (cls, body) in _case_files(patches, viscosity / density, iterations, tolerance).items():
        _write(os.path.join(case_dir, path), cls, os.path.basename(path), body)
    _foam(case_dir, "gmshToFoam mesh.msh", bashrc, timeout, "log.gmshToFoam")
    if dual:
        # Polyhedra around the tetrahedra's vertices: faces nearly square to
        # the lines between cell centres, which the cell-centred schemes
        # need for the wall's shear (on the tetrahedra themselves the drop
        # came out a quarter too high at five cells across the radius).
        _foam(case_dir, "polyDualMesh 80 -overwrite -concaveMultiCells", bashrc, timeout, "log.polyDualMesh")
    # gmshToFoam makes every patch a plain patch: the wall is a wall.
    boundary_file = os.path.join(case_dir, "constant", "polyMesh", "boundary")
    with open(boundary_file) as f:
        boundary = f.read()
    boundary = re.sub(r"(\bwall\s*\{[^}]*?type\s+)patch;", r"\1wall;", boundary)
    with open(boundary_file, "w") as f:
        f.write(boundary)
    field = mesh.GetFieldData()
    ids = field.GetArray("CapModelFaceID")
    inlet = [k for k in range(ids.GetNumberOfTuples()) if int(ids.GetTuple1(k)) == 2][0]
    centre = [x * metre for x in field.GetArray("CapCenter").GetTuple3(inlet)]
    normal = list(field.GetArray("CapNormal").GetTuple3(inlet))
    radius = field.GetArray("CapEquivalentRadius").GetTuple1(inlet) * metre
    _write_velocity(case_dir, patches, inflow_rate, centre, normal, radius)
    return patches


def run_case(case_dir, bashrc=None, timeout=600):
    """simpleFoam on a case that write_case made."""
    _foam(case_dir, "simpleFoam", bashrc or find_bashrc(), timeout, "log.simpleFoam")


def _last_average(case_dir, name):
    files = glob.glob(os.path.join(case_dir, "postProcessing", "pressure_" + name, "*", "surfaceFieldValue.dat"))
    if not files:
        raise RuntimeError("simpleFoam wrote no mean pressure for %s; see %s" % (name, case_dir))
    rows = [line.split() for line in open(files[0]) if line.strip() and not line.startswith("#")]
    return int(float(rows[-1][0])), float(rows[-1][1])


def _read_wall(case_dir, bashrc, density, metre, timeout):
    """The wall patch's pressure as foamToVTK writes it, back in the mesh's
    unit and in Pa."""
    import vtk

    _foam(case_dir, 'foamToVTK -latestTime -fields "(p)" -no-internal -no-point-data -patches "(wall)"', bashrc,
          timeout, "log.foamToVTK")
    files = sorted(glob.glob(os.path.join(case_dir, "VTK", "*", "boundary", "wall.vtp")))
    if not files:
        raise RuntimeError("foamToVTK wrote no wall patch; see %s" % os.path.join(case_dir, "log.foamToVTK"))
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(files[-1])
    scale = vtk.vtkTransform()
    scale.Scale(1.0 / metre, 1.0 / metre, 1.0 / metre)
    transform = vtk.vtkTransformPolyDataFilter()
    transform.SetInputConnection(reader.GetOutputPort())
    transform.SetTransform(scale)
    transform.Update()
    wall = vtk.vtkPolyData()
    wall.DeepCopy(transform.GetOutput())
    kinematic = wall.GetCellData().GetArray("p")
    pressure = vtk.vtkDoubleArray()
    pressure.SetName("Pressure")
    for c in range(kinematic.GetNumberOfTuples()):
        pressure.InsertNextValue(density * kinematic.GetTuple1(c))
    wall.GetCellData().AddArray(pressure)
    return wall


def read_result(case_dir, patches, density=1060.0, unit_scale=1.0, bashrc=None, timeout=600):
    """The run's last mean pressures (Pa) and its wall, as an OpenFOAMResult."""
    iterations, inlet = _last_average(case_dir, "inlet")
    outlets = {name: density * _last_average(case_dir, name)[1] for name in patches if name.startswith("outlet")}
    wall = _read_wall(case_dir, bashrc or find_bashrc(), density, 1e-3 / unit_scale, timeout)
    return OpenFOAMResult(case_dir, density * inlet, outlets, iterations, wall)


def simulate(mesh, case_dir, inflow_rate, viscosity=0.0035, density=1060.0, unit_scale=1.0, iterations=400,
             tolerance=1e-5, bashrc=None, timeout=600, dual=True):
    """write_case, run_case and read_result in one call."""
    patches = write_case(mesh, case_dir, inflow_rate, viscosity, density, unit_scale, iterations, tolerance,
                         bashrc, timeout, dual)
    run_case(case_dir, bashrc, timeout)
    return read_result(case_dir, patches, density, unit_scale, bashrc, timeout)
