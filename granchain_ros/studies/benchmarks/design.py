"""`granchain bench design`: a whole design (search, full-contact checks, margin, verification) timed (issue 25).

The goal: 2000 candidate scenes of the paper's chain family (6-12 spheres, 600 us) in <= 60 s on the 2-core
machine, verification and margin included; on a Dask LocalCluster of 2 workers not slower.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from .common import Emit

#: The issue's goal [s] for a 2000-candidate design on 2 cores.
DESIGN_GOAL_S = 60.0
GOAL_BUDGET = 2000

#: The benchmark's target: an f/5 train of at least 0.3 m/s, elastic, from 6-12 chrome-steel spheres on acrylic.
TARGET = {
    "scene": "paper-6",
    "duration": 600.0e-6,
    "target": {"order": 5, "peak": {"min": 0.3}},
    "constraints": {"elastic": True, "max_tip_amplitude": 3.0e-6},
    "search": {"spheres": [6, 12], "tip_amplitude": [0.2e-6, 3.0e-6], "precompression": [0.006, 0.03]},
    "robustness": {"amplitude": 0.1, "precompression": 0.2},
}


def design_benchmark(budget: int = GOAL_BUDGET, workers: int | None = None, seed: int = 0, emit: Emit = print) -> dict:
    """Time one design of `budget` candidates (kernels compiled first, untimed), here and, with `workers`, on a
    Dask LocalCluster of that many workers (the same seed: the same candidates)."""
    import os

    from ...physics.scene import scene_source
    from ..design import design, parse_target
    from ..design.evaluate import evaluate_scenes

    target = parse_target(TARGET)
    evaluate_scenes([{**scene_source("paper-6"), "duration": 20e-6}])  # compile the batch kernel and the metrics
    runs = {}
    with tempfile.TemporaryDirectory() as folder:
        for label, w in [("this process (numba threads)", None)] + ([(f"Dask, {workers} workers", workers)]
                                                                     if workers else []):  # fmt: skip
            url = f"sqlite:///{Path(folder) / f'bench-{w}.db'}"
            started = time.perf_counter()
            result = design(target, budget=budget, seed=seed, study=url, round_size=100, workers=w)
            runs[label] = (time.perf_counter() - started, result)
    first = next(iter(runs.values()))[1]
    steps = sum(int(round(c.metrics.get("spheres", 0) or 0)) for c in first.candidates) * round(600e-6 / 1e-9)
    emit(f"A design of {budget} candidates (target: f/5, peak >= 0.3 m/s, elastic; 6-12 chrome-steel spheres on "
         f"acrylic, 600 us, tip 0.2-3 um, precompression 6-30 mN; margin +-10% / +-20%), seed {seed}, "
         f"{os.cpu_count()} cores, kernels compiled first; about {steps:.3g} sphere-steps.")  # fmt: skip
    emit("")
    emit("| where | total [s] | batch kernel + metrics [s] | sampler [s] | SQLite [s] | full contacts [s] "
         "| margin [s] | verification [s] | ns per sphere-step (batch + metrics) | found | goal |")  # fmt: skip
    emit("|---|---|---|---|---|---|---|---|---|---|---|")
    rows = {}
    for label, (total, r) in runs.items():
        t = r.timings
        per = t.get("search", 0.0) / steps * 1e9 if steps else float("nan")
        at_goal = total * GOAL_BUDGET / budget
        goal = f"<= {DESIGN_GOAL_S:g} s at {GOAL_BUDGET}: " + ("met" if at_goal <= DESIGN_GOAL_S else "not met")
        if budget != GOAL_BUDGET:
            goal += f" (extrapolated from {budget}: {at_goal:.0f} s)"
        emit(f"| {label} | {total:.1f} | {t.get('search', 0):.1f} | {t.get('sampler', 0):.1f} | "
             f"{t.get('storage', 0):.1f} | {t.get('full contacts', 0):.1f} | "
             f"{t.get('margin', 0):.1f} | {t.get('verification', 0):.1f} | {per:.2f} | "
             f"{'yes' if r.found else 'no: ' + str(r.binding)} | {goal} |")  # fmt: skip
        rows[label] = {"total": total, "found": r.found, "timings": dict(t)}
    emit("")
    if first.found:
        d = first.design
        emit(f"- the design: {d.params}, peak {d.peak:.3g} m/s, margin {first.margin.level:.0%} of the box")
    return rows
