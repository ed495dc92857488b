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


def compile_times(scene: str = "paper-6", duration: float = 20e-6, methods: Sequence[str] = TIMED_METHODS,
                  emit: Callable[[str], None] = print) -> list[dict]:  # fmt: skip
    """First call (fresh cache), cached call and a further effect set, per method, with no-effect rows beside."""
    base = {"duration": duration}
    emit(f"{scene}, {duration * 1e6:g} us: wall time of the `simulate` call [s] in a child process, each method with "
         "a fresh, empty NUMBA_CACHE_DIR of its own.")  # fmt: skip
    emit("")
    emit("| method | effects | first call (compiles) | cached call | + a further effect set (compiles) |")
    emit("|---|---|---|---|---|")
    rows = []
    for method in methods:
        for label, overrides in (("the scene's", base), ("none", {**base, **BARE})):
            with tempfile.TemporaryDirectory(prefix="granchain-compile-") as cache:
                first = _child(scene, overrides, method, cache)
                cached = _child(scene, overrides, method, cache)
                further = _child(scene, {**base, **FURTHER}, method, cache) - cached
            rows.append({"method": method, "effects": label, "first": first, "cached": cached, "further": further})
            emit(f"| {method} | {label} | {first:.2f} | {cached:.2f} | {further:+.2f} |")
    with tempfile.TemporaryDirectory(prefix="granchain-compile-") as cache:
        _child(scene, base, "verlet", cache)
        end_to_end = min(_end_to_end(scene, cache) for _ in range(3))
    emit("")
    emit(f"`granchain simulate {scene} --set duration=2e-5` end to end with its kernels cached (imports included, "
         f"minimum of 3): {end_to_end:.2f} s.")  # fmt: skip
    rows.append({"method": "granchain simulate", "effects": "the scene's", "end_to_end": end_to_end})
    return rows
