"""The paper report and the regime map: the numbers it states against the paper's, and its files."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from granchain_ros.cli import main
from granchain_ros.physics import load_scene, simulate
from granchain_ros.physics.contact import chain_constants, overlaps
from granchain_ros.physics.scene import scene_source
from granchain_ros.studies.report.effect_sets import quick_effect_sets
from granchain_ros.studies.report.paper import PAPER
from granchain_ros.studies.report.regime import REGIME_AMPLITUDES, SMALL_GRID, subharmonic_windows


@pytest.fixture(scope="module")
def report(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("report")
    # --quick: the small regime grid and the first effect sets (the shipped report runs the full ones).
    assert main(["report", "paper", "--out", str(out), "--workers", "2", "--quick"]) == 0
    return out


def test_report_states_periods_lines_and_locking_against_the_paper(report: Path) -> None:
    text = (report / "report.md").read_text()
    for n, period, k in ((3, 27, 2), (6, 41, 3), (10, 55, 4)):
        row = re.search(rf"^\| {n} \| [\d.]+ um \| ([\d.]+) us \({period} us\) \| ([+-][\d.]+)% \|.*\| f/{k} \|$",
                        text, re.M)  # fmt: skip
        assert row, f"no period row for {n} spheres"
        assert abs(float(row.group(1)) - period) / period < 0.03
    # Soliton speeds: measured here against the paper's numerical 444, 588, 621 m/s, within 3%.
    for n, paper in ((3, 444), (6, 588), (10, 621)):
        row = re.search(rf"^\| {n} \| [\d.]+ m/s \| \d+ m/s \| (\d+) m/s \|", text, re.M)
        assert row and abs(int(row.group(1)) - paper) / paper < 0.03
    assert "The paper does not state its drive amplitudes" in text


def test_regime_map_files_and_the_paper_chains_lock_where_it_says(report: Path) -> None:
    import pyarrow.parquet as pq

    rows = pq.read_table(report / "regime_map.parquet").to_pylist()
    assert len(rows) == SMALL_GRID.size and all(r["status"] == "ok" for r in rows)
    for name in ("regime_map.png", "regime_map.md", "regime_map.sweep.yaml", "fig8_spectra.png",
                 "paper-10/fig9_velocities.png", "paper-10/fig11_displacements.png", "regime_map_sustained.parquet",
                 "regime_map_sustained.sweep.yaml", "effect_sets.png", "paper_drive.png"):  # fmt: skip
        assert (report / name).stat().st_size > 500, name
    # Each of the paper's chains has a window of drive locked at its subharmonic.
    for n, k in ((3, 2), (6, 3), (10, 4)):
        assert any(w[0] == k for w in subharmonic_windows(rows, n)), n
    # And at the lowest drive every chain simply follows the drive (k = 1).
    low = [r for r in rows if r["horn.drive.amplitude"] == REGIME_AMPLITUDES[0]]
    assert all(r["locking_order"] == 1 for r in low)
    # The sustained test: a 60-cycle drive; the weakly nonlinear response repeats every period, and none of
    # the paper's transient trains lasts at its order (the finding, from both codes).
    sustained = pq.read_table(report / "regime_map_sustained.parquet").to_pylist()
    assert len(sustained) == SMALL_GRID.size
    assert {r["horn.drive.cycles"] for r in sustained} == {60}
    for r in sustained:
        if r["horn.drive.amplitude"] == REGIME_AMPLITUDES[0]:
            assert r["sustained_order"] == 1 and r["sustained_residual"] < 0.01
    for n, k in ((3, 2), (6, 3), (10, 4)):
        for _, lo, hi in (w for w in subharmonic_windows(rows, n) if w[0] == k):
            held = [r for r in sustained if r["chain.spheres"] == n and lo <= r["horn.drive.amplitude"] <= hi]
            assert held and all(r["sustained_order"] != k for r in held)


def test_report_states_the_yield_excess_against_a_hand_calculation(report: Path) -> None:
    text = (report / "report.md").read_text()
    for name in ("paper-3", "paper-6", "paper-10"):
        scene = load_scene(name)
        r = simulate(scene)
        # p0 = (2 E*/pi) sqrt(delta/R*) at the sphere-sphere contacts: E* = E/(2 (1 - nu^2)), R* = R/2.
        m = scene.sphere_material
        delta = overlaps(r.u, r.horn_u, chain_constants(scene))[:, 1 : scene.spheres].max()
        pressure = (
            2 * (m.youngs_modulus / (2 * (1 - m.poisson_ratio**2))) / math.pi * math.sqrt(delta / (scene.radius / 2))
        )
        row = re.search(
            rf"^\| {name} \| sphere \| ([\d.]+) GPa \| 3.2 GPa \(chrome_steel\) \| ([\d.]+)x \|$", text, re.M
        )
        assert row, name
        assert float(row.group(1)) * 1e9 == pytest.approx(pressure, rel=0.005)
        assert float(row.group(2)) == pytest.approx(pressure / 3.2e9, abs=0.006)
        assert float(row.group(2)) > 1.3  # past the onset of yield, as the issue found
    # Q = 40 and the amplitudes are ours; the tip reaches 1 - exp(-pi n / Q) of the label within n = 20 cycles
    # (a resonator driven at its resonance grows as 1 - exp(-zeta w t)): 79%.
    assert "our choices, not the paper's" in text
    reached = re.search(r"reaches (\d+)% of the labelled amplitude within the 20 cycles", text)
    assert reached and int(reached.group(1)) == round(100 * (1 - math.exp(-math.pi * 20 / 40)))


def test_report_holds_the_effect_set_table_at_the_paper_drive(report: Path) -> None:
    text = (report / "report.md").read_text()
    assert "## The paper at its own drive" in text
    for s in quick_effect_sets():
        if s.awaits():
            assert f"- {s.name}: awaits the effect" in text, s.name
            continue
        for n in PAPER:
            row = re.search(rf"^\| {re.escape(s.name)} \| [^|]+ \| {n} \| ([\d.]+) um \| ([\d.]+) m/s \(([\d.]+)\) "
                            r"\|.*\| (yes|no)[^|]* \|$", text, re.M)  # fmt: skip
            assert row, (s.name, n)
            peak, target = float(row.group(2)), float(row.group(3))
            assert abs(peak - target) <= 0.005 * target + 0.0001  # the root finder's tolerance, 4 digits shown
    # The plain answer: one line per chain, either who reproduces it or what comes closest.
    answer = text.split("**Which effect sets reproduce f/2, f/3, f/4 at the paper's drive:**")[1]
    for n, spec in PAPER.items():
        assert re.search(rf"^- {n} spheres: (f/{spec['k']} at the paper's drive(, robust under every check, with|"
                         r", robust with no set; fragile \(flipped by a check\) with| with)|"
                         rf"no effect set gives "
                         rf"f/{spec['k']} at the paper's drive\. Closest: )", answer, re.M), n  # fmt: skip
    # The matched-peak speeds: at the paper's v_m, within 6% of the paper's numerical speeds.
    for n, paper in ((3, 444), (6, 588), (10, 621)):
        row = re.search(rf"^\| {n} \| [\d.]+ um \| [\d.]+ m/s \([\d.]+\) \| (\d+) m/s \| {paper} m/s \|", text, re.M)
        assert row and abs(int(row.group(1)) - paper) / paper < 0.06, n


def test_regime_map_command_rewrites_its_markdown_block(report: Path, tmp_path: Path) -> None:
    doc = tmp_path / "sweeps.md"
    begin, end = "<!-- begin: granchain report regime-map -->", "<!-- end: granchain report regime-map -->"
    doc.write_text(f"# Sweeps\n\n{begin}\nold\n{end}\nafter\n")
    # The rows are already in the report's Parquet files: the sweeps resume, nothing is run again.
    assert main(["report", "regime-map", "--out", str(report), "--quick", "--markdown", str(doc)]) == 0
    text = doc.read_text()
    assert "old" not in text and text.endswith("after\n")
    block = text.split("<!-- begin: granchain report regime-map -->")[1].split("<!-- end")[0]
    assert "| tip amplitude [um] \\ N | 3 | 6 | 10 |" in block and "| 0.05 | 1 / 1 | 1 / 1 | 1 / 1 |" in block
    n = SMALL_GRID.size
    assert f"{n} scenes of a 20-cycle burst (600 us) and {n} of a 60-cycle drive (822 us): 0 of them were run" in block


def test_an_interrupted_regime_map_keeps_its_rows_draws_nothing_and_exits_130(tmp_path):
    import os
    import re
    import signal
    import subprocess
    import sys

    proc = subprocess.Popen([sys.executable, "-m", "granchain_ros.cli", "report", "regime-map", "--quick",
                             "--workers", "1", "--out", str(tmp_path)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)  # fmt: skip
    seen = b""
    # Wait for a state, not a time: the first sweep has finished a row and not yet all (its bar shows more than 0%
    # and less than 100%: a signal after its last row would land between the two sweeps, not in the first).
    while not [m for m in re.findall(rb"regime map \[[^\]]*\]\s+([0-9.]+)%", seen) if 0.0 < float(m) < 100.0]:
        chunk = os.read(proc.stderr.fileno(), 4096)
        assert chunk, seen
        seen += chunk
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    lines = (seen + err).decode().replace("\r", "\n").splitlines()
    assert proc.returncode == 130, lines
    said = [line for line in lines if line.startswith("granchain: interrupted")]
    assert len(said) == 1, lines
    last = said[0]
    assert "regime_map.parquet keeps the" in last and "the same command goes on from there" in last
    assert not (tmp_path / "regime_map.md").exists() and not (tmp_path / "regime_map.png").exists()
    assert not (tmp_path / "regime_map_sustained.parquet").exists()  # the second sweep never started
    assert "Traceback" not in (seen + err).decode()


# -- the checks of issue 27: robustness, fragility, yield, drift -------------------------------------------------
def _cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split("|")]


def test_how_robust_marks_a_run_robust_exactly_when_every_check_gives_its_order(report: Path) -> None:
    text = (report / "report.md").read_text()
    section = text.split("## How robust")[1].split("\n## ")[0]
    header = next(line for line in section.splitlines() if line.startswith("| run |"))
    names = _cells(header)[2:-3]
    assert names == ["dt/2", "drive x0.95", "drive x0.99", "drive x1.01", "drive x1.05", "half-step damping velocity"]
    rows = [_cells(line) for line in section.splitlines() if line.startswith("| ") and not line.startswith("| run")]
    assert len(rows) == 3 + 3 * len([s for s in quick_effect_sets() if not s.awaits()])
    for row in rows:
        base, checks, verdict = row[1], row[2 : 2 + len(names)], row[2 + len(names)]
        assert (verdict == "robust") == all(c == base for c in checks), row
        if verdict != "robust":  # the grade names what flips it: the integration's checks, else the drive's
            integration = any(c != base for name, c in zip(names, checks, strict=True) if not name.startswith("drive"))
            assert verdict == ("**fragile: integration**" if integration else "**fragile: drive**"), row
    # The half-step damping velocity is a real change: at least one run's order or line moves with it.
    assert "half-step damping velocity" in text.split("## In short")[1].split("## Drive amplitudes")[0]


def test_regime_map_marks_fragile_exactly_the_cells_a_check_changes(report: Path) -> None:
    import pyarrow.parquet as pq

    def key(r: dict) -> tuple:
        return (r["chain.spheres"], r["horn.drive.amplitude"])

    base = sorted(pq.read_table(report / "regime_map.parquet").to_pylist(), key=key)
    rows = pq.read_table(report / "regime_map_checks.parquet").to_pylist()
    assert len(rows) == 4 * SMALL_GRID.size and all(r["status"] == "ok" for r in rows)
    amplitudes = sorted({r["horn.drive.amplitude"] for r in base})
    groups: dict[str, list[dict]] = {}
    for r in rows:  # which check a row is, from its own values
        if r["solver.damping_velocity"] == "half_step":
            name = "half"
        elif r["solver.dt"] == 0.5e-9:
            name = "dt/2"
        else:
            x = r["horn.drive.amplitude"]
            name = f"x{min((0.99, 1.01), key=lambda f: min(abs(x / (f * a) - 1) for a in amplitudes))}"
        groups.setdefault(name, []).append(r)
    assert sorted(groups) == ["dt/2", "half", "x0.99", "x1.01"] and all(
        len(g) == SMALL_GRID.size for g in groups.values()
    )
    flipped = {j for g in groups.values() for j, r in enumerate(sorted(g, key=key))
               if r["locking_order"] != base[j]["locking_order"]}  # fmt: skip
    block = (report / "regime_map.md").read_text()
    starred = sum(line.count("*") for line in block.splitlines() if re.match(r"^\| [\d.]+ \|", line))
    assert starred == len(flipped)
    assert f"{len(flipped)} of {SMALL_GRID.size} cells are fragile" in block
    assert "Inputs: paper-6 with chain.spheres and horn.drive.amplitude swept" in block and "verlet, dt 1 ns" in block


def test_yield_report_of_a_plastic_run_against_a_hand_calculation() -> None:
    """Thornton's yield overlap d_y = (pi p_y / 2E*)^2 R* with p_y = 1.6 Y, the dent d_p = d* - F* / (k sqrt(d*))
    of the unloading from the largest overlap d*, by hand, for paper-6-plastic's sphere contacts."""
    from granchain_ros.physics.stability import yield_report

    scene = load_scene("paper-6-plastic")
    r = simulate(scene)
    m = scene.sphere_material
    e_star, r_star, p_y = m.youngs_modulus / (2 * (1 - m.poisson_ratio**2)), scene.radius / 2, 1.6 * 2.0e9
    d_y = (math.pi * p_y / (2 * e_star)) ** 2 * r_star
    d = overlaps(r.u, r.horn_u, chain_constants(scene))[:, 1 : scene.spheres].max(axis=0)
    k = 4 / 3 * e_star * math.sqrt(r_star)
    peak = k * d_y**1.5 + math.pi * p_y * r_star * (d - d_y)
    dents = d - peak / (k * np.sqrt(d))
    sphere = next(y for y in yield_report(scene, r.u, r.horn_u) if y.label == "sphere")
    assert sphere.yield_overlap == pytest.approx(d_y, rel=1e-12)
    assert sphere.largest_overlap == pytest.approx(d.max(), rel=1e-12)
    assert sphere.dent == pytest.approx(dents.max(), rel=1e-9)
    assert sphere.yielded == int(np.sum(d > d_y)) == 5 and sphere.ratio > 1.5  # the 1.95x
    assert any("the sphere contacts yielded (plasticity)" in w for w in r.warnings)


def _committed() -> str:
    return (Path(__file__).resolve().parents[2] / "docs" / "report" / "report.md").read_text()


def _row(text: str, pattern: str) -> re.Match:
    row = re.search(pattern, text, re.M)
    assert row, pattern
    return row


def test_committed_report_agrees_with_the_built_in_scenes() -> None:
    """Drift: the built-in drives' table and the -plastic scenes against docs/report/report.md, within the
    tolerances the report states (~10 s: six runs)."""
    from granchain_ros.analysis.metrics import run_metrics
    from granchain_ros.studies.report.checks_markdown import DRIFT_TOLERANCES as TOL
    from granchain_ros.studies.report.markdown import order_text

    text = _committed()
    for n, period_paper in ((3, 27), (6, 41), (10, 55)):
        scene = load_scene(f"paper-{n}")
        r = simulate(scene)
        m = run_metrics(scene, scene.output_rate, r.horn_v, r.v[:, 0], r.output)
        row = _row(text, rf"^\| {n} \| [\d.]+ um \| ([\d.]+) us \({period_paper} us\) \| [+-][\d.]+% \| ([\d.]+) kHz "
                   r"\(f/\d = [\d.]+ kHz, [+-][\d.]+%\) \| [^|]+ \| (\d+) \| (\S+) \|$")  # fmt: skip
        assert float(row[1]) == pytest.approx(m["impulse_period"] * 1e6, rel=TOL["period_tolerance"] / 100, abs=0.05)
        assert float(row[2]) == pytest.approx(m["lowest_line"] / 1e3, abs=TOL["line_tolerance"])
        assert int(row[3]) == m["impulse_count"] and row[4] == (f"f/{m['locking_order']}" if m["locking_order"]
                                                               else "none")  # fmt: skip
        peak = _row(text, rf"^\| {n} \| [\d.]+ um \| ([\d.]+) m/s \| [\d.]+ m/s \| [\d.]+x \|$")
        assert float(peak[1]) == pytest.approx(np.max(r.v[:, 0]), abs=0.005)
    for n in (3, 6, 10):
        scene = load_scene(f"paper-{n}-plastic")
        r = simulate(scene)
        m = run_metrics(scene, scene.output_rate, r.horn_v, r.v[:, 0], r.output)
        row = _row(text, rf"^\| \+ plasticity \| - \| {n} \| ([\d.]+) um \| ([\d.]+) m/s \([\d.]+\) \| ([\d.]+) kHz = "
                   r"f/[\d.]+ \| (.+?) \(f/\d\) \| (\d+) \|")  # fmt: skip
        assert scene.drive.amplitude * 1e6 == pytest.approx(float(row[1]), rel=TOL["amplitude_tolerance"] / 100)
        assert np.max(r.v[:, 0]) == pytest.approx(float(row[2]), rel=TOL["peak_tolerance"] / 100)
        assert m["lowest_line"] / 1e3 == pytest.approx(float(row[3]), abs=TOL["line_tolerance"])
        assert order_text(m) == row[4] and m["impulse_count"] == int(row[5])
        # The scene's description says what the report says of it: its order there and whether it is fragile.
        description = scene_source(f"paper-{n}-plastic")["description"]
        assert f"It gives {order_text(m)} there" in description


@pytest.mark.hard
def test_committed_paper_drive_rows_regenerate_within_the_stated_tolerances() -> None:
    """Drift, the rest: the paper's model and + plasticity at the paper's drive, root finder and every check again
    (~2 min), against the committed effect-set table and "How robust" rows."""
    from granchain_ros.studies.report.checks_markdown import DRIFT_TOLERANCES as TOL
    from granchain_ros.studies.report.checks_markdown import short_order
    from granchain_ros.studies.report.effect_sets import EFFECT_SETS
    from granchain_ros.studies.report.markdown import order_text
    from granchain_ros.studies.report.paper_drive import paper_drive
    from granchain_ros.studies.report.plasticity import plastic_set

    text = _committed()
    study = paper_drive([EFFECT_SETS[0], plastic_set()])
    for r in study.results:
        name = re.escape(r.effect_set.name)
        row = _row(text, rf"^\| {name} \| - \| {r.spheres} \| ([\d.]+) um \| ([\d.]+) m/s \([\d.]+\) \| ([\d.]+) kHz = "
                   r"f/[\d.]+ \| (.+?) \(f/\d\) \|")  # fmt: skip
        assert r.search.amplitude * 1e6 == pytest.approx(float(row[1]), rel=TOL["amplitude_tolerance"] / 100)
        assert r.search.peak == pytest.approx(float(row[2]), rel=TOL["peak_tolerance"] / 100)
        assert r.metrics["lowest_line"] / 1e3 == pytest.approx(float(row[3]), abs=TOL["line_tolerance"])
        assert order_text(r.metrics) == row[4]
        robust = _row(text, rf"^\| {name}, {r.spheres} spheres, paper's drive \([\d.]+ um\) \| (.+)$")
        cells = _cells(robust[0])
        assert cells[1 : 2 + len(r.sensitivity.checks)] == [short_order(r.sensitivity.base)] + [
            short_order(x) for x in r.sensitivity.checks.values()]  # fmt: skip


@pytest.mark.hard
def test_independent_code_confirms_the_reports_orders() -> None:
    """tests/independent_verlet.py (no granchain): the paper's model at the committed paper's drive gives the
    report's lowest lines and spectral orders for 3, 6, 10 spheres; + plasticity, 6 spheres gives the report's f/3
    at 1 ns with the predicted damping velocity, and the lowest line granchain gives at 0.25 ns with the half-step
    one, which is not f/3 (so the report's f/3 is fragile). ~1.5 min."""
    from granchain_ros.physics.solver import Solver
    from tests.independent_rig import Rig
    from tests.independent_verlet import lowest_line, run, spectral_order

    text = _committed()
    for n in (3, 6, 10):
        row = _row(text, rf"^\| the paper's model \| - \| {n} \| ([\d.]+) um \| [\d.]+ m/s \([\d.]+\) "
                   r"\| ([\d.]+) kHz = f/([\d.]+) \|")  # fmt: skip
        _, _, out, _ = run(Rig(spheres=n, amplitude=float(row[1]) * 1e-6), 1e-9, 600e-6, 1.0, plastic=False)
        line = lowest_line(out, 1e8)
        assert line / 1e3 == pytest.approx(float(row[2]), abs=0.3), n  # the committed amplitude has 4 digits
        assert spectral_order(line, 73e3) == spectral_order(float(row[2]) * 1e3, 73e3), n
    scene = load_scene("paper-6-plastic")
    rig = Rig(spheres=6, amplitude=scene.drive.amplitude)
    _, _, predicted, dents = run(rig, 1e-9, 600e-6, 1.0, plastic=True)
    row = _row(text, r"^\| \+ plasticity \| - \| 6 \| [\d.]+ um \| [\d.]+ m/s \([\d.]+\) \| ([\d.]+) kHz")
    assert lowest_line(predicted, 1e8) / 1e3 == pytest.approx(float(row[1]), abs=0.1)
    assert dents[1:6].max() == pytest.approx(112e-9, rel=0.05) and dents[6] == pytest.approx(81e-9, rel=0.05)
    _, _, half, _ = run(rig, 0.25e-9, 600e-6, 0.5, plastic=True)
    ours = simulate(scene, Solver("verlet", dt=0.25e-9, damping_velocity="half_step")).output
    lines = [lowest_line(x, 1e8) for x in (half, ours)]
    assert lines[0] == pytest.approx(lines[1], abs=1.0)  # the two codes agree (to ~5e-9 of the output)
    # ... and both lose the f/3: 16.95 kHz = f/4.31 when this was written (the issue read f/4).
    assert spectral_order(lines[0], 73e3) != 3 and spectral_order(lines[1], 73e3) != 3
    robust = _row(text, r"^\| \+ plasticity, 6 spheres, paper's drive \([\d.]+ um\) \| (.+)$")
    assert "fragile: integration" in robust[1]
