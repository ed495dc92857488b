"""The twin: the measured drive (issue 14, part 1) and `granchain calibrate` on sessions written by independent code.

The sessions are written by tests/independent_rig.py: scipy's DOP853 on a numpy right-hand side of
the paper's Eqs. 2-4 with its own horn ODE, sharing nothing with granchain's kernels.
"""

from pathlib import Path

import numpy as np
import pytest
import yaml
from independent_rig import Rig, write_session

from granchain_ros.cli import main
from granchain_ros.physics import load_scene, simulate
from granchain_ros.physics.batch import simulate_batch
from granchain_ros.physics.measured import DriveStream, SampledDrive

RATE = 10.0e6  # Hz, the vibrometer's
#: What docs/twin.md states the measured drive costs (relative L2 of the output, paper-6, 300 us, 10 MHz; its
#: stamped block, from `granchain bench calibrate`, measured 3.81e-06 and 6.43e-02 on the same samples and noise).
STATED_NOISELESS = 1.0e-5
STATED_NOISY = 0.07  # with 1 mm/s rms noise on the input channel


def measured_twin(scene, velocity, rate=RATE):
    """`scene` driven by `velocity` [m/s] sampled at `rate` (its horn_resonance dropped: the record is the tip)."""
    return scene.driven_by(SampledDrive(velocity, rate, source="record.csv"))


def write_csv(path, t, *columns, header="time [s],input [m/s],output [m/s]"):
    with open(path, "w") as f:
        f.write(header + "\n")
        for row in zip(t, *columns, strict=True):
            f.write(",".join(f"{x:.12e}" for x in row) + "\n")
    return path


def one_line_error(capsys, kind="file error"):
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith(f"granchain: {kind}:"), err
    assert "Traceback" not in err
    return err


# ----------------------------------------------------------------------------- the measured drive


def test_interpolant_reproduces_a_cubic_and_integrates_it_exactly():
    """Catmull-Rom is exact for quadratics away from the first interval; its integral is exact piece by piece."""
    h = 1.0 / RATE
    t = np.arange(200) * h
    y = 3.0 + 2.0e5 * t - 4.0e10 * t**2  # m/s
    drive = SampledDrive(y, RATE)
    tq = np.linspace(2 * h, 190 * h, 777)
    u, v = drive.tip_motion(tq)
    np.testing.assert_allclose(v, 3.0 + 2.0e5 * tq - 4.0e10 * tq**2, rtol=1e-12, atol=1e-12)
    # displacement from rest at the first sample: the first interval's slope is one-sided (error O(h^3) there once)
    exact = 3.0 * tq + 1.0e5 * tq**2 - 4.0e10 * tq**3 / 3.0
    np.testing.assert_allclose(u, exact, rtol=0, atol=4.0e10 * h**3)


def test_blocks_give_the_whole_record_numbers_bit_for_bit():
    rng = np.random.default_rng(3)
    y = np.sin(2 * np.pi * 73e3 * np.arange(5000) / RATE) + 1e-3 * rng.standard_normal(5000)
    whole = SampledDrive(y, RATE)
    dt = 1.0e-9
    stream = DriveStream(RATE, keep=300)  # a small window: samples are dropped along the way
    got_u, got_v, step, fed = [], [], 0, 0
    while fed < len(y):
        size = int(rng.integers(1, 400))
        stream.extend(y[fed : fed + size])
        fed += size
        ready = stream.ready_steps(dt)
        if ready > step:
            u, v = stream.tip_steps(dt, step, ready - step)
            got_u.append(u)
            got_v.append(v)
            step = ready
    u, v = whole.tip_steps(dt, 0, step)
    assert step == (len(y) - 2) * 100  # every step before the last interval the samples determine
    assert np.array_equal(np.concatenate(got_u), u) and np.array_equal(np.concatenate(got_v), v)


def test_measured_drive_reproduces_the_closed_form_within_the_stated_figure():
    """paper-6, 300 us: the closed-form burst against the same burst sampled at 10 MHz, without and with noise."""
    base = load_scene("paper-6", {"duration": 300e-6})
    reference = simulate(base).output
    t = np.arange(3005) / RATE
    tip = base.horn().tip_motion(t)[1]
    clean = simulate(measured_twin(base, tip)).output
    noisy = simulate(measured_twin(base, tip + 1e-3 * np.random.default_rng(0).standard_normal(len(t)))).output
    l2 = [np.linalg.norm(x - reference) / np.linalg.norm(reference) for x in (clean, noisy)]
    assert l2[0] < STATED_NOISELESS
    assert l2[1] < STATED_NOISY
    assert l2[0] < l2[1] / 100  # without noise the interpolant's error is far below the noise's


def test_batch_kernel_runs_the_measured_drive_as_simulate_does():
    base = load_scene("paper-3", {"duration": 80e-6})
    tip = base.horn().tip_motion(np.arange(900) / RATE)[1]
    scenes = [measured_twin(base, tip).replaced({"damping": d}) for d in (0.1, 0.5)] + [base]
    for scene, out in zip(scenes, simulate_batch(scenes), strict=True):
        assert np.array_equal(out.output, simulate(scene).output)


def _scene_file(tmp_path, record, **drive):
    scene = tmp_path / "measured.yaml"
    data = yaml.safe_load(load_scene("paper-3").to_yaml())
    data["effects"] = [e for e in data["effects"] if e != "horn_resonance"]
    data["horn"].pop("q_factor", None)
    data["horn"].pop("resonance_frequency", None)
    data["horn"]["drive"] = {"measured": record.name, "frequency": 73.0e3, **drive}
    data["duration"] = 50e-6
    scene.write_text(yaml.safe_dump(data))
    return scene


def test_simulate_takes_a_measured_drive_relative_to_the_scene_file(tmp_path, capsys):
    t = np.arange(600) / RATE
    tip = load_scene("paper-3").horn().tip_motion(t)[1]
    record = write_csv(tmp_path / "session.csv", t, tip, np.zeros_like(t))
    assert main(["simulate", str(_scene_file(tmp_path, record)), "--out", str(tmp_path / "run.npz")]) == 0
    run = np.load(tmp_path / "run.npz")
    np.testing.assert_allclose(run["horn_v"][::10], tip[: len(run["horn_v"][::10])], rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    "case, problem",
    [
        ("output only", "no input channel"),
        ("1 MHz", "samples per drive period"),
        ("short", "less than the scene's duration"),
        ("nan", "NaN or Inf"),
        ("dop853", "verlet"),
    ],
)
def test_bad_measured_drives_are_one_line_naming_the_file(tmp_path, capsys, case, problem):
    rate = 1.0e6 if case == "1 MHz" else RATE
    n = 300 if case == "short" else int(60e-6 * rate) + 10
    t = np.arange(n) / rate
    tip = np.sin(2 * np.pi * 73e3 * t)
    if case == "nan":
        tip[7] = np.nan
        record = tmp_path / "session.npz"
        np.savez(record, t=t, input=tip, output=np.zeros_like(t))
    elif case == "output only":
        record = write_csv(tmp_path / "session.csv", t, tip, header="time [s],output [m/s]")
    else:
        record = write_csv(tmp_path / "session.csv", t, tip, np.zeros_like(t))
    scene = _scene_file(tmp_path, record)
    extra = ["--set", "solver.method=dop853"] if case == "dop853" else []
    assert main(["simulate", str(scene), *extra]) == 2
    err = one_line_error(capsys, "scene error" if case == "dop853" else "file error")
    assert problem in err.lower() or problem in err
    if case != "dop853":
        assert record.name in err


# ----------------------------------------------------------------------------- calibrate


def _fitted(path):
    return yaml.safe_load(Path(path).read_text())["calibration"]["fitted"]


def _calibrate_and_check(tmp_path, capsys, rig, seed):
    session = write_session(tmp_path / f"s{rig.spheres}.csv", rig, seed=seed)
    out = tmp_path / "C.yaml"
    args = [str(session), "--scene", "paper-6", "--set", f"chain.spheres={rig.spheres}"]
    assert main(["calibrate", *args, "--fit", "damping", "precompression", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "correlation matrix" in text and "noise floor" in text and "model evaluations" in text
    fitted = _fitted(out)
    for key, true, bound in (("damping", rig.damping, 0.08), ("precompression", rig.precompression, 0.12)):
        value, sigma = fitted[key]["value"], fitted[key]["sigma"]
        assert not fitted[key]["undetermined"]
        assert abs(value - true) <= bound * true, (key, value, true)
        assert abs(value - true) <= 2 * sigma, (key, value, sigma, true)  # within the printed 2-sigma
    assert main(["simulate", str(out), "--out", str(tmp_path / "twin.npz")]) == 0
    return out


def test_calibrate_recovers_damping_and_precompression_of_an_independent_rig(tmp_path, capsys):
    out = _calibrate_and_check(tmp_path, capsys, Rig(spheres=4, damping=0.5, precompression=0.02), seed=1)
    # the calibrated scene reproduces the twin the fit found: its output, at the data's samples, fits the record
    record = np.loadtxt(tmp_path / "s4.csv", delimiter=",", skiprows=1)
    twin = np.load(tmp_path / "twin.npz")
    n = len(twin["t"][::10])
    residual = record[:n, 2] - twin["v"][::10, -1]
    assert np.sqrt(np.mean(residual**2)) < 3 * 1e-3  # below 3 x the 1 mm/s noise floor
    assert yaml.safe_load(out.read_text())["solver"]["method"] == "verlet"


@pytest.mark.hard
@pytest.mark.parametrize(
    "rig", [Rig(spheres=5, damping=0.2, precompression=0.006), Rig(spheres=6, damping=0.42, precompression=0.03)]
)
def test_calibrate_recovers_other_chains(tmp_path, capsys, rig):
    _calibrate_and_check(tmp_path, capsys, rig, seed=rig.spheres)


def test_a_key_the_data_cannot_determine_is_reported_as_such(tmp_path, capsys):
    """The output depends on the spheres' modulus and Poisson ratio only through E / (1 - nu^2): one direction."""
    session = write_session(tmp_path / "s.csv", Rig(spheres=4), duration=80e-6, seed=2)
    args = [str(session), "--scene", "paper-6", "--set", "chain.spheres=4", "--fit", "chain.youngs_modulus",
            "chain.poisson_ratio", "--out", str(tmp_path / "C.yaml")]  # fmt: skip
    assert main(["calibrate", *args]) == 1  # it ran, but leaves a key undetermined: no scene under the asked name
    text = capsys.readouterr().out
    assert not (tmp_path / "C.yaml").exists()
    fitted = _fitted(tmp_path / "C.undetermined.yaml")
    assert fitted["chain.poisson_ratio"]["undetermined"]
    assert "undetermined" in text and "C.undetermined.yaml, not" in text


@pytest.mark.parametrize(
    "make, problem",
    [
        (lambda d: write_csv(d / "s.csv", np.arange(100) / RATE, np.zeros(100), header="t,output"), "input channel"),
        (lambda d: d / "missing.csv", "missing.csv"),
        (lambda d: (d / "s.csv").write_text("time,input,output\n0,1,2\n1e-7,1\n") and d / "s.csv", "s.csv"),
    ],
)
def test_bad_sources_are_one_line(tmp_path, capsys, make, problem):
    source = make(tmp_path)
    assert main(["calibrate", str(source), "--scene", "paper-6", "--fit", "damping"]) == 2
    err = one_line_error(capsys)
    assert problem in err


def test_non_finite_samples_given_as_arrays_are_refused_too():
    y = np.zeros(1000)
    y[500] = np.inf
    with pytest.raises(Exception, match=r"record.csv: the input channel has 1 non-finite samples \(NaN or Inf\)"):
        measured_twin(load_scene("paper-3", {"duration": 50e-6}), y)


# ----------------------------------------------------------------------------- the live twin


def _blocks(session, topic):
    from granchain_msgs.msg import WaveformBlock
    from rclpy.serialization import deserialize_message

    from granchain_ros.io.sessions.reader import iter_session_messages

    msgs = [deserialize_message(d, WaveformBlock) for _, _, _, _, d in iter_session_messages(session, ["/" + topic])]
    msgs.sort(key=lambda m: m.sequence)
    assert [m.sequence for m in msgs] == list(range(len(msgs)))
    return msgs, np.concatenate([np.asarray(m.samples) for m in msgs])


def test_live_twin_equals_simulate_on_the_calibrated_scene_sample_for_sample(tmp_path, capsys):
    """A file source plays an independent rig's session; the twin node, fed its input channel block by block,
    publishes what `simulate` computes for the calibrated scene (the same record as its measured drive)."""
    from granchain_ros.io.records import with_measured_drive

    rig = Rig(spheres=4, damping=0.45, precompression=0.015)
    session = write_session(tmp_path / "s.csv", rig, duration=60e-6, seed=4)
    data = yaml.safe_load(load_scene("paper-6").to_yaml())
    data["chain"]["spheres"] = 4
    data["damping"], data["precompression"] = rig.damping, rig.precompression
    data["effects"] = ["contact_damping", "precompression"]
    data["horn"] = {"material": "chrome_steel", "drive": {"measured": "s.csv", "frequency": 73.0e3}}
    data["duration"] = 55e-6
    calibrated = tmp_path / "C.yaml"
    calibrated.write_text(yaml.safe_dump(data))
    recording = tmp_path / "twin.mcap"
    args = ["run", "paper-6", "--set", "chain.spheres=4", "--source", f"file:{session}", "--twin", str(calibrated),
            "--record", str(recording)]  # fmt: skip
    assert main(args) == 0
    text = capsys.readouterr().out
    assert "twin residual rms" in text
    expected = simulate(with_measured_drive(load_scene(calibrated))).output
    msgs, twin = _blocks(recording, "twin/output/velocity")
    assert msgs[0].source == "simulated" and msgs[0].target == "sphere_4" and msgs[0].sample_rate == 100e6
    assert len(twin) == len(expected) and np.array_equal(twin, expected)
    # the residual: the measured output (the CSV's, at 10 MHz) minus every 10th twin sample
    record = np.loadtxt(session, delimiter=",", skiprows=1)
    _, residual = _blocks(recording, "twin/residual")
    n = len(residual)
    assert n == (len(expected) - 1) // 10 + 1
    np.testing.assert_allclose(residual, record[:n, 2] - expected[::10], rtol=0, atol=1e-12)
    rms = float(np.sqrt(np.mean(residual**2)))
    assert f"{rms:.4g} m/s" in text


def test_twin_with_a_lab_whose_digitizer_has_no_input_channel_is_refused(tmp_path, capsys):
    lab = Path(__file__).parents[2] / "docs" / "lab.example.yaml"  # its input channel is commented out
    assert main(["run", "paper-3", "--instruments", str(lab), "--twin"]) == 2
    err = one_line_error(capsys, "option error")
    assert "input channel" in err and "digitizer" in err


# ----------------------------------------------------------------------------- the drive chain


def test_drive_gain_is_recovered_from_a_session_on_simulated_instruments(tmp_path, capsys):
    """Simulated generator (horn_gain 3 um/V: the volts it is sent) and digitizer (the virtual rig, 1 mm/s noise)."""
    import re

    lab = tmp_path / "lab.yaml"
    lab.write_text(
        "function_generator: {driver: simulated, horn_gain: 3.0e-6, limits: {max_amplitude: 2.0}}\n"
        "digitizer: {driver: simulated, sample_rate: 10.0e6, points: 1000, channels: "
        "{output: {channel: 1, sensitivity: 1.0}, input: {channel: 2, sensitivity: 1.0}}}\n"
    )
    session = tmp_path / "lab.mcap"
    noisy = ["--set", "effects=[contact_damping, precompression, horn_resonance, vibrometer_noise]", "--set",
             "vibrometer.noise_floor=1e-3"]  # fmt: skip
    assert main(["run", "paper-3", *noisy, "--instruments", str(lab), "--record", str(session)]) == 0
    capsys.readouterr()
    assert main(["calibrate", str(session), "--drive-gain"]) == 0
    text = capsys.readouterr().out
    assert "0.9333 Vpp" in text  # 2 x 1.4 um / 3 um/V, what the generator was sent
    gain, sigma = (float(x) for x in re.search(r"horn_gain = (\S+) m/V \+/- (\S+)", text).groups())
    assert abs(gain - 3.0e-6) <= 3 * sigma and sigma < 0.01 * gain
    assert re.search(r"^  horn_gain: \S+   # m/V", text, re.M)


def test_drive_gain_needs_a_session_recorded_with_instruments(tmp_path, capsys):
    t = np.arange(100) / RATE
    source = write_csv(tmp_path / "s.csv", t, np.zeros(100), np.zeros(100))
    assert main(["calibrate", str(source), "--scene", "paper-3", "--drive-gain"]) == 2
    assert "--instruments" in one_line_error(capsys)


def test_calibrate_recovers_the_wall_modulus_of_a_simulated_session_on_dask_with_a_report(tmp_path, capsys):
    """A session synthesised with `simulate` (resonant horn, 150 us) from a known wall modulus and damping, 1 mm/s
    noise on both channels; the grid on two local Dask workers; the report's figures."""
    truth = load_scene("paper-6", {"chain.spheres": 4, "wall.youngs_modulus": 4.0e9, "damping": 0.5,
                                   "duration": 152e-6})  # fmt: skip
    run = simulate(truth)
    rng = np.random.default_rng(8)
    t = run.t[::10]
    tip = run.horn_v[::10] + 1e-3 * rng.standard_normal(len(t))
    out = run.output[::10] + 1e-3 * rng.standard_normal(len(t))
    session = write_csv(tmp_path / "wall.csv", t, tip, out)
    report = tmp_path / "report"
    args = [str(session), "--scene", "paper-6", "--set", "chain.spheres=4", "--fit", "damping", "wall.youngs_modulus",
            "--out", str(tmp_path / "C.yaml"), "--report", str(report), "--workers", "2"]  # fmt: skip
    assert main(["calibrate", *args]) == 0
    fitted = _fitted(tmp_path / "C.yaml")
    for key, true in (("damping", 0.5), ("wall.youngs_modulus", 4.0e9)):
        assert abs(fitted[key]["value"] - true) <= 2 * fitted[key]["sigma"], (key, fitted[key], true)
    for name in ("twin_output.png", "misfit_landscape.png"):
        assert (report / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_rerun_and_view_overlay_the_twin_output_and_its_residual(tmp_path, capsys):
    from rerun.chunk import RrdReader

    def column(rrd, name):
        tbl = RrdReader(rrd).stream().collect().reader(index="sim_time").to_arrow_table()
        return np.array([v[0] for v in tbl.column(name).to_pylist() if v is not None])

    session, live, viewed = tmp_path / "s.mcap", tmp_path / "live.rrd", tmp_path / "view.rrd"
    assert (
        main(["run", "paper-3", "--duration", "40e-6", "--twin", "--record", str(session), "--rerun", str(live)]) == 0
    )
    assert main(["view", str(session), "--out", str(viewed)]) == 0
    _, twin = _blocks(session, "twin/output/velocity")
    _, residual = _blocks(session, "twin/residual")
    for rrd in (live, viewed):
        assert np.array_equal(column(rrd, "/waveforms/twin_output:Scalars:scalars"), twin)
        assert np.array_equal(column(rrd, "/residual/measured_minus_twin:Scalars:scalars"), residual)
    # the same scene's twin, driven by its own simulated input at 100 MHz, follows it to the interpolant's error
    assert np.max(np.abs(residual)) < 1e-6 * np.max(np.abs(twin))


# ----------------------------------------------------------------------------- the assimilating twin


def test_live_assimilating_twin_flags_a_changed_rig_and_its_record_is_whole(tmp_path, capsys):
    """An independent rig whose damping goes up 30% at 100 us (of 150 us), played by a file source; the twin with
    --assimilate publishes what `assimilate` computes offline (the same noise floors: the first 1024 samples of each
    channel), its /diagnostics go WARN after the change, the run summary gives the residual per 50 us, and the
    recording holds the twin's scene with its provenance and the record's simulated span."""
    from diagnostic_msgs.msg import DiagnosticArray
    from independent_rig import write_changed_session
    from rclpy.serialization import deserialize_message

    from granchain_ros.analysis.assimilation import AssimilationSettings, assimilate
    from granchain_ros.analysis.calibration.data import noise_floor
    from granchain_ros.io.sessions.inspection import inspect_session
    from granchain_ros.io.sessions.reader import iter_session_messages

    rig = Rig(spheres=5, damping=0.38, precompression=0.0085, q_factor=30.0)
    changed = Rig(spheres=5, damping=0.38 * 1.3, precompression=0.0085, q_factor=30.0)
    session = write_changed_session(tmp_path / "s.csv", rig, changed, at=100e-6, duration=150e-6, seed=6)
    data = yaml.safe_load(load_scene("paper-6").to_yaml())
    data["chain"]["spheres"] = 5
    data["damping"], data["precompression"] = rig.damping, rig.precompression
    data["effects"] = ["contact_damping", "precompression"]
    data["horn"] = {"material": "chrome_steel", "drive": {"measured": "s.csv", "frequency": 73.0e3}}
    data["duration"] = 149.8e-6
    data["name"] = "calibrated-5"
    data["calibration"] = {"source": str(session), "window": 60e-6}  # provenance, as calibrate writes it (in part)
    calibrated = tmp_path / "C.yaml"
    calibrated.write_text(yaml.safe_dump(data))
    recording = tmp_path / "twin.mcap"
    args = ["run", "paper-6", "--set", "chain.spheres=5", "--source", f"file:{session}", "--twin", str(calibrated),
            "--assimilate", "--record", str(recording), "--rerun", str(tmp_path / "live.rrd")]  # fmt: skip
    assert main(args) == 0
    text = capsys.readouterr().out
    record = np.loadtxt(session, delimiter=",", skiprows=1)
    inp, out = record[:, 1], record[:, 2]
    floors = noise_floor(out[:1024], RATE), noise_floor(inp[:1024], RATE)
    offline, twin = assimilate(load_scene(calibrated), RATE, inp, out, *floors, AssimilationSettings())
    for topic, expected in (("twin/output/velocity", offline.forecast), ("twin/residual", offline.residual),
                            ("twin/innovation", offline.innovation), ("twin/spread", offline.spread)):  # fmt: skip
        msgs, got = _blocks(recording, topic)
        assert msgs[0].sample_rate == RATE
        assert np.array_equal(got, expected), topic
    from rerun.chunk import RrdReader

    table = RrdReader(tmp_path / "live.rrd").stream().collect().reader(index="sim_time").to_arrow_table()
    for entity, expected in (("residual/normalised_innovation", offline.innovation),
                             ("residual/ensemble_spread", offline.spread)):  # fmt: skip
        logged = [v[0] for v in table.column(f"/{entity}:Scalars:scalars").to_pylist() if v is not None]
        assert np.array_equal(np.array(logged), expected), entity  # viewed in Rerun beside the residual
    assert 100e-6 <= twin.flagged_at / RATE <= 150e-6
    warned = []
    for _, _, _, _, raw in iter_session_messages(recording, ["/diagnostics"]):
        warned += [s.message for s in deserialize_message(raw, DiagnosticArray).status
                   if s.level == b"\x01" and "twin" in s.name]  # fmt: skip
    assert any("the rig has changed" in m for m in warned), warned
    assert f"raised at {twin.flagged_at / RATE * 1e6:.1f} us" in text
    assert "twin forecast residual rms per 50 us segment" in text and "over the fitted window (60.0 us)" in text
    summary = inspect_session(recording)
    # the file source's record: 1501 samples of 0.1 us, its clock ends at 150.1 us; the wall clock's span is apart
    assert summary.simulated == pytest.approx((0.0, 150.1e-6), abs=1e-12)
    lines = "\n".join(summary.lines())
    assert "(wall clock); simulated time 0.0 .. 150.1 us" in lines
    assert "twin: calibrated-5" in lines and "assimilating (32 members" in lines
    assert f"calibrated from {session}" in lines
    assert "the twin's scene" in lines and "damping: 0.38" in lines


@pytest.mark.parametrize(
    "extra, problem",
    [(["--assimilate", "--members", "2"], "--members"), (["--block", "2000"], "--block"), (["--out", "t.csv"], ".npz")],
)
def test_twin_replay_refuses_bad_options_with_one_line(tmp_path, capsys, extra, problem):
    t = np.arange(600) / RATE
    source = write_csv(tmp_path / "s.csv", t, np.sin(2 * np.pi * 73e3 * t), np.zeros_like(t))
    assert main(["twin", str(source), "--scene", "paper-3", *extra]) == 2
    assert problem in one_line_error(capsys, "option error")


def test_twin_replay_refuses_a_record_without_an_output_channel_and_run_assimilate_without_twin(tmp_path, capsys):
    t = np.arange(600) / RATE
    source = write_csv(tmp_path / "s.csv", t, np.zeros_like(t), header="time [s],input [m/s]")
    assert main(["twin", str(source), "--scene", "paper-3"]) == 2
    assert "output" in one_line_error(capsys)
    assert main(["run", "paper-3", "--assimilate"]) == 2
    assert "--twin" in one_line_error(capsys, "option error")


class _StopAfter:
    """A stop event that is set once it has been asked `checks` times (the run's Ctrl-C, mid-record)."""

    def __init__(self, checks: int) -> None:
        self.checks, self.asked = checks, 0

    def is_set(self) -> bool:
        self.asked += 1
        return self.asked > self.checks


def test_ctrl_c_stops_an_assimilating_twin_between_slices_of_a_whole_record_block(tmp_path, context):
    """A file source sends its whole record as one block: the twin feeds it FEED_SLICE samples at a time and stops
    between slices once the run stops, so Ctrl-C does not wait for the whole record's assimilation. What it fed is
    the whole record's numbers (the offline `assimilate`) up to where it stopped."""
    from granchain_msgs.msg import WaveformBlock
    from rclpy.parameter import Parameter

    from granchain_ros.analysis.assimilation import AssimilationSettings, assimilate
    from granchain_ros.nodes.convert import stamp, to_field
    from granchain_ros.nodes.twin import FEED_SLICE, TwinNode

    rig = Rig(spheres=5, damping=0.38, precompression=0.0085, q_factor=30.0)
    session = write_session(tmp_path / "s.csv", rig, 60e-6, seed=3)
    t, inp, out = np.loadtxt(session, delimiter=",", skiprows=1, unpack=True)
    data = yaml.safe_load(load_scene("paper-6").to_yaml())
    data["chain"]["spheres"], data["damping"], data["precompression"] = 5, rig.damping, rig.precompression
    data["effects"], data["duration"], data["name"] = ["contact_damping", "precompression"], 59.8e-6, "calibrated-5"
    data["horn"] = {"material": "chrome_steel", "drive": {"measured": str(session), "frequency": 73.0e3}}
    params = {"scene_yaml": yaml.safe_dump(data), "assimilate": True, "members": 8, "output_noise": 1e-3,
              "input_noise": 1e-3}  # fmt: skip
    node = TwinNode(context=context, parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])
    try:
        node.stop_event = _StopAfter(4)  # asked once per block (2), then before each slice: 2 slices fed
        for on_block, samples in ((node._on_output, out), (node._on_input, inp)):
            msg = WaveformBlock(sequence=0, sample_rate=RATE, quantity="velocity", unit="m/s",
                                source=WaveformBlock.SOURCE_MEASURED, samples=to_field(samples))  # fmt: skip
            msg.header.stamp = stamp(0.0)
            on_block(msg)
        fed = len(node.residual)
        assert FEED_SLICE < fed <= 2 * FEED_SLICE < len(t) - FEED_SLICE  # it stopped: most was not fed
        offline, _ = assimilate(node.scene, RATE, inp, out, 1e-3, 1e-3, AssimilationSettings(members=8))
        assert np.array_equal(node.residual, offline.residual[:fed])
    finally:
        node.destroy_node()
