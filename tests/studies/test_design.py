"""granchain design (issue 25): a known answer found, an impossible target refused, a resumed study, bad target files,
DESIGN.yaml under simulate and run, the impulses' band against hand calculations. Tiny budgets and 400 us runs: seconds
each."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from granchain_ros.cli import main
from granchain_ros.physics.scene import load_scene
from granchain_ros.studies.design import design, load_target, search
from granchain_ros.studies.design.evaluate import evaluate_scenes

SHORT = 400.0e-6


def _target(tmp_path, text: str, name: str = "target.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


KNOWN = """\
scene: paper-6
duration: 400.0e-6
target:
  order: {order}
  peak: {{min: {peak}}}
constraints: {{elastic: true, max_tip_amplitude: 3.0e-6}}
search:
  spheres: 2
  tip_amplitude: [0.3e-6, 0.8e-6]
robustness: {{amplitude: 0.05, precompression: 0.1}}
"""


#: The known answer's band: its measured centre and -6 dB width, each +-BAND_SHARE (below).
BAND_SHARE = 0.05


def _band_text(centre: float, width: float, share: float = BAND_SHARE) -> str:
    return (f"  band: {{centre: {{min: {centre * (1 - share)!r}, max: {centre * (1 + share)!r}}}, "
            f"width: {{min: {width * (1 - share)!r}, max: {width * (1 + share)!r}}}}}\n")  # fmt: skip


@pytest.fixture(scope="module")
def known(tmp_path_factory):
    """A measured scene (2 spheres at 0.5 um: its order, peak and band), then a design asking for them.

    The band asked (+-5% of the measured centre and width) holds over the tip amplitudes where the peak and the
    elastic limit leave a design (0.44-0.53 um: widths 46.5-49 kHz), and excludes the widths of 50.8-53.7 kHz of
    the chains driven at 0.6-0.8 um, which the search also tries (their contacts are past the yield onset too)."""
    scene = load_scene("paper-6", {"chain.spheres": 2, "horn.drive.amplitude": 0.5e-6, "duration": SHORT})
    [measured] = evaluate_scenes([{**scene.raw}])
    folder = tmp_path_factory.mktemp("known")
    text = KNOWN.format(order=measured["locking_order"], peak=0.8 * measured["peak_output_velocity"])
    text = text.replace("target:\n", "target:\n" + _band_text(measured["band_centre"], measured["band_width"]))
    path = _target(folder, text)
    result = design(path, budget=16, round_size=8, seed=1, study=f"sqlite:///{folder / 'study.db'}")
    out = folder / "DESIGN.yaml"
    if result.found:
        out.write_text(result.design_yaml())
    return measured, result, out


def test_a_target_with_a_known_answer_is_found(known):
    measured, result, _ = known
    assert measured["locking_order"] == 2 and measured["peak_output_velocity"] == pytest.approx(0.3052, rel=0.01)
    assert result.found, result.binding
    d = result.design
    assert d.metrics["locking_order"] == 2
    assert d.peak >= 0.8 * measured["peak_output_velocity"]
    assert max(d.metrics["contacts"].values()) < 1.0  # every contact, the interior one included (a full run)
    assert set(d.metrics["contacts"]) == {"horn", "sphere", "wall"}
    v = result.verification
    assert v.agrees and v.method == "dop853" and v.metrics["locking_order"] == 2
    assert v.metrics["peak_output_velocity"] == pytest.approx(d.peak, rel=0.05)
    assert result.margin.level == 1.0 and result.margin.meets.all()
    assert 0.3e-6 <= d.params["horn.drive.amplitude"] <= 0.8e-6
    # The band: measured on the search's run and again on the verification's, both inside the range asked.
    assert measured["band_centre"] == pytest.approx(43.31e3, rel=0.01)
    assert measured["band_width"] == pytest.approx(48.01e3, rel=0.01)
    for m in (d.metrics, v.metrics):
        assert m["band_centre"] == pytest.approx(measured["band_centre"], rel=BAND_SHARE)
        assert m["band_width"] == pytest.approx(measured["band_width"], rel=BAND_SHARE)
    assert d.violations["band"] == 0.0
    assert any(c.violations["band"] > 0 for c in result.candidates)  # the band was read: some candidates miss it


def test_design_yaml_runs_under_simulate_and_run(known, capsys):
    _, result, out = known
    scene = load_scene(str(out))
    assert scene.raw["design"]["achieved"]["locking_order"] == 2
    assert scene.raw["design"]["verification"]["agrees"] is True
    assert scene.raw["design"]["seed"] == 1
    achieved, verified = scene.raw["design"]["achieved"]["band"], scene.raw["design"]["verification"]["band"]
    assert achieved["centre"] == result.design.metrics["band_centre"]
    assert verified["width"] == result.verification.metrics["band_width"]
    assert scene.spheres == 2
    assert main(["simulate", str(out)]) == 0
    assert "(f/2)" in capsys.readouterr().out
    assert main(["run", str(out), "--duration", "40e-6"]) == 0


def test_an_impossible_target_exits_1_naming_the_binding_constraint(tmp_path, capsys):
    # f/2 at 0.5 m/s from 2 spheres needs about 0.8 um, where the contact between the spheres is past its yield onset.
    path = _target(tmp_path, KNOWN.format(order=2, peak=0.5).replace("[0.3e-6, 0.8e-6]", "[0.6e-6, 1.2e-6]"))
    out = tmp_path / "DESIGN.yaml"
    code = main(["design", str(path), "--budget", "8", "--round", "8", "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 1
    line = [x for x in err.splitlines() if x.startswith("granchain: no design")][0]
    assert re.search(r"elastic: every f/2 train found .* needs 1\.\d{3}x the yield onset at the sphere contact", line)
    assert not out.exists()
    closest = load_scene(str(tmp_path / "DESIGN.closest.yaml"))
    assert closest.raw["design"]["closest_candidate"] is True


def test_a_band_that_binds_caps_the_design(tmp_path):
    """Without the elastic limit, the -6 dB width is what stops the peak: it grows with the drive (46-54 kHz over
    0.3-0.8 um for 2 spheres), so a width of at most 50 kHz leaves out the strongest f/2 trains, and the design is
    the strongest train inside it, on the search's run and on the verification's."""
    text = KNOWN.format(order=2, peak=0.13).replace("elastic: true", "elastic: false")
    text = text.replace("robustness: {amplitude: 0.05, precompression: 0.1}\n", "")  # the margin is not the point
    path = _target(tmp_path, text.replace("target:\n", "target:\n  band: {width: {max: 50.0e3}}\n"))
    result = design(path, budget=16, round_size=8, seed=1, study=f"sqlite:///{tmp_path / 's.db'}")
    assert result.found, result.binding
    d, v = result.design, result.verification
    assert d.metrics["band_width"] <= 50.0e3 and v.metrics["band_width"] <= 50.0e3 and v.agrees
    assert d.peak == max(c.peak for c in result.candidates if c.meets)
    stronger = [c for c in result.candidates if c.peak > d.peak]
    assert stronger and all(c.violations == {"order": 0.0, "peak": 0.0, "band": c.violations["band"]}
                            and c.metrics["band_width"] > 50.0e3 for c in stronger)  # fmt: skip


def test_a_band_no_candidate_has_exits_1_naming_band(tmp_path, capsys):
    # Every 2-sphere chain driven at 0.3-0.5 um is an f/2 train of >= 0.13 m/s inside the elastic range, its largest
    # impulse's spectrum peaking at 42.8-43.3 kHz: a centre of 150 kHz or more is all that binds.
    text = KNOWN.format(order=2, peak=0.13).replace("[0.3e-6, 0.8e-6]", "[0.3e-6, 0.5e-6]")
    path = _target(tmp_path, text.replace("target:\n", "target:\n  band: {centre: {min: 150.0e3}}\n"))
    code = main(["design", str(path), "--budget", "8", "--round", "8", "--out", str(tmp_path / "DESIGN.yaml")])
    err = capsys.readouterr().err
    assert code == 1
    line = [x for x in err.splitlines() if x.startswith("granchain: no design")][0]
    found = re.search(r"band: all 8 f/2 trains found that meet the other constraints have a centre at "
                      r"([\d.]+)-([\d.]+) kHz, below the 150 kHz asked", line)  # fmt: skip
    assert found, line
    assert 42.0 < float(found.group(1)) <= float(found.group(2)) < 44.0
    assert not (tmp_path / "DESIGN.yaml").exists()


def test_the_verification_disagrees_when_its_band_is_outside_the_range(known):
    """The verification run's band (dop853, measured again) against a range it misses, and the range it meets."""
    from granchain_ros.studies.design import parse_target
    from granchain_ros.studies.design.search import disagreements

    _, result, _ = known
    v, d = result.verification, result.design
    assert disagreements(result.target, v.metrics, d) == []
    centre = v.metrics["band_centre"]
    outside = parse_target({**result.target.raw, "target": {**result.target.raw["target"],
                            "band": {"centre": {"max": 0.9 * centre}}}})  # fmt: skip
    [reason] = disagreements(outside, v.metrics, d)
    assert reason.startswith(f"band: centre {centre / 1e3:.4g} kHz, -6 dB width ")
    assert reason.endswith(f"on the verification run; asked centre <= {0.9 * centre / 1e3:.4g} kHz")


# -- the impulses' band (analysis/band.py) against hand calculations ---------------------------------------------------
RATE = 100.0e6  # the output rate of the built-in scenes


def test_the_band_of_a_gaussian_impulse_and_of_a_gaussian_burst_is_the_hand_calculation():
    """|F| of exp(-t^2 / (2 s^2)) is a Gaussian in f of sigma_f = 1 / (2 pi s): maximum at 0 Hz, half of it at
    sigma_f sqrt(2 ln 2); a carrier f0 under that envelope moves it to f0 (both sides: width 2 sigma_f sqrt(2 ln 2)).

    Tolerance: 1% of the zero-padded bin (1.53 kHz here). The -6 dB ends are interpolated linearly on a Gaussian,
    an error of about A'' df^2 / (8 |A'|) = 0.041 df^2 / sigma_f = 8e-4 df at the half point; the parabola through
    the highest three bins of a Gaussian peak is symmetric about it to the same order; truncating the pulse at
    +-10 s and sampling it at 100 MHz change the spectrum by less than 1e-20."""
    from granchain_ros.analysis.band import pulse_band

    s = 2.0e-6
    t = np.arange(-10 * s, 10 * s, 1.0 / RATE)
    pulse = np.exp(-(t**2) / (2 * s**2))
    half = math.sqrt(2 * math.log(2)) / (2 * math.pi * s)  # 93.695 kHz
    centre, width, low, high, df = pulse_band(pulse, RATE)
    assert df == pytest.approx(RATE / 2**16) and df < 0.02 * half  # 16 x 2000 samples, padded to 2^16
    assert (centre, low) == (0.0, 0.0)
    assert abs(width - half) < 0.01 * df and abs(high - half) < 0.01 * df
    f0 = 500.0e3  # 5.3 sigma_f above the envelope's half point: the image at -f0 is exp(-57) of the maximum
    centre, width, low, high, df = pulse_band(pulse * np.cos(2 * math.pi * f0 * t), RATE)
    assert abs(centre - f0) < 0.01 * df
    assert abs(width - 2 * half) < 0.01 * df and abs(low - (f0 - half)) < 0.01 * df


def test_the_band_is_taken_of_the_largest_impulse_between_the_midpoints_to_its_neighbours():
    from granchain_ros.analysis.band import impulse_band, impulse_window

    s, period = 1.0e-6, 20.0e-6  # impulses 20 s apart: each is below 1e-21 of its peak at the midpoints
    t = np.arange(0.0, 5 * period, 1.0 / RATE)
    heights = [0.6, 0.8, 1.0, 0.7, 0.9]
    train = sum(h * np.exp(-((t - (n + 0.5) * period) ** 2) / (2 * s**2)) for n, h in enumerate(heights))
    band = impulse_band(train, RATE)
    middle = round(2.5 * period * RATE)
    assert band.window == (middle - round(0.5 * period * RATE), middle + round(0.5 * period * RATE) + 1)
    assert band.centre == 0.0
    assert abs(band.width - math.sqrt(2 * math.log(2)) / (2 * math.pi * s)) < 0.01 * band.resolution
    first = train * np.where(t < period, 2.0, 1.0)  # the first impulse the largest: its window mirrors the next side
    assert impulse_window(first, RATE) == (0, round(period * RATE) + 1)
    assert impulse_band(np.exp(-((t - period) ** 2) / (2 * s**2)), RATE) is None  # one impulse: no train


def test_an_interrupted_design_resumes_without_repeating_a_candidate(tmp_path, monkeypatch):
    path = _target(tmp_path, KNOWN.format(order=2, peak=0.25).replace("spheres: 2", "spheres: [2, 3]"))
    common = dict(budget=16, round_size=8, seed=7, verify=False, study_name="resume")
    whole = design(path, study=f"sqlite:///{tmp_path / 'whole.db'}", **common)
    assert whole.evaluated == 16 and not whole.interrupted
    first = design(path, study=f"sqlite:///{tmp_path / 'cut.db'}", keep_going=lambda: False, **common)
    assert first.interrupted and first.evaluated == 8 and len(first.candidates) == 8
    ran = []
    original = search.evaluate_scenes
    monkeypatch.setattr(search, "evaluate_scenes", lambda datas: ran.extend(datas) or original(datas))
    resumed = design(path, study=f"sqlite:///{tmp_path / 'cut.db'}", **common)
    assert resumed.evaluated == 8 and len(resumed.candidates) == 16
    done_before = [c.params for c in first.candidates]
    searched = ran[:8]  # the one round run now (the margin grid of the finalists comes after it)
    assert all(d["horn"]["drive"]["amplitude"] != p["horn.drive.amplitude"] for d in searched for p in done_before)
    assert [c.params for c in resumed.candidates] == [c.params for c in whole.candidates]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("target: {order: 0}\nsearch: {tip_amplitude: [1e-7, 1e-6]}\n",
         "target error: target.order = 0: must be a whole number from 1 to 12"),
        ("target: {order: 2}\nsearch: {sphere: [2, 3], tip_amplitude: [1e-7, 1e-6]}\n",
         "target error: search.sphere = [2, 3]: is not a key here; allowed: spheres, "),
        ("target: {order: 2}\nsearch: {material: unobtainium, tip_amplitude: [1e-7, 1e-6]}\n",
         "target error: search.material = 'unobtainium': must be a material name or a list of them: chrome_steel"),
        ("target: {order: 2}\nconstraints: {max_tip_amplitude: 1.0e-6}\nsearch: {tip_amplitude: [1e-7, 2e-6]}\n",
         "target error: search.tip_amplitude = [1e-07, 2e-06]: goes past constraints.max_tip_amplitude = 1e-06 m"),
        ("target: {order: 2, period: {value: 2.7e-5}}\nsearch: {tip_amplitude: [1e-7, 1e-6]}\n",
         "target error: target = {'order': 2, 'period': {'value': 2.7e-05}}: needs exactly one of order"),
        ("target: {order: 2, band: {}}\nsearch: {tip_amplitude: [1e-7, 1e-6]}\n",
         "target error: target.band = {}: needs centre and/or width, each {min, max} [Hz]"),
        ("target: {order: 2, band: {middle: {min: 1.0e3}}}\nsearch: {tip_amplitude: [1e-7, 1e-6]}\n",
         "target error: target.band.middle = {'min': 1000.0}: is not a key here; allowed: centre, width"),
        ("target: {order: 2, band: {centre: {mid: 4.0e4}}}\nsearch: {tip_amplitude: [1e-7, 1e-6]}\n",
         "target error: target.band.centre.mid = 40000.0: is not a key here; allowed: min, max"),
        ("target: {order: 2, band: {centre: {min: -1.0e3}}}\nsearch: {tip_amplitude: [1e-7, 1e-6]}\n",
         "target error: target.band.centre.min = -1000.0: must be a number from 0 to 1e+09 Hz"),
        ("target: {order: 2, band: {width: {min: 5.0e4, max: 4.0e4}}}\nsearch: {tip_amplitude: [1e-7, 1e-6]}\n",
         "target error: target.band.width = {'max': 40000.0, 'min': 50000.0}: needs min <= max"),
        ("target: {order: 2, band: {width: {}}}\nsearch: {tip_amplitude: [1e-7, 1e-6]}\n",
         "target error: target.band.width = {}: needs min, max or both [Hz]"),
        ("target: {order: 2}\ntarget: {order: 3}\n", "target error: "),
        ("- just a list\n", "target error: "),
    ],
)  # fmt: skip
def test_bad_target_files_give_one_line_and_exit_2(tmp_path, capsys, text, expected):
    path = _target(tmp_path, text)
    assert main(["design", str(path), "--out", str(tmp_path / "D.yaml")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("granchain: " + expected), err
    assert not (tmp_path / "D.yaml").exists()


def test_design_help_lists_every_flag(capsys):
    with pytest.raises(SystemExit):
        main(["design", "--help"])
    text = capsys.readouterr().out
    for flag in ("--budget", "--seed", "--grid", "--study", "--study-name", "--round", "--sampler", "--scene", "--lab",
                 "--out", "--report", "--workers", "--scheduler"):  # fmt: skip
        assert flag in text


def test_target_reader_reads_sets_ranges_and_fixed_values(tmp_path):
    path = _target(tmp_path, "target: {period: {value: 27.4e-6, tolerance: 0.1}, peak: {min: 0.2, max: 1.0}}\n"
                   "search: {spheres: [6, 8], radius: {set: [0.5e-3, 1.0e-3]}, tip_amplitude: [1e-7, 1e-6], "
                   "wall: [acrylic, ptfe], cycles: 20}\n")  # fmt: skip
    t = load_target(path)
    axes = {a.name: a for a in t.axes}
    assert axes["spheres"].values == (6, 7, 8) and axes["radius"].values == (0.5e-3, 1.0e-3)
    assert (axes["tip_amplitude"].low, axes["tip_amplitude"].high) == (1e-7, 1e-6)
    assert axes["cycles"].fixed == 20 and axes["wall"].values == ("acrylic", "ptfe")
    assert (t.order, t.period, t.period_tolerance, t.peak_min, t.peak_max) == (None, 27.4e-6, 0.1, 0.2, 1.0)


def test_the_scene_reader_keeps_a_design_section_and_refuses_one_that_is_not_a_mapping():
    from granchain_ros.base.errors import SceneError
    from granchain_ros.physics.scene import scene_from_dict, scene_source

    data = {**scene_source("paper-3"), "design": {"seed": 4}}
    assert "design:\n  seed: 4" in scene_from_dict(data).to_yaml()
    with pytest.raises(SceneError, match=r"design = 'f/5': is the provenance granchain design writes: a mapping"):
        scene_from_dict({**data, "design": "f/5"})


def test_the_design_holds_on_an_independent_implementation_of_eqs_2_to_4(known):
    """tests/independent_rig.py (scipy DOP853 on numpy, the horn as an ODE) re-simulates DESIGN.yaml."""
    from independent_rig import Rig, integrate

    from granchain_ros.analysis.metrics import run_metrics

    _, result, out = known
    scene = load_scene(str(out))
    rig = Rig(spheres=scene.spheres, damping=scene.damping, precompression=scene.precompression,
              amplitude=scene.drive.amplitude, q_factor=scene.q_factor, frequency=scene.drive.frequency,
              cycles=scene.drive.cycles, radius=scene.radius)  # fmt: skip
    t, tip, output = integrate(rig, scene.duration, scene.output_rate)
    m = run_metrics(scene, scene.output_rate, tip, tip, output)
    assert m["locking_order"] == 2
    assert m["peak_output_velocity"] == pytest.approx(result.design.peak, rel=0.05)


def test_ctrl_c_stops_after_the_round_keeps_the_study_and_exits_130(tmp_path):
    import signal
    import subprocess
    import sys

    import optuna

    path = _target(tmp_path, KNOWN.format(order=2, peak=0.25))
    db = tmp_path / "cut.db"
    cmd = [sys.executable, "-m", "granchain_ros.cli", "design", str(path), "--budget", "64", "--round", "8",
           "--study", f"sqlite:///{db}", "--study-name", "cut", "--out", str(tmp_path / "D.yaml")]  # fmt: skip
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    done_now = 0
    while done_now < 8:  # a round is in (off a terminal the bar writes a line a quarter)
        line = proc.stderr.readline()
        assert line, proc.stderr.read()
        found = re.match(r"design (\d+)/64 candidates", line)
        done_now = int(found.group(1)) if found else 0
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "design interrupted after" in err and "run the same command again to resume" in err
    done = optuna.load_study(study_name="cut", storage=f"sqlite:///{db}").get_trials(deepcopy=False)
    assert 8 <= len(done) < 64 and len(done) % 8 == 0  # whole rounds only
    assert not (tmp_path / "D.yaml").exists()


def test_a_design_whose_verification_disagrees_is_not_offered(tmp_path, monkeypatch):
    text = KNOWN.format(order=2, peak=0.24).replace("amplitude: 0.05, precompression: 0.1", "amplitude: 0.0")
    path = _target(tmp_path, text)

    def disagrees(target, scene, searched):
        return search.Verification(
            "dop853", 1e-9, {"locking_order": 3}, {}, False, ["order: 3 on the verification run"]
        )

    monkeypatch.setattr(search, "verify_scene", disagrees)
    result = design(path, budget=8, round_size=8, seed=1, study=f"sqlite:///{tmp_path / 's.db'}")
    assert not result.found and result.scene is None
    assert result.binding.startswith("verification: verification disagrees: order: 3 on the verification run")
    assert all(why.startswith(("verification disagrees", "past the yield")) for _, why in result.finalists)


def test_violations_read_the_target():
    from granchain_ros.studies.design import parse_target, violations

    t = parse_target({"target": {"order": 3, "peak": {"min": 0.4}, "sustained": True},
                      "search": {"tip_amplitude": [1e-7, 1e-6]}})  # fmt: skip
    locked = {"locking_order": 3, "spectral_order": 3, "impulse_order": 3, "sustained_order": 3,
              "peak_output_velocity": 0.5, "contacts": {"horn": 0.5, "wall": 1.2}}  # fmt: skip
    assert violations(t, locked) == {"order": 0.0, "peak": 0.0, "elastic": pytest.approx(0.2)}
    transient = {**locked, "sustained_order": None, "peak_output_velocity": 0.3}
    v = violations(t, transient)
    assert v["order"] == pytest.approx(1 - 0.5 * 2 / 3) and v["peak"] == pytest.approx(0.25)
    period = parse_target({"target": {"period": {"value": 40e-6, "tolerance": 0.05}},
                           "search": {"tip_amplitude": [1e-7, 1e-6]}})  # fmt: skip
    assert violations(period, {**locked, "impulse_period": 41e-6})["period"] == 0.0
    assert violations(period, {**locked, "impulse_period": 44e-6})["period"] == pytest.approx(0.05)
    band = parse_target({"target": {"order": 3, "band": {"centre": {"min": 40e3, "max": 50e3}, "width": {"max": 60e3}}},
                         "search": {"tip_amplitude": [1e-7, 1e-6]}})  # fmt: skip
    inside = {**locked, "band_centre": 45e3, "band_width": 50e3}
    assert violations(band, inside)["band"] == 0.0
    assert violations(band, {**inside, "band_centre": 36e3})["band"] == pytest.approx(0.1)  # 4 kHz short of 40
    assert violations(band, {**inside, "band_centre": 55e3, "band_width": 66e3})["band"] == pytest.approx(0.2)
    assert violations(band, {**inside, "band_centre": None, "band_width": None})["band"] == 2.0  # no train
    assert "band" not in violations(t, inside)  # asked for only when the target has a band


GRID = """\
scene: paper-6
duration: 400.0e-6
target:
  order: 2
  peak: {{min: {peak}}}
constraints: {{elastic: true, max_tip_amplitude: 3.0e-6}}
search:
  spheres: 2
  tip_amplitude: [0.3e-6, 0.8e-6]
"""


def test_the_grid_finds_the_known_answer_and_meets_in_the_cells_a_hand_evaluation_finds(tmp_path):
    """The known answer (2 spheres at 0.5 um: f/2 at 0.305 m/s) lies inside the grid 0.3-0.8 um; the grid's meeting
    cells are those the same cells, built by hand and evaluated one by one, meet; the best goes the finalist path
    (a full run of every contact, dop853) and is the design."""
    from granchain_ros.studies.design import design_grid
    from granchain_ros.studies.design.constraints import violations

    path = _target(tmp_path, GRID.format(peak=0.25))
    result = design_grid(path, levels=6, round_size=4)
    amplitudes = np.linspace(0.3e-6, 0.8e-6, 6)  # a factor 2.7 < 4: the search samples it linearly, so the grid
    assert result.axes["horn.drive.amplitude"] == pytest.approx(tuple(amplitudes), rel=1e-15)
    assert result.cells == result.evaluated == 6 and result.rounds == 2 and not result.interrupted
    by_hand = evaluate_scenes([load_scene("paper-6", {"chain.spheres": 2, "horn.drive.amplitude": a,
                                                      "duration": SHORT}).raw for a in amplitudes])  # fmt: skip
    meets = [all(v <= 0 for v in violations(result.target, m).values()) for m in by_hand]
    assert [c.meets for c in result.candidates] == meets and 0 < sum(meets) < 6
    assert result.found and result.design.meets and result.verification.agrees
    assert result.design.params["horn.drive.amplitude"] in set(amplitudes[meets])
    assert result.scene.raw["design"]["grid"]["cells"] == 6


def test_the_grid_spaces_ranges_as_the_search_samples_them_and_counts_every_cell(tmp_path):
    from granchain_ros.studies.design.grid import grid_axes, grid_cells

    path = _target(tmp_path, "target: {order: 3}\nsearch: {spheres: [2, 4], tip_amplitude: [1.0e-7, 3.0e-6], "
                   "precompression: [0.01, 0.02], wall: [acrylic, ptfe], cycles: 20}\n")  # fmt: skip
    axes, scales = grid_axes(load_target(path), 3)
    assert axes["chain.spheres"] == (2, 3, 4) and axes["wall.material"] == ("acrylic", "ptfe")
    assert axes["horn.drive.amplitude"] == pytest.approx((1e-7, math.sqrt(3e-13), 3e-6), rel=1e-12)  # log: x30
    assert axes["precompression"] == pytest.approx((0.01, 0.015, 0.02), rel=1e-12)  # linear: x2 < 4
    assert axes["horn.drive.cycles"] == (20,) and scales["horn.drive.cycles"] == "fixed"
    cells = grid_cells(axes)
    assert len(cells) == 3 * 3 * 3 * 2 and len({tuple(c.values()) for c in cells}) == len(cells)


@pytest.mark.parametrize(
    ("flags", "expected"),
    [
        (["--grid", "1"], "target error: --grid = 1: must be a whole number from 2 to 1000"),
        (["--grid", "1001"], "target error: --grid = 1001: must be a whole number from 2 to 1000"),
        (["--grid", "four"], "option error: granchain design: argument --grid: 'four' is not a whole number"),
        (["--grid", "4", "--budget", "10"], "option error: --budget = 10: a search's flag; --grid evaluates every"),
        (["--grid", "4", "--study", "sqlite:///x.db"], "option error: --study = sqlite:///x.db: a search's flag"),
    ],
)
def test_bad_grid_values_give_one_line_and_exit_2(tmp_path, capsys, flags, expected):
    path = _target(tmp_path, GRID.format(peak=0.25))
    assert main(["design", str(path), "--out", str(tmp_path / "D.yaml"), *flags]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("granchain: " + expected), err
    assert not (tmp_path / "D.yaml").exists()


def test_the_screen_and_the_margin_grid_flag_an_interior_contact_past_yield():
    """paper-6 at 2 um for 200 us: a sphere contact 1.017x the yield onset while the horn (0.71x) and the wall
    (0.95x) are below it. The batch's per-contact overlaps give the full run's numbers, so the screen and the margin
    grid (both `evaluate_scenes`) refuse it; the horn and wall channels alone would have passed it."""
    from granchain_ros.physics.batch import simulate_batch
    from granchain_ros.physics.simulate import simulate
    from granchain_ros.studies.design.constraints import violations
    from granchain_ros.studies.design.evaluate import full_contacts, screen_contacts

    scene = load_scene("paper-6", {"horn.drive.amplitude": 2.0e-6, "duration": 200e-6})
    [m] = evaluate_scenes([scene.raw])
    r = simulate(scene)
    assert m["contacts"] == pytest.approx(full_contacts(scene, r.u, r.horn_u), rel=1e-12)
    assert m["contacts"]["sphere"] == pytest.approx(1.0167, abs=1e-3)
    assert m["contacts"]["horn"] < 1.0 and m["contacts"]["wall"] < 1.0
    [out] = simulate_batch([scene])
    assert max(screen_contacts(scene, out.t, out.horn_v, out.first_v, out.output).values()) < 1.0  # the old screen
    target = load_target_text("target: {order: 2}\nsearch: {tip_amplitude: [1.0e-7, 3.0e-6]}\n")  # elastic by default
    assert violations(target, m)["elastic"] == pytest.approx(0.0167, abs=1e-3)
    margin = search._margin(target, [m] * len(search.MARGIN_LEVELS) ** 2)
    assert not margin.meets.any() and margin.level == 0.0


def load_target_text(text: str):
    import yaml

    from granchain_ros.studies.design import parse_target

    return parse_target(yaml.safe_load(text))


def test_ctrl_c_stops_a_grid_after_the_round_writes_nothing_and_exits_130(tmp_path):
    import signal
    import subprocess
    import sys

    path = _target(tmp_path, GRID.format(peak=0.25))
    cmd = [sys.executable, "-m", "granchain_ros.cli", "design", str(path), "--grid", "400", "--round", "8",
           "--out", str(tmp_path / "D.yaml")]  # fmt: skip
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    done_now = 0
    while done_now < 8:  # a round is in (off a terminal the bar writes a line a quarter)
        line = proc.stderr.readline()
        assert line, proc.stderr.read()
        found = re.match(r"design grid (\d+)/400 cells", line)
        done_now = int(found.group(1)) if found else 0
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    cut = re.search(r"design grid interrupted after (\d+) of 400 cells; nothing written", err)
    assert cut and 8 <= int(cut.group(1)) < 400 and int(cut.group(1)) % 8 == 0, err  # whole rounds, not all
    assert not (tmp_path / "D.yaml").exists() and not (tmp_path / "D.closest.yaml").exists()
