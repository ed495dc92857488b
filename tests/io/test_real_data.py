"""Real data in the same pipeline: vibrometer exports in five formats, replayed sessions, bad files."""

import io
import random
import re

import numpy as np
import pytest
import pyuff
from scipy.io import savemat, wavfile

from granchain_ros.cli import main
from granchain_ros.io.sessions.reader import iter_session_messages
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


def npz_bytes(**arrays):
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    return buffer.getvalue()


def mat_bytes(**arrays):
    buffer = io.BytesIO()
    savemat(buffer, arrays)
    return buffer.getvalue()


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
    "cut_in_a_line.csv": ("t,v\n0,1\n1e-7,2", "cut short"),
    "latin1.csv": ("t;v [\u00b5m/s]\n0;1\n1e-7;2\n".encode("latin-1"), r"byte 0xb5 at byte offset 5 \(line 1\)"),
    "binary.csv": (b"\x89PNG\r\n\x1a\n\x00\x00", "is a binary file"),
    "input_only.csv": ("t,input\n0,1\n1e-7,2\n", "holds only the channel 'input'"),
    "thousands.csv": ("t;v\n0;1.000,5\n1e-7;2\n", r"line 2, column 2 holds '1.000,5'"),
    "string_t.npz": (npz_bytes(t=np.array(["0", "1e-7"]), output=np.zeros(2)), "t holds text, not numbers"),
    "complex.npz": (npz_bytes(t=T, output=OUTPUT * (1 + 1e-3j)), "output holds complex values"),
    "input_only.npz": (npz_bytes(t=T, input=INPUT), "no output"),
    "array.npz": (b"\x93NUMPY\x01\x00", "is not an NPZ file"),
    "cell.mat": (mat_bytes(t=T, output=np.array([OUTPUT[:3], OUTPUT[:2]], dtype=object)), "MATLAB cell array"),
    "struct.mat": (mat_bytes(t=T, output={"v": OUTPUT}), "MATLAB struct"),
    "complex.mat": (mat_bytes(t=T, output=OUTPUT * 1j), "output holds complex values"),
    "matrix.mat": (mat_bytes(t=np.vstack([T, T]), output=OUTPUT), "t is a 2x4000 matrix"),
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
    from granchain_ros.io.sessions.inspection import inspect_session

    summary = inspect_session(session)  # finished and readable, with the scene it was started for
    assert summary.complete and "paper-3" in summary.scene


def write_uff(path, datasets=(("input", INPUT), ("output", OUTPUT)), func_type=1):
    writer = pyuff.UFF(str(path))
    for name, data in datasets:
        writer.write_sets(pyuff.prepare_58(func_type=func_type, id1=name, rsp_node=1, rsp_dir=1, ref_node=0,
                                           ref_dir=0, data=data, x=T, abscissa_spacing=1, abscissa_min=0.0,
                                           abscissa_inc=1 / RATE, orddenom_spec_data_type=17,
                                           ordinate_spec_data_type=11), mode="add")  # fmt: skip
    return path.read_bytes()


def test_semicolon_csv_with_decimal_commas_reads_every_velocity(tmp_path):
    rows = [";".join(repr(float(v)).replace(".", ",") for v in row) for row in zip(T, INPUT, OUTPUT, strict=True)]
    for header in (["Zeit [s];Eingang [m/s];Ausgang [m/s]"], []):
        path = tmp_path / "comma.csv"
        path.write_text("\n".join(header + rows) + "\n")
        e = read_export(path)
        assert e.sample_rate == pytest.approx(RATE, rel=1e-9)
        np.testing.assert_array_equal(e.channels["input"], INPUT)
        np.testing.assert_array_equal(e.channels["output"], OUTPUT)
    tabs = tmp_path / "tabs.txt"  # tabs and CRLF, as spreadsheet programs write them
    tabs.write_bytes(
        "".join(f"{float(t)!r}\t{float(v)!r}\r\n".replace(".", ",") for t, v in zip(T, OUTPUT, strict=True)).encode()
    )
    np.testing.assert_array_equal(read_export(tabs).channels["output"], OUTPUT)
    blanks = tmp_path / "blanks.txt"
    blanks.write_text("".join(f"{float(t)!r}  {float(v)!r}\n" for t, v in zip(T, OUTPUT, strict=True)))
    np.testing.assert_array_equal(read_export(blanks).channels["output"], OUTPUT)


def test_a_csv_with_a_byte_order_mark_and_no_header_keeps_its_first_sample(tmp_path):
    text = "".join(f"{float(t)!r},{float(v)!r}\n" for t, v in zip(T, OUTPUT, strict=True))
    for name, data in (("utf8.csv", b"\xef\xbb\xbf" + text.encode()), ("utf16.csv", text.encode("utf-16"))):
        path = tmp_path / name
        path.write_bytes(data)
        e = read_export(path)
        assert e.samples == N and e.start == 0.0
        np.testing.assert_array_equal(e.channels["output"], OUTPUT)


def test_truncated_exports_are_refused_at_every_offset(tmp_path):
    exports = {}
    write_csv(tmp_path / "whole.csv")
    exports["csv"] = (tmp_path / "whole.csv").read_bytes()
    exports["uff"] = write_uff(tmp_path / "whole.uff")
    wavfile.write(tmp_path / "whole.wav", int(RATE), np.round(OUTPUT / 0.5 * 32767).astype(np.int16))
    exports["wav"] = (tmp_path / "whole.wav").read_bytes()
    exports["npz"] = npz_bytes(t=T, input=INPUT, output=OUTPUT)
    exports["mat"] = mat_bytes(t=T, input=INPUT, output=OUTPUT)
    for ending, data in exports.items():
        path = tmp_path / f"cut.{ending}"
        cuts = sorted({1, 4, 8, 12, 44, 100, 128, 1000, len(data) // 3, len(data) // 2, len(data) - 100,
                       len(data) - 7, len(data) - 1})  # fmt: skip
        for cut in cuts:
            if not data[cut:].strip():
                continue  # only the final line break cut: nothing is missing
            path.write_bytes(data[:cut])
            with pytest.raises(ExportError) as failure:
                read_export(path, sensitivity=0.5 if ending == "wav" else None)
            assert str(path) in str(failure.value) and "\n" not in failure.value.line(), (ending, cut)
        path.write_bytes(data)
        assert read_export(path, sensitivity=0.5 if ending == "wav" else None).samples == N


def test_a_uff_cut_after_its_input_dataset_is_not_read_as_the_output(tmp_path):
    path = tmp_path / "export.uff"
    data = write_uff(path)
    second = data.index(b"    -1", data.index(b"    -1", 10) + 1)  # where the output dataset starts
    path.write_bytes(data[:second])
    with pytest.raises(ExportError, match="holds only the channel 'input'.*the output .* is missing"):
        read_export(path)
    path.write_bytes(data[: second + 200])
    with pytest.raises(ExportError, match=f"is cut short: its dataset 2 \\(from byte {second}\\) has no end tag"):
        read_export(path)
    path.unlink()
    write_uff(path, (("output", OUTPUT * (1 + 0.5j)),))
    with pytest.raises(ExportError, match="dataset 'output' holds complex values"):
        read_export(path)
    path.unlink()
    write_uff(path, (("output", OUTPUT),), func_type=4)
    with pytest.raises(ExportError, match="function type 4"):
        read_export(path)


def test_wav_files_cut_short_or_without_a_rate_are_refused(tmp_path):
    path = tmp_path / "v.wav"
    wavfile.write(path, int(RATE), np.round(OUTPUT / 0.5 * 32767).astype(np.int16))
    data = bytearray(path.read_bytes())
    path.write_bytes(data[:-1000])
    with pytest.raises(ExportError, match=f"is cut short: {len(data) - 1000} bytes of the {len(data)}"):
        read_export(path, sensitivity=0.5)
    data[24:28] = data[28:32] = (0).to_bytes(4, "little")  # sample rate and byte rate 0
    path.write_bytes(data)
    with pytest.raises(ExportError, match="has a sample rate of 0 Hz in its header; it must be > 0"):
        read_export(path, sensitivity=0.5)


def test_complex_values_with_zero_imaginary_parts_are_read(tmp_path):
    path = tmp_path / "real.npz"
    path.write_bytes(npz_bytes(t=T, output=OUTPUT + 0j))
    np.testing.assert_array_equal(read_export(path).channels["output"], OUTPUT)


def test_random_bytes_in_every_format_are_one_clear_error(tmp_path):
    rng = random.Random(18)
    for ending in ("csv", "uff", "wav", "npz", "mat"):
        path = tmp_path / f"random.{ending}"
        for _ in range(25):
            path.write_bytes(rng.randbytes(rng.randrange(1, 3000)))
            with pytest.raises(ExportError) as failure:
                read_export(path, sensitivity=1.0)
            assert "\n" not in failure.value.line()


@pytest.mark.parametrize(
    ("header", "step", "scale"),
    [("time_us", 0.1, 1e-6), ("t [ms]", 1e-4, 1e-3), ("Time (s)", 1e-7, 1.0), ("t_ns", 100.0, 1e-9), ("t", 1e-7, 1.0)],
)
def test_a_time_column_whose_header_names_its_unit_is_converted(tmp_path, header, step, scale):
    t = np.arange(200) * step
    path = tmp_path / "unit.csv"
    path.write_text(f"{header},v\n" + "".join(f"{float(x)!r},{np.sin(i / 7)}\n" for i, x in enumerate(t)))
    export = read_export(path)
    assert export.sample_rate == pytest.approx(1 / (step * scale), rel=1e-9)
    assert export.start == 0.0


@pytest.mark.parametrize(
    ("header", "step", "said"),
    [("time [min]", 1e-7, "names a unit granchain does not read"), ("t_h", 1e-7, "names a unit"),
     ("time_us", 1e4, "slower than any vibrometer"), ("t", 0.01, "(100 Hz), slower than any vibrometer")],
)  # fmt: skip
def test_a_time_unit_that_is_unknown_or_implausible_is_refused(tmp_path, header, step, said):
    path = tmp_path / "unit.csv"
    path.write_text(f"{header},v\n" + "".join(f"{i * step!r},{i}\n" for i in range(50)))
    with pytest.raises(ExportError, match=re.escape(said)):
        read_export(path)
