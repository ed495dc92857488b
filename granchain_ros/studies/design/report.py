"""What `granchain design` prints: the search, the design against its verification side by side, the margin."""

from __future__ import annotations

from typing import Any

from .grid import GridResult, all_but, neighbour_steps
from .search import DesignResult

_PARAMS = {
    "chain.spheres": ("spheres", "{:d}", 1),
    "chain.radius": ("radius", "{:.4g} mm", 1e3),
    "chain.material": ("spheres of", "{}", None),
    "wall.material": ("wall", "{}", None),
    "precompression": ("precompression", "{:.4g} N", 1),
    "damping": ("damping", "{:.4g} N s/m", 1),
    "horn.drive.amplitude": ("tip amplitude", "{:.4g} um", 1e6),
    "horn.drive.cycles": ("cycles", "{:d}", 1),
    "horn.drive.frequency": ("drive frequency", "{:.5g} kHz", 1e-3),
}


def _shown(key: str, value: Any) -> str:
    label, fmt, scale = _PARAMS.get(key, (key, "{}", None))
    return f"{label} {fmt.format(value if scale is None else (value * scale if scale != 1 else value))}"


def _contacts(c: dict[str, float]) -> str:
    return ", ".join(f"{k} {v:.2f}" for k, v in sorted(c.items())) or "-"


def _band(m: dict) -> str:
    centre, width = m.get("band_centre"), m.get("band_width")
    return "-" if centre is None or width is None else f"{centre / 1e3:.4g}, {width / 1e3:.4g}"


def _num(x: Any, fmt: str) -> str:
    return "-" if x is None else fmt.format(x)


def _axis_words(key: str, values: tuple, scale: str) -> str:
    label = _PARAMS.get(key, (key,))[0]
    if scale == "fixed":
        return _shown(key, values[0])
    if scale in ("whole", "set"):
        if scale == "whole" and len(values) > 2 and list(values) == list(range(values[0], values[-1] + 1)):
            return f"{label} {values[0]}..{values[-1]} (every whole number)"
        return f"{label} {{{', '.join(str(v) for v in values)}}}"
    ends = f"{_shown(key, values[0])} to {_shown(key, values[-1]).removeprefix(label + ' ')}"
    step = f"x{values[1] / values[0]:.4g}" if scale == "log" else f"+{(values[1] - values[0]):.4g}"
    return f"{ends}, {len(values)} levels {scale} ({step} a step)"


def grid_lines(result: GridResult) -> list[str]:
    """The grid: cells evaluated, its axes and resolution, how many cells meet, the best one, and how much the yield
    excess moves between neighbouring cells near the target (what the resolution leaves unseen)."""
    met = result.meeting
    lines = [f"grid: {result.evaluated} of {result.cells} cells evaluated ({result.rounds} rounds, "
             f"{result.timings.get('search', 0.0):.1f} s), {len(met)} meet the target"]  # fmt: skip
    varied = [k for k, sc in result.scales.items() if sc != "fixed"]
    fixed = [k for k, sc in result.scales.items() if sc == "fixed"]
    lines.append("  axes: " + "; ".join(_axis_words(k, result.axes[k], result.scales[k]) for k in varied))
    if fixed:
        lines.append("  fixed: " + ", ".join(_axis_words(k, result.axes[k], "fixed") for k in fixed))
    if met:
        best = met[0]
        contacts = _contacts(best.metrics.get("contacts", {}))
        lines.append(f"  best meeting cell {best.number}: " + ", ".join(_shown(k, best.params[k]) for k in varied)
                     + f"; peak {best.peak:.4g} m/s, contacts / yield onset {contacts}")  # fmt: skip
    steps = neighbour_steps(result, lambda c: all_but(c, "elastic"))
    near = [c for c in result.candidates if all_but(c, "elastic")]
    if near and steps:
        lines.append(f"  resolution: between neighbouring cells that both meet all but the elastic constraint ("
                     f"{len(near)} cells), the largest contact's yield excess moves by "
                     + "; ".join(f"median {med:.3g}, at most {top:.3g} along {_PARAMS.get(k, (k,))[0]} ({n} pairs)"
                                 for k, (med, top, n) in steps.items()))  # fmt: skip
    return lines


def summary_lines(result: DesignResult) -> list[str]:
    t = result.target
    met = sum(1 for c in result.candidates if c.meets)
    lines = [f"target: {t.describe()} (base scene {t.scene})"]
    if isinstance(result, GridResult):
        lines += grid_lines(result)
    else:
        lines.append(f"search: {len(result.candidates)} candidates in the study ({result.evaluated} run now, "
                     f"{result.rounds} rounds, {result.timings.get('search', 0.0):.1f} s), {met} meet the target; "
                     f"study {result.study_name} in {result.study_url}")  # fmt: skip
    for c, why in result.finalists:
        lines.append(f"  finalist {c.number}: peak {c.peak:.3g} m/s: {why}")
    shown = result.design or result.closest
    if shown is None:
        return lines
    grid = isinstance(result, GridResult)
    lines.append(("design: " if result.found else "closest cell: " if grid else "closest candidate: ")
                 + ", ".join(_shown(k, v) for k, v in shown.params.items()))  # fmt: skip
    if result.found:
        v = result.verification
        vm = v.metrics if v else {}
        lines += ["", f"| measured on | search (verlet batch) | verification ({v.method} rtol {v.rtol:g})|"
                  if v else "| measured on | search (verlet batch) |", "|---|---|---|"]  # fmt: skip

        def us(x: Any) -> str:
            return "-" if x is None else f"{x * 1e6:.4g}"

        rows = [
            ("locking order", _num(shown.metrics.get("locking_order"), "f/{}"), _num(vm.get("locking_order"), "f/{}")),
            ("impulse period [us]", us(shown.metrics.get("impulse_period")), us(vm.get("impulse_period"))),
            ("peak output [m/s]", f"{shown.peak:.4g}", _num(vm.get("peak_output_velocity"), "{:.4g}")),
            ("band centre, -6 dB width [kHz]", _band(shown.metrics), _band(vm)),
            ("contacts / yield onset", _contacts(shown.metrics.get("contacts", {})),
             _contacts(v.contacts if v else {})),
        ]  # fmt: skip
        for label, a, b in rows:
            lines.append(f"| {label} | {a} | {b} |")
        if result.margin is not None:
            m = result.margin
            lines.append("")
            lines.append(f"margin: the target holds for drive amplitude +-{m.amplitude:.0%} and precompression "
                         f"+-{m.precompression:.0%} ({m.meets.sum()} of {m.meets.size} grid points; "
                         f"{m.level:.0%} of the box asked)")  # fmt: skip
    return lines


def lab_line(scene: Any, lab: Any | None) -> str:
    """The design's drive as a lab.yaml / generator line where the drive chain is known (--lab)."""
    d = scene.drive
    if lab is None or lab.function_generator is None:
        return (f"lab: burst {d.frequency:.6g} Hz, {d.cycles} cycles, tip amplitude {d.amplitude * 1e6:.4g} um "
                "(give --lab LAB.yaml for the generator's Vpp: it needs the horn's gain)")  # fmt: skip
    from ...instruments.lab import check_burst, drive_amplitude

    g = lab.function_generator
    vpp = drive_amplitude(d.amplitude, g)
    line = f"lab: function_generator: {{frequency: {d.frequency:.6g}, cycles: {d.cycles}, amplitude: {vpp:.4g}}}  # Vpp"
    try:
        check_burst(d.frequency, d.cycles, vpp, g)
    except Exception as exc:  # noqa: BLE001 - a lab limit: say it, the design stands
        line += f" (past the lab's limits: {exc})"
    return line
