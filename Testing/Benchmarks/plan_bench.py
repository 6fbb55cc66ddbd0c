"""The batch runner's cost: 100 stent variants (10 radii x 10 transition
lengths) on the ThoracicAneurysm phantom at about 200k triangles.

  1. Per variant, in this process and in turn: the work done directly
     (vtkVirtualStent, vtkSurfaceIntegrity, the .vtp written) and the same
     variant through plan_cases.run_variant, the function the workers run.
     Taken in pairs, so that the shared machine's changing load falls on
     both alike: the difference is the runner's cost inside the worker.
  2. virtualintervention.plan on a LocalCluster of 1 worker (started before
     the clock): its wall time less the workers' time in run_variant is
     Dask's dispatch and results.csv.
  3. The same on 2 workers: the speed-up.

Overhead = 1 + 2 per variant, beside vtkVirtualStent's own time.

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


def paired(folder, variants, out_dir):
    """Per variant: (direct seconds, run_variant seconds, filter seconds)."""
    os.makedirs(os.path.join(out_dir, "direct"), exist_ok=True)
    surface = plan_cases._read(os.path.join(folder, "aorta.vtp"))
    centerline = plan_cases._read(os.path.join(folder, "aorta_centerline.vtp"))
    plan_cases._case_inputs(variants[0].task)  # the runner's one read of the inputs, not counted
    pairs = []
    for variant in variants:
        start = time.perf_counter()
        edit = vi.vtkVirtualStent()
        edit.SetInputData(surface)
        edit.SetCenterlineData(centerline)
        plan_cases.apply_parameters(edit, variant.task["parameters"])
        edit.Update()
        filter_seconds = time.perf_counter() - start
        integrity = vi.vtkSurfaceIntegrity()
        integrity.SetInputData(edit.GetOutput())
        integrity.Update()
        write(edit.GetOutput(), os.path.join(out_dir, "direct", variant.variant + ".vtp"))
        direct_seconds = time.perf_counter() - start
        start = time.perf_counter()
        row = plan_cases.run_variant(variant.task, out_dir)
        assert row["status"] == "ok", row["error"]
        pairs.append((direct_seconds, time.perf_counter() - start, filter_seconds))
    return pairs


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

    pairs = paired(folder, variants, os.path.join(folder, "paired"))
    direct_mean = statistics.mean(p[0] for p in pairs)
    wrapped_mean = statistics.mean(p[1] for p in pairs)
    filter_mean = statistics.mean(p[2] for p in pairs)
    inside = statistics.mean(p[1] - p[0] for p in pairs)
    spread = statistics.stdev(p[1] - p[0] for p in pairs) / len(pairs) ** 0.5
    print("in turn, per variant: direct %.0f ms (vtkVirtualStent %.0f ms), run_variant %.0f ms: "
          "%+.1f ms +- %.1f ms (standard error); load average %.1f" % (
              1000 * direct_mean, 1000 * filter_mean, 1000 * wrapped_mean, 1000 * inside, 1000 * spread,
              os.getloadavg()[0]))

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
            dispatch = (wall - worker_seconds) / n
            overhead = inside + dispatch
            print("  outside run_variant (Dask, results.csv): %.1f ms a variant" % (1000 * dispatch))
            print("overhead a variant: %.1f ms = %.1f %% of vtkVirtualStent's %.0f ms (%.1f %% of the variant's "
                  "%.0f ms of work)" % (1000 * overhead, 100 * overhead / filter_mean, 1000 * filter_mean,
                                        100 * overhead / direct_mean, 1000 * direct_mean))
    print("speed-up, 2 workers over 1: %.2f" % (walls[1] / walls[2]))


if __name__ == "__main__":
    main()
