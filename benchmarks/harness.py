"""A small benchmark harness: a registry of specs, median of repeats, ratios to a baseline.

Each spec times one callable on one problem size; the table prints the median wall time of
``repeats`` runs, the spread (min–max), the throughput, and the ratio to the spec marked as the
baseline of its group, measured in the same process.
"""

from __future__ import annotations

import platform
import statistics
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Spec:
    group: str
    name: str
    fn: Callable[[], object]  # the timed call, problem already built
    items: int  # work items per call (for throughput)
    baseline: bool = False


def machine() -> str:
    import os

    return (f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
            f"numpy {np.__version__}")


def run(specs: Sequence[Spec], repeats: int = 5, min_time_s: float = 0.05) -> list[dict[str, object]]:
    rows = []
    for spec in specs:
        fn = spec.fn
        fn()  # warm-up (caches, imports)
        times = []
        for _ in range(repeats):
            n, t0 = 0, time.perf_counter()
            while True:
                fn()
                n += 1
                elapsed = time.perf_counter() - t0
                if elapsed >= min_time_s:
                    break
            times.append(elapsed / n)
        rows.append({"group": spec.group, "name": spec.name, "median_s": statistics.median(times),
                     "min_s": min(times), "max_s": max(times), "items": spec.items,
                     "baseline": spec.baseline})
    for group in dict.fromkeys(r["group"] for r in rows):
        base = [r for r in rows if r["group"] == group and r["baseline"]]
        ref = base[0]["median_s"] if base else None
        for r in rows:
            if r["group"] == group:
                r["speedup"] = (ref / r["median_s"]) if ref else float("nan")
    return rows


def print_table(rows: Sequence[dict[str, object]], title: str) -> None:
    print(f"## {title}\n\nmachine: {machine()}\n")
    print("| group | method | median | spread | items/s | speed-up vs baseline |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        med = float(r["median_s"])  # type: ignore[arg-type]
        print(f"| {r['group']} | {r['name']} | {med * 1e3:.3f} ms | {float(r['min_s']) * 1e3:.3f}–"  # type: ignore[arg-type]
              f"{float(r['max_s']) * 1e3:.3f} ms | {int(r['items']) / med:,.0f} | "  # type: ignore[call-overload]
              f"{float(r['speedup']):.1f}× |")  # type: ignore[arg-type]
