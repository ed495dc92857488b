"""Real data in the same pipeline: vibrometer exports in five formats, replayed sessions, bad files."""

import numpy as np
import pytest
import pyuff
from scipy.io import savemat, wavfile

from granchain_ros.cli import main
from granchain_ros.io.mcap_session import iter_session_messages
from granchain_ros.io.vibrometer_files import ExportError, read_export
from granchain_ros.nodes.graph import run_graph
from granchain_ros.physics import load_scene

RATE = 10e6
N = 4000
T = np.arange(N) / RATE
INPUT = 0.3 * np.sin(2 * np.pi * 73e3 * T)
OUTPUT = 0.2 * np.sin(2 * np.pi * 24.33e3 * T) ** 3


def write_csv(path, header=True, delimiter=","):
    lines = [delimiter.join(["time_s", "input_m_per_s", "output_m_per_s"])] if header else []
    lines += [delimiter.join(repr(float(v)) for v in row) for row in zip(T, INPUT, OUTPUT, strict=True)]
    path.write_text("\n".join(lines) + "\n")


def test_csv_with_and_without_header(tmp_path):
    for header, delimiter in ((True, ","), (False, ","), (True, ";")):
        path = tmp_path / f"export-{header}-{delimiter == ';'}.csv"
        write_csv(path, header, delimiter)
        e = read_export(path)
        assert e.sample_rate == pytest.approx(RATE, rel=1e-9) and e.start == 0.0
        np.testing.assert_array_equal(e.channels["input"], INPUT)
        np.testing.assert_array_equal(e.channels["output"], OUTPUT)


def test_uff58_npz_mat_and_wav(tmp_path):
    uff = tmp_path / "export.uff"
    writer = pyuff.UFF(str(uff))
    for name, data, node in (("input", INPUT, 0), ("output", OUTPUT, 6)):
        writer.write_sets(pyuff.prepare_58(func_type=1, id1=name, rsp_node=node, rsp_dir=1, ref_node=0, ref_dir=0,
                                           data=data, x=T, abscissa_spacing=1, abscissa_min=0.0,
                                           abscissa_inc=1 / RATE, orddenom_spec_data_type=17,
                                           ordinate_spec_data_type=11), mode="add")  # fmt: skip
    e = read_export(uff)
    assert e.sample_rate == pytest.approx(RATE, rel=1e-6)
    np.testing.assert_allclose(e.channels["output"], OUTPUT, rtol=1e-6, atol=1e-9)  # UFF stores 13 digits
    np.testing.assert_allclose(e.channels["input"], INPUT, rtol=1e-6, atol=1e-9)

    np.savez(tmp_path / "export.npz", t=T, input=INPUT, output=OUTPUT)
    savemat(tmp_path / "export.mat", {"t": T, "input": INPUT, "output": OUTPUT})
    for name in ("export.npz", "export.mat"):
        e = read_export(tmp_path / name)
        np.testing.assert_array_equal(e.channels["output"], OUTPUT)

    volts = OUTPUT / 0.5  # a vibrometer at 0.5 (m/s)/V, 16-bit, full scale 1 V
    wavfile.write(tmp_path / "export.wav", int(RATE), np.round(volts * 32767).astype(np.int16))
    e = read_export(tmp_path / "export.wav", sensitivity=0.5)
    assert list(e.channels) == ["output"] and e.sample_rate == RATE
    np.testing.assert_allclose(e.channels["output"], OUTPUT, atol=0.5 / 32767)


BAD = {
    "one_column.csv": ("0.0\n1e-7\n2e-7\n", "needs a time column"),
    "short_row.csv": ("t,v\n0,1\n1e-7\n", "truncated"),
    "nan.csv": ("t,v\n0,1\n1e-7,nan\n2e-7,3\n", "NaN"),
    "backwards.csv": ("t,v\n0,1\n2e-7,2\n1e-7,3\n", "does not increase"),
    "uneven.csv": ("t,v\n0,1\n1e-7,2\n3e-7,3\n", "not uniform"),
    "header_only.csv": ("t,v\n", "no data rows"),
    "empty.csv": ("", "empty"),
    "words.csv": ("t,v\n0,one\n1e-7,two\n", "not a number"),
    "data.xyz": ("1 2\n", "unknown ending"),
    "truncated.npz": (b"PK\x03\x04garbage", "not a readable NPZ"),
}


@pytest.mark.parametrize("name", list(BAD))
def test_bad_files_name_the_file_and_the_problem(tmp_path, name, capsys):
    content, problem = BAD[name]
    path = tmp_path / name
    path.write_bytes(content if isinstance(content, bytes) else content.encode())
    with pytest.raises(ExportError, match=problem) as failure:
        read_export(path)
    assert name in str(failure.value)
    assert main(["ingest", str(path)]) == 2
    err = capsys.readouterr().err
    assert name in err and "Traceback" not in err


def test_unknown_uff_dataset_type_is_named(tmp_path):
    path = tmp_path / "nodes.uff"
    pyuff.UFF(str(path)).write_sets(pyuff.prepare_15(node_nums=[1], def_cs=[0], disp_cs=[0], color=[1],
                                                     x=[0.0], y=[0.0], z=[0.0]), mode="add")  # fmt: skip
    with pytest.raises(ExportError, match="type 15"):
        read_export(path)


def test_wav_without_sensitivity_is_refused(tmp_path):
    wavfile.write(tmp_path / "v.wav", 1000, np.zeros(10, dtype=np.int16))
    with pytest.raises(ExportError, match="sensitivity"):
        read_export(tmp_path / "v.wav")


def test_downstream_is_identical_for_the_simulated_stream_and_a_file_of_the_same_samples(tmp_path):
    scene = load_scene("paper-6", {"duration": 300e-6})
    simulated = run_graph(scene)
    path = tmp_path / "same.npz"
    simulated.save_npz(str(path))
    measured = run_graph(scene, source=("file", str(path)))
    np.testing.assert_array_equal(measured.output, simulated.output)
    np.testing.assert_array_equal(measured.input, simulated.input)
    a, b = simulated.spectrum, measured.spectrum
    assert a.source == "simulated" and b.source == "measured" and a.target == b.target == "sphere_6"
    for field in ("frequencies", "amplitudes", "line_frequencies", "line_amplitudes"):
        np.testing.assert_array_equal(np.asarray(getattr(a, field)), np.asarray(getattr(b, field)))
    assert a.lowest_line == b.lowest_line and a.impulse_period == b.impulse_period
    assert measured.gaps == {"input": 0, "output": 0}


def test_a_replayed_session_recorded_again_holds_the_same_messages(tmp_path):
    original, again = tmp_path / "original.mcap", tmp_path / "again.mcap"
    scene = load_scene("paper-3", {"duration": 100e-6})
    run_graph(scene, record=str(original))
    assert main(["replay", str(original), "--rate", "0", "--record", str(again)]) == 0

    def by_topic(path):
        out = {}
        for topic, type_name, _log, publish, data in iter_session_messages(path):
            out.setdefault(topic, []).append((type_name, publish, bytes(data)))
        return out

    first, second = by_topic(original), by_topic(again)
    # /diagnostics carries the health of the processes that are running now, not of the recorded rig.
    for topic in set(first) - {"/diagnostics"}:
        assert second[topic] == first[topic], topic


def test_replay_as_the_source_of_a_run(tmp_path):
    session = tmp_path / "s.mcap"
    scene = load_scene("paper-3", {"duration": 100e-6})
    live = run_graph(scene, record=str(session))
    replayed = run_graph(scene, source=("replay", str(session)))
    np.testing.assert_array_equal(replayed.output, live.output)
    assert replayed.spectrum.lowest_line == live.spectrum.lowest_line


def test_a_bad_source_file_loses_nothing_already_recorded(tmp_path, capsys):
    bad, session = tmp_path / "bad.csv", tmp_path / "kept.mcap"
    bad.write_text("t,v\n0,1\n1e-7,nan\n")
    assert main(["run", "paper-3", "--source", f"file:{bad}", "--record", str(session)]) == 2
    assert "bad.csv" in capsys.readouterr().err
    from granchain_ros.io.mcap_session import inspect_session

    summary = inspect_session(session)  # finished and readable, with the scene it was started for
    assert summary.complete and "paper-3" in summary.scene
