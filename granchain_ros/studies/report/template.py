"""The paper report's Markdown: templates of its prose, filled from the results (`PaperReport`).

Every `{field}` of a template is a number or a name of the results; a `{block}` is a table or
list of lines made from them (`_blocks`), each line ending in a newline, so an empty block
leaves no line behind.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ...analysis.nesterenko import profile_half_width, solitary_wave_speed, solitary_wave_width
from ...analysis.periodicity import (
    LINE_TOLERANCE_BINS,
    SUSTAINED_CYCLES,
    SUSTAINED_MAX_ORDER,
    SUSTAINED_PERIODS,
    SUSTAINED_THRESHOLD,
)
from ...physics.materials import MATERIALS
from .builtin_drives import BuiltinDrives
from .checks_markdown import checked_section, plastic_section, robust_section
from .drive_search import DRIVE_BRACKET, PEAK_TOLERANCE, SCAN_POINTS
from .effect_sets import EFFECT_SETS, EffectSet
from .markdown import (
    effect_set_answer,
    effect_set_table,
    floor_text,
    fragility_lines,
    order_text,
    regime_summary,
    regime_table,
    span,
    sustained_distribution,
)
from .paper import PAPER
from .paper_drive import CONTACTS, PaperDriveStudy
from .plasticity import Comparison
from .record import inputs_line
from .regime import RegimeMap, axes_of, subharmonic_windows
from .robustness import CHECKS, Sensitivity


@dataclass
class ReportFigures:
    """The figures the report shows (paths under its folder)."""

    chains: dict[int, Path]  # spheres -> waveform and spectrum at the built-in drive
    spectra: Path
    chain10: list[Path]  # every figure of paper-10 (`viz.figures.write_figures`)
    effect_sets: Path
    paper_drive: Path


@dataclass
class PaperReport:
    """Everything the paper report states: the studies' results and the figures drawn from them."""

    builtin: BuiltinDrives
    study: PaperDriveStudy
    effect_sets: Sequence[EffectSet]  # the sets asked for (`--quick`: some of EFFECT_SETS)
    best: EffectSet
    regime: RegimeMap  # the paper's model
    best_regime: RegimeMap | None  # the best effect set's, when that is not the paper's model
    figures: ReportFigures
    comparisons: list[Comparison]  # plasticity's part (`plasticity.compare_plasticity`)
    checks: Sequence[tuple[str, float, str]] = CHECKS  # the checks each run was put to


REPORT = """\
# granchain reproduces Yang, Hutchins et al., Phys. Rev. E 93, 063002 (2016)

Written by `granchain report paper`. Model: the paper's Eqs. 2-4 (Hertz contacts, contact-only damping
0.32 N s/m, precompression 0.012 N, flat steel horn, acrylic wall), 1 mm chrome-steel spheres, a
20-cycle 73 kHz tone burst through a resonant horn (Q = {b.q_factor:g}: our addition, see below), velocity Verlet
at 1 ns, output every 10 ns.

{summary}## Drive amplitudes

The paper does not state its drive amplitudes. This report uses the tip amplitudes of the built-in
scenes: 1.4 um (3 spheres), 2.0 um (6), 3.0 um (10), chosen by us as amplitudes at which each chain
locks into the paper's impulse train in this model. The regime map below shows how narrow or wide each
locked region is, so the choice can be checked, not taken on trust.

Both the amplitudes and the horn's resonance (Q = {b.q_factor:g}) are our choices, not the paper's: the paper says
only that the tip motion is an elongated version of the burst. With the resonance the tip builds up
slowly and reaches {reached:.0f}% of the labelled amplitude within the 20 cycles (it would reach 100%
only in the steady state), so the labelled 1.4/2.0/3.0 um are not the amplitudes the tip reaches.

At these drives sphere 1 peaks well above the peaks the paper's own Eq. 8 speeds imply (its
568/674/706 m/s, inverted: v_m = (V_s / ((16/25)^(1/5) c^(4/5)))^5 with c = {b.c:.0f} m/s):

| spheres | tip amplitude | sphere-1 peak here | paper's implied v_m | ratio |
|---|---|---|---|---|
{peak_rows}
The section "The paper at its own drive" runs each chain where sphere 1 peaks at the paper's v_m.

## Yield: the built-in drives are past the range of Hertz's elastic law

Peak contact pressure p0 = (2 E*/pi) sqrt(delta/R*) against the onset of yield (1.6 Y: chrome steel
Y = {steel_yield:g} GPa, acrylic Y = {acrylic_yield:g} GPa), per contact type, as \
`physics.stability.hertz_flags` computes them
(`granchain simulate` warns with the same numbers). Past the onset the contact deforms plastically and
Eq. 2 overstates the force; the elastic model is used there all the same.

| scene | contact | peak pressure | onset of yield (material) | excess |
|---|---|---|---|---|
{yield_rows}
## Periods and lowest lines (the paper's Figs. 5-8)

| spheres | tip amplitude | impulse period (paper) | difference | lowest line (paper) \
| lines off the multiples of f/k | impulses | locking order |
|---|---|---|---|---|---|---|---|
{period_rows}
{builtin_inputs} How robust each of these orders, periods and lines is: "How robust", below.
The locking order takes the lowest line as f/k when it lies within 5% of f/k. A line counts as a
multiple of f/k only within {bins:g} bins of one (a bin is {bin_khz:.2f} kHz for 600 us, so {tolerance_khz:.2f} kHz),
1.4x the error of a refined line of a pure tone on such a record. Lines off every multiple are listed
(kHz, and in units of f/k) and marked x in the spectra below: a lowest line a few % off f/k, or lines
between the multiples, mean the output is not strictly periodic with period k/f, whatever its label.
'impulses' counts the output's impulses (peaks of at least half the largest) in the 600 us: the train a
locking verdict rests on, a transient of a few impulses (see the regime map's sustained test).

Velocity of the horn tip (input, grey) and of the last sphere (output, black), and the output's
amplitude spectrum with its lines:

{chain_figures}## Every sphere of the 10-sphere chain (the paper's Figs. 9-11)

{chain10_figures}## Solitary waves against Nesterenko's theory (Eqs. 7-9)

Speed: the largest impulse's time of flight from sphere 1 to sphere N, the impulse followed sphere by
sphere (`analysis.nesterenko.transit`). At the built-in drives (first table) sphere 1 peaks 1.3-2.9x
higher than in the paper, so measured speeds and the paper's are not compared like for like there;
the second table compares them at matched sphere-1 peaks.

| spheres | v_m | Eq. 8 here | measured here | paper: Eq. 8, numerical | measured vs paper \
| paper's implied v_m |
|---|---|---|---|---|---|---|
{speed_rows}
At matched peaks: each chain with the paper's model at the tip amplitude where sphere 1 peaks at the
paper's implied v_m (found by the root finder below), so Eq. 8 here is the paper's Eq. 8 value (within
the root finder's {peak_tolerance:g}% on v_m, 0.1% on V_s):

| spheres | tip amplitude | v_m here (paper's) | measured here | paper's numerical | difference \
| measured / Eq. 8: here, paper |
|---|---|---|---|---|---|---|
{matched_rows}
Width: Eq. 9 gives a solitary wave {eq9:.2f} diameters long (about 5), whose
Eq. 7 profile is {eq7:.2f} diameters wide at half maximum. Measured at the middle sphere (half-maximum
width in time times the measured speed), at the built-in drives:

| spheres | half-maximum width | against Eq. 7 |
|---|---|---|
{width_rows}
These chains are shorter than a solitary wave needs to form (the tests' 150-sphere chain reaches
Eq. 8 within 1% and Eq. 7's width within 15%); the impulses here are narrower than Eq. 7's
long-wave profile, and their speed is below Eq. 8 (last column of the matched table: measured over
Eq. 8, here and in the paper).

{paper_drive_section}{robust_section}{plastic_section}{regime_section}{regime_findings}{checked_section}"""


PAPER_DRIVE = """\
## The paper at its own drive

The paper's Eq. 8 speeds imply sphere-1 peaks of {targets} m/s (3, 6, 10 spheres).
For each effect set (a variant of the model: scene keys over paper-3/6/10, `report.EFFECT_SETS`) and
chain, a root finder finds the tip amplitude at which sphere 1 peaks there, and the chain is run at it:
a scan of {scan_points} log-spaced amplitudes over {bracket_low:g}-{bracket_high:g} um \
(the regime map's range), then Brent's method on log(amplitude) in the lowest scan step that crosses
the target, until the peak is within {peak_tolerance:g}% of it (the precision of the targets: V_s ~ v_m^(1/5), so
the paper's 3-digit speeds fix v_m to 0.4%). The peak is not monotone in the amplitude: on the scans it
rises on {rising_low:.0f}-{rising_high:.0f}% of the steps, and the scan crosses the target \
more than once for {multiple} of the {searches} searches
(the lowest crossing is taken: the threshold a physicist turning the drive up meets first).
{tolerance}
Orders as in the regime map: 'f/k' locked (lowest line at f/k and impulses every k periods), else what
each reading gives; 'sustained': the same chain and amplitude under a {sustained_cycles}-cycle drive, \
the smallest k whose
residual rho is below {threshold:g} (else none, with the smallest rho); yield excess: \
peak pressure over the onset of yield
per contact type (none: all below); impulses: the output's peaks of at least half the largest.

{table}
{inputs} {runs} runs at the paper's drive in {seconds:.0f} s (root finding and the checks \
of "How robust" included).

**Which effect sets reproduce f/2, f/3, f/4 at the paper's drive:**

{answer}{skipped}{quick}
The best effect set at the paper's drive: {best} (most chains reproduced, then the smallest summed
distance |ln(line / (f/k))| + |ln(period / paper's)|). Lowest line of each effect set and chain:

![effect sets]({effect_figure})

Output at the paper's drive, the paper's model{and_best}

![paper's drive]({drive_figure})

"""

REGIME = """\
## Regime map: which chains lock, and at what drive

Locking is a reading of a transient: k where the output after the 20-cycle burst is an impulse train of
period k/f, the lowest spectral line at f/k and at least 75% of consecutive impulses k periods apart
(within 10%); a train of a few impulses is enough. Whether the train lasts is a second test: the same
chain under a {sustained_cycles}-cycle drive (the tip then within 4% of its steady amplitude), \
whose output is compared with itself k periods later over the drive's last {sustained_periods} periods:
rho_k = rms(v(t + kT) - v(t)) / sqrt(rms(v(t))^2 + rms(v(t + kT))^2), 0 for a train that repeats every
kT, about 1 for unrelated waveforms. The sustained order is the smallest k <= {max_order} with rho_k < {threshold:g}
({floor}; unrelated waveforms give about 1). Each cell: 'locking order /
sustained order' ('-': none). Computed as two sweeps of {label} (`regime_map.sweep.yaml`,
`regime_map_sustained.sweep.yaml`; results in `regime_map.parquet`, `regime_map_sustained.parquet`,
columns `locking_order`, `sustained_order`, `sustained_residual`).

![regime map](regime_map.png)

{table}

{summary}
{inputs}

{fragility}
"""


def _block(lines: Sequence[str]) -> str:
    """Lines as a template's block: each ending in a newline."""
    return "".join(f"{line}\n" for line in lines)


def render_report(report: PaperReport) -> str:
    """The whole of report.md."""
    b = report.builtin
    return REPORT.format(
        b=b,
        summary=_block(_summary(b, report.study, report.regime)[:-1] + _checks_summary(report)),
        reached=100 * b.reached_tip,
        peak_rows=_block(_peak_rows(b)),
        steel_yield=MATERIALS["chrome_steel"].yield_strength / 1e9,
        acrylic_yield=MATERIALS["acrylic"].yield_strength / 1e9,
        yield_rows=_block(_yield_rows(b)),
        period_rows=_block(_period_rows(b)),
        bins=LINE_TOLERANCE_BINS,
        bin_khz=b.resolution / 1e3,
        tolerance_khz=LINE_TOLERANCE_BINS * b.resolution / 1e3,
        chain_figures=_block(_figure_lines(report.figures)),
        chain10_figures=_block(_chain10_lines(report.figures)),
        speed_rows=_block(_speed_rows(b)),
        peak_tolerance=100 * PEAK_TOLERANCE,
        matched_rows=_block(_matched_rows(b, report.study)),
        eq9=solitary_wave_width(1.0),
        eq7=profile_half_width(1.0),
        width_rows=_block(_width_rows(b)),
        builtin_inputs=inputs_line("paper-3/6/10 as shipped", b.runs[3][0]),
        paper_drive_section=_paper_drive_section(report),
        robust_section=robust_section(_robust_rows(report), report.checks),
        plastic_section=plastic_section(report.comparisons),
        checked_section=checked_section(),
        regime_section=_regime_section(report.regime, "the paper's model"),
        regime_findings=_block(_regime_findings(report.regime) + _best_regime_lines(report)),
    )


# -- the blocks at the built-in drives ----------------------------------------------------------
def _peak_rows(b: BuiltinDrives) -> list[str]:
    return [f"| {n} | {scene.drive.amplitude * 1e6:.1f} um | {b.peaks[n]:.2f} m/s | {b.implied[n]:.3f} m/s "
            f"| {b.peaks[n] / b.implied[n]:.1f}x |" for n, (scene, _) in b.runs.items()]  # fmt: skip


def _yield_rows(b: BuiltinDrives) -> list[str]:
    lines = []
    for n, (scene, _) in b.runs.items():
        found = b.yields[n]
        for label in CONTACTS:
            if label in found:
                p, onset, material = found[label]
                lines.append(f"| {scene.name} | {label} | {p / 1e9:.3g} GPa | {onset / 1e9:.3g} GPa ({material}) "
                             f"| {p / onset:.2f}x |")  # fmt: skip
            else:
                lines.append(f"| {scene.name} | {label} | below the onset | - | none |")
    return lines


def _period_rows(b: BuiltinDrives) -> list[str]:
    lines = []
    for n, (scene, _) in b.runs.items():
        m, p = b.metrics[n], PAPER[n]
        f = scene.drive.frequency
        diff = (m["impulse_period"] - p["period"]) / p["period"]
        line_diff = (m["lowest_line"] - f / p["k"]) / (f / p["k"])
        k = m["locking_order"]
        off_text = ", ".join(f"{x / 1e3:.1f} ({x * p['k'] / f:.2f} f/{p['k']})" for x in b.off_lines[n]) or "none"
        lines.append(
            f"| {n} | {scene.drive.amplitude * 1e6:.1f} um | {m['impulse_period'] * 1e6:.1f} us "
            f"({p['period'] * 1e6:.0f} us) | {100 * diff:+.1f}% | {m['lowest_line'] / 1e3:.2f} kHz "
            f"(f/{p['k']} = {f / p['k'] / 1e3:.2f} kHz, {100 * line_diff:+.1f}%) | {off_text} "
            f"| {m['impulse_count']} | {f'f/{k}' if k else 'none'} |"
        )
    return lines


def _figure_lines(figures: ReportFigures) -> list[str]:
    lines = []
    for n, path in figures.chains.items():
        lines += [f"![{n} spheres]({path.name})", ""]
    return lines + [f"![spectra]({figures.spectra.name})", ""]


def _chain10_lines(figures: ReportFigures) -> list[str]:
    lines = []
    for path in figures.chain10:
        if path.stem in ("fig9_velocities", "fig11_displacements", "chain_forces"):
            lines += [f"![{path.stem}]({path.parent.name}/{path.name})", ""]
    return lines


def _speed_rows(b: BuiltinDrives) -> list[str]:
    lines = []
    for n, crossing in b.crossings.items():
        vm, p = b.peaks[n], PAPER[n]
        against = (crossing.speed - p["numerical"]) / p["numerical"]
        lines.append(
            f"| {n} | {vm:.2f} m/s | {solitary_wave_speed(vm, b.c):.0f} m/s | {crossing.speed:.0f} m/s | "
            f"{p['eq8']:.0f}, {p['numerical']:.0f} m/s | {100 * against:+.1f}% | {b.implied[n]:.2f} m/s |"
        )
    return lines


def _matched_rows(b: BuiltinDrives, study: PaperDriveStudy) -> list[str]:
    lines = []
    for r in study.of(EFFECT_SETS[0]):
        n, p = r.spheres, PAPER[r.spheres]
        measured = f"{r.speed:.0f} m/s" if np.isfinite(r.speed) else f"not measured ({r.speed_note})"
        eq8 = solitary_wave_speed(r.search.peak, b.c)
        lines.append(
            f"| {n} | {r.search.amplitude * 1e6:.3g} um | {r.search.peak:.3f} m/s ({r.search.target:.3f}) "
            f"| {measured} | {p['numerical']:.0f} m/s | {100 * (r.speed - p['numerical']) / p['numerical']:+.1f}% "
            f"| {r.speed / eq8:.2f}, {p['numerical'] / p['eq8']:.2f} |"
        )
    return lines


def _width_rows(b: BuiltinDrives) -> list[str]:
    eq7 = profile_half_width(1.0)
    return [f"| {n} | {width:.2f} diameters | {100 * (width - eq7) / eq7:+.0f}% |" for n, width in b.widths]


# -- the sections ---------------------------------------------------------------------------------
def _summary(b: BuiltinDrives, study: PaperDriveStudy, regime: RegimeMap) -> list[str]:
    """The report in a few computed lines."""
    ratios = [b.peaks[n] / b.implied[n] for n in b.runs]
    excess = [max(p / onset for p, onset, _ in b.yields[n].values()) for n in b.runs]
    lines = [
        "## In short",
        "",
        f"- At the built-in drives sphere 1 peaks {min(ratios):.1f}-{max(ratios):.1f}x above the peaks the paper's "
        f"Eq. 8 speeds imply, and the contacts are past the onset of yield (up to {max(excess):.2f}x): the drives "
        "and the Q = 40 horn are our choices.",
    ]
    model = {r.spheres: r for r in study.of(EFFECT_SETS[0])}
    parts = []
    for n, spec in PAPER.items():
        r = model.get(n)
        if r is not None:
            got = "yes" if r.reproduces else f"no, {order_text(r.metrics)}"
            robust = "" if r.sensitivity is None else " (robust)" if r.robust else (
                f" (**{r.sensitivity.grade()}**: {'; '.join(r.sensitivity.flips())})")  # fmt: skip
            parts.append(f"{n} spheres f/{spec['k']}: {got}{robust}")
    if parts:
        lines.append(f"- At the paper's own drive the paper's model gives: {'; '.join(parts)}.")
        past = {n: max((p / onset for p, onset, _ in r.yields.values()), default=0.0) for n, r in model.items()}
        over = [f"{n} spheres {x:.2f}x" for n, x in past.items() if x > 1]
        lines.append(f"  Past the onset of yield there too: {', '.join(over)}." if over
                     else "  There every contact stays below the onset of yield.")  # fmt: skip
    for n, spec in PAPER.items():
        if n in model and not model[n].reproduces:
            robust = [r.effect_set.name for r in study.reproducing(n, robust=True)]
            fragile = [r.effect_set.name for r in study.reproducing(n, robust=False)]
            lines.append(
                f"  For {n} spheres f/{spec['k']} comes robustly with: {', '.join(robust) or 'none of the effect sets'}"
                + (f"; and fragile (a check flips it) with: {', '.join(fragile)}" if fragile else "") + "."
            )  # fmt: skip
    speeds = [(r.speed - PAPER[n]["numerical"]) / PAPER[n]["numerical"] for n, r in model.items()]
    if speeds:
        lines.append("- Solitary-wave speeds at matched sphere-1 peaks against the paper's numerical ones: "
                     + ", ".join(f"{100 * x:+.1f}%" for x in speeds) + " (3, 6, 10 spheres).")  # fmt: skip
    held = 0
    locked = 0
    for n, spec in PAPER.items():
        sustained = {q["horn.drive.amplitude"] for q in regime.sustained
                     if q["chain.spheres"] == n and q.get("sustained_order") == spec["k"]}  # fmt: skip
        cells = [r for r in regime.rows if r["chain.spheres"] == n and r.get("locking_order") == spec["k"]]
        locked += len(cells)
        held += sum(r["horn.drive.amplitude"] in sustained for r in cells)
    lead = "Locking is a transient: of" if held == 0 else "Of"
    lines.append(f"- {lead} the {locked} regime-map cells where the paper's chains lock at the paper's order after a "
                 f"20-cycle burst, {held} repeat with that period under a {SUSTAINED_CYCLES}-cycle drive.")  # fmt: skip
    return lines + [""]


def _robust_rows(report: PaperReport) -> list[tuple[str, Sensitivity]]:
    """(label, sensitivity) of every checked run: the built-in drives, then every effect set at the paper's drive."""
    rows = [(f"paper-{n} as shipped ({scene.drive.amplitude * 1e6:.1f} um)", report.builtin.sensitivity[n])
            for n, (scene, _) in report.builtin.runs.items() if n in report.builtin.sensitivity]  # fmt: skip
    rows += [(f"{r.effect_set.name}, {r.spheres} spheres, paper's drive ({r.search.amplitude * 1e6:.4g} um)",
              r.sensitivity) for r in report.study.results if r.sensitivity is not None]  # fmt: skip
    return rows


def _checks_summary(report: PaperReport) -> list[str]:
    """The lines of "In short" on the checks: how many orders are robust; plasticity's part."""
    rows = _robust_rows(report)
    lines = []
    if rows:
        fragile = [label for label, s in rows if not s.robust]
        numerics = [label for label, s in rows if not s.numerically_robust]
        lines.append(f"- Of the {len(rows)} orders this report reads from its runs, {len(rows) - len(fragile)} are "
                     f"robust under all {len(report.checks)} checks (half the step, drive -5% to +5%, dop853, the "
                     f"half-step damping velocity), {len(fragile) - len(numerics)} flip only with the drive and "
                     f"{len(numerics)} with the integration itself (\"How robust\").")  # fmt: skip
    same = [c for c in report.comparisons if c.elastic_at_plastic.reading.order() == c.plastic.reading.order()]
    if report.comparisons:
        more = ", ".join(f"{100 * (c.plastic.scene.drive.amplitude / c.elastic.scene.drive.amplitude - 1):+.0f}%"
                         for c in report.comparisons)  # fmt: skip
        lines.append(f"- Plasticity at the same tip amplitude gives the elastic model's order for {len(same)} of "
                     f"{len(report.comparisons)} chains; what it changes is the tip amplitude the paper's sphere-1 "
                     f"peak needs ({more} for {', '.join(str(c.spheres) for c in report.comparisons)} spheres) and "
                     "the dents (\"Plasticity's part\").")  # fmt: skip
    fragile_map = report.regime.fragile()
    if report.regime.checks:
        lines.append(f"- {len(fragile_map)} of {len(report.regime.rows)} regime-map cells change their locking order "
                     f"under one of {len(report.regime.checks)} checks (marked * in the map).")  # fmt: skip
    return lines + [""]


def _paper_drive_section(report: PaperReport) -> str:
    study, best = report.study, report.best
    searches = [r.search for r in study.results]
    rising = [s.rising_share for s in searches]
    missed = [r for r in study.results if not r.search.converged]
    if missed:
        tolerance = [f"{len(missed)} searches did not reach the tolerance:"]
        tolerance += [f"- {r.effect_set.name}, {r.spheres} spheres: {r.search.note}" for r in missed]
    else:
        tolerance = [f"Every search reached the tolerance ({min(s.evaluations for s in searches)}-"
                     f"{max(s.evaluations for s in searches)} runs each, the scan included)."]  # fmt: skip
    skipped = ["", "Effect sets not run:", ""] + [f"- {line}" for line in study.skipped] if study.skipped else []
    quick = len(report.effect_sets) < len(EFFECT_SETS)
    return PAPER_DRIVE.format(
        targets=", ".join(f"{r.search.target:.3f}" for r in study.of(EFFECT_SETS[0])),
        scan_points=SCAN_POINTS,
        bracket_low=DRIVE_BRACKET[0] * 1e6,
        bracket_high=DRIVE_BRACKET[1] * 1e6,
        peak_tolerance=100 * PEAK_TOLERANCE,
        rising_low=100 * min(rising),
        rising_high=100 * max(rising),
        multiple=sum(r.search.crossings > 1 for r in study.results),
        searches=len(searches),
        tolerance=_block(tolerance),
        sustained_cycles=SUSTAINED_CYCLES,
        threshold=SUSTAINED_THRESHOLD,
        table=_block(effect_set_table(study)),
        inputs=inputs_line("paper-3/6/10 with each effect set's keys", study.results[0].scene) if study.results else "",
        runs=len(study.results),
        seconds=study.seconds,
        answer=_block(effect_set_answer(study)),
        skipped=_block(skipped),
        quick=_block(
            ["", f"(A quick report: {len(report.effect_sets)} of the {len(EFFECT_SETS)} effect sets.)"] if quick else []
        ),  # fmt: skip
        best=best.name,
        effect_figure=report.figures.effect_sets.name,
        and_best=f" and {best.name}:" if best != EFFECT_SETS[0] else ":",
        drive_figure=report.figures.paper_drive.name,
    )


def _regime_section(regime: RegimeMap, label: str) -> str:
    return REGIME.format(
        sustained_cycles=SUSTAINED_CYCLES,
        sustained_periods=SUSTAINED_PERIODS,
        max_order=SUSTAINED_MAX_ORDER,
        threshold=SUSTAINED_THRESHOLD,
        floor=floor_text(regime),
        label=label,
        table=regime_table(regime),
        summary=regime_summary(regime),
        inputs=regime.inputs,
        fragility=_block(fragility_lines(regime)),
    )


def _regime_findings(regime: RegimeMap) -> list[str]:
    """The regime map read for the paper's chains: where they lock, the subharmonic windows, what lasts."""
    rows = regime.rows
    lines = []
    for n in PAPER:
        amplitudes = sorted({r["horn.drive.amplitude"] for r in rows if r.get("status") == "ok"
                             and r["chain.spheres"] == n and r.get("locking_order") == PAPER[n]["k"]})  # fmt: skip
        where = (
            f"at {', '.join(f'{a * 1e6:.2g}' for a in amplitudes)} um" if amplitudes else "at none of the amplitudes"
        )
        lines.append(f"- {n} spheres lock at the paper's f/{PAPER[n]['k']} {where} (20-cycle burst).")
    lines += [
        "- Every length repeats with the drive itself (k = 1: the weakly nonlinear response) at the lowest",
        "  drives; transient impulse trains at a subharmonic (k >= 2) appear only in windows of drive:",
    ]
    spheres, _ = axes_of(rows)
    for n in spheres:
        windows = subharmonic_windows(rows, n)
        text = "; ".join(f"f/{k} at {span(lo, hi)} um" for k, lo, hi in windows) or "none"
        sustained = subharmonic_windows(regime.sustained, n, "sustained_order")
        kept = "; ".join(f"k = {k} at {span(lo, hi)} um" for k, lo, hi in sustained) or "none"
        lines.append(f"  - N = {n}: {text} (sustained, {SUSTAINED_CYCLES} cycles: {kept})")
    for n, spec in PAPER.items():
        if n not in spheres:
            continue
        k = spec["k"]
        locked = [
            r for r in rows if r.get("status") == "ok" and r["chain.spheres"] == n and r.get("locking_order") == k
        ]
        held = {q["horn.drive.amplitude"] for q in regime.sustained
                if q["chain.spheres"] == n and q.get("sustained_order") == k}  # fmt: skip
        kept = [r for r in locked if r["horn.drive.amplitude"] in held]
        lines.append(f"- {n} spheres: of the {len(locked)} amplitudes locked at f/{k} after the burst, {len(kept)} "
                     f"repeat every {k}T under the {SUSTAINED_CYCLES}-cycle drive.")  # fmt: skip
    failed = [r for r in rows + regime.sustained if r.get("status") != "ok"]
    if failed:
        lines.append(f"- {len(failed)} rows of the map failed: {failed[0]['error']}")
    return lines + sustained_distribution(regime)


def _best_regime_lines(report: PaperReport) -> list[str]:
    best, best_regime = report.best, report.best_regime
    if best_regime is None:
        return ["", "The best effect set at the paper's drive is the paper's model itself: its map is the one above.",
                ""]  # fmt: skip
    return ["", f"### The regime map of the best effect set: {best.name} ({best.keys()})", "",
            f"![regime map, {best.name}](regime_map_best.png)", "", regime_table(best_regime), "",
            regime_summary(best_regime), ""]  # fmt: skip
