"""Markdown of the report's checks: how robust each order is (`robustness`), plasticity's part (`plasticity`), the
yield of the plastic runs (`physics.stability.yield_report`). Each function formats what a study computed."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ...physics.stability import ContactYield
from .plasticity import Comparison, Run
from .robustness import DOP853_RTOL, LINE_TOLERANCE_BINS, PERIOD_TOLERANCE, Reading, Sensitivity


def short_order(r: Reading) -> str:
    """'f/3' locked; '(f/4)' not locked, the spectrum's order; '-' neither."""
    if r.locking_order:
        return f"f/{r.locking_order}"
    return f"({f'f/{r.spectral_order}' if r.spectral_order else '-'})"


def robustness_table(rows: Sequence[tuple[str, Sensitivity]]) -> list[str]:
    """Markdown: one row per (label, sensitivity): the order of the run and under each check, the verdict, the
    spreads of the period and of the lowest line."""
    if not rows:
        return []
    names = list(rows[0][1].checks)
    lines = ["| run | order | " + " | ".join(names) + " | order: verdict | impulse period | lowest line |",
             "|---|---|" + "---|" * len(names) + "---|---|---|"]  # fmt: skip
    for label, s in rows:
        cells = " | ".join(short_order(s.checks[name]) for name in names)
        verdict = "robust" if s.robust else f"**{s.grade()}**"
        lines.append(f"| {label} | {short_order(s.base)} | {cells} | {verdict} | {s.base.period * 1e6:.1f} us, "
                     f"{s.period_verdict()} | {s.base.line / 1e3:.2f} kHz, {s.line_verdict()} |")  # fmt: skip
    return lines


def robustness_legend() -> str:
    return (f"'f/k': locked at k; '(f/k)': not locked, the lowest line at f/k; '(-)': neither. A period is robust "
            f"when every check stays within {100 * PERIOD_TOLERANCE:g}% of it, a line within "
            f"{LINE_TOLERANCE_BINS:g} bins (a refined line's error is about 0.2 bins).")  # fmt: skip


def yield_text(report: Sequence[ContactYield]) -> str:
    """The yield of a plastic run, measured: 'sphere 1.95x, wall 1.36x delta_y; dents 111, 80 nm; 6 of 7 yielded', or
    'none (largest 0.91x delta_y)'."""
    if not report:
        return "-"
    yielded = [y for y in report if y.yielded]
    if not yielded:
        worst = max(report, key=lambda y: y.ratio)
        return f"none (largest overlap {worst.ratio:.2f}x delta_y, {worst.label})"
    total, count = sum(y.contacts for y in report), sum(y.yielded for y in report)
    return (", ".join(f"{y.label} {y.ratio:.2f}x" for y in yielded) + " delta_y; dents "
            + ", ".join(f"{y.dent * 1e9:.0f}" for y in yielded) + f" nm; {count} of {total} yielded")  # fmt: skip


def _dents(run: Run) -> str:
    return yield_text(run.yields) if run.yields else "elastic"


def plasticity_table(comparisons: Sequence[Comparison]) -> list[str]:
    lines = ["| N | model | drive | tip amplitude | sphere-1 peak | output peak | order | lowest line | yield |",
             "|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for c in comparisons:
        for model, drive, run in (("elastic", "its paper's drive", c.elastic),
                                  ("plastic", "its paper's drive", c.plastic),
                                  ("elastic", "the plastic one's tip amplitude", c.elastic_at_plastic),
                                  ("plastic", "the elastic one's tip amplitude", c.plastic_at_elastic)):  # fmt: skip
            r = run.reading
            line = f"{r.line / 1e3:.2f} kHz" if np.isfinite(r.line) and r.line > 0 else "none"
            lines.append(f"| {c.spheres} | {model} | {drive} | {run.scene.drive.amplitude * 1e6:.4g} um "
                         f"| {run.peak_first:.4f} m/s | {run.peak_output:.4f} m/s | {short_order(r)} | {line} "
                         f"| {_dents(run)} |")  # fmt: skip
    return lines


def plasticity_findings(comparisons: Sequence[Comparison]) -> list[str]:
    """One line per chain: what plasticity changes, with numbers."""
    lines = []
    for c in comparisons:
        ae, ap = c.elastic.scene.drive.amplitude, c.plastic.scene.drive.amplitude
        same_tip = c.elastic_at_plastic.reading.order() == c.plastic.reading.order()
        same_peak = c.elastic.reading.order() == c.plastic.reading.order()
        early, late = c.waveform_residuals()
        yielded = [y for y in c.plastic.yields if y.yielded]
        dents = ("no contact yields: this is the elastic run" if not yielded else
                 "dents " + ", ".join(f"{y.dent * 1e9:.0f} nm ({y.label})" for y in yielded))  # fmt: skip
        op, oe, ot = c.plastic.reading.order(), c.elastic.reading.order(), c.elastic_at_plastic.reading.order()
        lines.append(
            f"- {c.spheres} spheres: the paper's sphere-1 peak takes {ap * 1e6:.3g} um with plasticity, "
            f"{ae * 1e6:.3g} um without ({100 * (ap / ae - 1):+.0f}%); there the orders are "
            f"{op} and {oe} ({'the same' if same_peak else 'different'}). "
            f"At the same tip amplitude ({ap * 1e6:.3g} um) the elastic model gives {ot}"
            f" ({'the same order: plasticity does not decide it' if same_tip else 'a different order'}), sphere 1 "
            f"{c.elastic_at_plastic.peak_first:.3f} m/s against {c.plastic.peak_first:.3f}; the outputs differ by "
            f"rho = {early:.3f} up to the second impulse period and {late:.2f} after it; {dents}."
        )
    return lines


ROBUST = """\
## How robust: every order, period and line under {count} checks

A chain's output past a few hundred microseconds is chaotic, and an order read from a 600 us record can
hang on the integration's last digits. Every run of the tables above is run again {checks_list}; \
dop853 at rtol {rtol:g}. An order is robust when every check gives the same one (locked or not, and the
lowest line's k), else fragile: 'fragile: integration' when a check of the integration (half the step,
dop853, the half-step damping velocity) flips it (the model itself does not decide it at this drive),
'fragile: drive' when only a change of the drive does (a lab's drive is good to a few %). The claims of
"In short" rest on robust orders or say that they do not.
{legend}

{table}
{robust_count} of {total} orders are robust, {drive_count} fragile to the drive only, {numerics_count} fragile to \
the integration: {fragile_list}.

"""

PLASTIC = """\
## Plasticity's part, measured

The paper's drive is a sphere-1 velocity here: the paper states solitary-wave speeds (its Eq. 8 values),
which fix the peak velocity of sphere 1, not a tip amplitude. With and without plasticity the same sphere-1
peak takes different tip amplitudes, so each chain is run four ways: each model at its own paper's drive
(the same sphere-1 peak) and each at the other's tip amplitude (the same tip motion: the difference is
plasticity's alone). 'yield': the largest overlap over Thornton's yield overlap delta_y per contact type that
yielded, the permanent dents (residual overlap delta_p) and the contacts that yielded \
(`physics.stability.yield_report`).

{table}
{findings}
"""

CHECKED = """\
## How this report is checked

tests/studies/test_report.py regenerates this report's numbers and compares them with this file: the
built-in drives' periods, lines, orders, peaks and yield pressures and the -plastic scenes' peaks and orders
in the default suite, the paper's drive of the paper's model and + plasticity under `hard`. The sphere-1
peak comes late in the burst, once the horn has built up, inside the chaotic stretch: the -plastic scenes
hold the tip amplitude to 7 digits (rounded to 4, the peak moves by more than the tolerance). Tolerances:
orders exact; periods {period_tolerance:g}% ; lines {line_tolerance:g} kHz; sphere-1 peaks {peak_tolerance:g}%; \
tip amplitudes {amplitude_tolerance:g}%; yield pressures and overlap ratios 0.01 (the digits shown). The
built-in -plastic scenes hold the + plasticity row's tip amplitude; their descriptions say what plasticity
changes there.
"""

#: The tolerances the report states for its regeneration test (tests/studies/test_report.py reads them here).
DRIFT_TOLERANCES = {"period_tolerance": 0.5, "line_tolerance": 0.1, "peak_tolerance": 0.1, "amplitude_tolerance": 0.1}


def robust_section(rows: Sequence[tuple[str, Sensitivity]], checks: Sequence[tuple[str, float, str]]) -> str:
    """The section "How robust": every run of the report and its checks."""
    if not rows:
        return ""
    fragile = [label for label, s in rows if not s.robust]
    numerics = [label for label, s in rows if not s.numerically_robust]
    names = [name for name, _, _ in checks]
    return ROBUST.format(count=len(checks), checks_list="with " + ", ".join(names), rtol=DOP853_RTOL,
                         legend=robustness_legend(), table="".join(f"{x}\n" for x in robustness_table(rows)),
                         robust_count=len(rows) - len(fragile), total=len(rows),
                         drive_count=len(fragile) - len(numerics), numerics_count=len(numerics),
                         fragile_list="; ".join(numerics) or "none")  # fmt: skip


def plastic_section(comparisons: Sequence[Comparison]) -> str:
    if not comparisons:
        return ""
    return PLASTIC.format(table="".join(f"{x}\n" for x in plasticity_table(comparisons)),
                          findings="".join(f"{x}\n" for x in plasticity_findings(comparisons)))  # fmt: skip


def checked_section() -> str:
    return CHECKED.format(**DRIFT_TOLERANCES)
