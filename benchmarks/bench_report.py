"""Wall time of ``hcctrl report`` on the embedded baseline, cold and warm, per step, this
checkout beside a reference commit measured in the same run (not a test).

    python benchmarks/bench_report.py [--reference main] [--warm 2] [--workers N]

Both trees are copied to a temporary folder (the reference by ``git archive``, this checkout
with its uncommitted changes) and run as ``python -m hcctrl report`` in a subprocess:

* **cold**: the first run of a fresh install: no bytecode, and numba's cache in a new empty
  folder (``NUMBA_CACHE_DIR``), so the plant is compiled (JIT) inside the run;
* **warm**: the runs after it, with the cache written by the cold run (the best of
  ``--warm`` runs is shown, the two trees alternating so that the load of a shared machine
  falls on both).

The wall time is the subprocess's, start to exit; the CPU time that of all its processes
(the worker processes and the fork server included: this process adopts them as their
reaper, Linux). The steps are the report's progress lines: the reference's are each step's
wall time (one after the other); this checkout's each step's CPU time summed over its tasks
(they overlap on the worker processes). On a machine that others load, the wall times tell
what a user waited then; the CPU times, which the load hardly moves, what the work costs, and
CPU / cores the wall time an idle machine would approach. The load is printed before and after.
"""

from __future__ import annotations

import argparse
import ctypes
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PR_SET_CHILD_SUBREAPER = 36  # prctl option (linux/prctl.h)
STEP_LINE = re.compile(r"^\[\s*\d+/\d+\] (?P<name>.+?) \.\.\. ?(?P<seconds>[0-9.]+) s$")


@dataclass
class Run:
    """One report run: wall time, CPU time of its processes, per-step seconds."""

    wall_s: float
    cpu_s: float
    steps: dict[str, float] = field(default_factory=dict)


def _adopt_orphans() -> bool:
    """Make this process the reaper of its orphaned descendants (Linux): a report's worker
    processes, forked from a fork server that outlives the report by a moment, then count in
    this process's children's CPU time."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _children_cpu_s() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _reap_all() -> None:
    """Wait for every descendant left (adopted orphans), so that their CPU time counts."""
    while True:
        try:
            os.waitpid(-1, 0)
        except ChildProcessError:
            return


def _copy_reference(rev: str, dest: Path) -> str:
    """``git archive`` of ``rev`` into ``dest``; its short hash."""
    dest.mkdir(parents=True)
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", rev], check=True,
                             capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(dest)], input=archive, check=True)
    return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", rev], check=True,
                          capture_output=True, text=True).stdout.strip()


def _copy_checkout(dest: Path) -> str:
    """The tracked files of this checkout as they are now (uncommitted changes included)."""
    files = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], check=True,
                           capture_output=True, text=True).stdout.split("\0")
    for name in filter(None, files):
        source = ROOT / name
        if source.is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, dest / name)
    head = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], check=True,
                          capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain"], check=True,
                           capture_output=True, text=True).stdout.strip()
    return head + ("+changes" if dirty else "")


def _run(tree: Path, cache: Path, workdir: Path, extra: list[str]) -> Run:
    out = workdir / "report"
    if out.exists():
        shutil.rmtree(out)
    env = {**os.environ, "PYTHONPATH": str(tree), "NUMBA_CACHE_DIR": str(cache),
           "MPLBACKEND": "Agg"}
    cpu_before = _children_cpu_s()
    started = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "hcctrl", "report", "--out", str(out),
                             *extra], cwd=workdir, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    try:
        _, stderr = proc.communicate()
    except BaseException:
        proc.terminate()  # the report removes its staging folder and ends its workers
        proc.wait()
        raise
    wall = time.perf_counter() - started
    _reap_all()
    if proc.returncode != 0:
        raise SystemExit(f"report in {tree} failed ({proc.returncode}):\n{stderr}")
    run = Run(wall, _children_cpu_s() - cpu_before)
    for line in stderr.splitlines():
        m = STEP_LINE.match(line.strip())
        if m:
            run.steps[m["name"]] = run.steps.get(m["name"], 0.0) + float(m["seconds"])
    return run


def _seconds(run: Run, name: str) -> str:
    value = run.steps.get(name)
    return "–" if value is None else f"{value:.1f} s"


def _table(labels: tuple[str, str], cold: tuple[Run, Run], warm: tuple[Run, Run]) -> str:
    """Per step and in total: cold and warm, reference and this checkout, warm ratio."""
    names = list(dict.fromkeys(n for run in (*cold, *warm) for n in run.steps))
    width = max([len(n) for n in names] + [24])
    head = (f"{'':<{width}}  {'cold':>21}  {'warm':>21}  warm\n"
            f"{'step':<{width}}  {'reference':>10} {'this':>10}  {'reference':>10} "
            f"{'this':>10}  ratio")
    rule = "-" * len(head.splitlines()[1])
    lines = [f"reference = {labels[0]}, this = {labels[1]}", head, rule]
    for name in names:
        a, b = warm[0].steps.get(name), warm[1].steps.get(name)
        ratio = f"{b / a:5.2f}" if a and b is not None else "    –"
        lines.append(f"{name:<{width}}  {_seconds(cold[0], name):>10} {_seconds(cold[1], name):>10}"
                     f"  {_seconds(warm[0], name):>10} {_seconds(warm[1], name):>10}  {ratio}")
    lines += [rule, f"{'wall time':<{width}}  {cold[0].wall_s:>8.1f} s {cold[1].wall_s:>8.1f} s"
                    f"  {warm[0].wall_s:>8.1f} s {warm[1].wall_s:>8.1f} s  "
                    f"{warm[1].wall_s / warm[0].wall_s:5.2f}",
              f"{'CPU time, all processes':<{width}}  {cold[0].cpu_s:>8.1f} s "
              f"{cold[1].cpu_s:>8.1f} s  {warm[0].cpu_s:>8.1f} s {warm[1].cpu_s:>8.1f} s  "
              f"{warm[1].cpu_s / warm[0].cpu_s:5.2f}",
              f"{'cold ratio (wall)':<{width}}  {cold[1].wall_s / cold[0].wall_s:>21.2f}"]
    return "\n".join(lines)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", default="main", help="git revision to compare with")
    parser.add_argument("--warm", type=int, default=2, help="warm runs of each (best shown)")
    parser.add_argument("--workers", type=int, default=None,
                        help="report --workers for this checkout (default: its default)")
    args = parser.parse_args()
    if args.warm < 1:
        parser.error("--warm must be >= 1")
    signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(128 + signum))  # cleans up
    if not _adopt_orphans():
        print("(CPU time: the worker processes are not counted on this platform)")
    extra = [] if args.workers is None else ["--workers", str(args.workers)]
    with tempfile.TemporaryDirectory(prefix="bench-report-") as tmp:
        tmp_path = Path(tmp)
        ref_tree, new_tree = tmp_path / "reference", tmp_path / "checkout"
        ref_label = f"{args.reference} {_copy_reference(args.reference, ref_tree)}"
        new_label = f"this {_copy_checkout(new_tree)}"
        (tmp_path / "work").mkdir()
        caches = {ref_tree: tmp_path / "cache-reference", new_tree: tmp_path / "cache-checkout"}
        print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} CPUs; reference "
              f"{ref_label}, {new_label}", flush=True)
        runs: dict[Path, list[Run]] = {ref_tree: [], new_tree: []}
        for i in range(1 + args.warm):  # the first of each is cold
            for tree in (ref_tree, new_tree):
                run = _run(tree, caches[tree], tmp_path / "work",
                           extra if tree is new_tree else [])
                runs[tree].append(run)
                print(f"  {'cold' if i == 0 else 'warm'} {tree.name}: {run.wall_s:.1f} s wall, "
                      f"{run.cpu_s:.1f} s CPU", flush=True)
        warm = {tree: min(r[1:], key=lambda run: run.wall_s) for tree, r in runs.items()}
        print(f"load average {os.getloadavg()[0]:.2f} at the end\n")
        print(_table((ref_label, new_label), (runs[ref_tree][0], runs[new_tree][0]),
                     (warm[ref_tree], warm[new_tree])))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
