"""Batch planning (virtualintervention.plan): plans checked before any work,
variants run on a Dask LocalCluster or on a scheduler and workers started
here, surfaces the same as the filter's own, failures and dead workers as
rows, resume. The tests that start Dask carry the `slow` marker."""
import csv
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time

import pytest
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import virtualintervention as vi
from virtualintervention import plan_cases
from virtualintervention.plan import run_plan
from virtualintervention.plan_cases import PlanError

PHANTOMS = ("Tube", "ThoracicAneurysm", "Coarctation")
# Four stent variants per phantom: the contour's own radius or a device
# radius near the vessel's, each with the default or a given transition.
SWEEPS = {
    "Tube": {"StentRadius": [0.0, 4.2], "TransitionLength": [0.0, 6.0]},
    "ThoracicAneurysm": {"StentRadius": [0.0, 12.0], "TransitionLength": [0.0, 15.0]},
    "Coarctation": {"StentRadius": [0.0, 9.0], "TransitionLength": [0.0, 12.0]},
}


def write(data, path):
    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetInputData(data)
    writer.SetFileName(str(path))
    assert writer.Write()


def read(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


@pytest.fixture(scope="module")
def phantom_dir(tmp_path_factory):
    """The three phantoms and their centerlines as .vtp files, and
    AbdominalAneurysm (for points on different paths)."""
    folder = tmp_path_factory.mktemp("phantoms")
    for model in PHANTOMS + ("AbdominalAneurysm",):
        phantom = vi.vtkVesselPhantomSource()
        getattr(phantom, "SetModelTo" + model)()
        phantom.Update()
        write(phantom.GetOutput(0), folder / (model + ".vtp"))
        write(phantom.GetOutput(1), folder / (model + "_centerline.vtp"))
    return folder


def stent_plan(folder, name="plan.json", **extra):
    cases = [dict(name=model, surface=model + ".vtp", centerline=model + "_centerline.vtp", intervention="stent",
                  sweep=SWEEPS[model], picture=True, **extra) for model in PHANTOMS]
    path = folder / name
    path.write_text(json.dumps(cases, indent=1))
    return path


def rows_of(out_dir):
    with open(os.path.join(out_dir, "results.csv"), newline="") as stream:
        return list(csv.DictReader(stream))


def direct_stent(folder, model, parameters):
    """vtkVirtualStent run directly on the files, as a user would."""
    edit = vi.vtkVirtualStent()
    edit.SetInputData(read(folder / (model + ".vtp")))
    edit.SetCenterlineData(read(folder / (model + "_centerline.vtp")))
    plan_cases.apply_parameters(edit, parameters)
    edit.Update()
    return edit.GetOutput()


def assert_same_surface(a, b):
    assert a.GetNumberOfPoints() == b.GetNumberOfPoints() > 0
    assert a.GetNumberOfCells() == b.GetNumberOfCells()
    assert (vtk_to_numpy(a.GetPoints().GetData()) == vtk_to_numpy(b.GetPoints().GetData())).all()
    assert (vtk_to_numpy(a.GetPolys().GetConnectivityArray()) == vtk_to_numpy(b.GetPolys().GetConnectivityArray())).all()
    for name in ("InterventionRegion", "vtkOriginalCellIds"):
        assert (vtk_to_numpy(a.GetCellData().GetArray(name)) == vtk_to_numpy(b.GetCellData().GetArray(name))).all()
    assert (vtk_to_numpy(a.GetPointData().GetArray("vtkOriginalPointIds"))
            == vtk_to_numpy(b.GetPointData().GetArray("vtkOriginalPointIds"))).all()


def assert_twelve_rows_as_direct(folder, out_dir):
    rows = rows_of(out_dir)
    assert len(rows) == 12
    assert [row["case"] for row in rows] == [model for model in PHANTOMS for _ in range(4)]  # plan order
    for row in rows:
        assert row["status"] == "ok", row["error"]
        parameters = {"StentRadius": float(row["StentRadius"]), "TransitionLength": float(row["TransitionLength"])}
        expected = direct_stent(folder, row["case"], parameters)
        got = read(os.path.join(out_dir, row["case"], row["variant"] + ".vtp"))
        assert_same_surface(got, expected)
        assert int(row["triangles"]) == expected.GetNumberOfCells()
        assert row["non_manifold_edges"] == "0" and row["self_intersections"] == "0"
        assert row["boundary_loops"] == "2" and row["components"] == "1"
        assert float(row["minimum_angle"]) > 0
    # A device radius other than the contour's changes the surface.
    tube = {row["variant"]: int(row["triangles"]) for row in rows if row["case"] == "Tube"}
    assert tube["StentRadius-0_TransitionLength-0"] != tube["StentRadius-4.2_TransitionLength-0"]
    return rows


# ---- quick: no Dask --------------------------------------------------------

def test_bad_plans_give_one_error_each_before_any_work(phantom_dir, tmp_path):
    cases = [
        dict(name="missing", surface="nowhere.vtp", intervention="stent"),
        dict(name="unknown", surface="Tube.vtp", intervention="stnet"),
        dict(name="misspelt", surface="Tube.vtp", intervention="stent", parameters={"StentRadus": 4.0}),
        dict(name="wrongtype", surface="Tube.vtp", intervention="stent", sweep={"TransitionLength": [6.0, "long"]}),
    ]
    plan = phantom_dir / "bad.json"
    plan.write_text(json.dumps(cases))
    out_dir = tmp_path / "out"
    with pytest.raises(PlanError) as caught:
        run_plan(plan, out_dir, workers=1)
    problems = caught.value.problems
    assert len(problems) == 4, problems
    assert "missing" in problems[0] and "nowhere.vtp" in problems[0] and "does not exist" in problems[0]
    assert "stnet" in problems[1] and "unknown intervention" in problems[1]
    assert "StentRadus" in problems[2] and "not a parameter of vtkVirtualStent" in problems[2]
    assert "TransitionLength" in problems[3] and "'long'" in problems[3] and "wrong type" in problems[3]
    assert not out_dir.exists()  # no work started

    # The command line prints the same sentences and does nothing either.
    command = subprocess.run([sys.executable, "-m", "virtualintervention.plan", str(plan), str(out_dir)],
                             capture_output=True, text=True, timeout=120)
    assert command.returncode == 2
    assert command.stderr.count("plan: ") == 4 and "StentRadus" in command.stderr
    assert not out_dir.exists()


def test_more_bad_plans_are_named(phantom_dir):
    def problems(cases):
        with pytest.raises(PlanError) as caught:
            plan_cases.check_plan(cases, str(phantom_dir))
        return caught.value.problems

    assert "unknown key 'centreline'" in problems([dict(name="a", surface="Tube.vtp", centreline="x.vtp")])[0]
    assert "InputData is not a parameter" in problems([dict(name="a", surface="Tube.vtp", intervention="stent",
                                                            parameters={"InputData": 1})])[0]
    assert "true/false" in problems([dict(name="a", surface="Tube.vtp", intervention="stent",
                                          parameters={"StentRadius": True})])[0]
    assert "given twice" in problems([dict(name="a", surface="Tube.vtp"), dict(name="a", surface="Tube.vtp")])[0]
    assert "not a .vtp" in problems([dict(name="a", surface="Tube.obj")])[0]
    assert "takes no parameters" in problems([dict(name="a", surface="Tube.vtp", parameters={"StentRadius": 1})])[0]
    # An enumerated parameter by its option's name is fine; a wrong option is not.
    ok = plan_cases.check_plan([dict(name="a", surface="Tube.vtp", intervention="side_branch",
                                     parameters={"BooleanMethod": "Nef"})], str(phantom_dir))
    assert len(ok) == 1
    assert "wrong type" in problems([dict(name="a", surface="Tube.vtp", intervention="side_branch",
                                          parameters={"BooleanMethod": "Neff"})])[0]


def test_a_sweep_is_the_product_of_its_lists(phantom_dir):
    cases = [dict(name="t", surface="Tube.vtp", intervention="stent", parameters={"StentRadius": 4.0},
                  sweep={"TransitionLength": [4, 6, 8], "ProximalPoint": [[30, 0, 0], [35, 0, 0]]})]
    variants = plan_cases.check_plan(cases, str(phantom_dir))
    assert len(variants) == 6
    assert variants[0].variant == "TransitionLength-4_ProximalPoint-30,0,0"
    assert variants[-1].task["parameters"] == {"StentRadius": 4.0, "TransitionLength": 8, "ProximalPoint": [35, 0, 0]}
    assert variants[0].task["surface"] == os.path.join(str(phantom_dir), "Tube.vtp")
    assert plan_cases.check_plan([dict(name="n", surface="Tube.vtp")], str(phantom_dir))[0].variant == "base"


def test_a_variant_run_in_process_is_the_filter_s_surface(phantom_dir, tmp_path):
    (variant,) = plan_cases.check_plan([dict(name="Tube", surface="Tube.vtp", centerline="Tube_centerline.vtp",
                                             intervention="stent", parameters={"StentRadius": 4.2},
                                             picture=False)], str(phantom_dir))
    row = plan_cases.run_variant(variant.task, str(tmp_path))
    assert row["status"] == "ok", row["error"]
    assert_same_surface(read(tmp_path / "Tube" / "base.vtp"), direct_stent(phantom_dir, "Tube", {"StentRadius": 4.2}))
    assert row["boundary_loops"] == 2 and row["self_intersections"] == 0


def test_struts_on_a_stented_surface_are_the_filter_s_surface(phantom_dir, tmp_path):
    if not hasattr(vi, "vtkStrutMap"):
        pytest.skip("no vtkStrutMap in this build")
    # A stented tube (the plan's stent variant, as a file), then its struts.
    write(direct_stent(phantom_dir, "Tube", {"StentRadius": 4.2}), tmp_path / "stented.vtp")
    case = dict(name="Struts", surface="stented.vtp", centerline=str(phantom_dir / "Tube_centerline.vtp"),
                intervention="struts", parameters={"RefinementSteps": 2}, picture=False)
    with pytest.raises(plan_cases.PlanError) as error:
        plan_cases.check_plan([dict(case, pattern={"CellsAroundd": 6})], str(tmp_path))
    assert "pattern parameter CellsAroundd" in str(error.value)
    pattern = {"Pattern": "ZigzagRings", "CellsAround": 6}
    (variant,) = plan_cases.check_plan([dict(case, pattern=pattern)], str(tmp_path))
    row = plan_cases.run_variant(variant.task, str(tmp_path / "out"))
    assert row["status"] == "ok", row["error"]
    assert row["boundary_loops"] == 2 and row["self_intersections"] == 0
    direct = plan_cases.run_intervention("struts", read(tmp_path / "stented.vtp"),
                                         read(phantom_dir / "Tube_centerline.vtp"), {"RefinementSteps": 2},
                                         pattern=pattern)
    assert direct.GetNumberOfCells() > read(tmp_path / "stented.vtp").GetNumberOfCells()
    assert_same_surface(read(tmp_path / "out" / "Struts" / "base.vtp"), direct)


def test_flow_gives_numbers_or_says_the_model_is_missing(phantom_dir, tmp_path):
    (variant,) = plan_cases.check_plan([dict(name="Coarctation", surface="Coarctation.vtp",
                                             centerline="Coarctation_centerline.vtp", intervention="stent",
                                             parameters={"StentRadius": 9.0}, flow=True, picture=False)],
                                       str(phantom_dir))
    row = plan_cases.run_variant(variant.task, str(tmp_path))
    if hasattr(vi, plan_cases.FLOW_CLASS):
        assert row["status"] == "ok", row["error"]
        # Opening the coarctation lowers the pressure drop and raises FFR.
        assert 0 < row["pressure_drop_after"] < row["pressure_drop_before"]
        assert row["min_ffr_before"] < row["min_ffr_after"] <= 1
    else:
        assert row["status"] == "error"
        assert "flow model" in row["error"] and "not available" in row["error"]
        assert row["pressure_drop_before"] == "" and row["triangles"] > 0


def test_flow_takes_the_model_s_parameters(phantom_dir, tmp_path):
    if not hasattr(vi, plan_cases.FLOW_CLASS):
        pytest.skip("no flow model in this build")
    case = dict(name="Coarctation", surface="Coarctation.vtp", centerline="Coarctation_centerline.vtp",
                intervention="stent", parameters={"StentRadius": 9.0}, picture=False)
    with pytest.raises(plan_cases.PlanError) as error:
        plan_cases.check_plan([dict(case, flow={"InflowRat": 1e-4})], str(phantom_dir))
    assert "flow parameter InflowRat" in str(error.value)
    rows = []
    for inflow in (1e-5, 1e-4):
        (variant,) = plan_cases.check_plan([dict(case, flow={"InflowRate": inflow})], str(phantom_dir))
        rows.append(plan_cases.run_variant(variant.task, str(tmp_path / str(inflow))))
    assert all(row["status"] == "ok" for row in rows), [row["error"] for row in rows]
    # Ten times the flow: more than ten times the drop (Poiseuille's loss is
    # linear in it, the stenosis's expansion loss quadratic).
    assert rows[1]["pressure_drop_before"] > 10 * rows[0]["pressure_drop_before"]
    assert rows[1]["pressure_drop_after"] > 10 * rows[0]["pressure_drop_after"] * 0.999


# ---- slow: Dask ------------------------------------------------------------

@pytest.mark.slow
def test_pictures_without_a_display(phantom_dir, tmp_path, monkeypatch):
    # The command's own LocalCluster starts an Xvfb for its workers when
    # there is no X display, and stops it afterwards.
    monkeypatch.delenv("DISPLAY", raising=False)
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps([dict(name="Tube", surface=str(phantom_dir / "Tube.vtp"),
                                     centerline=str(phantom_dir / "Tube_centerline.vtp"), intervention="stent",
                                     parameters={"StentRadius": 4.2})]))
    summary = run_plan(str(plan), str(tmp_path / "out"), workers=1, progress=False)
    assert summary["failed"] == 0
    assert (tmp_path / "out" / "Tube" / "base.png").stat().st_size > 1000
    assert "DISPLAY" not in os.environ


@pytest.mark.slow
def test_three_phantoms_times_four_stents_on_a_local_cluster_then_resume(phantom_dir, tmp_path):
    out_dir = tmp_path / "out"
    summary = run_plan(stent_plan(phantom_dir), out_dir, workers=2, progress=False)
    assert summary == {"total": 12, "ran": 12, "skipped": 0, "failed": 0}
    assert_twelve_rows_as_direct(phantom_dir, out_dir)
    if os.environ.get("DISPLAY"):
        assert (out_dir / "Tube" / "StentRadius-4.2_TransitionLength-6.png").stat().st_size > 1000

    # Resume: nothing to do, results.csv untouched (bytes and time).
    results = out_dir / "results.csv"
    before = (results.read_bytes(), results.stat().st_mtime_ns)
    start = time.monotonic()
    summary = run_plan(stent_plan(phantom_dir), out_dir, workers=2, progress=False)
    assert summary == {"total": 12, "ran": 0, "skipped": 12, "failed": 0}
    assert (results.read_bytes(), results.stat().st_mtime_ns) == before
    assert time.monotonic() - start < 5  # no cluster was started for it

    # A half-done run (rows lost) does only what is missing.
    rows = results.read_text().splitlines()
    results.write_text("\n".join(rows[:6]) + "\n")
    summary = run_plan(stent_plan(phantom_dir), out_dir, workers=2, progress=False)
    assert summary["ran"] == 7 and summary["skipped"] == 5
    assert_twelve_rows_as_direct(phantom_dir, out_dir)


@pytest.mark.slow
def test_a_failing_variant_is_a_row_and_the_others_complete(phantom_dir, tmp_path):
    fields = read(phantom_dir / "AbdominalAneurysm.vtp").GetFieldData()
    iliacs = [list(fields.GetArray(name).GetTuple3(0)) for name in ("DistalPoint1", "DistalPoint2")]
    cases = [
        dict(name="Tube", surface="Tube.vtp", intervention="stent", sweep={"TransitionLength": [0.0, 6.0]}),
        dict(name="Aneurysm", surface="AbdominalAneurysm.vtp", centerline="AbdominalAneurysm_centerline.vtp",
             intervention="stent", parameters={"ProximalPoint": iliacs[0], "DistalPoint": iliacs[1]}),
    ]
    plan = phantom_dir / "failing.json"
    plan.write_text(json.dumps(cases))
    summary = run_plan(plan, tmp_path / "out", workers=2, progress=False)
    assert summary["failed"] == 1
    rows = {row["case"] + "/" + row["variant"]: row for row in rows_of(tmp_path / "out")}
    assert len(rows) == 3
    bad = rows["Aneurysm/base"]
    assert bad["status"] == "error" and bad["triangles"] == ""
    assert bad["error"] == ("ProximalPoint and DistalPoint lie on different vessel paths (no path from the inlet to "
                            "an outlet passes both); place both on one vessel.")
    assert not (tmp_path / "out" / "Aneurysm" / "base.vtp").exists()
    for key in ("Tube/TransitionLength-0", "Tube/TransitionLength-6"):
        assert rows[key]["status"] == "ok" and int(rows[key]["triangles"]) > 20000


def free_port():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class LocalhostCluster:
    """dask-scheduler and dask-worker processes on localhost, as on a
    cluster's nodes; stopped (and waited for) by stop()."""

    def __init__(self, folder, workers=2):
        self.address = "tcp://127.0.0.1:%d" % free_port()
        self.folder = folder
        self.scheduler = self._start(["dask-scheduler", "--host", "127.0.0.1", "--port", self.address.rsplit(":", 1)[1],
                                      "--no-dashboard"], "scheduler")
        self.workers = [self._start(["dask-worker", self.address, "--nthreads", "1", "--no-nanny", "--no-dashboard",
                                     "--name", "w%d" % i, "--local-directory", str(folder / ("w%d" % i))], "w%d" % i)
                        for i in range(workers)]
        from distributed import Client
        self.client = Client(self.address, timeout=60)
        self.client.wait_for_workers(workers, timeout=120)

    def _start(self, command, name):
        log = open(self.folder / (name + ".log"), "w")
        return subprocess.Popen([shutil.which(command[0]) or command[0]] + command[1:], stdout=log, stderr=log,
                                env=dict(os.environ))

    def stop(self):
        self.client.close()
        for process in self.workers + [self.scheduler]:
            if process.poll() is None:
                process.send_signal(signal.SIGTERM)
        for process in self.workers + [self.scheduler]:
            try:
                process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


@pytest.fixture
def localhost_cluster(tmp_path):
    cluster = LocalhostCluster(tmp_path)
    yield cluster
    cluster.stop()


@pytest.mark.slow
def test_the_same_plan_on_a_scheduler_and_two_workers(phantom_dir, tmp_path, localhost_cluster):
    out_dir = tmp_path / "out"
    command = subprocess.run([sys.executable, "-m", "virtualintervention.plan", str(stent_plan(phantom_dir)),
                              str(out_dir), "--scheduler", localhost_cluster.address],
                             capture_output=True, text=True, timeout=600)
    assert command.returncode == 0, command.stderr
    assert "12 variants: 12 run, 0 already done, 0 failed" in command.stdout
    assert "12/12 done, 0 failed" in command.stderr  # the progress bar
    assert_twelve_rows_as_direct(phantom_dir, out_dir)
    # Both workers took part.
    assert all(count > 0 for count in localhost_cluster.client.run(lambda: len(plan_cases._CACHE)).values())


@pytest.mark.slow
def test_killing_a_worker_mid_run_still_ends_every_variant_with_a_row(phantom_dir, tmp_path, localhost_cluster):
    # 24 variants, no centerline given (each worker computes it once per
    # case), so that the run lasts long enough to kill a worker in it.
    transitions = {"Tube": [0.0, 4.0, 5.0, 6.0], "ThoracicAneurysm": [0.0, 10.0, 12.5, 15.0],
                   "Coarctation": [0.0, 8.0, 10.0, 12.0]}
    cases = [dict(name=model, surface=model + ".vtp", intervention="stent", picture=False,
                  sweep={"StentRadius": SWEEPS[model]["StentRadius"], "TransitionLength": transitions[model]})
             for model in PHANTOMS]
    plan = phantom_dir / "kill.json"
    plan.write_text(json.dumps(cases))
    total = len(plan_cases.check_plan(cases, str(phantom_dir)))
    assert total == 24
    out_dir = tmp_path / "out"
    runner = subprocess.Popen([sys.executable, "-m", "virtualintervention.plan", str(plan), str(out_dir),
                               "--scheduler", localhost_cluster.address, "--quiet"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    results = out_dir / "results.csv"
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and runner.poll() is None:
        if results.exists() and len(results.read_text().splitlines()) >= 3:  # header + 2 rows
            break
        time.sleep(0.05)
    assert runner.poll() is None, "the run ended before a worker could be killed"
    rows_at_kill = len(results.read_text().splitlines()) - 1
    victim = localhost_cluster.workers[0]
    victim.kill()
    victim.wait()
    stdout, stderr = runner.communicate(timeout=600)
    assert runner.returncode == 0, stderr
    rows = rows_of(out_dir)
    assert rows_at_kill < total
    # The scheduler saw the worker go with variants still on it.
    removal = [line for line in (tmp_path / "scheduler.log").read_text().splitlines()
               if "Remove worker" in line and "name: w0," in line]
    assert removal and "processing: 0>" not in removal[0], removal
    assert len(rows) == total
    assert len({(row["case"], row["variant"]) for row in rows}) == total
    assert all(row["status"] == "ok" for row in rows), [row["error"] for row in rows if row["status"] != "ok"]
