"""The flow classes from Python, and the real solver run that checks them:
vtkCenterlineHemodynamics and vtkFlowDomain in a pipeline, the Gmsh file
written for OpenFOAM, and (slow: VI_SLOW_TESTS=1, with OpenFOAM installed)
simpleFoam on the Tube phantom, meshed by TetGen and by Gmsh, against
Poiseuille's drop."""
import math
import os
import re
import shutil

import pytest
import vtk

import virtualintervention as vi
from virtualintervention import openfoam

VISCOSITY = 0.0035


def phantom_of(model, voxel_factor=1.0):
    """The phantom `model` at voxel_factor times its default voxel."""
    phantom = vi.vtkVesselPhantomSource()
    getattr(phantom, "SetModelTo" + model)()
    phantom.Update()
    if voxel_factor != 1.0:
        phantom.SetVoxelSize(voxel_factor * phantom.GetVoxelSizeUsed())
        phantom.Update()
    return phantom


def tube(voxel_factor=1.0):
    return phantom_of("Tube", voxel_factor)


def poiseuille(phantom, inflow):
    """8 mu L Q / (pi r^4) for the Tube phantom (r = 4 mm), in Pa."""
    length = phantom.GetOutput(1).GetPointData().GetArray("Abscissa").GetRange()[1] * 1e-3
    return 8.0 * VISCOSITY * length * inflow / (math.pi * 4e-3 ** 4)


def one_d_drop(phantom, inflow, surface=None):
    """The 1D model's largest drop on the phantom's surface, or on `surface`
    (an edit of it) along the phantom's centerline."""
    model = vi.vtkCenterlineHemodynamics()
    if surface is None:
        model.SetInputConnection(phantom.GetOutputPort(0))
    else:
        model.SetInputData(surface)
    model.SetCenterlineConnection(phantom.GetOutputPort(1))
    model.SetInflowRate(inflow)
    model.Update()
    return model.GetMaximumPressureDrop()


def volume_mesh(source, largest_volume=0.0, gmsh=False):
    """vtkFlowDomain's volume mesh of a phantom (an algorithm) or a surface."""
    domain = vi.vtkFlowDomain()
    if isinstance(source, vtk.vtkPolyData):
        domain.SetInputData(source)
    else:
        domain.SetInputConnection(source.GetOutputPort())
    domain.GenerateVolumeMeshOn()
    if gmsh:
        domain.SetVolumeMesherToGmsh()
    domain.SetMaximumTetrahedronVolume(largest_volume)
    domain.Update()
    return domain.GetVolumeMesh()


def test_hemodynamics_in_a_pipeline():
    phantom = tube()
    drop = one_d_drop(phantom, 5e-6)
    assert drop == pytest.approx(poiseuille(phantom, 5e-6), rel=0.02)


def test_gmsh_file_has_every_labelled_face(tmp_path):
    mesh = volume_mesh(tube(2.0))
    path = str(tmp_path / "mesh.msh")
    assert openfoam.write_gmsh(mesh, path) == ["wall", "inlet", "outlet3"]
    text = open(path).read()
    names = re.search(r"\$PhysicalNames\n(\d+)\n(.*?)\$EndPhysicalNames", text, re.S)
    assert int(names.group(1)) == 4
    elements = text[text.index("$Elements"):].split("\n")
    kinds = {}
    for line in elements[2:-2]:
        fields = line.split()
        kinds[(fields[1], fields[3])] = kinds.get((fields[1], fields[3]), 0) + 1
    triangles = sum(1 for c in range(mesh.GetNumberOfCells()) if mesh.GetCellType(c) == vtk.VTK_TRIANGLE)
    assert sum(n for (kind, _), n in kinds.items() if kind == "2") == triangles
    assert {tag for kind, tag in kinds if kind == "2"} == {"1", "2", "3"}
    assert sum(n for (kind, _), n in kinds.items() if kind == "4") == mesh.GetNumberOfCells() - triangles
    # In metres: the tube is 4 mm in radius.
    nodes = text[text.index("$Nodes"):text.index("$EndNodes")].split("\n")[2:-1]
    largest = max(abs(float(v)) for line in nodes for v in line.split()[1:])
    assert 0.05 < largest < 0.2


@pytest.mark.skipif(not os.environ.get("VI_SLOW_TESTS") or openfoam.find_bashrc() is None,
                    reason="slow: set VI_SLOW_TESTS=1, with OpenFOAM installed")
def test_simplefoam_gives_poiseuilles_drop(tmp_path):
    # A coarse surface (twice the default voxel) with tetrahedra bounded
    # to about its edge length inside, turned into polyhedra: some 90
    # thousand cells, 10 across the tube.
    inflow = 1e-6  # Reynolds number 48: no entrance or Dean effect to speak of
    phantom = tube(2.0)
    mesh = volume_mesh(phantom, 0.05)
    result = openfoam.simulate(mesh, str(tmp_path / "case"), inflow)
    drop = result.pressure_drop["outlet3"]
    expected = poiseuille(phantom, inflow)
    one_d = one_d_drop(phantom, inflow)
    print("simpleFoam %.4f Pa in %d iterations, Poiseuille %.4f Pa (%+.1f %%), 1D %.4f Pa (%+.1f %%)"
          % (drop, result.iterations, expected, 100 * (drop / expected - 1), one_d, 100 * (drop / one_d - 1)))
    assert drop == pytest.approx(expected, rel=0.05)
    assert drop == pytest.approx(one_d, rel=0.05)
    assert result.iterations < 400  # converged, not stopped
    # The wall's pressure back in VTK, in the mesh's unit: from the drop
    # at the inlet's end to 0 at the outlet's.
    wall = result.wall
    assert wall.GetNumberOfCells() > 1000
    low, high = wall.GetCellData().GetArray("Pressure").GetRange()
    assert low == pytest.approx(0.0, abs=0.05 * drop)
    assert high == pytest.approx(drop, rel=0.05)
    assert wall.GetBounds()[1] == pytest.approx(mesh.GetBounds()[1], rel=1e-6)


@pytest.mark.skipif(not os.environ.get("VI_SLOW_TESTS") or openfoam.find_bashrc() is None
                    or shutil.which("gmsh") is None,
                    reason="slow: set VI_SLOW_TESTS=1, with OpenFOAM and Gmsh installed")
def test_simplefoam_on_gmshs_mesh_gives_poiseuilles_drop(tmp_path):
    # The same surface and volume bound as TetGen's run above; Gmsh keeps
    # the surface's triangles, so the wall is coarser than TetGen's.
    inflow = 1e-6
    phantom = tube(2.0)
    mesh = volume_mesh(phantom, 0.05, gmsh=True)
    result = openfoam.simulate(mesh, str(tmp_path / "case"), inflow)
    drop = result.pressure_drop["outlet3"]
    expected = poiseuille(phantom, inflow)
    tetrahedra = sum(1 for c in range(mesh.GetNumberOfCells()) if mesh.GetCellType(c) == vtk.VTK_TETRA)
    print("Gmsh: %d tetrahedra; simpleFoam %.4f Pa in %d iterations, Poiseuille %.4f Pa (%+.1f %%)"
          % (tetrahedra, drop, result.iterations, expected, 100 * (drop / expected - 1)))
    assert drop == pytest.approx(expected, rel=0.05)
    assert result.iterations < 400


def stented(phantom, lesion_margins=None):
    """vtkVirtualStent on the phantom: at its defaults, or from
    lesion_margins[0] mm before the LesionPoint to lesion_margins[1] after
    it along the main path."""
    stent = vi.vtkVirtualStent()
    stent.SetInputConnection(phantom.GetOutputPort(0))
    stent.SetCenterlineConnection(phantom.GetOutputPort(1))
    if lesion_margins:
        centerline = phantom.GetOutput(1)
        ids = centerline.GetCell(0).GetPointIds()
        points = [centerline.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())]
        arc = [0.0]
        for a, b in zip(points, points[1:]):
            arc.append(arc[-1] + math.dist(a, b))
        lesion = phantom.GetOutput(0).GetFieldData().GetArray("LesionPoint").GetTuple3(0)
        at = arc[min(range(len(points)), key=lambda k: math.dist(points[k], lesion))]
        point_at = lambda s: points[min(range(len(points)), key=lambda k: abs(arc[k] - s))]
        stent.SetProximalPoint(point_at(at - lesion_margins[0]))
        stent.SetDistalPoint(point_at(at + lesion_margins[1]))
    stent.Update()
    assert stent.GetOutput().GetNumberOfCells() > 0
    return stent.GetOutput()


def simplefoam_and_1d_before_and_after(phantom, surface_after, inflow, case_dir):
    """simpleFoam's drop (inlet to the first outlet) and the 1D model's
    largest, on the phantom and on its edit."""
    drops = {}
    for name, surface in (("before", phantom.GetOutput(0)), ("after", surface_after)):
        result = openfoam.simulate(volume_mesh(surface), str(case_dir / name), inflow)
        simplefoam, one_d = result.pressure_drop["outlet3"], one_d_drop(phantom, inflow, surface)
        print("%s: simpleFoam %.2f Pa (%d iterations), 1D %.2f Pa (%+.1f %%)"
              % (name, simplefoam, result.iterations, one_d, 100 * (one_d / simplefoam - 1)))
        drops[name] = (simplefoam, one_d, result.iterations)
    return drops


@pytest.mark.skipif(not os.environ.get("VI_SLOW_TESTS") or openfoam.find_bashrc() is None,
                    reason="slow: set VI_SLOW_TESTS=1, with OpenFOAM installed")
def test_stent_in_simplefoam_and_in_the_1d_model_on_the_coronary_stenosis(tmp_path):
    # The 70 % stenosis at a resting 0.5 ml/s (Reynolds number about 230
    # in the throat), the surface at 1.4 times the default voxel (65k
    # polyhedra; the drop moved 0.3 % from there to half that voxel),
    # stented as the paper's Fig. 17 from 5 mm before the lesion to 3.5 mm
    # after it. Both outlets are at 0 Pa in simpleFoam, Murray's split in
    # the 1D model.
    inflow = 0.5e-6
    phantom = phantom_of("CoronaryStenosis", 1.4)
    drops = simplefoam_and_1d_before_and_after(phantom, stented(phantom, (5.0, 3.5)), inflow, tmp_path)
    for name in ("before", "after"):
        simplefoam, one_d, iterations = drops[name]
        assert one_d == pytest.approx(simplefoam, rel=0.25), name
        assert iterations < 400, name
    assert drops["after"][0] < 0.2 * drops["before"][0]


@pytest.mark.skipif(not os.environ.get("VI_SLOW_TESTS") or openfoam.find_bashrc() is None,
                    reason="slow: set VI_SLOW_TESTS=1, with OpenFOAM installed")
def test_stent_in_simplefoam_and_in_the_1d_model_on_the_coarctation(tmp_path):
    # 5 ml/s, a Reynolds number about 260 in the coarctation's throat:
    # steady laminar flow that simpleFoam converges on (the resting 80
    # ml/s makes a jet of Reynolds number 4000).
    inflow = 5e-6
    phantom = phantom_of("Coarctation", 1.5)
    drops = simplefoam_and_1d_before_and_after(phantom, stented(phantom), inflow, tmp_path)
    for index in (0, 1):
        assert drops["after"][index] < 0.5 * drops["before"][index]
    assert drops["before"][2] < 400 and drops["after"][2] < 400
