"""`granchain bench pipeline`: `granchain run` (the node graph) against `granchain simulate`, `--rerun` and
`--foxglove` (no client connected)."""

from __future__ import annotations

import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from ...physics import load_scene
from .common import Emit

#: The goals of issue 16 for the node graph: in one process, run / simulate and run --rerun / run (paper-6, 600 us);
#: of issue 26: run --foxglove (a server, nobody connected) / run.
PIPELINE_GOALS = {"run": 1.3, "rerun": 1.2, "foxglove": 1.05}
#: The bench's Foxglove server: this machine only, a port the OS picks (never one a user's server holds).
BENCH_FOXGLOVE = {"host": "127.0.0.1", "port": 0}


def _side_by_side(first: Callable[[], object], second: Callable[[], object], repeats: int) -> dict:
    """Both after a warm-up, then `repeats` rounds timing one and the other in turn [s]: minima and per-round ratios."""
    first(), second()
    a, b, kept = [], [], []
    for _ in range(repeats):
        for times, fn in ((a, first), (b, second)):
            start = time.perf_counter()
            out = fn()
            times.append(time.perf_counter() - start)
        kept.append(out)
    ratios = [y / x for x, y in zip(a, b, strict=True)]
    return {"first_s": min(a), "second_s": min(b), "ratio": min(b) / min(a), "low": min(ratios), "high": max(ratios),
            "best_second": kept[int(np.argmin(b))]}  # fmt: skip


def pipeline(scene_name: str = "paper-6", repeats: int = 3, duration: float | None = None, emit: Emit = print) -> dict:
    """Wall time of `granchain run` (the node graph) against `granchain simulate` for one scene, and of `--rerun`.

    Two measurements, both in this one benchmark run, each after a warm-up, `repeats` rounds
    timing the two in turn: the two commands as a user types them (separate processes:
    imports, start-up, graph set-up and teardown included), and the two paths called in this
    process (the graph's own overhead over the solve). simulate's time includes its summary
    analysis, as the graph's includes its spectrum node. Then the graph with `--rerun FILE.rrd`
    against the same graph without, the same two ways, and with `--foxglove` (its server up,
    no client connected) likewise. Prints minimum times, the ratio of the
    minima and the lowest and highest ratio of a single round, against `PIPELINE_GOALS`, and
    where the fastest in-process run spent its time (`RunResult.phases`).
    """
    import subprocess
    import sys

    from ...analysis.summary import summarize
    from ...nodes.graph import run_graph
    from ...physics import simulate

    overrides = {"duration": duration} if duration else {}
    scene = load_scene(scene_name, overrides)
    extra = [f"--set=duration={duration!r}"] if duration else []

    def command(name: str, *options: str) -> Callable[[], None]:
        argv = [sys.executable, "-m", "granchain_ros.cli", name, scene_name, *extra, *options]  # noqa: S603
        return lambda: subprocess.run(argv, check=True, capture_output=True)

    def run_simulate() -> None:
        r = simulate(scene)
        summarize(r.t, r.v, r.horn_v, scene)

    def graph(**options: object) -> Callable[[], object]:
        def run() -> object:
            result = run_graph(scene, **options)
            if result.errors or any(result.gaps.values()):
                raise RuntimeError(f"the graph reported {result.errors or result.gaps}")
            return result

        return run

    with tempfile.TemporaryDirectory() as folder:
        rrd = str(Path(folder) / "bench.rrd")
        rows = {
            "commands (separate processes)": _side_by_side(command("simulate"), command("run"), repeats),
            "in one process": _side_by_side(run_simulate, graph(), repeats),
        }
        cost = {
            "commands (separate processes)": _side_by_side(command("run"), command("run", f"--rerun={rrd}"), repeats),
            "in one process": _side_by_side(graph(), graph(rerun={"rrd": rrd}), repeats),
        }
        fox = "--foxglove=127.0.0.1:0"
        foxglove = {
            "commands (separate processes)": _side_by_side(command("run"), command("run", fox), repeats),
            "in one process": _side_by_side(graph(), graph(foxglove=dict(BENCH_FOXGLOVE)), repeats),
        }

    def spread(row: dict) -> str:
        return f"{row['ratio']:.2f} ({row['low']:.2f}-{row['high']:.2f})"

    emit(f"{scene.name}, {scene.duration * 1e6:.0f} us simulated; {repeats} rounds after a warm-up, each timing the "
         "two in turn: minimum times, the ratio of the minima and in brackets the lowest and highest ratio of one "
         "round.")  # fmt: skip
    for header, table, goal_key in (("| | simulate [s] | run [s] | run / simulate | goal |", rows, "run"),
                                    ("| | run [s] | run --rerun [s] | rerun / run | goal |", cost, "rerun"),
                                    ("| | run [s] | run --foxglove, no client [s] | foxglove / run | goal |", foxglove,
                                     "foxglove")):  # fmt: skip
        emit("")
        emit(header)
        emit("|---|---|---|---|---|")
        for label, row in table.items():
            goal = f"<= {PIPELINE_GOALS[goal_key]}" if label == "in one process" else ""
            emit(f"| {label} | {row['first_s']:.3f} | {row['second_s']:.3f} | {spread(row)} | {goal} |")
    phases = rows["in one process"]["best_second"].phases
    emit("")
    emit("The fastest in-process run: " + ", ".join(f"{name} {seconds * 1e3:.0f} ms" for name, seconds in
         phases.items()) + " (start: nodes made and taken through their transitions, up to the fire; run: to the "
         "last block and the spectrum; end: draining and teardown).")  # fmt: skip
    for row in (*rows.values(), *cost.values(), *foxglove.values()):
        row.pop("best_second")
    return {"graph": rows, "rerun": cost, "foxglove": foxglove, "phases": phases}
