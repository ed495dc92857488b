"""The paper report and the regime map: the numbers it states against the paper's, and its files."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from granchain_ros.cli import main
from granchain_ros.physics import load_scene, simulate
from granchain_ros.physics.contact import chain_constants, overlaps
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
                            r"\|.*\| (yes|no) \|$", text, re.M)  # fmt: skip
            assert row, (s.name, n)
            peak, target = float(row.group(2)), float(row.group(3))
            assert abs(peak - target) <= 0.005 * target + 0.0001  # the root finder's tolerance, 4 digits shown
    # The plain answer: one line per chain, either who reproduces it or what comes closest.
    answer = text.split("**Which effect sets reproduce f/2, f/3, f/4 at the paper's drive:**")[1]
    for n, spec in PAPER.items():
        assert re.search(rf"^- {n} spheres: (f/{spec['k']} at the paper's drive with|no effect set gives "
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
    # Wait for a state, not a time: the first sweep has finished a row (its progress bar shows more than 0%).
    while not [m for m in re.findall(rb"regime map \[[^\]]*\]\s+([0-9.]+)%", seen) if float(m) > 0.0]:
        chunk = os.read(proc.stderr.fileno(), 4096)
        assert chunk, seen
        seen += chunk
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    lines = (seen + err).decode().replace("\r", "\n").splitlines()
    assert proc.returncode == 130, lines
    (last,) = [line for line in lines if line.startswith("granchain: interrupted")]
    assert "regime_map.parquet keeps the" in last and "the same command goes on from there" in last
    assert not (tmp_path / "regime_map.md").exists() and not (tmp_path / "regime_map.png").exists()
    assert not (tmp_path / "regime_map_sustained.parquet").exists()  # the second sweep never started
    assert "Traceback" not in (seen + err).decode()
