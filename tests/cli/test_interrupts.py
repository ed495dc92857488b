"""Ctrl-C (and SIGTERM) during `granchain simulate`: every kind of solver stops, keeps what it computed, exits 130."""

from __future__ import annotations

import signal
import subprocess
import sys
import time

import numpy as np
import pytest

CASES = {
    # A fixed-step run, the compiled adaptive one, and a scipy peer (a Python callback per evaluation).
    "verlet": ["paper-10", "--set", "duration=0.3", "--set", "output.every=10000"],
    "dopri5": ["paper-10", "--set", "duration=0.05", "--set", "horn.drive.cycles=4000", "--set", "output.every=1000",
               "--set", "solver={method: dopri5, rtol: 1.0e-10}"],
    "scipy_lsoda": ["paper-3", "--set", "duration=40e-3", "--set", "horn.drive.cycles=4000",
                    "--set", "output.every=100", "--set", "solver={method: scipy_lsoda, rtol: 1.0e-8}"],
}  # fmt: skip


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
@pytest.mark.parametrize("method", list(CASES))
def test_an_interrupted_simulate_keeps_the_output_and_exits_130(tmp_path, method, sig):
    out = tmp_path / "x.npz"
    proc = subprocess.Popen([sys.executable, "-m", "granchain_ros.cli", "simulate", *CASES[method], "--out", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)  # fmt: skip
    first = proc.stderr.readline()  # the progress bar's first line: the run is under way
    assert first.startswith("simulating "), first + proc.stderr.read()
    started = time.perf_counter()
    time.sleep(0.5)
    proc.send_signal(sig)
    stdout, stderr = proc.communicate(timeout=60)
    acted = time.perf_counter() - started
    assert proc.returncode == 130, stdout + stderr
    assert acted < 60, f"the run went on for {acted:.1f} s after the signal"  # a run to its end takes minutes
    assert "interrupted at t = " in stdout and "Traceback" not in stderr
    data = np.load(out)
    duration = float([a for a in CASES[method] if a.startswith("duration=")][0].split("=")[1])
    assert 0 < data["t"][-1] < duration
    assert data["v"].shape == (len(data["t"]), 10 if "paper-10" in CASES[method] else 3)
    assert np.isfinite(data["v"]).all()
    assert method in str(data["scene"])
