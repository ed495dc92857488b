"""`granchain bench compile`: what numba's compilation costs, the first call against the cached one.

For each method, in child processes that share one fresh, empty NUMBA_CACHE_DIR (so nothing is compiled
before, and nothing of the parent's process is reused): the first `simulate` of the scene with its own
effects (every kernel it needs compiled and written to the cache), the same call in a new process (every
kernel read from the cache), then one more effect set in a new process (what each further effect set adds:
only the effect-dependent functions compile again). The times are of the `simulate` call alone (imports
apart); `granchain simulate` end to end with every kernel cached is timed beside them.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence

#: What the child runs: one `simulate` of SCENE with METHOD and the overrides, printing its wall time [s].
_CHILD = """
import json, sys, time
from granchain_ros.physics import Solver, load_scene, simulate
scene = load_scene(sys.argv[1], json.loads(sys.argv[2]))
method = sys.argv[3]
solver = Solver.at(method, 1e-9 if method in ("verlet", "rk4") else 1e-8, scene.output_interval)
start = time.perf_counter()
simulate(scene, solver)
print(time.perf_counter() - start)
"""
#: The methods timed (scipy's run on the compiled right-hand side, which compiles once for all of them).
TIMED_METHODS: tuple[str, ...] = ("verlet", "rk4", "dopri5", "dop853", "scipy_dop853")
#: The further effect set each method compiles after the scene's own: plasticity and the holder on top.
FURTHER = {"effects": ["contact_damping", "precompression", "horn_resonance", "plasticity", "holder_friction"],
           "holder.drag": 0.01}  # fmt: skip
#: The scene with no kernel effect at all (no damping, no precompression): the bare Hertz chain.
BARE = {"effects": ["horn_resonance"], "damping": None, "precompression": None}


def _child(scene: str, overrides: dict, method: str, cache: str) -> float:
    env = {**os.environ, "NUMBA_CACHE_DIR": cache}
    done = subprocess.run([sys.executable, "-c", _CHILD, scene, json.dumps(overrides), method], env=env,
                          capture_output=True, text=True, check=False)  # fmt: skip
    if done.returncode != 0:
        raise RuntimeError(f"bench compile: {method} on {scene} failed: {done.stderr.strip().splitlines()[-1:]}")
    return float(done.stdout.strip().splitlines()[-1])


def _end_to_end(scene: str, cache: str) -> float:
    """Wall time [s] of `granchain simulate SCENE --set duration=2e-5` (imports included), kernels cached."""
    env = {**os.environ, "NUMBA_CACHE_DIR": cache}
    command = [sys.executable, "-m", "granchain_ros.cli", "simulate", scene, "--set", "duration=2e-5"]
    start = time.perf_counter()
    subprocess.run(command, env=env, capture_output=True, check=True)
    return time.perf_counter() - start


#: The issue's goals [s] (28): the first call on a fresh cache per method, and what each further effect set adds.
FIRST_CALL_GOAL = {"verlet": 3.0, "rk4": 8.0, "dopri5": 8.0, "dop853": 8.0}
FURTHER_GOAL = 4.0


def _cell(values: list[float], signed: bool = False) -> str:
    """The minimum of the rounds, and with more than one round their range in brackets."""
    form = "{:+.2f}" if signed else "{:.2f}"
    best = form.format(min(values))
    return best if len(values) == 1 else f"{best} ({min(values):.2f}-{max(values):.2f})"


def _goal(method: str, first: float, further: float) -> str:
    words = []
    if method in FIRST_CALL_GOAL:
        goal = FIRST_CALL_GOAL[method]
        words.append(f"first <= {goal:g} s: " + ("met" if first <= goal else "missed"))
    words.append(f"further <= {FURTHER_GOAL:g} s: " + ("met" if further <= FURTHER_GOAL else "missed"))
    return "; ".join(words)


def compile_times(scene: str = "paper-6", duration: float = 20e-6, methods: Sequence[str] = TIMED_METHODS,
                  repeats: int = 3, emit: Callable[[str], None] = print) -> list[dict]:  # fmt: skip
    """First call (fresh cache), cached call and a further effect set, per method, with no-effect rows beside; each
    measured `repeats` times, every round in a fresh cache (the minimum is the figure, the range the spread)."""
    base = {"duration": duration}
    emit(f"{scene}, {duration * 1e6:g} us: wall time of the `simulate` call [s] in a child process, each method with "
         f"a fresh, empty NUMBA_CACHE_DIR of its own; the minimum of {repeats} rounds (a fresh cache each), their "
         "range in brackets.")  # fmt: skip
    emit("")
    emit("| method | effects | first call (compiles) | cached call | + a further effect set (compiles) | goal |")
    emit("|---|---|---|---|---|---|")
    rows = []
    for method in methods:
        for label, overrides in (("the scene's", base), ("none", {**base, **BARE})):
            firsts, cacheds, furthers = [], [], []
            for _ in range(repeats):
                with tempfile.TemporaryDirectory(prefix="granchain-compile-") as cache:
                    firsts.append(_child(scene, overrides, method, cache))
                    cacheds.append(_child(scene, overrides, method, cache))
                    furthers.append(_child(scene, {**base, **FURTHER}, method, cache) - cacheds[-1])
            first, cached, further = min(firsts), min(cacheds), min(furthers)
            rows.append({"method": method, "effects": label, "first": first, "cached": cached, "further": further,
                         "first_rounds": firsts, "further_rounds": furthers})  # fmt: skip
            goal = _goal(method, first, further) if label == "the scene's" else ""
            emit(f"| {method} | {label} | {_cell(firsts)} | {_cell(cacheds)} | {_cell(furthers, True)} | {goal} |")
    with tempfile.TemporaryDirectory(prefix="granchain-compile-") as cache:
        _child(scene, base, "verlet", cache)
        end_to_end = min(_end_to_end(scene, cache) for _ in range(3))
    emit("")
    emit(f"`granchain simulate {scene} --set duration=2e-5` end to end with its kernels cached (imports included, "
         f"minimum of 3): {end_to_end:.2f} s (goal <= 1.0 s: {'met' if end_to_end <= 1.0 else 'missed'}).")  # fmt: skip
    rows.append({"method": "granchain simulate", "effects": "the scene's", "end_to_end": end_to_end})
    return rows
