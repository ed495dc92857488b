"""The assimilating twin (analysis/assimilation.py) on sessions written by independent code (tests/independent_rig.py).

The chain is chaotic once it clatters: the open-loop twin's residual grows segment by segment; the
filter's forecast (the ensemble mean before the update that uses the sample) must stay at the noise.
The default tests cost about 25 s together on a quiet 2-core machine (three independent sessions of
up to 300 us, each integrated by DOP853 in 1-4 s, and the filter over them); the statistical runs
(false-alarm rate over 100 change-free realisations, the change flag on four changes, the calibrated
session) are `hard`.
"""

import math

import numpy as np
import pytest
import yaml
from independent_rig import Rig, integrate, write_changed_session, write_session

from granchain_ros.analysis.assimilation import (
    AssimilationSettings,
    ChangeDetector,
    EnsembleTwin,
    assimilate,
    cusum_increment,
    residual_summary,
)
from granchain_ros.analysis.calibration.data import noise_floor
from granchain_ros.physics import load_scene
from granchain_ros.physics.scene import scene_from_dict

RATE = 10.0e6  # Hz
#: The issue's clean 5-sphere session: lambda 0.38 N s/m, F0 8.5 mN, Q = 30.
RIG5 = Rig(spheres=5, damping=0.38, precompression=0.0085, q_factor=30.0)


def twin_scene(rig, duration, record, damping=None, precompression=None):
    """The twin's scene for `rig` (its true keys unless given): verlet at 1 ns, `record` its measured drive."""
    data = yaml.safe_load(load_scene("paper-6").to_yaml())
    data["chain"]["spheres"] = rig.spheres
    data["damping"] = rig.damping if damping is None else damping
    data["precompression"] = rig.precompression if precompression is None else precompression
    data["effects"] = ["contact_damping", "precompression"]
    data["horn"] = {"material": "chrome_steel", "drive": {"measured": str(record), "frequency": rig.frequency}}
    data["duration"] = duration
    data["solver"] = {"method": "verlet", "dt": 1.0e-9}
    data["output"] = {"every": 10}
    return scene_from_dict(data)


def read(path):
    record = np.loadtxt(path, delimiter=",", skiprows=1)
    return record[:, 1], record[:, 2]


def run_twin(scene, inp, out, floors=None, **settings):
    no, ni = floors or (noise_floor(out, RATE), noise_floor(inp, RATE))
    samples, twin = assimilate(scene, RATE, inp, out, no, ni, AssimilationSettings(**settings))
    return samples, twin, no


def rms(x):
    return float(np.sqrt(np.mean(np.asarray(x) ** 2)))


# ----------------------------------------------------------------------------- by hand


def test_cusum_increment_is_the_log_likelihood_ratio_of_a_doubled_variance():
    """For d ~ N(0, s^2 I_p) against N(0, 2 s^2 I_p): log L1/L0 = nis / 4 - (p / 2) ln 2 with nis = |d|^2 / s^2."""
    d = np.array([0.3, -1.2, 2.0, 0.1, -0.7])
    s2 = 1.0
    nis = float(d @ d / s2)

    def log_normal(x, var):
        return float(-0.5 * np.sum(x**2) / var - 0.5 * len(x) * math.log(2 * math.pi * var))

    assert cusum_increment(nis, 5) == pytest.approx(log_normal(d, 2 * s2) - log_normal(d, s2), rel=1e-12)


def test_residual_summary_by_hand():
    r = np.concatenate([np.full(500, 1e-3), np.full(500, 3e-3), np.full(200, 2e-3)])  # 120 us at 10 MHz
    s = residual_summary(r, RATE, 1e-3, window=30e-6)
    assert s.whole == pytest.approx(math.sqrt((500 * 1 + 500 * 9 + 200 * 4) / 1200) * 1e-3)
    assert s.fitted == pytest.approx(1e-3)  # the first 301 samples
    assert [x for _, _, x in s.segments] == pytest.approx([1e-3, 3e-3, 2e-3])
    assert s.segments[1][:2] == pytest.approx((50e-6, 100e-6))
    lines = s.lines("forecast residual")
    assert "1.00, 3.00, 2.00" in lines[-1] and "per 50 us segment" in lines[-1]


# ----------------------------------------------------------------------------- the filter


def test_forecast_never_sees_its_own_sample_and_blocks_give_the_whole_record_numbers(tmp_path):
    """60 us: a sample changed after the fact changes no forecast up to it, only later ones; fed in random pieces,
    the twin gives the whole record's numbers bit for bit."""
    rig = Rig(spheres=4, damping=0.45, precompression=0.015)
    session = write_session(tmp_path / "s.csv", rig, duration=60e-6, seed=5)
    inp, out = read(session)
    scene = twin_scene(rig, 59e-6, session)
    floors = (noise_floor(out, RATE), noise_floor(inp, RATE))
    whole, _, no = run_twin(scene, inp, out, floors, members=16)
    j = 400  # a sample inside a block (blocks end at 5, 10, ...: 400 ends one, 402 is inside the next)
    for k in (j, j + 2):
        bent = out.copy()
        bent[k] += 0.05
        other, _, _ = run_twin(scene, inp, bent, floors, members=16)
        first_changed = int(np.flatnonzero(other.forecast != whole.forecast)[0])
        assert first_changed > k  # the forecast of sample k was made before sample k was used
        assert first_changed <= k + 6  # and the next block's forecast follows the update
    twin = EnsembleTwin(scene, RATE, *floors, AssimilationSettings(members=16))
    rng = np.random.default_rng(2)
    pieces, i, o = [], 0, 0
    while i < len(inp) or o < len(out):
        a, b = int(rng.integers(0, 90)), int(rng.integers(0, 90))
        got = twin.feed(inp[i : i + a], out[o : o + b])
        i, o = i + a, o + b
        if got is not None:
            pieces.append(got.forecast)
    assert np.array_equal(np.concatenate(pieces), whole.forecast)


def test_assimilating_twin_stays_at_the_noise_through_the_clatter_where_the_open_loop_twin_drifts(tmp_path):
    """The issue's 5-sphere session (300 us, 1 mm/s on both channels), the twin on the rig's own keys: the open-loop
    twin's last 100 us are several noise floors off; the forecast stays within 1.5x the floor in every 50 us."""
    session = write_session(tmp_path / "s5.csv", RIG5, seed=1)
    inp, out = read(session)
    scene = twin_scene(RIG5, 299.8e-6, session)
    open_loop, _, no = run_twin(scene, inp, out, assimilate=False)
    assimilated, twin, _ = run_twin(scene, inp, out)
    late = slice(2000, None)
    assert rms(open_loop.residual[late]) > 3 * no
    summary = residual_summary(assimilated.residual, RATE, no)
    assert summary.whole <= 1.5 * no, summary.lines()
    assert max(x for _, _, x in summary.segments) <= 1.5 * no, summary.lines()
    assert 0.5 < rms(assimilated.innovation) < 1.5  # the ensemble's spread is its real error, about
    assert twin.flagged_at is None


@pytest.mark.parametrize("block", [1, 2])
def test_small_blocks_inflate_per_sample_and_stay_at_the_noise(tmp_path, block):
    """The inflation is per 5 output samples: with an update every sample or two the forecast stays within 1.5
    floors over 100 us of the 5-sphere session (1.05 per update compounded on the directions the updates do not
    shrink: the members ran off, 1e2-1e8 floors in the first 50 us, exit 0). About 5 s each."""
    session = write_session(tmp_path / "s5.csv", RIG5, duration=100e-6, seed=1)
    inp, out = read(session)
    samples, twin, no = run_twin(twin_scene(RIG5, 99.8e-6, session), inp, out, block=block)
    assert rms(samples.residual) <= 1.5 * no, rms(samples.residual) / no
    assert twin.flagged_at is None


def test_an_unseen_8_sphere_session_stays_at_the_noise(tmp_path):
    """8 spheres (lambda 0.30 N s/m, F0 10 mN, Q 35; 300 us, 1 mm/s), the twin on the rig's keys: within 1.5 floors
    over the record (at an inflation of 1.05 per 5 samples: 2.08 floors; docs/unseen). About 8 s."""
    rig = Rig(spheres=8, damping=0.30, precompression=0.010, q_factor=35.0)
    session = write_session(tmp_path / "s8.csv", rig, seed=1)
    inp, out = read(session)
    samples, twin, no = run_twin(twin_scene(rig, 299.8e-6, session), inp, out)
    assert rms(samples.residual) <= 1.5 * no, rms(samples.residual) / no
    assert twin.flagged_at is None


def test_a_non_finite_statistic_raises_the_change_flag():
    """max(0, nan) is 0: a NaN NIS (members run off) would reset the CUSUM and hide the loss; it flags instead."""
    detector = ChangeDetector(AssimilationSettings())
    assert detector.add(3.0, 5, 0.1, 10) < 1.0 and detector.flagged_at is None
    assert detector.add(float("nan"), 5, 0.0, 15) >= 1.0 and detector.flagged_at == 15
    assert detector.add(3.0, 5, 0.1, 20) >= 1.0 and detector.flagged_at == 15


def test_a_damping_that_changes_halfway_raises_the_change_flag_within_50_us(tmp_path):
    """Independent code: the rig's damping goes up 30% at 150 us (of 200 us); the flag rises within 50 us of it."""
    changed = Rig(spheres=5, damping=0.38 * 1.3, precompression=0.0085, q_factor=30.0)
    path = write_changed_session(tmp_path / "c.csv", RIG5, changed, at=150e-6, duration=200e-6, seed=3)
    inp, out = read(path)
    _, twin, _ = run_twin(twin_scene(RIG5, 199.8e-6, path), inp, out)
    assert twin.flagged_at is not None
    assert 150e-6 <= twin.flagged_at / RATE <= 200e-6


# ----------------------------------------------------------------------------- hard: the statistics


@pytest.mark.hard
@pytest.mark.parametrize("key, factor", [("damping", 1.3), ("damping", 0.7), ("precompression", 1.3),
                                         ("precompression", 0.7)])  # fmt: skip
@pytest.mark.parametrize("seed", [3, 4])
def test_changes_of_30_percent_are_flagged_within_50_us(tmp_path, capsys, key, factor, seed):
    values = {"damping": RIG5.damping, "precompression": RIG5.precompression}
    values[key] *= factor
    changed = Rig(spheres=5, q_factor=30.0, **values)
    path = write_changed_session(tmp_path / "c.csv", RIG5, changed, at=150e-6, seed=seed)
    inp, out = read(path)
    samples, twin, _ = run_twin(twin_scene(RIG5, 299.8e-6, path), inp, out, seed=seed)
    assert twin.flagged_at is not None, (key, factor)
    with capsys.disabled():
        print(f"\n{key} x {factor}, seed {seed}: flagged {twin.flagged_at / RATE * 1e6 - 150:.1f} us after the change")
    assert 150e-6 <= twin.flagged_at / RATE <= 200e-6, (key, factor, twin.flagged_at)


@pytest.mark.hard
def test_false_alarm_rate_over_100_change_free_realisations_is_at_most_5_percent(tmp_path, capsys):
    """One noiseless 300 us trajectory of the 5-sphere rig (DOP853), 100 realisations of the 1 mm/s noise on both
    channels and of the members' drive noise; the twin on the rig's keys. The docs state the measured figure."""
    t, tip, last = integrate(RIG5, 300e-6, RATE)
    scene = twin_scene(RIG5, 299.8e-6, tmp_path / "unread.csv")  # the drive is the realisation's input channel
    alarms, ratios = 0, []
    for seed in range(100):
        rng = np.random.default_rng(1000 + seed)
        inp = tip + 1e-3 * rng.standard_normal(len(t))
        out = last + 1e-3 * rng.standard_normal(len(t))
        samples, twin, no = run_twin(scene, inp, out, seed=seed)
        alarms += twin.flagged_at is not None
        ratios.append(rms(samples.residual) / no)
    with capsys.disabled():
        print(
            f"\nfalse alarms {alarms}/100; forecast residual / noise floor: median {np.median(ratios):.3f}, "
            f"max {np.max(ratios):.3f}"
        )
    assert alarms <= 5
    assert np.max(ratios) <= 1.5


@pytest.mark.hard
def test_assimilating_twin_of_the_calibrated_session_is_within_1_5_noise_floors(tmp_path, capsys):
    """The issue's goal: the clean 5-sphere session calibrated by granchain calibrate (as tests/nodes/test_twin.py
    does), then `granchain twin --assimilate`: the forecast residual over the whole 300 us <= 1.5x the floor."""
    from granchain_ros.cli import main

    session = write_session(tmp_path / "s5.csv", RIG5, seed=1)
    calibrated = tmp_path / "C.yaml"
    args = [str(session), "--scene", "paper-6", "--set", "chain.spheres=5", "--fit", "damping", "precompression"]
    assert main(["calibrate", *args, "--out", str(calibrated)]) == 0
    capsys.readouterr()
    out = tmp_path / "t.npz"
    assert main(["twin", str(session), "--scene", str(calibrated), "--assimilate", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    run = np.load(out)
    no = noise_floor(read(session)[1], RATE)
    assert rms(run["residual"]) <= 1.5 * no, text
    assert "forecast residual rms over the whole record" in text and "change flag: not raised" in text
