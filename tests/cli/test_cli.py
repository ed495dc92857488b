"""The command line: summaries, files, and bad input that exits 2 with the key named and no traceback."""

import subprocess
import sys

import numpy as np
import pytest

from granchain_ros.cli import main


def run(*args, stdin=None):
    return subprocess.run(
        [sys.executable, "-m", "granchain_ros.cli", *args], capture_output=True, text=True, timeout=300, input=stdin
    )


def test_scenes_lists_the_paper_chains(capsys):
    assert main(["scenes"]) == 0
    out = capsys.readouterr().out
    for name in ("paper-3", "paper-6", "paper-10"):
        assert name in out


def test_simulate_writes_arrays_and_prints_a_summary(tmp_path, capsys):
    out = tmp_path / "run.npz"
    assert main(["simulate", "paper-3", "--set", "duration=100e-6", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "peak velocity, sphere 1" in text and "impulse-train period" in text and "lowest spectral line" in text
    data = np.load(out)
    assert data["v"].shape == (len(data["t"]), 3)
    assert data["u"].shape == data["v"].shape
    assert data["horn_u"].shape == data["t"].shape == data["horn_v"].shape
    assert data["t"][-1] == pytest.approx(100e-6)


def test_plot_is_written(tmp_path):
    png = tmp_path / "fig.png"
    assert main(["simulate", "paper-3", "--set", "duration=60e-6", "--plot", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


BAD = [
    (["--set", "chain.spheres=0"], "chain.spheres"),
    (["--set", "chain.spheres=2.5"], "chain.spheres"),
    (["--set", "chain.radius=-1e-3"], "chain.radius"),
    (["--set", "chain.radius=.nan"], "chain.radius"),
    (["--set", "horn.drive.frequency=.inf"], "horn.drive.frequency"),
    (["--set", "solver.dt=0"], "solver.dt"),
    (["--set", "chain.material=unobtainium"], "chain.material"),
    (["--set", "effects=[contact_damping, warp_drive]"], "effects"),
    (["--set", "effects=[contact_damping]"], "precompression"),  # a value for an effect not listed
    (["--set", "wall.colour=red"], "wall.colour"),
    (["--set", "chain.poisson_ratio=0.7"], "chain.poisson_ratio"),
    (["--set", "duration=-1"], "duration"),
    (["--set", "output.every=0"], "output.every"),
    (["--set", "solver.method=euler"], "solver.method"),
]


@pytest.mark.parametrize("args, key", BAD, ids=[b[1] + ":" + b[0][1] for b in BAD])
def test_bad_override_exits_2_naming_the_key(args, key, capsys):
    assert main(["simulate", "paper-6", *args]) == 2
    err = capsys.readouterr().err
    assert err.startswith("granchain: scene error: ") and key in err
    assert "Traceback" not in err


@pytest.mark.parametrize(
    "text, key",
    [
        ("", "empty"),
        ("chain: [1, 2\n", "YAML"),
        ("- just\n- a list\n", "mapping"),
        ("chain: {spheres: 3, radius: 0.5e-3, material: chrome_steel}\n", "horn"),
    ],
)
def test_malformed_scene_files_exit_2(tmp_path, text, key):
    path = tmp_path / "scene.yaml"
    path.write_text(text)
    proc = run("simulate", str(path))
    assert proc.returncode == 2
    assert key in proc.stderr and "Traceback" not in proc.stderr


def test_missing_scene_file_exits_2():
    proc = run("simulate", "no-such-scene.yaml")
    assert proc.returncode == 2 and "no-such-scene.yaml" in proc.stderr and "Traceback" not in proc.stderr
