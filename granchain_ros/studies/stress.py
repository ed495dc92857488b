"""The hard cases of the stress suite: each runs a scene and returns what it measured.

`tests/studies/test_stress.py` holds these figures to their bounds; `granchain bench stress` prints
them as the table in docs/stability.md (`--markdown docs/stability.md` rewrites it there).
"""

from __future__ import annotations

import resource
from collections.abc import Callable

import numpy as np

from ..analysis.energy import energy_balance, mechanical_energy
from ..physics import Solver, chain_constants, iter_blocks, load_scene, simulate
from ..physics.contact import overlaps
from ..physics.scene import Scene

#: The integrators every case runs with, at their everyday settings.
FAST_METHODS: list[tuple[str, float]] = [("verlet", 1e-9), ("rk4", 1e-9), ("dopri5", 1e-8), ("dop853", 1e-8)]
ALL_METHODS: list[tuple[str, float]] = [*FAST_METHODS, ("scipy_dop853", 1e-8), ("scipy_lsoda", 1e-8),
                                        ("scipy_radau", 1e-6)]  # fmt: skip
UNDAMPED = {"effects": [], "damping": None, "precompression": None, "horn.q_factor": None}


def balance_error(scene: Scene, r) -> float:  # noqa: ANN001
    """max |work - energy change - dissipation| / work of a run."""
    b = energy_balance(r.t, r.u, r.v, r.horn_u, r.horn_v, chain_constants(scene))
    return float(np.abs(b.residual).max() / abs(b.work[-1]))


def sonic_vacuum(method: str, setting: float) -> dict:
    """Zero precompression, the tip at 3 um from the first cycle (no resonance build-up): spheres
    separate and re-collide all the time."""
    scene = load_scene("paper-6", {"effects": ["contact_damping"], "precompression": None, "horn.q_factor": None,
                                   "horn.drive.amplitude": 3e-6, "duration": 60e-6, "output.every": 1})  # fmt: skip
    r = simulate(scene, Solver.at(method, setting, scene.output_interval))
    return {
        "finite": bool(np.isfinite(r.v).all() and np.isfinite(r.u).all()),
        "open_fraction": float((overlaps(r.u, r.horn_u, chain_constants(scene)) <= 0).mean()),
        "peak_velocity": float(np.abs(r.v).max()),
        "balance_error": balance_error(scene, r),
    }


def clatter(method: str, setting: float) -> dict:
    """An undamped chain rattling after a short hard burst: contacts open and close at tiny overlaps."""
    scene = load_scene("paper-10", {**UNDAMPED, "horn.drive.cycles": 4, "horn.drive.amplitude": 3e-6,
                                    "duration": 1e-3, "output.every": 2})  # fmt: skip
    r = simulate(scene, Solver.at(method, setting, scene.output_interval))
    c = chain_constants(scene)
    d = overlaps(r.u, r.horn_u, c)
    closed = d > 0
    energy = mechanical_energy(r.u, r.v, r.horn_u, c)
    after = energy[r.t > scene.drive.duration + 1e-6]
    return {
        "finite": bool(np.isfinite(energy).all()),
        "contact_changes": int(np.count_nonzero(closed[1:] != closed[:-1])),
        "smallest_overlap": float(d[closed].min()),
        "energy_spread": float((after.max() - after.min()) / after.mean()),
    }


def wall_stiffness(method: str, setting: float, modulus: float) -> dict:
    """The far wall from a soft polymer (0.5 GPa) to tungsten carbide (400 GPa)."""
    scene = load_scene("paper-6", {"wall.material": None, "wall.youngs_modulus": modulus, "wall.poisson_ratio": 0.3,
                                   "duration": 80e-6, "output.every": 1})  # fmt: skip
    r = simulate(scene, Solver.at(method, setting, scene.output_interval))
    return {"finite": bool(np.isfinite(r.v).all()), "balance_error": balance_error(scene, r)}


def few_spheres(method: str, setting: float, spheres: int) -> dict:
    scene = load_scene("paper-3", {"chain.spheres": spheres, "duration": 100e-6, "output.every": 1})
    r = simulate(scene, Solver.at(method, setting, scene.output_interval))
    return {"finite": bool(np.isfinite(r.v).all()), "spheres": r.v.shape[1], "balance_error": balance_error(scene, r)}


def drive_frequency(method: str, setting: float, frequency: float) -> dict:
    """One cycle at 1 kHz (a millisecond) or at 2 MHz (half a microsecond)."""
    low = frequency < 1e5
    scene = load_scene("paper-6", {"horn.drive.frequency": frequency, "horn.drive.cycles": 1,
                                   "duration": 1.2e-3 if low else 20e-6,
                                   "horn.drive.amplitude": 1e-6 if low else 2e-8})  # fmt: skip
    r = simulate(scene, Solver.at(method, setting, scene.output_interval))
    return {"finite": bool(np.isfinite(r.v).all()), "peak_velocity": float(np.abs(r.v).max())}


def long_chain() -> dict:
    """10,000 spheres for 2e6 steps: finite, and no memory growth after the first blocks."""
    scene = load_scene("paper-6", {"chain.spheres": 10_000, "duration": 2e-3, "output.every": 100_000})
    rss, finite = [], True
    for i, block in enumerate(iter_blocks(scene)):
        finite &= bool(np.isfinite(block.v).all())
        if i % 5 == 0:
            rss.append(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)
    return {"finite": finite, "steps": scene.time_grid().steps, "rss_growth_mib": (rss[-1] - rss[1]) / 1024}


def long_energy(method: str, setting: float) -> dict:
    """No damping for 10^7 steps of 1 ns: the energy's spread and its drift from the first to the last tenth."""
    scene = load_scene("paper-6", {**UNDAMPED, "effects": ["precompression"], "precompression": 0.012,
                                   "horn.drive.cycles": 5, "duration": 1e-2, "output.every": 1000})  # fmt: skip
    r = simulate(scene, Solver.at(method, setting, scene.output_interval))
    energy = mechanical_energy(r.u, r.v, r.horn_u, chain_constants(scene))
    after = energy[r.t > scene.drive.duration + 1e-6]
    tenth = len(after) // 10
    drift = (after[-tenth:].mean() - after[:tenth].mean()) / after[:tenth].mean()
    return {
        "finite": bool(np.isfinite(energy).all()),
        "energy_spread": float((after.max() - after.min()) / after.mean()),
        "drift": float(drift),
        "drift_per_second": float(drift / (r.t[-1] - scene.drive.duration)),
    }


def horn_yield(method: str, setting: float) -> dict:
    """plasticity with the tip at 3 um from the first cycle: the horn face and the contacts behind it yield."""
    scene = load_scene("paper-6", {"effects": ["contact_damping", "precompression", "plasticity"],
                                   "horn.q_factor": None, "horn.drive.amplitude": 3e-6, "duration": 40e-6,
                                   "output.every": 1})  # fmt: skip
    r = simulate(scene, Solver.at(method, setting, scene.output_interval))
    b = energy_balance(r.t, r.u, r.v, r.horn_u, r.horn_v, chain_constants(scene))
    residual_overlap = residual_overlaps(scene, r)
    return {
        "finite": bool(np.isfinite(r.v).all() and np.isfinite(r.u).all()),
        "horn_residual_overlap": float(residual_overlap[0]),  # m: the horn face has yielded
        "plastic_share": float(b.plastic[-1] / b.work[-1]),
        "balance_error": float(np.abs(b.residual).max() / abs(b.work[-1])),
    }


def residual_overlaps(scene: Scene, r) -> np.ndarray:  # noqa: ANN001
    """delta_p [m] of the N+1 contacts at the end of a run, from its output (analysis.energy's sampled history)."""
    from ..physics.contact import RESIDUAL_OVERLAP
    from ..physics.model import EffectSet, sampled_forces

    chain = chain_constants(scene).arrays()
    count, n = r.u.shape
    sampled_forces(EffectSet.of(scene).code, np.ascontiguousarray(r.u), np.ascontiguousarray(r.v),
                   np.ascontiguousarray(r.horn_u), np.ascontiguousarray(r.horn_v), chain,
                   np.empty((count, n + 1)))  # fmt: skip
    # (The forces move the history sample by sample; only the history is kept.)
    return chain.plastic[RESIDUAL_OVERLAP].copy()


def holder_stop(method: str, setting: float) -> dict:
    """A holder drag c = 5 m / T (T the drive period): after a 2-cycle burst the chain stops within a period."""
    base = load_scene("paper-6")
    period = 1.0 / base.drive.frequency
    drag = 5.0 * chain_constants(base).mass / period  # N s/m: e^-5 of the velocity in one period
    scene = load_scene("paper-6", {"effects": ["contact_damping", "precompression", "holder_friction"],
                                   "horn.q_factor": None, "holder.drag": drag, "horn.drive.cycles": 2,
                                   "duration": 2 * period + 3 * period, "output.every": 1})  # fmt: skip
    r = simulate(scene, Solver.at(method, setting, scene.output_interval))
    late = r.t > scene.drive.duration + period
    return {
        "finite": bool(np.isfinite(r.v).all()),
        "stopped_ratio": float(np.abs(r.v[late]).max() / np.abs(r.v).max()),
        "balance_error": balance_error(scene, r),
    }


def holder_friction_slow(method: str, setting: float) -> dict:
    """Coulomb friction of the holder (1 mN, v_r = 0.1 mm/s) under one cycle of a 1 kHz drive at 1 um."""
    scene = load_scene("paper-6", {"effects": ["contact_damping", "precompression", "holder_friction"],
                                   "horn.q_factor": None, "holder.friction": 1e-3, "horn.drive.frequency": 1e3,
                                   "horn.drive.cycles": 1, "horn.drive.amplitude": 1e-6, "duration": 1.2e-3,
                                   "output.every": 10})  # fmt: skip
    r = simulate(scene, Solver.at(method, setting, scene.output_interval))
    b = energy_balance(r.t, r.u, r.v, r.horn_u, r.horn_v, chain_constants(scene))
    return {
        "finite": bool(np.isfinite(r.v).all()),
        "peak_velocity": float(np.abs(r.v).max()),
        "holder_share": float(b.holder[-1] / b.work[-1]),
    }


def table(hard: bool = False, emit: Callable[[str], None] = print) -> list[tuple[str, str, dict]]:
    """Run the cases and write case, integrator, result and the measured figures as a Markdown table."""
    cases: list[tuple[str, Callable[[str, float], dict], list[tuple[str, float]]]] = [
        ("sonic vacuum, 3 um, F0 = 0", sonic_vacuum, ALL_METHODS),
        ("clatter after the burst", clatter, FAST_METHODS),
        ("wall 0.5 GPa", lambda m, s: wall_stiffness(m, s, 0.5e9), FAST_METHODS),
        ("wall 400 GPa", lambda m, s: wall_stiffness(m, s, 400e9), FAST_METHODS),
        ("one sphere", lambda m, s: few_spheres(m, s, 1), FAST_METHODS),
        ("two spheres", lambda m, s: few_spheres(m, s, 2), FAST_METHODS),
        ("drive 1 kHz", lambda m, s: drive_frequency(m, s, 1e3), FAST_METHODS),
        ("drive 2 MHz", lambda m, s: drive_frequency(m, s, 2e6), FAST_METHODS),
        ("plasticity: yield at the horn face, 3 um", horn_yield, FAST_METHODS),
        ("holder drag stopping the chain in a period", holder_stop, FAST_METHODS),
        ("holder friction, 1 kHz drive", holder_friction_slow, FAST_METHODS),
    ]
    if hard:
        cases.append(("no damping, 10^7 steps", long_energy, FAST_METHODS))
    rows = []
    emit("| case | integrator | result | measured |")
    emit("|---|---|---|---|")
    for label, case, methods in cases:
        for method, setting in methods:
            figures = case(method, setting)
            rows.append((label, method, figures))
            shown = ", ".join(f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}" for k, v in figures.items()
                              if k != "finite")  # fmt: skip
            emit(f"| {label} | {method} | {'finite' if figures['finite'] else 'NON-FINITE'} | {shown} |")
    if hard:
        figures = long_chain()
        rows.append(("10,000 spheres", "verlet", figures))
        result = "finite" if figures["finite"] else "NON-FINITE"
        emit(f"| 10,000 spheres, {figures['steps']} steps | verlet | {result} "
             f"| peak memory growth {figures['rss_growth_mib']:.1f} MiB |")  # fmt: skip
    return rows
