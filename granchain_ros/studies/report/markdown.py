"""Markdown over results: the regime map's table and legend, the effect-set table and answer, the readings'
texts. Each function formats what a study computed; none runs anything."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from ...analysis.periodicity import SUSTAINED_CYCLES, SUSTAINED_MAX_ORDER, SUSTAINED_THRESHOLD
from .checks_markdown import yield_text
from .effect_sets import EffectSet
from .paper import PAPER
from .paper_drive import CONTACTS, PaperDrive, PaperDriveStudy
from .regime import REGIME_CHECKS, RegimeMap, axes_of, order_grid


def span(lo: float, hi: float) -> str:
    return f"{lo * 1e6:.2g}" if lo == hi else f"{lo * 1e6:.2g}-{hi * 1e6:.2g}"


def regime_table(result: RegimeMap) -> str:
    """Markdown: tip amplitude down, spheres across; each cell 'k / s': the locking order after the 20-cycle
    burst and the sustained order under the 60-cycle drive ('-': none); 'k*': a check changes k (fragile)."""
    spheres, amplitudes = axes_of(result.rows)
    k, s = order_grid(result.rows, "locking_order"), order_grid(result.sustained, "sustained_order")
    fragile = result.fragile()

    def cell(x: float) -> str:
        return "-" if np.isnan(x) else f"{int(x)}"

    lines = ["| tip amplitude [um] \\ N | " + " | ".join(str(n) for n in spheres) + " |",
             "|---|" + "---|" * len(spheres)]  # fmt: skip
    for j, a in enumerate(amplitudes):
        cells = [f"{cell(k[i, j])}{'*' if (n, a) in fragile else ''} / {cell(s[i, j]) if s.shape == k.shape else '?'}"
                 for i, n in enumerate(spheres)]  # fmt: skip
        lines.append(f"| {a * 1e6:.3g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def regime_summary(result: RegimeMap) -> str:
    """One line: what the map cost."""
    where = f"{result.workers} local workers" if result.workers else "the Dask workers (one per core by default)"
    frequency = next((r["drive_frequency"] for r in result.rows if r.get("drive_frequency")), 73e3)
    total = len(result.rows) + len(result.sustained)
    if result.ran < total:
        cost = (
            f"{result.ran} of them were run by this call ({result.seconds:.0f} s), the other {total - result.ran} "
            "read back from the Parquet files of an earlier run; the cost of a full run: `seconds` per row there"
        )
    else:
        cost = f"took {result.seconds:.0f} s on {where}, the sweeps' Dask start-up included"
    return (f"{len(result.rows)} scenes of a 20-cycle burst (600 us) and {len(result.sustained)} of a "
            f"{SUSTAINED_CYCLES}-cycle drive ({SUSTAINED_CYCLES / frequency * 1e6:.0f} us): {cost}.")  # fmt: skip


def excess_text(found: Mapping[str, tuple[float, float, str]]) -> str:
    if not found:
        return "none"
    return ", ".join(f"{label} {p / onset:.2f}x" for label in CONTACTS if label in found
                     for p, onset, _ in [found[label]])  # fmt: skip


def order_text(metrics: Mapping[str, Any]) -> str:
    """'f/k' when locked, else what each reading says."""
    k = metrics["locking_order"]
    if k:
        return f"f/{k}"
    spec, imp = metrics["spectral_order"], metrics["impulse_order"]
    return (f"not locked (spectrum {f'f/{spec}' if spec else 'none'}, "
            f"impulses {f'every {imp} T' if imp else 'irregular'})")  # fmt: skip


def line_text(metrics: Mapping[str, Any]) -> str:
    f, line = metrics["drive_frequency"], metrics["lowest_line"]
    return f"{line / 1e3:.2f} kHz = f/{f / line:.2f}" if np.isfinite(line) and line > 0 else "none"


def reproduces_text(r: PaperDrive) -> str:
    """'yes (robust)', 'yes (fragile: check: order; ...)', 'no', 'no (fragile: ...)' or '... (unchecked)'."""
    answer = "yes" if r.reproduces else "no"
    if r.sensitivity is None:
        return f"{answer} (unchecked)"
    if r.sensitivity.robust:
        return f"{answer} (robust)" if r.reproduces else answer
    return f"{answer} (fragile: {'; '.join(r.sensitivity.flips())})"


def effect_set_table(study: PaperDriveStudy) -> list[str]:
    """Markdown: one row per effect set and chain at the paper's drive."""
    lines = [
        "| effect set | keys | N | tip amplitude | sphere-1 peak (target) | lowest line | order (paper) | impulses "
        "| impulse period (paper) | sustained, 60 cycles | yield excess | reproduces |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in study.results:
        m, s = r.metrics, r.search
        period = m["impulse_period"]
        k_s, rho = r.sustained
        flag = "" if s.converged else " (target not reached)"
        lines.append(
            f"| {r.effect_set.name} | {r.effect_set.keys()} | {r.spheres} | {s.amplitude * 1e6:.4g} um{flag} "
            f"| {s.peak:.4f} m/s ({s.target:.4f}) | {line_text(m)} | {order_text(m)} (f/{r.k}) "
            f"| {m['impulse_count']} "
            f"| {period * 1e6:.1f} us ({PAPER[r.spheres]['period'] * 1e6:.0f} us) "
            f"| {f'k = {k_s}' if k_s else 'none'} (rho {rho:.2f}) "
            f"| {yield_text(r.plastic_yield) if r.scene.has('plasticity') else excess_text(r.yields)} "
            f"| {reproduces_text(r)} |"
        )
    return lines


def effect_set_answer(study: PaperDriveStudy) -> list[str]:
    """The plain answer: which effect sets reproduce f/2, f/3, f/4 at the paper's drive, else what comes closest."""
    lines = []
    for n, spec in PAPER.items():
        robust, fragile = study.reproducing(n, robust=True), study.reproducing(n, robust=False)
        unchecked = [r for r in fragile if r.sensitivity is None]
        if unchecked:
            names = "; ".join(f"{r.effect_set.name} ({r.search.amplitude * 1e6:.3g} um)" for r in unchecked)
            lines.append(f"- {n} spheres: f/{spec['k']} at the paper's drive with {names} (not checked).")
            continue
        if robust or fragile:
            names = "; ".join(f"{r.effect_set.name} ({r.search.amplitude * 1e6:.3g} um)" for r in robust) or "none"
            weak = "; ".join(f"{r.effect_set.name} ({r.search.amplitude * 1e6:.3g} um; flips with "
                             f"{', '.join(x.split(':')[0] for x in r.sensitivity.flips())})"
                             for r in fragile if r.sensitivity is not None)  # fmt: skip
            lead = f"- {n} spheres: f/{spec['k']} at the paper's drive"
            head = f"{lead}, robust under every check, with {names}" if robust else f"{lead}, robust with no set"
            lines.append(head + (f"; fragile (flipped by a check) with {weak}" if weak else "") + ".")
            continue
        best = study.closest(n)
        m = best.metrics
        lines.append(
            f"- {n} spheres: no effect set gives f/{spec['k']} at the paper's drive. Closest: "
            f"{best.effect_set.name} (keys: {best.effect_set.keys()}; tip amplitude "
            f"{best.search.amplitude * 1e6:.3g} um), which gives {order_text(m)}: lowest line {line_text(m)}, "
            f"impulses every {m['impulse_period'] * 1e6:.1f} us (the paper: {spec['period'] * 1e6:.0f} us)."
        )
    return lines


def fragility_lines(result: RegimeMap) -> list[str]:
    """What the map's checks found: the cells marked * (fragile), those of the paper's chains named."""
    if not result.checks:
        return ["The map's cells were not put to the checks (no cell is marked fragile)."]
    fragile = result.fragile()
    names = ", ".join(name for name, _, _ in REGIME_CHECKS if name in result.checks)
    lines = [f"'*': fragile, the locking order after the burst changes under one of {len(result.checks)} checks "
             f"({names}; the 20-cycle burst only: a subset of \"How robust\", for cost: one sweep of "
             f"{sum(len(v) for v in result.checks.values())} rows, {result.checks_ran} of them run by this call). "
             f"{len(fragile)} of {len(result.rows)} cells are fragile."]  # fmt: skip
    for n, spec in PAPER.items():
        cells = sorted((a, why) for (m, a), why in fragile.items() if m == n)
        locked = [(a, why) for a, why in cells
                  if any(r["chain.spheres"] == n and r["horn.drive.amplitude"] == a
                         and r.get("locking_order") == spec["k"] for r in result.rows)]  # fmt: skip
        if cells:
            text = "; ".join(f"{a * 1e6:.3g} um ({', '.join(why)})" for a, why in locked) or "none of them"
            lines.append(f"- {n} spheres: {len(cells)} fragile cells; of the cells locked at f/{spec['k']}: {text}.")
    return lines


def regime_markdown(result: RegimeMap, effect_set: EffectSet, stem: str) -> str:
    """out/STEM.md of a regime map: its legend, its table and what it cost."""
    legend = (f"Regime map of {effect_set.name} ({effect_set.keys()}): in each cell the locking order k after a "
              "20-cycle burst (a transient impulse train of period k/f: lowest line at f/k and impulses every k "
              f"periods) / the sustained order under a {SUSTAINED_CYCLES}-cycle drive (the smallest k <= "
              f"{SUSTAINED_MAX_ORDER} whose residual rho_k is below {SUSTAINED_THRESHOLD:g}); '-': none. "
              f"Rows: {stem}.parquet, {stem}_sustained.parquet.")  # fmt: skip
    fragility = "\n".join(fragility_lines(result))
    return f"{legend}\n\n{regime_table(result)}\n\n{regime_summary(result)}\n{result.inputs}\n\n{fragility}\n"


def floor_text(regime: RegimeMap) -> str:
    """What the weakest drive of the map gives: the floor of the residual."""
    ok = [r for r in regime.sustained if r.get("status") == "ok" and r.get("sustained_residual") is not None]
    if not ok:
        return "no sustained rows"
    lowest = min(r["horn.drive.amplitude"] for r in ok)
    floor = max(r["sustained_residual"] for r in ok if r["horn.drive.amplitude"] == lowest)
    return f"the weakest drive, {lowest * 1e6:.3g} um, gives rho_1 <= {floor:.1e} for every N"


def sustained_distribution(regime: RegimeMap) -> list[str]:
    """How the sustained residuals of the map spread (so the threshold's choice can be judged)."""
    rho = np.array([r["sustained_residual"] for r in regime.sustained
                    if r.get("status") == "ok" and r.get("sustained_residual") is not None])  # fmt: skip
    rho = rho[np.isfinite(rho)]
    if not len(rho):
        return []
    edges = [0.0, 0.01, SUSTAINED_THRESHOLD, 0.2, 0.5, np.inf]
    counts = np.histogram(rho, bins=edges)[0]
    labels = ["< 0.01", f"0.01-{SUSTAINED_THRESHOLD:g}", f"{SUSTAINED_THRESHOLD:g}-0.2", "0.2-0.5", ">= 0.5"]
    text = ", ".join(f"{label}: {c}" for label, c in zip(labels, counts, strict=True))
    transient = sum(1 for r in regime.rows if r.get("status") == "ok" and (r.get("locking_order") or 0) >= 2)
    held = 0
    for r in regime.rows:
        if r.get("status") == "ok" and (r.get("locking_order") or 0) >= 2:
            twin = next((s for s in regime.sustained if s["chain.spheres"] == r["chain.spheres"]
                         and s["horn.drive.amplitude"] == r["horn.drive.amplitude"]), None)  # fmt: skip
            held += int(twin is not None and twin.get("sustained_order") == r["locking_order"])
    return [
        f"- The smallest residual rho_k (k <= {SUSTAINED_MAX_ORDER}) of the {len(rho)} sustained runs: {text}. "
        "The threshold",
        "  is a choice; these counts say how many cells another one would move.",
        f"- Of the {transient} cells locked at a subharmonic after the 20-cycle burst, {held} repeat with the same "
        f"period under the {SUSTAINED_CYCLES}-cycle drive.",
    ]
