"""`granchain bench effects`: ns per step of the Verlet kernel for each effect set."""

from __future__ import annotations

from ...physics import ChainStepper, load_scene
from ...physics.scene import Scene
from ...physics.simulate import horn_steps
from .common import Emit, best_time


def effects(scene_name: str, repeats: int = 5, emit: Emit = print) -> list[dict]:
    """Cost per step of the Verlet kernel for each effect set: effects not called for cost nothing."""
    from ...physics.model import KERNEL_EFFECTS

    base = load_scene(scene_name)
    steps = 400_000
    hu, hv = horn_steps(base.horn().tip_motion, base.time_grid().dt, 1, steps)
    rows = []
    emit(f"{base.name}, {base.spheres} spheres: ns per step of the Verlet kernel (no output), minimum of {repeats}.")
    emit("")
    emit("| effects | ns per step | x the bare kernel |")
    emit("|---|---|---|")
    # None, each effect alone, the paper's pair, the pair with each effect beyond the paper, and all of them
    # (each set is a kernel of its own to compile: the 2^5 combinations would take minutes to compile).
    paper = ("contact_damping", "precompression")
    sets = list(dict.fromkeys([frozenset(), *(frozenset([e]) for e in KERNEL_EFFECTS), frozenset(paper),
                               *(frozenset([*paper, e]) for e in KERNEL_EFFECTS if e not in paper),
                               frozenset(KERNEL_EFFECTS)]))  # fmt: skip
    for effect_set in sets:
        overrides = {"effects": sorted(effect_set), "damping": None, "precompression": None, "horn.q_factor": None,
                     "output.every": 10_000_000}  # fmt: skip
        if "holder_friction" in effect_set:  # a drag and a friction: both terms priced
            overrides |= {"holder.drag": 0.01, "holder.friction": 1e-4}
        scene = load_scene(scene_name, overrides)

        def run(scene: Scene = scene) -> None:
            stepper = ChainStepper(scene)
            stepper.start(0.0, 0.0)
            stepper.advance(hu, hv)

        ns = best_time(run, repeats) / steps * 1e9
        rows.append({"effects": sorted(effect_set), "ns_per_step": ns})
    plain = rows[0]["ns_per_step"]
    for row in rows:
        label = " + ".join(row["effects"]) or "(none)"
        emit(f"| {label} | {row['ns_per_step']:.2f} | {row['ns_per_step'] / plain:.2f} |")
    return rows
