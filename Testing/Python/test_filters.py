"""The Python face: `import virtualintervention as vi` and the filters in
ordinary VTK pipelines."""
import os

import pytest
import vtk

import virtualintervention as vi

MODELS = {
    "Tube": 2,
    "ThoracicAneurysm": 2,
    "Coarctation": 2,
    "AbdominalAneurysm": 3,
    "CoronaryStenosis": 3,
    "CoronaryTree": 7,
}


def phantom_of(model):
    phantom = vi.vtkVesselPhantomSource()
    getattr(phantom, "SetModelTo" + model)()
    return phantom


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    assert array is not None, name
    return array.GetTuple1(0)


def test_import_names_every_public_class():
    for name in ("vtkVesselPhantomSource", "vtkSurfaceIntegrity", "vtkVesselCenterline", "vtkSplitByPlane",
                 "vtkMorphTransition", "vtkBridgeTube", "vtkBisectBifurcation", "vtkVirtualStent",
                 "vtkVirtualBifurcatedStentGraft", "vtkJoinBranch", "vtkVirtualSideBranchStent", "vtkVirtualBypassGraft",
                 "vtkInterventionArrays", "vtkVesselEditAlgorithm", "vtkStrutMap", "vtkStrutPatternSource"):
        assert hasattr(vi, name), name
    assert isinstance(vi.vtkVesselPhantomSource(), vtk.vtkPolyDataAlgorithm)
    assert isinstance(vi.vtkStrutPatternSource(), vtk.vtkImageAlgorithm)
    for name in ("vtkSplitByPlane", "vtkMorphTransition", "vtkBridgeTube", "vtkBisectBifurcation", "vtkVirtualStent",
                 "vtkVirtualBifurcatedStentGraft", "vtkJoinBranch", "vtkVirtualSideBranchStent", "vtkVirtualBypassGraft",
                 "vtkStrutMap"):
        assert isinstance(getattr(vi, name)(), vi.vtkVesselEditAlgorithm), name


ARRAYS = vi.vtkInterventionArrays


def assert_one_clean_piece(surface, openings):
    """One connected 2-manifold without self-intersections with `openings`
    boundary loops."""
    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputData(surface)
    integrity.Update()
    assert integrity.GetNumberOfBoundaryLoops() == openings
    assert integrity.GetNumberOfNonManifoldEdges() == 0
    assert integrity.GetNumberOfSelfIntersections() == 0
    assert integrity.GetNumberOfConnectedComponents() == 1


def test_the_shared_array_names_and_region_values_are_public():
    assert ARRAYS.CutContourArrayName() == "CutContour"
    assert ARRAYS.InterventionRegionArrayName() == "InterventionRegion"
    assert ARRAYS.OriginalPointIdsArrayName() == "vtkOriginalPointIds"
    assert ARRAYS.OriginalCellIdsArrayName() == "vtkOriginalCellIds"
    assert ARRAYS.MaximumInscribedSphereRadiusArrayName() == "MaximumInscribedSphereRadius"
    assert ARRAYS.AbscissaArrayName() == "Abscissa"
    assert ARRAYS.CenterlineIdsArrayName() == "CenterlineIds"
    assert ARRAYS.ModelFaceIDArrayName() == "ModelFaceID"
    values = (ARRAYS.UNTOUCHED, ARRAYS.TRANSITION, ARRAYS.DEVICE, ARRAYS.GRAFT, ARRAYS.JUNCTION)
    assert values == (0, 1, 2, 3, 4)
    assert [ARRAYS.GetRegionName(v) for v in values] == ["Untouched", "Transition", "Device", "Graft", "Junction"]
    assert ARRAYS.GetRegionName(5) is None
    # The phantom's centerline carries the names the class publishes.
    phantom = vi.vtkVesselPhantomSource()
    phantom.Update()
    centerline = phantom.GetOutput(1)
    assert centerline.GetPointData().GetArray(ARRAYS.MaximumInscribedSphereRadiusArrayName()) is not None
    assert centerline.GetPointData().GetArray(ARRAYS.AbscissaArrayName()) is not None
    assert centerline.GetCellData().GetArray(ARRAYS.CenterlineIdsArrayName()) is not None


@pytest.mark.parametrize("model,openings", MODELS.items())
def test_phantom_is_clean(model, openings):
    phantom = phantom_of(model)
    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputConnection(phantom.GetOutputPort(0))
    integrity.Update()
    out = integrity.GetOutput()
    assert phantom.GetModelAsString() == model
    assert out.GetNumberOfCells() > 20000
    assert field(out, "NumberOfBoundaryLoops") == openings
    assert field(out, "NumberOfNonManifoldEdges") == 0
    assert field(out, "NumberOfSelfIntersections") == 0
    assert field(out, "NumberOfDegenerateTriangles") == 0
    assert field(out, "IsConsistentlyOriented") == 1
    assert integrity.IsClean()
    centerline = phantom.GetOutput(1)
    assert centerline.GetNumberOfLines() == openings - 1
    assert centerline.GetPointData().GetArray("MaximumInscribedSphereRadius") is not None
    assert out.GetFieldData().GetArray("ProximalPoint").GetNumberOfComponents() == 3


@pytest.mark.parametrize("model", ["Tube", "AbdominalAneurysm"])
def test_lofted_and_capped_phantoms_come_out(model):
    openings = MODELS[model]
    for lofted in (False, True):
        for capped in (False, True):
            phantom = phantom_of(model)
            if lofted:
                phantom.SetTriangulationToLofted()
            phantom.SetCapped(capped)
            integrity = vi.vtkSurfaceIntegrity()
            integrity.SetInputConnection(phantom.GetOutputPort(0))
            integrity.Update()
            out = integrity.GetOutput()
            assert phantom.GetTriangulationAsString() == ("Lofted" if lofted else "Segmentation")
            assert field(out, "NumberOfBoundaryLoops") == (0 if capped else openings)
            assert field(out, "NumberOfSelfIntersections") == 0
            assert field(out, "IsConsistentlyOriented") == 1
            face_ids = out.GetCellData().GetArray(ARRAYS.ModelFaceIDArrayName())
            if capped:
                assert face_ids.GetRange() == (1.0, 1.0 + openings)
            else:
                assert face_ids is None


def test_results_survive_a_round_trip_through_a_file(tmp_path):
    phantom = vi.vtkVesselPhantomSource()
    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputConnection(phantom.GetOutputPort())
    path = str(tmp_path / "tube.vtp")
    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetInputConnection(integrity.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    assert field(reader.GetOutput(), "NumberOfBoundaryLoops") == 2
    assert reader.GetOutput().GetFieldData().GetArray("DistalPoint") is not None


def test_real_meshes_check_clean(data_dir):
    for name, openings, reader_class in (
        ("thoracic_aorta_arch.vtp", 6, vtk.vtkXMLPolyDataReader),
        ("abdominal_aorta_open_ends.stl", 3, vtk.vtkSTLReader),
    ):
        reader = reader_class()
        reader.SetFileName(os.path.join(data_dir, name))
        integrity = vi.vtkSurfaceIntegrity()
        integrity.SetInputConnection(reader.GetOutputPort())
        integrity.Update()
        assert integrity.GetNumberOfBoundaryLoops() == openings, name
        assert integrity.GetNumberOfSelfIntersections() == 0, name
        assert integrity.IsClean(), name


def test_progress_is_reported():
    phantom = vi.vtkVesselPhantomSource()
    phantom.SetModelToAbdominalAneurysm()
    progress = []
    phantom.AddObserver("ProgressEvent", lambda o, e: progress.append(o.GetProgress()))
    phantom.Update()
    assert len(progress) > 3
    assert progress[-1] == pytest.approx(1.0)


def test_bad_input_gives_one_error_and_an_empty_output(messages):
    integrity = messages.watch(vi.vtkSurfaceIntegrity())
    integrity.SetInputData(vtk.vtkPolyData())
    integrity.Update()
    assert len(messages.errors) == 1
    assert integrity.GetOutput().GetNumberOfPoints() == 0

    phantom = messages.watch(vi.vtkVesselPhantomSource())
    phantom.SetUnitScale(-1.0)
    phantom.Update()
    assert len(messages.errors) == 2
    assert phantom.GetOutput().GetNumberOfPoints() == 0


def test_units_scale_the_phantom():
    lengths = []
    for scale in (1.0, 0.1, 0.001):
        phantom = vi.vtkVesselPhantomSource()
        phantom.SetUnitScale(scale)
        phantom.Update()
        lengths.append(phantom.GetOutput().GetLength())
    assert lengths[1] / lengths[0] == pytest.approx(0.1, rel=1e-6)
    assert lengths[2] / lengths[0] == pytest.approx(0.001, rel=1e-6)


@pytest.mark.parametrize("model,openings", MODELS.items())
def test_centerline_has_one_path_per_outlet_ending_at_the_openings(model, openings):
    phantom = phantom_of(model)
    centerline = vi.vtkVesselCenterline()
    centerline.SetInputConnection(phantom.GetOutputPort(0))
    centerline.Update()
    out = centerline.GetOutput()
    assert out.GetNumberOfLines() == openings - 1
    assert out.GetPointData().GetArray("MaximumInscribedSphereRadius") is not None
    assert out.GetCellData().GetArray("CenterlineIds") is not None
    truth = phantom.GetOutput(1)
    # The inlet is the largest opening: the first point of every path is the
    # same opening centroid as one end of the true centerline.
    ends = [truth.GetPoint(i) for i in range(truth.GetNumberOfPoints())]
    first = out.GetPoint(0)
    assert min(sum((a - b) ** 2 for a, b in zip(first, e)) for e in ends) < 1e-12


def test_centerline_rejects_an_inlet_point_far_from_the_openings(messages):
    phantom = vi.vtkVesselPhantomSource()
    centerline = messages.watch(vi.vtkVesselCenterline())
    centerline.SetInputConnection(phantom.GetOutputPort(0))
    centerline.SetInletPoint(500.0, 500.0, 500.0)
    centerline.UseInletPointOn()
    centerline.Update()
    assert len(messages.errors) == 1
    assert centerline.GetOutput().GetNumberOfPoints() == 0


def landmark(data, name):
    return data.GetFieldData().GetArray(name).GetTuple3(0)


def test_split_by_plane_cuts_the_vessel_in_two_along_one_contour():
    phantom = vi.vtkVesselPhantomSource()
    phantom.SetModelToThoracicAneurysm()
    phantom.Update()
    split = vi.vtkSplitByPlane()
    split.SetInputConnection(phantom.GetOutputPort(0))
    split.SetCenterlineConnection(phantom.GetOutputPort(1))
    split.SetOrigin(landmark(phantom.GetOutput(0), "ProximalPoint"))
    split.Update()
    behind, front, contour = (split.GetOutput(i) for i in range(3))
    surface = phantom.GetOutput(0)
    assert behind.GetNumberOfCells() + front.GetNumberOfCells() >= surface.GetNumberOfCells()
    assert contour.GetNumberOfLines() == 1
    for part in (behind, front):
        assert part.GetPointData().GetArray(ARRAYS.OriginalPointIdsArrayName()) is not None
        assert part.GetCellData().GetArray(ARRAYS.OriginalCellIdsArrayName()) is not None
        marks = part.GetPointData().GetArray(ARRAYS.CutContourArrayName())
        on_contour = sum(marks.GetValue(i) for i in range(part.GetNumberOfPoints()))
        assert on_contour == contour.GetNumberOfPoints()
        integrity = vi.vtkSurfaceIntegrity()
        integrity.SetInputData(part)
        integrity.Update()
        assert integrity.GetNumberOfNonManifoldEdges() == 0
        assert integrity.GetNumberOfSelfIntersections() == 0
    # Behind is upstream: the inlet (the centerline's first point) is behind.
    normal = split.GetNormalUsed()
    inlet = phantom.GetOutput(1).GetPoint(0)
    origin = split.GetPlanePoint()
    assert sum(n * (a - b) for n, a, b in zip(normal, inlet, origin)) < 0.0
    assert 0.0 < split.GetCrossSectionArea() <= split.GetInitialCrossSectionArea()


def test_split_by_plane_rejects_a_zero_normal_and_a_plane_that_misses(messages):
    phantom = vi.vtkVesselPhantomSource()
    split = messages.watch(vi.vtkSplitByPlane())
    split.SetInputConnection(phantom.GetOutputPort(0))
    split.SetNormal(0.0, 0.0, 0.0)
    split.Update()
    assert len(messages.errors) == 1
    split.SetNormal(0.0, 0.0, 1.0)
    split.SetOrigin(0.0, 0.0, 1.0e6)
    split.Update()
    assert len(messages.errors) == 2
    assert all(split.GetOutput(i).GetNumberOfPoints() == 0 for i in range(3))


def region_values(data):
    regions = data.GetCellData().GetArray(ARRAYS.InterventionRegionArrayName())
    assert regions is not None
    return {int(regions.GetValue(i)) for i in range(regions.GetNumberOfTuples())}


def check_watertight_stent(data, openings):
    assert_one_clean_piece(data, openings)
    assert region_values(data) == {ARRAYS.UNTOUCHED, ARRAYS.TRANSITION, ARRAYS.DEVICE}


def test_virtual_stent_in_one_filter():
    phantom = vi.vtkVesselPhantomSource()
    phantom.SetModelToThoracicAneurysm()
    phantom.Update()
    stent = vi.vtkVirtualStent()
    stent.SetInputConnection(phantom.GetOutputPort(0))
    stent.SetCenterlineConnection(phantom.GetOutputPort(1))
    # Distal first: the centerline decides which end is upstream.
    stent.SetProximalPoint(landmark(phantom.GetOutput(0), "DistalPoint"))
    stent.SetDistalPoint(landmark(phantom.GetOutput(0), "ProximalPoint"))
    stent.Update()
    check_watertight_stent(stent.GetOutput(), 2)


def bifurcated_graft_of(phantom):
    graft = vi.vtkVirtualBifurcatedStentGraft()
    graft.SetInputConnection(phantom.GetOutputPort(0))
    graft.SetCenterlineConnection(phantom.GetOutputPort(1))
    return graft


@pytest.mark.parametrize("capped", [False, True])
def test_bifurcated_stent_graft_at_the_phantoms_landmarks(capped):
    phantom = phantom_of("AbdominalAneurysm")
    phantom.SetCapped(capped)
    graft = bifurcated_graft_of(phantom)
    # No points set: the landmarks, reported as the defaults.
    graft.Update()
    surface = phantom.GetOutput(0)
    for name in ("ProximalPoint", "DistalPoint1", "DistalPoint2"):
        assert getattr(graft, "GetDefault" + name)() == pytest.approx(landmark(surface, name)), name
    # Open, the aorta's inlet and the two iliac outlets stay; capped, the
    # caps keep their faces and the surface stays closed.
    check_watertight_stent(graft.GetOutput(), 0 if capped else 3)
    face_ids = graft.GetOutput().GetCellData().GetArray(ARRAYS.ModelFaceIDArrayName())
    if capped:
        assert face_ids.GetRange() == (1.0, 4.0)


def point_along_path_past(centerline, point, length):
    """The point `length` farther along the centerline path that passes
    nearest to `point`."""
    abscissas = centerline.GetPointData().GetArray(ARRAYS.AbscissaArrayName())
    ids = vtk.vtkIdList()
    nearest = None
    for cell in range(centerline.GetNumberOfCells()):
        centerline.GetCellPoints(cell, ids)
        path = [ids.GetId(k) for k in range(ids.GetNumberOfIds())]
        for k, i in enumerate(path):
            d = vtk.vtkMath.Distance2BetweenPoints(centerline.GetPoint(i), point)
            if nearest is None or d < nearest[0]:
                nearest = (d, path, k)
    _, path, k = nearest
    target = abscissas.GetValue(path[k]) + length
    return next(centerline.GetPoint(i) for i in path[k:] if abscissas.GetValue(i) >= target)


def test_bifurcated_stent_graft_refuses_both_distal_points_on_one_child(messages):
    phantom = phantom_of("AbdominalAneurysm")
    phantom.Update()
    surface = phantom.GetOutput(0)
    graft = messages.watch(bifurcated_graft_of(phantom))
    graft.SetProximalPoint(landmark(surface, "ProximalPoint"))
    graft.SetDistalPoint1(landmark(surface, "DistalPoint1"))
    graft.SetDistalPoint2(point_along_path_past(phantom.GetOutput(1), landmark(surface, "DistalPoint1"), 15.0))
    graft.Update()
    assert len(messages.errors) == 1
    assert "both on the same child" in messages.errors[0]
    assert graft.GetOutput().GetNumberOfPoints() == 0
    assert graft.GetOutput().GetNumberOfCells() == 0


def test_split_morph_and_bridge_compose_the_same_operation():
    phantom = vi.vtkVesselPhantomSource()
    phantom.SetModelToThoracicAneurysm()
    phantom.Update()
    surface = phantom.GetOutput(0)
    first = vi.vtkSplitByPlane()
    first.SetInputConnection(phantom.GetOutputPort(0))
    first.SetCenterlineConnection(phantom.GetOutputPort(1))
    first.SetOrigin(landmark(surface, "ProximalPoint"))
    second = vi.vtkSplitByPlane()
    second.SetInputConnection(first.GetOutputPort(1))
    second.SetCenterlineConnection(phantom.GetOutputPort(1))
    second.SetOrigin(landmark(surface, "DistalPoint"))
    upstream = vi.vtkMorphTransition()
    upstream.SetInputConnection(first.GetOutputPort(0))
    upstream.SetCenterlineConnection(phantom.GetOutputPort(1))
    downstream = vi.vtkMorphTransition()
    downstream.SetInputConnection(second.GetOutputPort(1))
    downstream.SetCenterlineConnection(phantom.GetOutputPort(1))
    both = vtk.vtkAppendPolyData()
    both.AddInputConnection(upstream.GetOutputPort())
    both.AddInputConnection(downstream.GetOutputPort())
    bridge = vi.vtkBridgeTube()
    bridge.SetInputConnection(both.GetOutputPort())
    bridge.Update()
    check_watertight_stent(bridge.GetOutput(), 2)


def test_join_branch_unites_a_closed_cylinder_with_the_capped_phantom(messages):
    phantom = phantom_of("CoronaryStenosis")
    phantom.CappedOn()
    phantom.Update()
    # A closed cylinder (vtkCylinderSource's axis is y) turned square to
    # the bend's plane, one end inside the vessel past its distal landmark.
    distal = phantom.GetOutput().GetFieldData().GetArray("DistalPoint").GetTuple3(0)
    cylinder = vtk.vtkCylinderSource()
    cylinder.SetRadius(0.4)
    cylinder.SetHeight(4.0)
    cylinder.SetResolution(24)
    turn = vtk.vtkTransform()
    turn.Translate(distal[0], distal[1], 2.0)
    turn.RotateX(90.0)
    moved = vtk.vtkTransformPolyDataFilter()
    moved.SetInputConnection(cylinder.GetOutputPort())
    moved.SetTransform(turn)
    # The source's caps and side have points of their own: merged, so that
    # the cylinder is one closed surface.
    merged = vtk.vtkCleanPolyData()
    merged.SetInputConnection(moved.GetOutputPort())
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputConnection(merged.GetOutputPort())
    join = messages.watch(vi.vtkJoinBranch())
    join.SetInputConnection(phantom.GetOutputPort())
    join.SetBranchConnection(triangles.GetOutputPort())
    integrity = vi.vtkSurfaceIntegrity()
    integrity.SetInputConnection(join.GetOutputPort())
    integrity.Update()
    assert messages.errors == []
    assert integrity.IsClean()
    assert integrity.GetNumberOfBoundaryLoops() == 0
    assert join.GetNumberOfJunctionTriangles() > 0
    regions = integrity.GetOutput().GetCellData().GetArray(ARRAYS.InterventionRegionArrayName())
    assert ARRAYS.JUNCTION in {int(regions.GetTuple1(i)) for i in range(regions.GetNumberOfTuples())}
    assert join.GetBooleanMethodAsString() == "Corefinement"

    join.SetBranchConnection(None)
    join.Update()
    assert len(messages.errors) == 1
    assert join.GetOutput().GetNumberOfPoints() == 0


def side_branch_stent_of(phantom):
    stent = vi.vtkVirtualSideBranchStent()
    stent.SetInputConnection(phantom.GetOutputPort(0))
    stent.SetCenterlineConnection(phantom.GetOutputPort(1))
    return stent


@pytest.mark.parametrize("capped", [False, True])
def test_side_branch_stent_at_the_phantoms_landmarks(messages, capped):
    phantom = phantom_of("CoronaryStenosis")
    phantom.SetCapped(capped)
    stent = messages.watch(side_branch_stent_of(phantom))
    # No points set: the landmarks, reported as the defaults.
    stent.Update()
    assert messages.errors == []
    surface = phantom.GetOutput(0)
    for name in ("ProximalPoint", "DistalPoint", "SideBranchPoint"):
        assert getattr(stent, "GetDefault" + name)() == pytest.approx(landmark(surface, name)), name
    assert stent.GetBooleanMethodAsString() == "Corefinement"
    result = stent.GetOutput()
    # Open, the main vessel's inlet and outlet and the side branch's outlet
    # stay; capped, the surface stays closed.
    assert_one_clean_piece(result, 0 if capped else 3)
    assert region_values(result) == {ARRAYS.UNTOUCHED, ARRAYS.TRANSITION, ARRAYS.DEVICE, ARRAYS.JUNCTION}
    regions = result.GetCellData().GetArray(ARRAYS.InterventionRegionArrayName())
    junction = sum(1 for i in range(regions.GetNumberOfTuples()) if regions.GetValue(i) == ARRAYS.JUNCTION)
    assert junction == stent.GetNumberOfJunctionTriangles() > 0


def test_side_branch_stent_refuses_a_side_branch_point_on_the_main_vessel(messages):
    phantom = phantom_of("CoronaryStenosis")
    phantom.Update()
    surface = phantom.GetOutput(0)
    stent = messages.watch(side_branch_stent_of(phantom))
    stent.SetProximalPoint(landmark(surface, "ProximalPoint"))
    stent.SetDistalPoint(landmark(surface, "DistalPoint"))
    stent.SetSideBranchPoint(landmark(surface, "LesionPoint"))
    stent.Update()
    assert len(messages.errors) == 1
    assert "main vessel" in messages.errors[0]
    assert "SideBranchPoint" in messages.errors[0]
    assert stent.GetOutput().GetNumberOfPoints() == 0
    assert stent.GetOutput().GetNumberOfCells() == 0


def bypass_graft_of(phantom, capped=False):
    phantom.SetCapped(capped)
    graft = vi.vtkVirtualBypassGraft()
    graft.SetInputConnection(phantom.GetOutputPort(0))
    return graft


@pytest.mark.parametrize("capped", [False, True])
def test_bypass_graft_at_its_defaults(messages, capped):
    # No point set: the phantom's ProximalPoint and DistalPoint landmarks,
    # either side of the stenosis; port 1 is the graft's path, left empty.
    graft = messages.watch(bypass_graft_of(phantom_of("CoronaryStenosis"), capped))
    graft.Update()
    assert messages.errors == []
    assert graft.GetBooleanMethod() == vi.vtkVirtualBypassGraft.COREFINEMENT
    assert graft.GetAnastomosisAngle() == 45.0
    result = graft.GetOutput()
    # Open, the main vessel's inlet and outlet and the side branch's outlet
    # stay; capped, the surface stays closed: the graft adds no opening.
    assert_one_clean_piece(result, 0 if capped else 3)
    assert region_values(result) == {ARRAYS.UNTOUCHED, ARRAYS.GRAFT, ARRAYS.JUNCTION}
    regions = result.GetCellData().GetArray(ARRAYS.InterventionRegionArrayName())
    junction = sum(1 for i in range(regions.GetNumberOfTuples()) if regions.GetValue(i) == ARRAYS.JUNCTION)
    assert junction == graft.GetNumberOfJunctionTriangles() > 0


def test_bypass_graft_takes_a_polyline_without_points_as_no_path(messages):
    # ParaView's proxy keeps port 1 connected to such a polyline when no
    # path is chosen: the graft must be the one made from the points.
    phantom = phantom_of("CoronaryStenosis")
    graft = messages.watch(bypass_graft_of(phantom))
    graft.Update()
    alone = vtk.vtkPolyData()
    alone.DeepCopy(graft.GetOutput())
    no_path = vtk.vtkPolyLineSource()
    with_empty = messages.watch(bypass_graft_of(phantom))
    with_empty.SetInputConnection(1, no_path.GetOutputPort())
    with_empty.Update()
    assert messages.errors == []
    result = with_empty.GetOutput()
    assert result.GetNumberOfPoints() == alone.GetNumberOfPoints() > 0
    assert result.GetNumberOfCells() == alone.GetNumberOfCells()
    assert all(result.GetPoint(i) == alone.GetPoint(i) for i in range(result.GetNumberOfPoints()))


def test_bypass_graft_reports_its_defaults(messages):
    # Before an update the points it will take (ParaView starts its handles
    # there); after it the radius and the bow it used. On the aortic-size
    # AbdominalAneurysm phantom four graft radii of bow turn too tightly
    # for the graft, so the bow used is lower.
    phantom = phantom_of("AbdominalAneurysm")
    phantom.Update()
    surface = phantom.GetOutput(0)
    graft = messages.watch(bypass_graft_of(phantom))
    graft.UpdateInformation()
    assert graft.GetDefaultProximalPoint() != graft.GetDefaultDistalPoint()
    assert graft.GetDefaultGraftRadius() == 0.0
    graft.Update()
    assert messages.errors == []
    radius, bow = graft.GetDefaultGraftRadius(), graft.GetDefaultBow()
    assert 5.0 < radius and 0.0 < bow < 4.0 * radius
    # The points reported, set, give the same graft.
    set_graft = messages.watch(bypass_graft_of(phantom))
    set_graft.SetProximalPoint(graft.GetDefaultProximalPoint())
    set_graft.SetDistalPoint(graft.GetDefaultDistalPoint())
    set_graft.Update()
    assert messages.errors == []
    assert set_graft.GetOutput().GetNumberOfCells() == graft.GetOutput().GetNumberOfCells() > surface.GetNumberOfCells()


def test_bypass_graft_refuses_a_point_far_from_the_vessel(messages):
    phantom = phantom_of("CoronaryStenosis")
    phantom.Update()
    surface = phantom.GetOutput(0)
    graft = messages.watch(bypass_graft_of(phantom))
    proximal = landmark(surface, "ProximalPoint")
    graft.SetProximalPoint(proximal[0], proximal[1] + 40.0, proximal[2])
    graft.SetDistalPoint(landmark(surface, "DistalPoint"))
    graft.Update()
    assert len(messages.errors) == 1
    assert "ProximalPoint" in messages.errors[0]
    assert graft.GetOutput().GetNumberOfPoints() == 0
    assert graft.GetOutput().GetNumberOfCells() == 0


def test_morph_bridge_and_bisection_reject_surfaces_without_cut_contours(messages):
    phantom = vi.vtkVesselPhantomSource()
    for filter_class in (vi.vtkMorphTransition, vi.vtkBridgeTube, vi.vtkBisectBifurcation):
        f = messages.watch(filter_class())
        f.SetInputConnection(phantom.GetOutputPort(0))
        f.Update()
        assert f.GetOutput().GetNumberOfPoints() == 0
    assert len(messages.errors) == 3
