"""The batch runner's cost: 100 stent variants (10 radii x 10 transition
lengths) on the ThoracicAneurysm phantom at about 200k triangles, run

  - directly, in this process: vtkVirtualStent, vtkSurfaceIntegrity and
    the .vtp written, per variant (the work a plan asks for);
  - by virtualintervention.plan on a LocalCluster of 1 worker and of 2
    workers (started before the clock, their start timed apart).

Runner overhead per variant = (runner's wall time with 1 worker - the
direct loop's time) / 100, set beside the filter's own time. On a shared
machine that difference carries the load's changes too, so the direct loop
runs before and after the runners (their mean is the reference), and the
part of the overhead outside run_variant (Dask's dispatch, results.csv:
wall time less the workers' time in run_variant) is printed apart; it is
what the load does not blur.

    PYTHONPATH=$(cat build/python-path.txt) /usr/bin/python3 Testing/Benchmarks/plan_bench.py [work dir] [--variants 100]
"""
import argparse
import csv
import json
import os
import shutil
import statistics
import tempfile
import time

import vtk

import virtualintervention as vi
from virtualintervention import plan_cases
from virtualintervention.plan import run_plan, start_client, stop_client

RADII = [10.0 + 0.5 * i for i in range(10)]
TRANSITIONS = [8.0 + 2.0 * i for i in range(10)]


def write(data, path):
    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetInputData(data)
    writer.SetFileName(path)
    writer.Write()


def make_inputs(folder):
    phantom = vi.vtkVesselPhantomSource()
    phantom.SetModelToThoracicAneurysm()
    phantom.Update()
    phantom.SetVoxelSize(0.37 * phantom.GetVoxelSizeUsed())
    phantom.Update()
    write(phantom.GetOutput(0), os.path.join(folder, "aorta.vtp"))
    write(phantom.GetOutput(1), os.path.join(folder, "aorta_centerline.vtp"))
    return phantom.GetOutput(0).GetNumberOfCells()


def make_plan(folder, variants):
    radii = RADII[:max(1, min(10, variants // 10 or 1))]
    transitions = TRANSITIONS[:max(1, variants // len(radii))]
    cases = [{"name": "aorta", "surface": "aorta.vtp", "centerline": "aorta_centerline.vtp", "intervention": "stent",
              "picture": False, "sweep": {"StentRadius": radii, "TransitionLength": transitions}}]
    path = os.path.join(folder, "plan.json")
    with open(path, "w") as stream:
        json.dump(cases, stream, indent=1)
    return path, plan_cases.check_plan(cases, folder)


def direct(folder, variants, out_dir):
    """Seconds of the whole loop, and each variant's filter seconds."""
    os.makedirs(out_dir, exist_ok=True)
    start = time.perf_counter()
    surface = plan_cases._read(os.path.join(folder, "aorta.vtp"))
    centerline = plan_cases._read(os.path.join(folder, "aorta_centerline.vtp"))
    filter_seconds = []
    for variant in variants:
        edit = vi.vtkVirtualStent()
        edit.SetInputData(surface)
        edit.SetCenterlineData(centerline)
        plan_cases.apply_parameters(edit, variant.task["parameters"])
        t = time.perf_counter()
        edit.Update()
        filter_seconds.append(time.perf_counter() - t)
        integrity = vi.vtkSurfaceIntegrity()
        integrity.SetInputData(edit.GetOutput())
        integrity.Update()
        write(edit.GetOutput(), os.path.join(out_dir, variant.variant + ".vtp"))
    return time.perf_counter() - start, filter_seconds


def runner(plan, out_dir, workers):
    shutil.rmtree(out_dir, ignore_errors=True)
    t = time.perf_counter()
    client = start_client(workers=workers)
    started = time.perf_counter() - t
    try:
        t = time.perf_counter()
        summary = run_plan(plan, out_dir, client=client, progress=False)
        wall = time.perf_counter() - t
    finally:
        stop_client(client)
    with open(os.path.join(out_dir, "results.csv"), newline="") as stream:
        rows = list(csv.DictReader(stream))
    return started, wall, summary, rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("work_dir", nargs="?", default=None)
    parser.add_argument("--variants", type=int, default=100)
    args = parser.parse_args()
    folder = args.work_dir or tempfile.mkdtemp(prefix="plan_bench_")
    os.makedirs(folder, exist_ok=True)
    triangles = make_inputs(folder)
    plan, variants = make_plan(folder, args.variants)
    n = len(variants)
    print("%d stent variants on ThoracicAneurysm, %d triangles; load average %.1f" % (n, triangles, os.getloadavg()[0]))

    def direct_once(when):
        wall, filter_seconds = direct(folder, variants, os.path.join(folder, "direct"))
        print("direct loop %s: %.1f s (%.0f ms a variant; vtkVirtualStent alone %.0f ms); load average %.1f" % (
            when, wall, 1000 * wall / n, 1000 * statistics.mean(filter_seconds), os.getloadavg()[0]))
        return wall, filter_seconds

    first_wall, first_filter = direct_once("before")

    walls = {}
    for workers in (1, 2):
        started, wall, summary, rows = runner(plan, os.path.join(folder, "out%d" % workers), workers)
        walls[workers] = wall
        worker_seconds = sum(float(row["seconds"]) for row in rows)
        print("runner, %d worker%s: %.1f s (%.0f ms a variant; cluster start %.1f s, not counted); %d failed; "
              "time in run_variant %.1f s, vtkVirtualStent in it %.0f ms a variant; load average %.1f" % (
                  workers, "" if workers == 1 else "s", wall, 1000 * wall / n, started, summary["failed"],
                  worker_seconds, 1000 * statistics.mean(float(row["filter_seconds"]) for row in rows),
                  os.getloadavg()[0]))
        if workers == 1:
            last_wall, last_filter = direct_once("after")
            direct_wall = 0.5 * (first_wall + last_wall)
            filter_mean = statistics.mean(first_filter + last_filter)
            overhead = (wall - direct_wall) / n
            dispatch = (wall - worker_seconds) / n
            print("  overhead a variant: %.1f ms = %.1f %% of vtkVirtualStent's %.0f ms (%.1f %% of the direct work); "
                  "of it outside run_variant (Dask, results.csv): %.1f ms" % (
                      1000 * overhead, 100 * overhead / filter_mean, 1000 * filter_mean,
                      100 * overhead * n / direct_wall, 1000 * dispatch))
    print("speed-up, 2 workers over 1: %.2f" % (walls[1] / walls[2]))


if __name__ == "__main__":
    main()
