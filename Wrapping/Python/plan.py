"""Batch planning on Dask: every variant of every case of a plan, on the
cores of this machine or on a Dask cluster.

    python3 -m virtualintervention.plan PLAN.json OUTDIR [--workers N] [--scheduler ADDRESS]

or from Python:

    from virtualintervention.plan import run_plan
    summary = run_plan("PLAN.json", "out", workers=2)

PLAN.json is a list of cases:

    [{"name": "P01", "surface": "P01.vtp", "centerline": "P01_cl.vtp",
      "intervention": "stent", "parameters": {"TransitionLength": 8},
      "sweep": {"StentRadius": [4, 4.5, 5]}, "flow": true}]

OUTDIR gets results.csv (one row per variant), CASE/VARIANT.vtp and
CASE/VARIANT.png. The whole plan is checked before anything runs; a variant
that fails is a row with its error; a worker that dies has its variants
run again elsewhere (Dask reschedules them); running the same plan into the
same OUTDIR again runs only the variants that have no row yet."""
import argparse
import csv
import logging
import os
import shutil
import subprocess
import sys
import time
import uuid

from virtualintervention.plan_cases import (
    LEADING_COLUMNS, TRAILING_COLUMNS, PlanError, check_plan, empty_row, format_value, load_plan,
    parameter_columns, run_variant)

RESULTS = "results.csv"


class Progress:
    """completed/total and failures on one console line (a line per tenth
    when the console is not a terminal, so that logs stay short)."""

    def __init__(self, total, skipped, stream=sys.stderr, enabled=True):
        self.total, self.skipped, self.stream, self.enabled = total, skipped, stream, enabled
        self.done = self.failed = 0
        self.start = time.monotonic()
        self.tty = enabled and hasattr(stream, "isatty") and stream.isatty()
        self.shown_tenth = -1

    def update(self, failed):
        self.done += 1
        self.failed += int(failed)
        if not self.enabled:
            return
        completed = self.skipped + self.done
        tenth = 10 * self.done // max(1, self.total - self.skipped)
        if not self.tty and tenth == self.shown_tenth and self.done < self.total - self.skipped:
            return
        self.shown_tenth = tenth
        width = 30
        filled = width * completed // max(1, self.total)
        line = "plan [%s%s] %d/%d done, %d failed, %.0f s" % (
            "#" * filled, "-" * (width - filled), completed, self.total, self.failed, time.monotonic() - self.start)
        self.stream.write(("\r" + line) if self.tty else line + "\n")
        self.stream.flush()

    def close(self):
        if self.tty:
            self.stream.write("\n")
            self.stream.flush()


def read_results(path):
    """The rows of an existing results.csv by (case, variant), and its header."""
    if not os.path.isfile(path):
        return {}, []
    with open(path, newline="") as stream:
        reader = csv.DictReader(stream)
        rows = {(row["case"], row["variant"]): row for row in reader}
        return rows, list(reader.fieldnames or [])


def _columns(variants, existing_header):
    parameters = parameter_columns(variants)
    fixed = set(LEADING_COLUMNS + TRAILING_COLUMNS)
    for column in existing_header:  # parameters of variants an earlier plan had
        if column not in fixed and column not in parameters:
            parameters.append(column)
    return LEADING_COLUMNS + parameters + TRAILING_COLUMNS


def _write_all(path, columns, rows):
    temporary = path + ".tmp"
    with open(temporary, "w", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=columns, extrasaction="ignore", restval="")
        writer.writeheader()
        for row in rows:
            writer.writerow(row)
    os.replace(temporary, path)


def _csv_row(row):
    return {key: format_value(value) for key, value in row.items()}


def _lost_row(task, error, killed):
    """The row of a variant whose task never returned one."""
    row = empty_row(task)
    row["status"] = "error"
    if killed:
        row["error"] = ("The worker running this variant died each time it was tried (a crash or out of memory "
                        "in the filter); run it alone to see why, or give the workers more memory.")
    else:
        row["error"] = "The variant was lost by Dask (%s: %s); run the plan again to retry it." % (
            type(error).__name__, error)
    return row


def start_client(workers=None, scheduler=None):
    """A Dask client: on the scheduler at ADDRESS, or on a new LocalCluster of
    `workers` single-threaded processes (default: the cores). VTK filters
    are not written for several threads in one process, and a process each
    keeps a crash to one worker."""
    from distributed import Client, LocalCluster
    if scheduler:
        return Client(scheduler, timeout=60)
    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=logging.ERROR)
    return Client(cluster)


def start_virtual_display():
    """An Xvfb server for the pictures of a LocalCluster's workers when this
    process has no X display (VTK's X window would abort them; they inherit
    DISPLAY): the server, or None when there is a display or no Xvfb."""
    if os.environ.get("DISPLAY") or not shutil.which("Xvfb"):
        return None
    read_end, write_end = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                              pass_fds=(write_end,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_end)
    with os.fdopen(read_end) as stream:
        number = stream.readline().strip()  # Xvfb writes it once it listens
    if not number:
        server.kill()
        return None
    os.environ["DISPLAY"] = ":" + number
    return server


def stop_virtual_display(server):
    if server is not None:
        os.environ.pop("DISPLAY", None)
        server.terminate()
        server.wait(timeout=10)


def stop_client(client):
    cluster = getattr(client, "cluster", None)
    client.close()
    if cluster is not None:
        cluster.close()


def run_plan(plan, out_dir, workers=None, scheduler=None, client=None, progress=True):
    """Runs the plan (a PLAN.json path, or its list of cases) into out_dir
    and returns {"total", "ran", "skipped", "failed"}. Raises PlanError,
    naming every problem, before any work when the plan is bad. `client`:
    an existing distributed.Client to use (then workers and scheduler are
    not looked at)."""
    cases, base_dir = load_plan(plan)
    variants = check_plan(cases, base_dir)
    out_dir = os.path.abspath(os.fspath(out_dir))
    os.makedirs(out_dir, exist_ok=True)
    results_path = os.path.join(out_dir, RESULTS)

    done, header = read_results(results_path)
    todo = [v for v in variants if (v.case, v.variant) not in done]
    summary = {"total": len(variants), "ran": len(todo), "skipped": len(variants) - len(todo), "failed": 0}
    if not todo:
        return summary  # nothing to do: no cluster, and results.csv untouched

    columns = _columns(variants, header)
    if header and header != columns:
        _write_all(results_path, columns, done.values())
    bar = Progress(len(variants), len(variants) - len(todo), enabled=progress)
    own_client = client is None
    display = None
    if own_client:
        if not scheduler and any(v.task["picture"] for v in todo):
            display = start_virtual_display()
        client = start_client(workers, scheduler)
    from distributed import as_completed
    from distributed.scheduler import KilledWorker
    try:
        run_id = uuid.uuid4().hex[:8]  # keys stay unique on a scheduler shared by several runs
        futures = []
        for variant in todo:
            futures.append(client.submit(run_variant, variant.task, out_dir, pure=False,
                                         key="%s-%s-%s" % (variant.case, variant.variant, run_id)))
        variant_of = {future.key: variant for future, variant in zip(futures, todo)}
        new_file = not os.path.isfile(results_path)
        with open(results_path, "a", newline="") as stream:
            # Rows are appended as they come, so that a run stopped half-way
            # resumes from what it finished; the file is put in plan order
            # at the end.
            writer = csv.DictWriter(stream, fieldnames=columns, extrasaction="ignore", restval="")
            if new_file:
                writer.writeheader()
            for future in as_completed(futures):
                variant = variant_of[future.key]
                try:
                    row = future.result()
                except KilledWorker as error:
                    row = _lost_row(variant.task, error, killed=True)
                except Exception as error:  # noqa: BLE001  every variant ends with a row
                    row = _lost_row(variant.task, error, killed=False)
                row = _csv_row(row)
                done[(variant.case, variant.variant)] = row
                writer.writerow(row)
                stream.flush()
                failed = row["status"] != "ok"
                summary["failed"] += int(failed)
                bar.update(failed)
    finally:
        bar.close()
        if own_client:
            stop_client(client)
        stop_virtual_display(display)
    order = {(v.case, v.variant): i for i, v in enumerate(variants)}
    rows = sorted(done.values(), key=lambda r: (order.get((r["case"], r["variant"]), len(order)), r["case"], r["variant"]))
    _write_all(results_path, columns, rows)
    return summary


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m virtualintervention.plan", description=__doc__.split("\n\n")[0])
    parser.add_argument("plan", help="PLAN.json: a list of cases")
    parser.add_argument("out_dir", metavar="OUTDIR", help="where results.csv and the surfaces go")
    parser.add_argument("--workers", type=int, default=None,
                        help="processes of the local cluster (default: the cores); not used with --scheduler")
    parser.add_argument("--scheduler", default=None, help="address of a running Dask scheduler, e.g. tcp://host:8786")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        parser.error("--workers must be at least 1")
    try:
        summary = run_plan(args.plan, args.out_dir, workers=args.workers, scheduler=args.scheduler,
                           progress=not args.quiet)
    except PlanError as error:
        for problem in error.problems:
            print("plan: " + problem, file=sys.stderr)
        return 2
    print("%d variants: %d run, %d already done, %d failed; results in %s" % (
        summary["total"], summary["ran"], summary["skipped"], summary["failed"],
        os.path.join(os.path.abspath(args.out_dir), RESULTS)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
