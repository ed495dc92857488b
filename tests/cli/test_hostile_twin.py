"""The twin's surfaces against hostile inputs (granchain twin, run --twin [--assimilate], calibrate's refusals, a
salvaged twin session): one line and exit 2 for bad input, nothing silently ignored, no claim the data cannot hold.

The session is written by tests/independent_rig.py (code that shares nothing with granchain): 60 us of the issue's
5-sphere rig at 10 MHz, 600 samples, fewer than the live twin's noise-floor estimate takes (its first 1024). The
twin's scene is the rig's own keys (verlet at 1 ns, the record as its measured drive), with a calibration section
whose window (80 us) is longer than the record. The refused cases and the two runs go in one child process
(tests/cli/test_hostile_inputs.py's batch); cost about 7 s.
"""

from __future__ import annotations

import numpy as np
import yaml
from independent_rig import Rig, write_session
from test_hostile_inputs import case, check, run_batch

RIG5 = Rig(spheres=5, damping=0.38, precompression=0.0085, q_factor=30.0)
HEADER = "time [s],input [m/s],output [m/s]"


def twin_scene(folder, record, **calibration) -> dict:
    """The twin's scene of RIG5 driven by `record`, with a calibration section (provenance) of `calibration`."""
    from granchain_ros.physics import load_scene

    data = yaml.safe_load(load_scene("paper-6").to_yaml())
    data.update(damping=RIG5.damping, precompression=RIG5.precompression, duration=59e-6,
                effects=["contact_damping", "precompression"], solver={"method": "verlet", "dt": 1.0e-9},
                output={"every": 10}, calibration=calibration)  # fmt: skip
    data["chain"]["spheres"] = RIG5.spheres
    data["horn"] = {"material": "chrome_steel", "drive": {"measured": str(record), "frequency": RIG5.frequency}}
    return data


def test_twin_options_records_and_scenes(tmp_path):
    session = write_session(tmp_path / "s.csv", RIG5, duration=60e-6, seed=1)
    rows = np.loadtxt(session, delimiter=",", skiprows=1)

    def csv(name, rows):
        np.savetxt(tmp_path / name, rows, delimiter=",", header=HEADER, comments="")
        return tmp_path / name

    slow = rows.copy()
    slow[:, 0] = np.arange(len(rows)) / 3.0e6  # 3 MHz: 333.3 steps of 1 ns between two samples
    huge = rows.copy()
    huge[:, 2] = 1.0e300
    slow, huge, tiny, short = csv("slow.csv", slow), csv("huge.csv", huge), csv("tiny.csv", rows[:20]), \
        csv("short.csv", rows[:250])  # fmt: skip
    export = tmp_path / "s.npz"
    np.savez(export, t=rows[:, 0], input=rows[:, 1], output=rows[:, 2])
    kept = export.read_bytes()
    fitted = {"damping": {"value": 0.3817750194764017, "sigma": 0.002}}
    scene = tmp_path / "T.yaml"
    scene.write_text(yaml.safe_dump(twin_scene(tmp_path, session, window=80e-6, fitted=fitted)))
    (tmp_path / "U.undetermined.yaml").mkdir()
    bad_window = tmp_path / "W.yaml"
    bad_window.write_text(yaml.safe_dump(twin_scene(tmp_path, session, window="soon")))
    rig = ["run", "paper-6", "--set", "chain.spheres=5"]
    twin = ["twin", session, "--scene", scene]
    live_rig = [*rig, "--source", f"file:{session}", "--twin", scene]
    cases = [
        case(*twin, "--assimilate", "--seed", "-1", expect=("--seed", "-1", "0 ..")),  # was a numpy traceback
        case(*twin, "--members", "8", expect=("--members", "--assimilate")),  # was ignored (open loop)
        case(*twin, "--block", "3", expect=("--block", "--assimilate")),
        case(*twin, "--seed", "3", expect=("--seed", "--assimilate")),
        case("twin", export, "--scene", scene, "--out", export, expect=("--out", "SOURCE")),  # it overwrote it
        case("twin", huge, "--scene", scene, "--assimilate", expect="noise floor"),  # was a RuntimeWarning first
        case("twin", session, "--scene", bad_window, expect=("calibration.window", "soon")),  # was a traceback
        case(*rig, "--source", f"file:{session}", "--twin", bad_window, expect="calibration.window"),  # traceback
        # a record the live twin cannot sample: refused as `granchain twin` refuses it (it ran, compared nothing,
        # exit 0)
        case(*rig, "--source", f"file:{slow}", "--twin", scene, "--assimilate", expect=("solver.dt", "3e+06 Hz")),
        case(*rig, "--source", f"file:{slow}", "--twin", scene, expect=("output.every", "3e+06 Hz")),
        case(*rig, "--source", f"file:{tiny}", "--twin", scene, "--assimilate", expect=("tiny.csv", "noise floor")),
        # calibrate's refusals are the one line alone (the record's line was printed before them)
        case("calibrate", short, "--scene", "paper-6", "--fit", "damping", expect=("short.csv", "3 drive periods")),
        case("calibrate", session, "--scene", "paper-6", "--fit", "nosuchkey", expect="nosuchkey"),
        # where an undetermined fit would write (NAME.undetermined.yaml) checked before the fit, not after it
        case(
            "calibrate",
            session,
            "--scene",
            "paper-6",
            "--fit",
            "damping",
            "--out",
            tmp_path / "U.yaml",
            expect=("U.undetermined.yaml", "is a folder"),
        ),  # fmt: skip
        # valid: the twin on a record shorter than its calibration's window; the live assimilating twin on a record
        # of fewer samples than its noise-floor estimate takes (it compared nothing and the run said exit 0)
        case(*twin, ok=True),
        case(
            *live_rig,
            "--assimilate",
            "--record",
            tmp_path / "t.mcap",
            "--",
            "--ros-args",
            "-p",
            "twin:members:=4",
            ok=True,
        ),  # fmt: skip
        # an ensemble parameter given to the open-loop twin: a WARN line (it was ignored silently)
        case(*live_rig, "--record", tmp_path / "o.mcap", "--", "--ros-args", "-p", "twin:members:=8", ok=True),
        # the sessions just recorded: an export whose --out ending is not its format (--out e.csv wrote HDF5 under
        # that name); innovation and spread of a session whose twin did not assimilate
        case(
            "export",
            tmp_path / "t.mcap",
            "--topics",
            "innovation",
            "spread",
            "--format",
            "h5",
            "--out",
            tmp_path / "e.csv",
            expect=("--out", "e.csv", "h5"),
        ),  # fmt: skip
        case("export", tmp_path / "o.mcap", "--topics", "innovation", "spread", expect=("/twin/innovation", "o.mcap")),
        case("export", tmp_path / "t.mcap", "--topics", "innovation", "spread", "--out", tmp_path / "e.csv", ok=True),
    ]
    results = run_batch(cases, tmp_path)
    check(cases, results)
    assert export.read_bytes() == kept  # the record is not its own output
    replay, live, open_loop = results[-6:-3]
    assert results[-1]["rc"] == 0 and (tmp_path / "e.csv").read_text().startswith("# granchain export")  # csv
    assert open_loop["rc"] == 0 and "members ignored: it goes with assimilate" in open_loop["err"], open_loop
    assert replay["rc"] == 0 and live["rc"] == 0, (replay, live)
    # the record (59 us) ends before the calibration's window (80 us): no rms is printed as the window's
    assert (
        "residual rms over the fitted window (80.0 us): none, the record ends before the window does" in replay["out"]
    ), replay["out"]
    assert "twin forecast residual rms over the whole record" in live["out"], live["out"]
    assert "none compared" not in live["out"]
    # the live twin's floors come from the whole record, as granchain twin takes them: its forecast is at the noise
    ratio = float(live["out"].split("twin forecast residual rms over the whole record")[1].split(" = ")[1].split()[0])
    assert 0.7 < ratio < 1.5, live["out"]
    _salvage_claims_no_span_it_lost(tmp_path / "t.mcap", tmp_path)


def _salvage_claims_no_span_it_lost(session, folder):
    """A session cut short and salvaged: its simulated span is not the source's (it held 0 .. 60 us, the salvage
    none of it); the twin's line gives the fitted value to its sigma's digits (0.3818 +/- 0.002, not 0.381775)."""
    import contextlib
    import io

    from granchain_ros.cli import main

    def say(*argv):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            assert main([str(a) for a in argv]) == 0
        return out.getvalue()

    whole = say("inspect", session)
    assert "simulated time 0.0 .. 60" in whole.splitlines()[0], whole
    assert "damping = 0.3818 +/- 0.002" in whole, whole
    assert "assimilating (4 members" in whole, whole  # as it ran (-p twin:members:=4), not the default's 32
    data = session.read_bytes()
    cut = folder / "cut.mcap"
    cut.write_bytes(data[: len(data) * 3 // 10])
    say("recover", cut, folder / "salvage.mcap")
    salvaged = say("inspect", folder / "salvage.mcap")
    assert "salvaged by granchain recover" in salvaged and "simulated time" not in salvaged.splitlines()[0], salvaged
