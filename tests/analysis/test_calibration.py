"""Lab-grade calibration (issue 23, items 1-3): offsets and drift, the noise's level and colour, refusals, the misfit
test, and the sigmas' coverage (`hard`). The sessions are written by tests/independent_rig.py (its `Artefacts`).

The default tests here are arrays checked against hand calculations, and one short calibration (about 20 s on
the 2 shared cores); the coverage and the goal's sessions are `hard` (docs/twin.md gives their figures).
"""

import math
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

sys.path.insert(0, str(Path(__file__).parents[1]))
from independent_rig import Artefacts, Rig, write_lab_session  # noqa: E402

from granchain_ros.analysis.calibration.levels import LineProjector, input_level, ramp  # noqa: E402
from granchain_ros.analysis.calibration.misfit import FALSE_ALARM, misfit_test  # noqa: E402
from granchain_ros.analysis.calibration.noise import estimate_noise  # noqa: E402
from granchain_ros.cli import main  # noqa: E402

RATE = 10.0e6
F = 73.0e3


def _tip(n: int, rate: float = RATE, amplitude: float = 2e-6, q: float = 30.0) -> np.ndarray:
    """A resonant horn's tip velocity driven from rest at resonance: x = -A cos(wt) (1 - e^(-t/tau)), by hand."""
    t = np.arange(n) / rate
    w = 2 * math.pi * F
    tau = 2 * q / w
    x = -amplitude * np.cos(w * t) * (1 - np.exp(-t / tau))
    return np.gradient(x, t)


def _quiet_then_signal(noise: np.ndarray, quiet: int) -> np.ndarray:
    x = noise.copy()
    t = np.arange(len(x) - quiet) / RATE
    x[quiet:] += 0.05 * np.sin(2 * math.pi * F * t) * (1 + t / t[-1])
    return x


def test_noise_level_and_colour_from_the_quiet_start():
    """1 mm/s white: the level within 15% (MAD of 300 samples) and no colour; low-passed: the samples' own rms and
    a colour model whose whitened noise has unit variance."""
    from scipy.signal import butter, lfilter

    rng = np.random.default_rng(3)
    white = estimate_noise(_quiet_then_signal(1e-3 * rng.standard_normal(4000), 400), RATE)
    assert abs(white.rms / 1e-3 - 1) < 0.15 and len(white.ar) == 1, white
    assert 250 <= white.quiet <= 400
    b, a = butter(2, 1.5e6, fs=RATE)
    coloured = lfilter(b, a, 1e-3 * rng.standard_normal(20000))[1000:]
    true_rms = float(np.std(coloured))
    noise = estimate_noise(_quiet_then_signal(coloured, 2000), RATE)
    assert abs(noise.rms / true_rms - 1) < 0.1 and len(noise.ar) > 2
    assert abs(float(np.std(noise.whiten(coloured / noise.rms))) - 1) < 0.1
    assert noise.long_run > 2  # the low-pass keeps the low-frequency density: a mean scatters more than white's


def test_the_drive_channels_noise_without_a_quiet_start_is_read_above_the_drive_not_above_fs_4():
    """The tip moving from the first sample, 3 mm/s of white noise (its density at 5 MHz) through a decoder's 1.5 MHz
    2nd-order low-pass (made at 20 MHz, every 4th sample kept): the level read between 2 f and fs/4 is within 15%
    of 3 mm/s on 5 records, where the spectrum above fs/4, which the low-pass takes down, reads under 0.7 x it; on a
    white 1 mm/s record the new band reads within 10% of 1 mm/s (the drive's line does not enter it)."""
    from scipy.signal import butter, lfilter

    from granchain_ros.analysis.calibration.noise import Noise

    rng = np.random.default_rng(8)
    white = Noise(1.0, "an output without a quiet start", np.ones(1))  # no colour to borrow
    b, a = butter(2, 1.5e6, fs=20e6)
    tip = _tip(6000, 20e6)
    for _ in range(5):
        x = lfilter(b, a, tip + 2 * 3e-3 * rng.standard_normal(len(tip)))[::4]
        noise = estimate_noise(x, 5e6, white, F)
        assert not noise.quiet and abs(noise.rms / 3e-3 - 1) < 0.15, noise
        assert "between 146 kHz and fs/4 = 1250 kHz" in noise.method
        assert estimate_noise(x, 5e6, white).rms < 0.7 * 3e-3
        plain = estimate_noise(_tip(3000) + 1e-3 * rng.standard_normal(3000), RATE, white, F)
        assert abs(plain.rms / 1e-3 - 1) < 0.1, plain
    # an output's colour is lent to the drive channel only from a quiet start of LEND_SAMPLES or more
    from granchain_ros.analysis.calibration.noise import LEND_SAMPLES

    ar = np.array([1.0, -0.5])
    short = estimate_noise(x, 5e6, Noise(1.0, "output", ar, LEND_SAMPLES - 1), F)
    long = estimate_noise(x, 5e6, Noise(1.0, "output", ar, LEND_SAMPLES), F)
    assert len(short.ar) == 1 and "white assumed" in short.method, short
    assert np.array_equal(long.ar, ar) and "with the output channel's colour" in long.method, long


def test_without_a_quiet_start_the_floor_is_the_fitted_residuals_level_less_the_input_noises_share():
    """No quiet start (the output moves from its first sample): the floor is sqrt(r.r / (n - p - 2) - mean e^2) x
    the spectral floor when that is above 1 (r the residual in units of the spectral floor, e the input-noise
    refits' effects, p keys), by hand; below 1 the spectral floor stays; with a quiet start it is the quiet
    start's."""
    from granchain_ros.analysis.calibration.data import Data
    from granchain_ros.analysis.calibration.fit import refined_floor
    from granchain_ros.analysis.calibration.noise import Noise

    rng = np.random.default_rng(4)
    n = 3000
    t = np.arange(n) / RATE
    moving = 0.05 * np.cos(2 * math.pi * F * t) + 1e-3 * rng.standard_normal(n)
    data = Data(moving, RATE, output_model=Noise(1e-3, "no quiet start: the spectrum above fs/4 (white assumed)"))
    assert not data.compare_model.quiet and data.step == 4
    r = 2.0 * rng.standard_normal(400)
    effects = [0.8 * rng.standard_normal(400) for _ in range(24)]
    explained = float(np.mean([np.mean(e**2) for e in effects]))
    floor = refined_floor(data, r, False, effects, 2)
    expected = data.compare_model.rms * math.sqrt(float(r @ r) / 396 - explained)
    assert abs(floor.rms / expected - 1) < 1e-12 and "the fitted residual's rms over 400 samples" in floor.method
    quiet = refined_floor(data, 0.9 * r / 2.0, False, None, 2)
    assert quiet.rms == data.compare_model.rms
    noisy = Data(_quiet_then_signal(1e-3 * rng.standard_normal(n), 400), RATE)
    assert refined_floor(noisy, r, False, effects, 2).rms == noisy.compare_model.rms


def test_input_offset_and_drift_from_the_tips_period_averaged_displacement():
    """A tip plus 3 mm/s offset, 20 m/s^2 drift and 1 mm/s noise: both recovered within 3 printed sigmas; the
    sigmas match the scatter over 20 noise draws within a factor 1.6."""
    n = 3000
    t = np.arange(n) / RATE
    rng = np.random.default_rng(5)
    clean = _tip(n)
    c, d = ramp(clean, RATE, F)
    assert abs(c) < 2e-5 and abs(c * t[-1] + d * t[-1] ** 2 / 2) < 3e-9  # the method's own bias: nanometres
    noise = estimate_noise(1e-3 * rng.standard_normal(n), RATE)
    found = []
    for _ in range(20):
        v = clean + 3e-3 + 20.0 * t + 1e-3 * rng.standard_normal(n)
        found.append(ramp(v, RATE, F))
    level = input_level(clean + 3e-3 + 20.0 * t + 1e-3 * rng.standard_normal(n), RATE, F, noise)
    assert abs(level.offset - 3e-3) < 3 * level.offset_sigma and abs(level.drift - 20.0) < 3 * level.drift_sigma
    scatter = np.std(np.array(found), axis=0)
    assert 1 / 1.6 < level.offset_sigma / scatter[0] < 1.6 and 1 / 1.6 < level.drift_sigma / scatter[1] < 1.6


def test_misfit_test_passes_noise_and_names_what_a_structured_residual_holds():
    rng = np.random.default_rng(11)
    n = 3000
    white = estimate_noise(rng.standard_normal(4000), RATE)
    t = np.arange(n) / RATE
    clean = misfit_test(LineProjector(RATE)(rng.standard_normal(n)), white, RATE, F)
    assert not clean.flagged and clean.p > FALSE_ALARM
    cases = {
        "f/2": 0.3 * np.sin(math.pi * F * t),
        "slow trend": 0.5 * np.cos(2 * math.pi * t / t[-1]),
        "growth": 1.5 * np.sin(2 * math.pi * 210e3 * t) * (t / t[-1]) ** 3,
    }
    for name, extra in cases.items():
        test = misfit_test(LineProjector(RATE)(rng.standard_normal(n) + extra), white, RATE, F)
        assert test.flagged, name
        assert any(name in shape for shape in test.looks_like), (name, test.looks_like)
        assert name in test.warning()


def test_low_passed_noise_is_not_a_misfit_as_compared():
    """A decoder's 1.5 MHz 2nd-order low-pass (made at 40 MHz, every 4th sample kept, as an analog filter before the
    digitiser) colours the noise; the output is compared anti-aliased at 2.5 MHz with the colour carried there from a
    40 us quiet start (a pre-trigger): at most 1 false alarm in 20 draws (at a 1% rate, 0.18 expected), where the
    record-rate residual's Ljung-Box statistic is far above chi^2_20's. (From a 7 us quiet start, all the output has
    without a pre-trigger, the colour is rougher: 3 of 20 flagged, docs/twin.md.)"""
    from scipy.signal import butter, lfilter

    from granchain_ros.analysis.calibration.data import Data
    from granchain_ros.analysis.calibration.misfit import ljung_box

    rng = np.random.default_rng(2)
    b, a = butter(2, 1.5e6, fs=4 * RATE)

    def decoder_noise(n):
        return 1e-3 * lfilter(b, a, 2 * rng.standard_normal(4 * n + 400))[400::4][:n]

    data = Data(_quiet_then_signal(decoder_noise(3000), 400), RATE)
    assert data.step == 4 and data.output_model.quiet >= 200
    flags = 0
    for _ in range(20):
        raw = decoder_noise(3000)
        assert ljung_box(raw, first=1) > 10 * 20
        r = data.compared(raw) / data.compare_model.rms
        test = misfit_test(LineProjector(data.compare_rate)(r), data.compare_model, data.compare_rate, F,
                           quiet_floor=data.output_model)  # fmt: skip
        assert math.isfinite(test.level_p)  # the level tested too, against the quiet start's estimate
        flags += test.flagged
    assert flags <= 1


def test_the_residuals_level_is_tested_against_the_quiet_starts_with_that_estimates_own_error():
    """White noise, its level read from the record's quiet start. A residual 1.8 x the noise but white is flagged by
    its level alone (Ljung-Box, scale-free, sees nothing), and the warning says so; without a quiet start the level
    is not tested. Over 300 clean residuals, each against its own record's estimate from a quiet start of 48-100
    samples (a MAD's sampling error there is about 15%), the level part (at 0.5%) flags at most 5 (1.5 expected;
    P(> 5) = 0.4%), while a test that ignores the estimate's error flags many more. (Ljung-Box's own false alarms
    from so short a quiet start, whose AR colour model is rough, are docs/twin.md's, not this test's.)"""
    rng = np.random.default_rng(21)
    n = 400

    def record_noise(quiet):
        return estimate_noise(_quiet_then_signal(1e-3 * rng.standard_normal(quiet + 1000), quiet), RATE)

    noise = record_noise(400)
    assert 200 <= noise.quiet <= 400, noise
    loud = LineProjector(RATE)(1.8 * noise.sample(rng, n) / noise.rms)
    test = misfit_test(loud, noise, RATE, F, quiet_floor=noise)
    assert test.flagged and test.p > test.threshold and test.level_p < 1e-4 and 1.6 < test.level < 2.0, test
    assert "its level" in test.warning() and "Ljung-Box p" not in test.warning()
    blind = misfit_test(loud, noise, RATE, F)
    assert not blind.flagged and not math.isfinite(blind.level_p)
    flags = naive = tested = 0
    while tested < 300:
        noise = record_noise(100)
        if not noise.quiet:  # a short quiet start is sometimes not found (then the level is not tested)
            continue
        assert 48 <= noise.quiet <= 100, noise
        tested += 1
        r = LineProjector(RATE)(1e-3 * rng.standard_normal(n) / noise.rms)  # in units of the estimate
        test = misfit_test(r, noise, RATE, F, quiet_floor=noise)
        flags += test.level_p < test.threshold
        naive += abs(math.log(test.level)) > 2.58 * math.sqrt(2 / n)  # a 1% two-sided test ignoring the estimate
    assert flags <= 5, flags
    assert naive > 30, naive


def _one_line(capsys):
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith("granchain: file error:") and "Traceback" not in err, err
    return err


@pytest.mark.parametrize(
    "case, problem",
    [("zeros", "output channel is flat"), ("short", "fewer than 3 drive periods"), ("flat input", "input channel")],
)
def test_sources_that_cannot_determine_the_keys_are_refused(tmp_path, capsys, case, problem):
    n = 20 if case == "short" else 3000
    t = np.arange(n) / RATE
    rng = np.random.default_rng(0)
    tip = _tip(n) + 1e-3 * rng.standard_normal(n)
    out = np.zeros(n) if case == "zeros" else 1e-3 * rng.standard_normal(n)
    if case == "flat input":
        tip = np.full(n, 0.5)
    path = tmp_path / "s.csv"
    np.savetxt(path, np.stack([t, tip, out], axis=1), delimiter=",", header="time [s],input [m/s],output [m/s]",
               comments="")  # fmt: skip
    assert (
        main(["calibrate", str(path), "--scene", "paper-6", "--fit", "damping", "--out", str(tmp_path / "C.yaml")]) == 2
    )
    err = _one_line(capsys)
    assert problem in err and "s.csv" in err
    assert not (tmp_path / "C.yaml").exists()


def _fitted(path):
    return yaml.safe_load(Path(path).read_text())["calibration"]


def test_a_lab_session_with_offsets_drift_and_a_low_pass_is_calibrated(tmp_path, capsys):
    """4 spheres, 100 us at 10 MHz, 2 mm/s noise through a 2 MHz low-pass, offsets +3 / -2 mm/s, drifts: damping
    within 8%, precompression within 12%, each within 2.5 sigma; the offsets found; the output's pre-burst level
    said in one line. About 20 s."""
    rig = Rig(spheres=4, damping=0.45, precompression=0.015, q_factor=30.0)
    art = Artefacts(noise=2e-3, offset=(3e-3, -2e-3), drift=(10.0, -5.0), lowpass=2e6)
    session = write_lab_session(tmp_path / "lab.csv", rig, art, duration=100e-6, seed=4)
    out = tmp_path / "C.yaml"
    args = ["calibrate", str(session), "--scene", "paper-6", "--set", "chain.spheres=4", "--fit", "damping",
            "precompression", "--out", str(out)]  # fmt: skip
    assert main(args) == 0
    captured = capsys.readouterr()
    cal = _fitted(out)
    for key, true, bound in (("damping", 0.45, 0.08), ("precompression", 0.015, 0.12)):
        f = cal["fitted"][key]
        assert abs(f["value"] / true - 1) <= bound and abs(f["value"] - true) <= 2.5 * f["sigma"], (key, f)
    levels = cal["levels"]
    assert abs(levels["input"]["offset"] - 3e-3) <= 3 * levels["input"]["offset_sigma"] + 1e-4, levels
    assert abs(levels["output"]["offset"] + 2e-3) <= 3 * levels["output"]["offset_sigma"] + 1e-4, levels
    assert "the output channel's level before the burst is" in captured.err
    assert "misfit test:" in captured.out and "input offset" in captured.out and "output offset" in captured.out


# ----------------------------------------------------------------------------- hard: coverage and the goal


def calibrate_session(tmp_path: Path, rig: Rig, art: Artefacts, duration: float, rate: float, seed: int) -> dict:
    session = write_lab_session(tmp_path / f"s{seed}.csv", rig, art, duration=duration, rate=rate, seed=seed)
    out = tmp_path / f"C{seed}.yaml"
    args = ["calibrate", str(session), "--scene", "paper-6", "--set", f"chain.spheres={rig.spheres}", "--fit",
            "damping", "precompression", "--out", str(out)]  # fmt: skip
    code = main(args)
    path = out if out.exists() else out.with_name(f"C{seed}.undetermined.yaml")
    cal = _fitted(path)
    return {"code": code, "cal": cal, "warned": bool(cal["warnings"])}


COVERAGE_RIG = Rig(spheres=5, damping=0.38, precompression=0.0085, q_factor=30.0)


@pytest.mark.hard
def test_sigmas_cover_the_truth_over_100_noise_realisations(tmp_path, capsys):
    """The clean 5-sphere session (300 us, 10 MHz, 1 mm/s) over seeds 0-99: each key within 1 sigma 55-80% of the
    time and within 2 sigma >= 90%; the misfit test flags at most 5 of the 100 (a 1% rate, 1 expected)."""
    within1 = {"damping": 0, "precompression": 0}
    within2 = dict(within1)
    flagged = 0
    seeds = range(100)
    for seed in seeds:
        got = calibrate_session(tmp_path, COVERAGE_RIG, Artefacts(noise=1e-3), 300e-6, RATE, seed)
        capsys.readouterr()
        for key, true in (("damping", 0.38), ("precompression", 0.0085)):
            f = got["cal"]["fitted"][key]
            z = abs(f["value"] - true) / f["sigma"]
            within1[key] += z <= 1
            within2[key] += z <= 2
        flagged += bool(got["cal"].get("misfit_test", {}).get("flagged"))
    for key in within1:
        assert 55 <= within1[key] <= 80 and within2[key] >= 90, (key, within1, within2)
    assert flagged <= 5


#: The goal's sessions (issue 23): the issue's rig (lambda 0.38 N s/m, F0 8.5 mN, Q 30) with a vibrometer's
#: artefacts, (spheres, duration [s], rate [Hz], artefacts); docs/twin.md's table gives what each measured.
GOAL_SESSIONS = {
    "offsets": (5, 300e-6, 10e6, Artefacts(noise=1e-3, offset=(3e-3, -2e-3))),
    "offsets and drift": (5, 300e-6, 10e6, Artefacts(noise=1e-3, offset=(3e-3, -2e-3), drift=(10.0, -5.0))),
    "low-pass": (5, 300e-6, 10e6, Artefacts(noise=1e-3, lowpass=1.5e6)),
    "8 spheres, all": (
        8,
        500e-6,
        2.56e6,
        Artefacts(noise=3e-3, offset=(3e-3, -2e-3), lowpass=1.5e6, pretrigger=20e-6),
    ),  # fmt: skip
    "4 spheres, 2.56 MHz": (
        4,
        300e-6,
        2.56e6,
        Artefacts(noise=3e-3, offset=(-2.5e-3, 1.5e-3), drift=(-8.0, 4.0), lowpass=1.0e6, pretrigger=20e-6),
    ),  # fmt: skip
    "6 spheres, 5 MHz": (
        6,
        300e-6,
        5e6,
        Artefacts(noise=3e-3, offset=(1.5e-3, 3e-3), drift=(6.0, -6.0), lowpass=1.5e6),
    ),  # fmt: skip
    "10 spheres, 25 MHz": (
        10,
        300e-6,
        25e6,
        Artefacts(noise=3e-3, offset=(2e-3, 1e-3), drift=(5.0, 3.0), lowpass=3e6, pretrigger=10e-6),
    ),  # fmt: skip
}


@pytest.mark.hard
@pytest.mark.parametrize("name", list(GOAL_SESSIONS))
def test_goal_sessions_are_within_their_bounds_or_warned(tmp_path, capsys, name):
    """Damping within 8% and precompression within 12%, each within 2.5 sigma, or a warning that names the cause
    (the misfit test's): no session silently wrong."""
    spheres, duration, rate, art = GOAL_SESSIONS[name]
    rig = Rig(spheres=spheres, damping=0.38, precompression=0.0085, q_factor=30.0)
    got = calibrate_session(tmp_path, rig, art, duration, rate, seed=0)
    capsys.readouterr()
    flagged = bool(got["cal"].get("misfit_test", {}).get("flagged"))
    for key, true, bound in (("damping", 0.38, 0.08), ("precompression", 0.0085, 0.12)):
        f = got["cal"]["fitted"][key]
        ok = abs(f["value"] / true - 1) <= bound and abs(f["value"] - true) <= 2.5 * f["sigma"]
        assert ok or flagged, (name, key, f)
