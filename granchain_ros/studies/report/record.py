"""What a table of the report was computed from: scene, method, step, output interval, granchain's version."""

from __future__ import annotations

import subprocess
from functools import cache
from pathlib import Path

from ... import __version__
from ...physics import Scene


@cache
def version() -> str:
    """granchain's version and, in a git checkout, its commit (with '+changes' when the tree differs from it)."""
    root = Path(__file__).resolve().parents[3]
    try:
        git = ["git", "-C", str(root)]
        commit = subprocess.run([*git, "rev-parse", "--short=10", "HEAD"], capture_output=True, text=True, timeout=10,
                                check=True).stdout.strip()  # fmt: skip
        dirty = subprocess.run([*git, "status", "--porcelain", "--untracked-files=no", "--", "granchain_ros"],
                               capture_output=True, text=True, timeout=10, check=True).stdout  # fmt: skip
    except (OSError, subprocess.SubprocessError):
        return f"granchain {__version__}"
    return f"granchain {__version__} (commit {commit}{'+changes' if dirty.strip() else ''})"


def inputs_line(scenes: str, scene: Scene, keys: str = "") -> str:
    """'Inputs: scenes ..., verlet dt 1 ns, damping velocity predicted, output every 10 ns; granchain ...'."""
    solver = scene.default_solver
    step = f"dt {solver.dt * 1e9:g} ns" if solver.fixed_step else f"rtol {solver.rtol:g}"
    damping = f", damping velocity {solver.damping_velocity}" if solver.method == "verlet" else ""
    return (
        f"Inputs: {scenes}{f' ({keys})' if keys else ''}; {solver.method}, {step}{damping}, output every "
        f"{scene.output_interval * 1e9:g} ns, {scene.duration * 1e6:g} us; {version()}."
    )
