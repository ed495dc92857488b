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


# ----------------------------------------------------------------------------- the measured drive (issue 23, item 6)


def _measured_scene(folder, record, duration=50e-6):
    """paper-3 driven by `record`'s input channel (horn_resonance and its keys dropped: the record is the tip)."""
    import yaml

    from granchain_ros.physics import load_scene

    data = yaml.safe_load(load_scene("paper-3").to_yaml())
    data["effects"] = [e for e in data["effects"] if e != "horn_resonance"]
    data["horn"].pop("q_factor", None)
    data["horn"].pop("resonance_frequency", None)
    data["horn"]["drive"] = {"measured": record.name, "frequency": 73.0e3}
    data["duration"] = duration
    scene = folder / "measured.yaml"
    scene.write_text(yaml.safe_dump(data))
    return scene


def test_run_drives_the_chain_with_a_measured_drive_scene_as_simulate_does(tmp_path, capsys):
    """`granchain run` on a scene whose drive is a record (a session of tests/independent_rig.py, 1 mm/s noise on its
    input channel): the horn node publishes the record as the tip at every step, and the graph's vibrometer channels
    are simulate's of the same scene bit for bit (the graph promises that for every drive it runs)."""
    from independent_rig import Rig, write_session

    from granchain_ros.io.records import with_measured_drive
    from granchain_ros.physics import load_scene, simulate

    session = write_session(tmp_path / "s.csv", Rig(spheres=3), duration=60e-6, seed=5)
    scene = _measured_scene(tmp_path, session)
    out = tmp_path / "run.npz"
    assert main(["run", str(scene), "--out", str(out)]) == 0
    assert "sequence gaps                    input 0, output 0" in capsys.readouterr().out
    expected = simulate(with_measured_drive(load_scene(str(scene))))
    run = np.load(out)
    assert len(run["output"]) == len(expected.output) == 5001
    np.testing.assert_array_equal(run["output"], expected.output)
    np.testing.assert_array_equal(run["input"], expected.horn_v)  # the tip: the record's cubic at each output sample
    record = np.loadtxt(session, delimiter=",", skiprows=1)
    np.testing.assert_allclose(run["input"][::10], record[:501, 1], rtol=0, atol=1e-12)  # through every sample


def test_run_with_a_measured_drive_refuses_what_cannot_run_it_in_one_line(tmp_path, capsys):
    t = np.arange(300) / 10.0e6  # 30 us: less than the scene's 50 us
    record = tmp_path / "short.csv"
    np.savetxt(record, np.column_stack([t, np.sin(2 * np.pi * 73e3 * t), np.zeros_like(t)]), delimiter=",",
               header="time [s],input [m/s],output [m/s]", comments="")  # fmt: skip
    scene = _measured_scene(tmp_path, record)
    cases = [([], ("file error", "short.csv", "less than the scene's duration")),
             (["--source", f"file:{record}"], ("option error", "--source", "measured drive")),
             (["--duration", "20e-6", "--set", "solver.method=rk45"], ("scene error", "solver.method"))]  # fmt: skip
    for argv, said in cases:
        assert main(["run", str(scene), *argv]) == 2
        err = capsys.readouterr().err.strip()
        assert err.count("\n") == 0 and "Traceback" not in err and all(s in err for s in said), err


def test_calibrate_with_the_model_drive_recovers_damping_and_the_drive_amplitude(tmp_path, capsys):
    """`--drive model`: the tone burst through the resonant horn drives the model (the input channel only compared),
    so the drive's amplitude can be fitted beside damping; on a session of tests/independent_rig.py (its own horn
    ODE, 4 spheres, lambda 0.45 N s/m, A 2 um, 1 mm/s noise) both within 2.5 sigma and 0.5%; the scene written
    keeps the model drive. A base scene whose drive is measured is refused with one line."""
    import yaml
    from independent_rig import Rig, write_session

    session = write_session(tmp_path / "s.csv", Rig(spheres=4, damping=0.45), duration=150e-6, seed=3)
    out = tmp_path / "C.yaml"
    args = ["calibrate", str(session), "--scene", "paper-6", "--set", "chain.spheres=4", "--drive", "model", "--fit",
            "damping", "horn.drive.amplitude", "--out", str(out)]  # fmt: skip
    assert main(args) == 0
    assert "drive model" in capsys.readouterr().out
    written = yaml.safe_load(out.read_text())
    fitted = written["calibration"]["fitted"]
    assert written["calibration"]["drive"] == "model" and "measured" not in written["horn"]["drive"]
    for key, true in (("damping", 0.45), ("horn.drive.amplitude", 2.0e-6)):
        value, sigma = fitted[key]["value"], fitted[key]["sigma"]
        assert abs(value - true) <= 2.5 * sigma and abs(value - true) <= 0.005 * true, (key, value, sigma)
    assert written["damping"] == fitted["damping"]["value"]
    assert written["horn"]["drive"]["amplitude"] == fitted["horn.drive.amplitude"]["value"]
    assert main(["calibrate", str(session), "--scene", str(_measured_scene(tmp_path, session)), "--drive", "model",
                 "--fit", "damping"]) == 2  # fmt: skip
    err = capsys.readouterr().err.strip()
    assert err.startswith("granchain: option error: --drive = 'model': needs a base scene with the model drive"), err
