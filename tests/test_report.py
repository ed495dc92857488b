"""The paper report and the regime map: the numbers it states against the paper's, and its files."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from granchain_ros.cli import main
from granchain_ros.report import REGIME_AMPLITUDES, subharmonic_windows


@pytest.fixture(scope="module")
def report(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("report")
    assert main(["report", "paper", "--out", str(out), "--workers", "2"]) == 0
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
    assert len(rows) == 11 * 16 and all(r["status"] == "ok" for r in rows)
    for name in ("regime_map.png", "regime_map.md", "regime_map.sweep.yaml", "fig8_spectra.png",
                 "paper-10/fig9_velocities.png", "paper-10/fig11_displacements.png"):  # fmt: skip
        assert (report / name).stat().st_size > 500, name
    # Each of the paper's chains has a window of drive locked at its subharmonic.
    for n, k in ((3, 2), (6, 3), (10, 4)):
        assert any(w[0] == k for w in subharmonic_windows(rows, n)), n
    # And at the lowest drive every chain simply follows the drive (k = 1).
    low = [r for r in rows if r["horn.drive.amplitude"] == REGIME_AMPLITUDES[0]]
    assert all(r["locking_order"] == 1 for r in low)
