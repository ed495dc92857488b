"""The target, measured: a candidate (its parameters, measurements and violations), how far its measurements
are from each part of the target, and which constraint binds.

`violations(target, metrics)` gives each constraint's distance (0: met) and `binding_constraint` the one line
that says which constraint alone stops the candidates of a search from meeting the rest.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from .target import Target, band_range


@dataclass
class Candidate:
    number: int  # the study's trial number
    params: dict[str, Any]  # scene key -> value
    metrics: dict[str, Any]
    violations: dict[str, float]

    @property
    def meets(self) -> bool:
        return not self.metrics.get("error") and all(v <= 0 for v in self.violations.values())

    @property
    def peak(self) -> float:
        return float(self.metrics.get("peak_output_velocity") or 0.0)

    @property
    def score(self) -> float:
        return -self.peak if self.meets else 1.0 + sum(self.violations.values())


def violations(target: Target, m: dict) -> dict[str, float]:
    """How far a measurement is from each part of the target (0: met), by the constraint's name."""
    if m.get("error"):
        return {"simulation": 1.0}
    out: dict[str, float] = {}
    if target.order is not None:
        k = target.order
        hits = [m.get("spectral_order") == k, m.get("impulse_order") == k]
        if target.sustained:
            hits.append(m.get("sustained_order") == k)
        out["order"] = 0.0 if m.get("locking_order") == k and all(hits) else 1.0 - 0.5 * sum(hits) / len(hits)
    else:
        p = m.get("impulse_period")
        if p is None or not math.isfinite(p):
            out["period"] = 1.0
        else:
            out["period"] = max(0.0, abs(p - target.period) / target.period - target.period_tolerance)
    peak = float(m.get("peak_output_velocity") or 0.0)
    short = 0.0
    if target.peak_min is not None and target.peak_min > 0:
        short += max(0.0, (target.peak_min - peak) / target.peak_min)
    if target.peak_max is not None and target.peak_max > 0:
        short += max(0.0, (peak - target.peak_max) / target.peak_max)
    out["peak"] = short
    if target.band:
        out["band"] = band_miss(target, m)
    if target.elastic:
        out["elastic"] = max(0.0, max(m.get("contacts", {}).values(), default=0.0) - 1.0)
    return out


def band_miss(target: Target, m: dict) -> float:
    """How far the measured band is outside the target's ranges: the sum over centre and width of the shortfall
    relative to the bound missed (1 for each part not measured: no train, no impulse to take the band of)."""
    miss = 0.0
    for part, (low, high) in target.band.items():
        value = m.get(f"band_{part}")
        if value is None or not math.isfinite(value):
            miss += 1.0
            continue
        if low is not None and value < low:
            miss += (low - value) / low
        if high is not None and value > high:
            miss += (value - high) / high if high > 0 else 1.0
    return miss


def _band_line(target: Target, alone: list[Candidate]) -> str:
    """band: the part (centre or width) most candidates miss, the range they have and the range asked."""
    missed = {}
    for part, (low, high) in target.band.items():
        values = [c.metrics.get(f"band_{part}") for c in alone]
        missed[part] = [v for v in values if v is None or not (low or 0.0) <= v <= (math.inf if high is None else high)]
    part = max(missed, key=lambda p: len(missed[p]))
    low, high = target.band[part]
    values = [v for v in missed[part] if v is not None]
    found = f"{train_name(target)}s found that meet the other constraints"
    if not values:
        return f"band: none of the {len(alone)} {found} has a second impulse, so no impulse's band was measured"
    if high is not None and min(values) > high:
        side = "above"
    elif low is not None and max(values) < low:
        side = "below"
    else:
        side = "outside"
    who = f"all {len(alone)}" if len(missed[part]) == len(alone) else f"{len(missed[part])} of the {len(alone)}"
    what = "a centre" if part == "centre" else "a -6 dB width"
    one = low if high is None else high
    asked = band_range(low, high) if low is not None and high is not None else f"{one / 1e3:.4g} kHz"
    return (
        f"band: {who} {found} have {what} at {min(values) / 1e3:.4g}-{max(values) / 1e3:.4g} kHz, {side} the "
        f"{asked} asked"
    )


def band_words(m: dict) -> str:
    """The measured band in words: `centre 43.3 kHz, -6 dB width 48 kHz` (`no band` without a second impulse)."""
    centre, width = m.get("band_centre"), m.get("band_width")
    if centre is None or width is None:
        return "no band (fewer than two impulses)"
    return f"centre {centre / 1e3:.4g} kHz, -6 dB width {width / 1e3:.4g} kHz"


def train_name(target: Target) -> str:
    """The wanted train in words: `f/3 train`, or `12.5 us train` for a period."""
    return f"f/{target.order} train" if target.order else f"{target.period * 1e6:.3g} us train"


def binding_constraint(target: Target, candidates: list[Candidate]) -> str:
    """One line naming the constraint that binds: the one that alone stops the candidates meeting the rest."""
    ran = [c for c in candidates if not c.metrics.get("error")]
    if not ran:
        return "simulation: no candidate ran to the end (every one became non-finite or failed its analysis)"
    names = list(ran[0].violations)
    alone = {n: [c for c in ran if all(c.violations[o] <= 0 for o in names if o != n)] for n in names}
    shape = "order" if target.order else "period"
    if alone.get("elastic"):
        best = min(alone["elastic"], key=lambda c: c.violations["elastic"])
        where = max(best.metrics["contacts"], key=best.metrics["contacts"].get)
        return (
            f"elastic: every {train_name(target)} found with the peak asked ({len(alone['elastic'])} candidates) "
            f"needs {1 + best.violations['elastic']:.3f}x the yield onset at the {where} contact"
        )
    if alone.get("peak"):
        best = max(alone["peak"], key=lambda c: c.peak)
        bound = f">= {target.peak_min:g}" if target.peak_min is not None else f"<= {target.peak_max:g}"
        return (
            f"peak: the {train_name(target)}s found that meet the other constraints ({len(alone['peak'])}) peak at "
            f"most {best.peak:.3g} m/s; {bound} m/s was asked"
        )
    if alone.get("band"):
        return _band_line(target, alone["band"])
    if alone.get(shape):
        orders: dict[Any, int] = {}
        for c in alone[shape]:
            orders[c.metrics.get("locking_order")] = orders.get(c.metrics.get("locking_order"), 0) + 1
        found = ", ".join(f"{'f/' + str(k) if k else 'none'}: {n}" for k, n in sorted(orders.items(), key=str))
        return (
            f"{shape}: no candidate that meets the other constraints shows the {train_name(target)} "
            f"({len(alone[shape])} candidates; locking orders found {found})"
        )
    counts = {n: sum(1 for c in ran if c.violations[n] > 0) for n in names}
    worst = max(counts, key=counts.get)
    return (
        f"{worst}: {counts[worst]} of {len(ran)} candidates miss it, and no candidate meets all but one "
        f"constraint (misses: {', '.join(f'{n} {k}' for n, k in counts.items())})"
    )
