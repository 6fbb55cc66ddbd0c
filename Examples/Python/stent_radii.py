"""Ten stent radii on the Coarctation phantom, as a batch plan: the
narrowing opened by a stent of 5 to 9.5 mm, each variant's surface, its
integrity and the reduced-order pressure drop and minimum FFR before and
after (vtkCenterlineHemodynamics, where the build has it), run by
virtualintervention.plan on a local Dask cluster. The pressure drop is
plotted against the radius when matplotlib is installed; results.csv
has the numbers either way.

    /usr/bin/python3 stent_radii.py [output directory] [--workers N]
"""
import argparse
import csv
import json
import os

import vtk

import virtualintervention as vi
from virtualintervention.plan import run_plan

RADII = [5.0 + 0.5 * i for i in range(10)]


def write(data, path):
    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetInputData(data)
    writer.SetFileName(path)
    writer.Write()


def plot(rows, path):
    """The pressure drop after the stent against its radius (the drop before
    as a line); False when matplotlib or the numbers are missing."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    done = [row for row in rows if row["pressure_drop_after"]]
    if not done:
        return False
    radii = [float(row["StentRadius"]) for row in done]
    figure, axes = plt.subplots(figsize=(6, 4))
    axes.plot(radii, [float(row["pressure_drop_after"]) / 133.322 for row in done], "o-", label="with the stent")
    axes.axhline(float(done[0]["pressure_drop_before"]) / 133.322, color="grey", linestyle="--", label="before")
    axes.set_xlabel("stent radius (mm)")
    axes.set_ylabel("pressure drop (mmHg)")
    axes.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out_dir", nargs="?", default="out_radii")
    parser.add_argument("--workers", type=int, default=None)
    args = parser.parse_args()
    inputs = os.path.join(args.out_dir, "inputs")
    os.makedirs(inputs, exist_ok=True)

    phantom = vi.vtkVesselPhantomSource()
    phantom.SetModelToCoarctation()
    phantom.Update()
    write(phantom.GetOutput(0), os.path.join(inputs, "coarctation.vtp"))
    write(phantom.GetOutput(1), os.path.join(inputs, "coarctation_centerline.vtp"))
    plan = [{"name": "coarctation", "surface": "coarctation.vtp", "centerline": "coarctation_centerline.vtp",
             "intervention": "stent", "sweep": {"StentRadius": RADII},
             # A resting cardiac output through the aorta, 5 l/min.
             "flow": {"InflowRate": 5e-3 / 60.0}}]
    plan_path = os.path.join(inputs, "plan.json")
    with open(plan_path, "w") as stream:
        json.dump(plan, stream, indent=1)

    summary = run_plan(plan_path, args.out_dir, workers=args.workers)
    with open(os.path.join(args.out_dir, "results.csv"), newline="") as stream:
        rows = list(csv.DictReader(stream))
    print("%d variants, %d failed" % (summary["total"], sum(row["status"] != "ok" for row in rows)))
    for row in rows:
        print("  StentRadius %4s mm: %s %s" % (
            row["StentRadius"], row["status"],
            "pressure drop %s -> %s Pa, min FFR %s -> %s" % (
                row["pressure_drop_before"], row["pressure_drop_after"], row["min_ffr_before"], row["min_ffr_after"])
            if row["status"] == "ok" else row["error"]))
    picture = os.path.join(args.out_dir, "pressure_drop_by_radius.png")
    if plot(rows, picture):
        print("plot: " + picture)
    else:
        print("no plot (matplotlib is not installed, or no variant has a pressure drop); the numbers are in "
              + os.path.join(args.out_dir, "results.csv"))


if __name__ == "__main__":
    main()
