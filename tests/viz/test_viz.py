"""Rerun views and figures, read back with Rerun's own reader (rerun.chunk + its DataFusion dataframe)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from rerun.chunk import RrdReader

from granchain_ros.analysis.spectrum import amplitude_spectrum, spectral_lines
from granchain_ros.cli import main
from granchain_ros.nodes.graph import run_graph
from granchain_ros.physics import load_scene


def table(path: Path):  # noqa: ANN201
    """The recording in `path` as an Arrow table indexed by sim_time (Rerun's dataframe API)."""
    store = RrdReader(path).stream().collect()
    return store.reader(index="sim_time").to_arrow_table()


def values(tbl, column: str) -> list:  # noqa: ANN001
    """Non-null cells of a column, in sim_time order."""
    return [v for v in tbl.column(column).to_pylist() if v is not None]


def tensor(cell: list) -> np.ndarray:
    """A tensor component cell (BarChart values/abscissa, Tensor data) as an array."""
    return np.asarray(cell[0]["buffer"])


@pytest.fixture(scope="module")
def live(tmp_path_factory: pytest.TempPathFactory):  # noqa: ANN201
    out = tmp_path_factory.mktemp("viz")
    scene = load_scene("paper-3")
    rrd, session = out / "run.rrd", out / "run.mcap"
    result = run_graph(scene, rerun={"rrd": str(rrd), "exaggeration": 40.0}, record=str(session))
    return scene, result, rrd, session, table(rrd)


def test_views_hold_every_sample_on_the_sim_time_timeline(live) -> None:  # noqa: ANN001
    scene, result, rrd, _, tbl = live
    n = len(result.output)
    assert n == 60001 and result.errors == {}
    for channel, truth in (("input", result.input), ("output", result.output)):
        logged = np.array([v[0] for v in values(tbl, f"/waveforms/{channel}:Scalars:scalars")])
        np.testing.assert_array_equal(logged, truth)
    # Every sphere's velocity and displacement, one series per sphere, at the chain's output rate.
    for quantity in ("velocity", "displacement"):
        rows = values(tbl, f"/spheres/{quantity}:Scalars:scalars")
        assert len(rows) == (n - 1) // 10 + 1 and all(len(r) == scene.spheres for r in rows)  # 10 MS/s of 100
    velocity = np.array(values(tbl, "/spheres/velocity:Scalars:scalars"))
    np.testing.assert_array_equal(velocity[:, -1], result.output[::10])  # the last sphere is the output channel
    t = np.array(tbl.column("sim_time").cast("int64").to_pylist())
    assert t[0] == 0 and t[-1] == 600_000  # ns: the 600 us of the scene


def test_logged_spectrum_strongest_line_is_where_the_analysis_finds_it(live) -> None:  # noqa: ANN001
    scene, result, _, _, tbl = live
    line_f = tensor(values(tbl, "/spectrum/lines:BarChart:abscissa")[-1])
    line_a = tensor(values(tbl, "/spectrum/lines:BarChart:values")[-1])
    lines = spectral_lines(amplitude_spectrum(result.output, scene.output_rate))
    assert line_f[int(np.argmax(line_a))] == pytest.approx(lines.frequencies[np.argmax(lines.amplitudes)], rel=1e-12)
    assert min(line_f) == pytest.approx(73.0e3 / 2, rel=0.01)  # f/2: the three-sphere chain's lowest line
    amplitudes = tensor(values(tbl, "/spectrum/amplitude:BarChart:values")[-1])
    assert max(amplitudes) == pytest.approx(max(line_a), rel=0.05)
    assert len(values(tbl, "/spectrogram:Tensor:data")) == 1


def test_chain_is_drawn_with_exaggerated_displacement_and_force_colours(live) -> None:  # noqa: ANN001
    scene, _, _, _, tbl = live
    frames = values(tbl, "/chain/spheres:Points3D:positions")
    assert len(frames) == 601  # one frame per us over 600 us
    assert all(len(f) == scene.spheres for f in frames)
    first = np.array(frames[0])
    np.testing.assert_allclose(first[:, 0], 2 * scene.radius * np.arange(scene.spheres), atol=1e-9)
    radii = values(tbl, "/chain/spheres:Points3D:radii")[0]
    np.testing.assert_allclose(radii, scene.radius, rtol=1e-6)
    contacts = values(tbl, "/chain/contacts:LineStrips3D:strips")
    assert len(contacts) == 601 and all(len(c) == scene.spheres - 1 for c in contacts)


def test_the_file_carries_the_blueprint(live) -> None:  # noqa: ANN001
    reader = RrdReader(live[2])
    assert len(reader.recordings()) == 1 and len(reader.blueprints()) == 1


def test_view_turns_a_session_into_the_same_views(live, tmp_path: Path, capsys) -> None:  # noqa: ANN001
    _, result, _, session, tbl = live
    out = tmp_path / "session.rrd"
    assert main(["view", str(session), "--out", str(out)]) == 0
    assert "waveforms/output 60001" in capsys.readouterr().out
    replayed = table(out)
    for column in ("/waveforms/output:Scalars:scalars", "/spectrum/lines:BarChart:abscissa",
                   "/chain/spheres:Points3D:colors"):  # fmt: skip
        assert values(replayed, column) == values(tbl, column), column
    # A default recording keeps the chain state at 1 MS/s: the per-sphere traces are every 10th of the live 10 MS/s.
    column = "/spheres/displacement:Scalars:scalars"
    assert values(replayed, column) == values(tbl, column)[::10], column


def test_figures_of_a_scene_and_of_a_session(live, tmp_path: Path) -> None:  # noqa: ANN001
    session = live[3]
    assert main(["figures", "paper-3", "--out", str(tmp_path / "scene")]) == 0
    assert main(["figures", str(session), "--out", str(tmp_path / "session")]) == 0
    names = {"fig2_waveforms.png", "fig3_spectrum.png", "spectrogram.png", "fig9_velocities.png",
             "fig11_displacements.png", "chain_forces.png"}  # fmt: skip
    for folder in ("scene", "session"):
        written = {p.name: p.stat().st_size for p in (tmp_path / folder).iterdir()}
        assert set(written) == names and min(written.values()) > 10_000


def test_a_visualiser_without_a_sink_is_refused(capsys) -> None:  # noqa: ANN001
    from granchain_ros.nodes.visualiser import main as visualiser_main

    assert visualiser_main(["--ros-args", "-p", "spawn:=false"]) == 2
    assert "visualiser.rrd" in capsys.readouterr().err


def test_an_rrd_that_cannot_be_written_is_a_clear_error(tmp_path: Path, capsys) -> None:  # noqa: ANN001
    missing = tmp_path / "no-such-folder" / "run.rrd"
    assert main(["run", "paper-3", "--duration", "20e-6", "--rerun", str(missing)]) == 2
    err = capsys.readouterr().err
    assert f"rrd = '{missing}': cannot be written: its folder does not exist" in err and "Traceback" not in err
