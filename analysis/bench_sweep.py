"""Sweep executors side by side: the same sweep (8 runs by default) on 1 local worker, 2 local workers, and a local
Dask cluster of 2 workers, one after the other in this one run.

Usage: ``python analysis/bench_sweep.py [--seeds 2] [--rounds 2] [--out results/bench_sweep]``

Targets (issues 5 and 15): 2 local workers take at most 0.55 x the 1-worker time; the Dask cluster at most
5 % more than the 2-worker local pool, with every row and every run folder sent back to the client (as a
cluster without a shared filesystem does: the workers write into temporary folders of their own). Each configuration writes into its own fresh folder, so nothing is
skipped.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import sys
import textwrap
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from adrrt_sumo.sweep.executors import DaskExecutor, LocalExecutor  # noqa: E402
from adrrt_sumo.sweep.job import ArtifactTarget  # noqa: E402
from adrrt_sumo.sweep.runner import load_results, run_sweep  # noqa: E402
from adrrt_sumo.sweep.spec import load_sweep  # noqa: E402
from analysis.machine import describe  # noqa: E402


def _spin(n: int) -> int:
    total = 0
    for i in range(n):
        total += i * i % 7
    return total


def machine_parallel_ratio(n: int = 20_000_000) -> float:
    """Time of two CPU-bound processes side by side over one alone: the best a 2-worker pool can do
    on this machine (0.5 on two independent cores)."""
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(2) as pool:
        pool.submit(_spin, 10).result()
        t = time.perf_counter()
        pool.submit(_spin, n).result()
        pool.submit(_spin, n).result()
        serial = time.perf_counter() - t
        t = time.perf_counter()
        list(pool.map(_spin, [n, n]))
        parallel = time.perf_counter() - t
    return parallel / serial


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "results" / "bench_sweep"))
    parser.add_argument("--seeds", type=int, default=2, help="seeds per cell (runs = 4 x seeds)")
    parser.add_argument("--rounds", type=int, default=2, help="repeats of the three configurations, order alternating")
    args = parser.parse_args()
    out = Path(args.out)
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    sweep = out / "sweep.toml"
    sweep.write_text(textwrap.dedent(f"""
        name = "bench-sweep"
        scenarios = ["{ROOT / 'scenarios' / 'arterial_left_turn.toml'}"]
        densities_veh_per_h_per_km = [5.0, 20.0]
        seeds = {args.seeds}
        planners = ["ad-rrt-star", "rrt-star"]
    """))
    spec = load_sweep(sweep)
    print(f"# {describe('eclipse-sumo', 'numba', 'dask', 'distributed')}")
    print(f"# python analysis/bench_sweep.py --seeds {args.seeds} --rounds {args.rounds}  ({len(spec.runs())} runs: arterial_left_turn x 2 "
          f"densities x {args.seeds} seeds x 2 planners)")
    configs = {"local, 1 worker": lambda: LocalExecutor(1), "local, 2 workers": lambda: LocalExecutor(2),
               "Dask local cluster, 2 workers": lambda: DaskExecutor(local_workers=2)}
    stores = {"Dask local cluster, 2 workers": ArtifactTarget("return")}  # rows and run folders come back
    # rounds alternate the order (A B C, C B A, ...) so a drift in this shared machine's speed falls
    # on every configuration alike; the figures are sums over rounds. Each round also measures the
    # machine's own floor: two CPU-bound processes side by side over one after the other.
    times = {label: 0.0 for label in configs}
    setup = {label: 0.0 for label in configs}
    run_sum = {label: 0.0 for label in configs}
    floors = []
    order = list(configs)
    for rnd in range(args.rounds):
        for label in (order if rnd % 2 == 0 else order[::-1]):
            t = time.perf_counter()
            executor = configs[label]()  # a Dask cluster's start and every worker's warm server
            setup[label] += time.perf_counter() - t
            folder = out / f"round{rnd}" / label.replace(" ", "_").replace(",", "")
            t = time.perf_counter()
            outcome = run_sweep(spec, folder, executor, progress=False, artifacts=stores.get(label))
            took = time.perf_counter() - t
            executor.close()
            times[label] += took
            run_sum[label] += float(load_results(folder).run_wall_s.sum())
            print(f"round {rnd}: {label:<30} {took:7.1f} s  ({outcome.ran} runs, {outcome.failed} failed)")
        floors.append(machine_parallel_ratio())
        print(f"round {rnd}: machine floor (two CPU-bound processes side by side / one after the other) "
              f"{floors[-1]:.2f}")
    print()
    print(f"{'configuration':<30} {'sweep s':>8} {'set-up s':>9} {'sum of run walls s':>19}")
    for label in configs:
        print(f"{label:<30} {times[label]:8.1f} {setup[label]:9.1f} {run_sum[label]:19.1f}")
    one, two, dask = (times[k] for k in configs)
    l1, l2, _ = configs
    print(f"\n2 workers / 1 worker: {two / one:.2f} (target <= 0.55); machine floor over the same rounds "
          f"{statistics.mean(floors):.2f} (min {min(floors):.2f}, max {max(floors):.2f})")
    print(f"  of which: a run takes {run_sum[l2] / run_sum[l1]:.2f} x as long beside another as alone; the pool "
          f"keeps its 2 workers {run_sum[l2] / (2 * two):.0%} busy")
    print(f"Dask / local 2 workers: {dask / two:.3f} (target <= 1.05); with set-up: "
          f"{(dask + setup[order[2]]) / (two + setup[l2]):.3f}")

if __name__ == "__main__":
    main()
