"""Throughput of ``hcctrl sweep`` (not a test): prints the benchmark table.

    python benchmarks/bench_sweep.py [--cells 200]

A sweep of 600 s irregular-sea runs (JONSWAP, H_s 0.5-5 m x T_p 4-13 s x 500 and 1500 m, the
first ``--cells`` cells of that 200-cell grid) run three ways in one process, side by side:
serially in this process (1 worker), on 2 local worker processes (the default executor), and on
a 2-worker local Dask cluster. For each: wall time, cells per second, and the overhead over the
bare simulation time (the ``sim_wall_time_s`` of the integrator):

* per-cell overhead: (cell time in its worker - integrator time) / integrator time, summed over
  cells (gain resolution, wave realisation, metrics, criteria);
* sweep overhead: (workers x wall - integrator time) / integrator time, everything included
  (process start-up and JIT cache load, transport, the store's fsync, idle workers at the end).

Run it from the repository root on an otherwise idle machine: other processes on the cores slow
the parallel executors more than the serial one (the ``sim/cell`` column shows it).
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

GRID = dict(hs="0.5:5:0.5", tp="4:13:1", length="500,1500")


def _one(name, config, grid, cells, folder: Path, workers: int, scheduler: str | None):
    from hcctrl.app.sweep import execute
    from hcctrl.app.sweep.store import SweepStore

    store = SweepStore.create_or_open(folder / name, grid, config)
    start = time.perf_counter()
    execute(store, cells, workers=workers, scheduler=scheduler)
    wall = time.perf_counter() - start
    records = list(store.records().values())
    sim = sum(r["sim_wall_time_s"] for r in records)
    cell = sum(r["cell_wall_time_s"] for r in records)
    return dict(name=name, workers=workers, wall=wall, rate=len(records) / wall,
                per_cell=(cell - sim) / sim, sweep=(workers * wall - sim) / sim,
                sim_mean=sim / len(records))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cells", type=int, default=200, help="cells to run (default 200)")
    args = parser.parse_args()

    from hcctrl.app.runs import warm_up
    from hcctrl.app.sweep.grid import sweep_grid
    from hcctrl.config import load_config

    config = load_config()  # sim.duration_s = 600
    grid = sweep_grid(config, GRID["hs"], GRID["tp"], GRID["length"], 1)
    cells = grid.cells()[:args.cells]
    load = os.getloadavg()
    warm_up()  # the serial run compiles (loads the cache) outside its timing, as a worker would
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        rows.append(_one("serial, 1 worker", config, grid, cells, folder, 1, None))
        rows.append(_one("local pool, 2 workers", config, grid, cells, folder, 2, None))
        try:
            from distributed import LocalCluster
        except ImportError:
            print('(Dask not installed: pip install -e ".[distributed]")')
        else:
            with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                              host="127.0.0.1", dashboard_address=None) as cluster:
                rows.append(_one("Dask LocalCluster, 2 workers", config, grid, cells, folder, 2,
                                 cluster.scheduler_address))
    print(f"{len(cells)} cells of {config.sim.duration_s:g} s irregular-sea runs, "
          f"{os.cpu_count()} cores, load average before {load[0]:.1f}, after "
          f"{os.getloadavg()[0]:.1f}")
    print(f"{'executor':<30} {'wall [s]':>9} {'cells/s':>8} {'speed-up':>9} "
          f"{'sim/cell [s]':>13} {'per-cell ovh':>13} {'sweep ovh':>10}")
    for r in rows:
        print(f"{r['name']:<30} {r['wall']:9.1f} {r['rate']:8.3f} {r['rate'] / rows[0]['rate']:8.2f}x "
              f"{r['sim_mean']:13.3f} {100 * r['per_cell']:12.1f}% {100 * r['sweep']:9.1f}%")
    print("sim/cell: mean integrator time of a cell in its worker; when it grows with the "
          "workers, the cores were busy with something else (the machine's load)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
