"""Sweeps: the batch kernel against simulate, a small sweep on a Dask LocalCluster, resuming, locking orders."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from granchain_ros.analysis.metrics import run_metrics
from granchain_ros.analysis.periodicity import impulse_order, locked_order, spectral_order
from granchain_ros.base.errors import SweepError
from granchain_ros.cli import main
from granchain_ros.physics import load_scene, simulate
from granchain_ros.physics.batch import simulate_batch
from granchain_ros.studies.sweep import parse_sweep, read_results, row_id, run_rows, run_sweep


def test_batch_kernel_matches_simulate_scene_by_scene() -> None:
    scenes = [
        load_scene("paper-3", {"duration": 150e-6}),
        load_scene("paper-10", {"duration": 100e-6, "solver.dt": 2e-9, "output.every": 5}),
        load_scene(
            "paper-6", {"duration": 120e-6, "effects": ["precompression"], "damping": None, "horn.q_factor": None}
        ),  # fmt: skip
        load_scene(
            "paper-6",
            {"duration": 80e-6, "effects": [], "damping": None, "precompression": None, "horn.q_factor": None},
        ),  # fmt: skip
    ]
    for scene, batch in zip(scenes, simulate_batch(scenes), strict=True):
        r = simulate(scene)
        assert batch.finite and len(batch.output) == len(r.output)
        # The same Verlet steps and the same compiled closed form of the tip: the same numbers, bit for bit.
        np.testing.assert_array_equal(batch.output, r.output)
        np.testing.assert_array_equal(batch.first_v, r.v[:, 0])
        np.testing.assert_array_equal(batch.horn_v, r.horn_v)
        np.testing.assert_array_equal(batch.t, r.t)


def test_the_paper_chains_lock_at_f2_f3_f4() -> None:
    for name, k, period in (("paper-3", 2, 27e-6), ("paper-6", 3, 41e-6), ("paper-10", 4, 55e-6)):
        scene = load_scene(name)
        r = simulate(scene)
        rate, f = scene.output_rate, scene.drive.frequency
        assert spectral_order(r.output, rate, f) == k
        assert impulse_order(r.output, rate, f) == k
        assert locked_order(r.output, rate, f) == k
        row = run_metrics(scene, rate, r.horn_v, r.v[:, 0], r.output)
        assert row["locking_order"] == k and row["impulse_period"] == pytest.approx(period, rel=0.03)


def test_impulse_order_needs_a_regular_train() -> None:
    rate, f = 100e6, 73e3
    t = np.arange(int(600e-6 * rate)) / rate
    train = np.zeros_like(t)
    for t0 in np.arange(10e-6, 590e-6, 3 / f):  # an impulse every three drive periods
        train += np.exp(-(((t - t0) / 1e-6) ** 2))
    assert impulse_order(train, rate, f) == 3
    rng = np.random.default_rng(1)
    jittered = np.zeros_like(t)
    for t0 in np.cumsum(rng.uniform(1.0, 5.0, 40) / f):
        jittered += np.exp(-(((t - t0) / 1e-6) ** 2))
    assert impulse_order(jittered, rate, f) is None


def test_sweep_files_expand_and_errors_name_the_key() -> None:
    sweep = parse_sweep({"scene": "paper-6", "grid": {"chain.spheres": [2, 3], "horn.drive.amplitude":
                                                      {"log": [1e-7, 1e-5, 3]}}})  # fmt: skip
    assert [r["chain.spheres"] for r in sweep.rows] == [2, 2, 2, 3, 3, 3]
    np.testing.assert_allclose([r["horn.drive.amplitude"] for r in sweep.rows[:3]], [1e-7, 1e-6, 1e-5], rtol=1e-12)
    listed = parse_sweep({"scene": "paper-3", "list": [{"chain.spheres": 4}, {"damping": 0.1}]})
    assert listed.keys == ["chain.spheres", "damping"] and len(listed.rows) == 2
    for bad, key in (
        ({"scene": "paper-6", "grid": {"a": 1}, "list": [{}]}, "grid"),
        ({"scene": "paper-6", "grid": {"chain.spheres": {"log": [0, 1, 3]}}}, "grid.chain.spheres.log"),
        ({"scene": "paper-6", "grid": {"x": [1]}, "workers": 2}, "workers"),
        ({"grid": {"x": [1]}}, "scene"),
    ):
        with pytest.raises(SweepError) as err:
            parse_sweep(bad)
        assert err.value.key == key


def test_a_row_the_stepper_would_refuse_is_recorded_not_raised() -> None:
    base = parse_sweep({"scene": "paper-6", "list": [{}]}).base
    rows = run_rows(base, [("a", {"solver.dt": 2e-6, "duration": 50e-6}), ("b", {"duration": 50e-6})])
    assert rows[0]["status"] == "failed" and "solver.dt" in rows[0]["error"]
    assert rows[1]["status"] == "ok" and rows[1]["solver"] == "verlet batch"


def test_small_sweep_on_a_local_cluster_resumes(tmp_path: Path) -> None:
    sweep = parse_sweep({
        "scene": "paper-6",
        "grid": {"chain.spheres": [3, 6, 0], "horn.drive.amplitude": [0.5e-6, 2.0e-6]},
        "set": {"duration": 150e-6},
        "batch": 2,
    })  # fmt: skip
    out = tmp_path / "results.parquet"
    seen = []
    report = run_sweep(sweep, out, workers=2, progress=lambda done, total: seen.append((done, total)))
    assert (report.ran, report.skipped, report.failed, report.interrupted) == (6, 0, 2, False)
    assert seen[-1] == (6, 6)
    rows = read_results(out)
    assert [r["row_id"] for r in rows] == [row_id({"duration": 150e-6, **r}) for r in sweep.rows]
    failed = [r for r in rows if r["status"] == "failed"]
    assert len(failed) == 2 and all("chain.spheres = 0" in r["error"] for r in failed)
    # A row as the sweep computed it (batch kernel, in a worker) against simulate in this process.
    row = next(r for r in rows if r["chain.spheres"] == 6 and r["horn.drive.amplitude"] == 2.0e-6)
    scene = load_scene("paper-6", {"chain.spheres": 6, "horn.drive.amplitude": 2.0e-6, "duration": 150e-6})
    r = simulate(scene)
    direct = run_metrics(scene, scene.output_rate, r.horn_v, r.v[:, 0], r.output)
    for key in ("peak_output_velocity", "peak_first_velocity", "lowest_line", "impulse_period"):
        assert row[key] == pytest.approx(direct[key], rel=1e-9), key
    # Run again: the ok rows are skipped, only the failed ones are tried (and fail) again.
    again = run_sweep(sweep, out, workers=2)
    assert (again.ran, again.skipped, again.failed) == (2, 4, 2)
    assert read_results(out) == rows


def test_sweep_command_reports_and_exits(tmp_path: Path, capsys) -> None:
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump({"scene": "paper-3", "list": [{"duration": 60e-6}], "colour": 1}))
    assert main(["sweep", str(path)]) == 2
    assert "colour" in capsys.readouterr().err
    path.write_text(yaml.safe_dump({"scene": "paper-3", "list": [{"duration": 60e-6}, {"duration": 80e-6}]}))
    assert main(["sweep", str(path), "--workers", "1"]) == 0
    assert "2 rows, 0 already done, 2 run (0 failed)" in capsys.readouterr().out
    assert len(read_results(tmp_path / "s.parquet")) == 2


def test_an_interrupted_sweep_keeps_finished_rows_and_a_named_scheduler_works(tmp_path: Path) -> None:
    from dask.distributed import LocalCluster

    sweep = parse_sweep({"scene": "paper-3", "grid": {"horn.drive.amplitude": [0.5e-6, 1.0e-6, 1.4e-6, 2.0e-6]},
                         "set": {"duration": 60e-6}, "batch": 1})  # fmt: skip
    out = tmp_path / "r.parquet"
    calls = []

    def stop_after_first(done: int, total: int) -> None:
        calls.append(done)
        if done >= 1:
            raise KeyboardInterrupt  # what Ctrl-C raises in the main thread

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:  # fmt: skip
        report = run_sweep(sweep, out, scheduler=cluster.scheduler_address, progress=stop_after_first)
        assert report.interrupted
        kept = read_results(out)
        assert 1 <= len(kept) < 4 and all(r["status"] == "ok" for r in kept)
        finished = run_sweep(sweep, out, scheduler=cluster.scheduler_address)
    assert finished.skipped == len(kept) and finished.ran == 4 - len(kept) and not finished.interrupted
    assert [r["status"] for r in read_results(out)] == ["ok"] * 4


def test_auto_solver_rows_calibrate_once_per_physics_and_record_the_method_used(tmp_path: Path, monkeypatch) -> None:
    """Rows asking for an accuracy are resolved before they run: once per distinct physics of the calibration
    window (rows differing only in what follows the window share one), and the rows name the method used."""
    import granchain_ros.analysis.accuracy as accuracy
    from granchain_ros.physics.solver import Solver

    calls = []

    def fake_choose(scene, target, window=100e-6, candidates=()):  # the real one takes ~20 s; counted here
        calls.append((scene.drive.amplitude, scene.duration, target))
        return accuracy.Choice(Solver("rk4", dt=2.5e-9, accuracy=target), "rk4", 2.5e-9, 1e-4, 0.1)

    monkeypatch.setattr(accuracy, "choose_solver", fake_choose)
    sweep = parse_sweep({"scene": "paper-3", "set": {"solver": {"accuracy": 1e-3}},
                         "grid": {"duration": [150e-6, 200e-6], "horn.drive.amplitude": [1.0e-6, 1.4e-6]}})  # fmt: skip
    out = tmp_path / "auto.parquet"
    report = run_sweep(sweep, out, workers=1)
    assert report.failed == 0 and report.ran == 4
    assert len(calls) == 2 and sorted(a for a, _, _ in calls) == [1.0e-6, 1.4e-6]  # one per amplitude
    rows = read_results(out)
    assert {r["solver"] for r in rows} == {"rk4"} and {r["solver_setting"] for r in rows} == {2.5e-9}


def test_a_sweep_over_a_measured_drive_scene_runs_each_cell_as_simulate_does(tmp_path: Path) -> None:
    """A grid around a measured-drive scene (the record: the paper-3 horn's tip velocity at 10 MHz, a CSV beside the
    scene file): each cell, run by the batch kernel in a Dask worker, has the metrics simulate gives that cell in this
    process, exactly (the same tip from the same samples, the same steps); a duration the record does not cover is a
    failed row naming the record, the other rows run."""
    from granchain_ros.io.records import with_measured_drive

    t = np.arange(560) / 10.0e6  # 56 us: covers a 50 us cell, not a 60 us one
    tip = load_scene("paper-3").horn().tip_motion(t)[1]
    np.savetxt(tmp_path / "session.csv", np.column_stack([t, tip, np.zeros_like(t)]), delimiter=",",
               header="time [s],input [m/s],output [m/s]", comments="")  # fmt: skip
    data = yaml.safe_load(load_scene("paper-3").to_yaml())
    data["effects"] = [e for e in data["effects"] if e != "horn_resonance"]
    data["horn"].pop("q_factor", None)
    data["horn"].pop("resonance_frequency", None)
    data["horn"]["drive"] = {"measured": "session.csv", "frequency": 73.0e3}
    (tmp_path / "measured.yaml").write_text(yaml.safe_dump(data))
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text("scene: measured.yaml\ngrid: {damping: [0.2, 0.5], duration: [50.0e-6, 60.0e-6]}\n")
    out = tmp_path / "results.parquet"
    report = run_sweep(parse_sweep(yaml.safe_load(sweep.read_text()), str(sweep)), out, workers=1)
    rows = read_results(out)
    assert (report.ran, report.failed) == (4, 2), [r["error"] for r in rows]
    for row in rows:
        if row["duration"] == 60.0e-6:
            assert (
                row["status"] == "failed" and row["error"].startswith("file error: ") and "session.csv" in row["error"]
            )
            assert "less than the scene's duration" in row["error"]
            continue
        assert row["status"] == "ok" and row["solver"] == "verlet batch", row
        cell = load_scene(str(tmp_path / "measured.yaml"), {"damping": row["damping"], "duration": row["duration"]})
        cell = with_measured_drive(cell)
        r = simulate(cell)
        direct = run_metrics(cell, cell.output_rate, r.horn_v, r.v[:, 0], r.output)
        for key in ("peak_input_velocity", "peak_first_velocity", "peak_output_velocity", "tip_amplitude",
                    "lowest_line", "locking_order", "impulse_count"):  # fmt: skip
            assert row[key] == direct[key], (key, row[key], direct[key])
        assert row["peak_input_velocity"] == pytest.approx(np.max(np.abs(tip[:500])), rel=0.02)  # the record drives it
