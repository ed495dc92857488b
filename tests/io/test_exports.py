"""`granchain export`: files that h5py, scipy.io.loadmat, pyarrow and a CSV reader open with the documented names and
attributes, that `ingest` reads back bit for bit, gaps kept in a gap table, truncated sessions and bad options
refused in one line."""

import json
import subprocess
import sys

import h5py
import numpy as np
import pyarrow.parquet as pq
import pytest
import yaml
from scipy.io import loadmat

from granchain_ros.io.exports import read_session_channels
from granchain_ros.io.records import read_record
from granchain_ros.io.sessions.reader import iter_session_messages
from granchain_ros.io.sessions.writer import SessionWriter
from granchain_ros.io.vibrometer_files import read_export

OUTPUT = "/vibrometer/output/velocity"


def granchain(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "granchain_ros.cli", *args], capture_output=True, text=True,
                          timeout=300, cwd=cwd)  # fmt: skip


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """paper-3 for 200 us with the twin, as one file and as a bag folder; the channels as recorded."""
    folder = tmp_path_factory.mktemp("export")
    for name in ("s.mcap", "bag"):
        done = granchain("run", "paper-3", "--duration", "2e-4", "--twin", "--record", str(folder / name))
        assert done.returncode == 0, done.stdout + done.stderr
    return folder, read_record(folder / "s.mcap")


@pytest.mark.parametrize("fmt", ["h5", "mat", "parquet", "csv"])
def test_an_export_reads_back_as_the_recorded_samples_bit_for_bit(recorded, fmt):
    folder, record = recorded
    out = folder / f"back.{fmt}"
    done = granchain("export", str(folder / "s.mcap"), "--format", fmt, "--out", str(out))
    assert done.returncode == 0, done.stderr
    assert f"wrote {out}: input, output" in done.stdout
    back = read_export(out)  # what ingest and --source file: read
    assert back.sample_rate == record.sample_rate == 100e6 and back.start == record.start == 0.0
    for channel in ("input", "output"):
        assert back.channels[channel].dtype == np.float64
        np.testing.assert_array_equal(back.channels[channel], record.channels[channel])  # bit for bit (CSV: %.17g)


def test_h5_holds_the_documented_names_units_and_metadata(recorded):
    folder, record = recorded
    out = folder / "all.h5"
    done = granchain("export", str(folder / "s.mcap"), "--topics", "input", "output", "twin_output", "residual",
                     "spectrum", "chain_state", "--out", str(out))  # fmt: skip
    assert done.returncode == 0, done.stderr
    with h5py.File(out, "r") as f:
        assert {"t", "input", "output", "twin_output", "residual", "gaps", "spectrum", "chain_state"} <= set(f)
        assert f["t"].attrs["unit"] == "s" and len(f["t"]) == record.samples
        for name in ("input", "output", "twin_output", "residual"):
            assert f[name].attrs["unit"] == "m/s" and f[name].attrs["sample_rate"] == 100e6
            assert f[name].attrs["start"] == 0.0
        assert f["output"].attrs["topic"] == OUTPUT
        assert yaml.safe_load(f.attrs["scene_yaml"])["name"] == "paper-3"
        assert f.attrs["sample_rate"] == repr(100e6) and f.attrs["namespace"] == "/"
        assert {"calibration_yaml", "instruments_lab_yaml", "granchain_version"} <= set(f.attrs)
        assert json.loads(f.attrs["recorded_gaps"])[OUTPUT] == 0 and len(json.loads(f.attrs["recorded_gaps"])) == 6
        assert len(f["gaps/channel"]) == 0 and f["gaps/start"].attrs["unit"] == "s"
        assert f["spectrum/frequencies"].attrs["unit"] == "Hz" and len(f["spectrum/amplitudes"]) > 100
        velocity = f["chain_state/velocity"][()]
        assert velocity.shape == (len(f["chain_state/t"]), 3) and f["chain_state/displacement"].attrs["unit"] == "m"
        # The twin's residual is measured - twin, sample for sample.
        finite = np.isfinite(f["residual"][()])
        assert finite.sum() > 1000


def test_mat_and_parquet_hold_the_documented_names_and_metadata(recorded):
    folder, record = recorded
    for fmt in ("mat", "parquet"):
        assert granchain("export", str(folder / "s.mcap"), "--format", fmt).returncode == 0  # beside the session
    mat = loadmat(folder / "s.mat")
    assert {"t", "input", "output", "units", "metadata", "gaps"} <= set(mat)
    np.testing.assert_array_equal(mat["output"].ravel(), record.channels["output"])
    assert mat["units"]["output"][0, 0][0] == "m/s"
    assert yaml.safe_load(str(mat["metadata"]["scene_yaml"][0, 0][0]))["name"] == "paper-3"
    table = pq.read_table(folder / "s.parquet")
    assert table.column_names == ["t", "input", "output"]
    meta = table.schema.metadata
    assert json.loads(meta[b"granchain.units"]) == {"t": "s", "input": "m/s", "output": "m/s"}
    assert float(meta[b"granchain.sample_rate"]) == 100e6 and json.loads(meta[b"granchain.gaps"]) == []
    assert yaml.safe_load(meta[b"granchain.scene_yaml"])["name"] == "paper-3"
    assert table.schema.field("output").metadata[b"unit"] == b"m/s"


def test_csv_has_a_commented_header_with_units_rate_start_and_scene(recorded):
    folder, _ = recorded
    out = folder / "c.csv"
    assert granchain("export", str(folder / "bag"), "--format", "csv", "--out", str(out)).returncode == 0
    head = out.read_text().splitlines()[:12]
    assert head[0].startswith("# granchain export of ")
    assert "# sample_rate: 100000000.0 Hz" in head and "# start: 0.0 s" in head
    assert "# units: t [s], input [m/s], output [m/s]" in head and "# scene:" in head
    assert "t,input,output" in out.read_text().splitlines()


def test_ingest_of_an_export_publishes_the_recorded_samples(recorded):
    folder, record = recorded
    for fmt in ("h5", "parquet"):
        export, again = folder / f"i.{fmt}", folder / f"again-{fmt}.mcap"
        assert granchain("export", str(folder / "s.mcap"), "--format", fmt, "--out", str(export)).returncode == 0
        done = granchain("ingest", str(export), "--record", str(again))
        assert done.returncode == 0, done.stderr
        back = read_record(again)
        for channel in ("input", "output"):
            np.testing.assert_array_equal(back.channels[channel], record.channels[channel])


def test_a_gap_stays_visible_as_nan_and_in_the_gap_table(recorded, tmp_path):
    folder, record = recorded
    holed = tmp_path / "holed.mcap"
    writer = SessionWriter(holed, scene_yaml=record.scene_yaml)
    seen = 0
    for topic, type_name, log, publish, data in iter_session_messages(folder / "s.mcap", [OUTPUT]):
        seen += 1
        if seen == 2:
            continue  # block 1 is lost
        if topic not in writer.topics:
            writer.add_topic(topic, type_name, [])
        writer.write(topic, data, log, publish)
    writer.close()
    export = read_session_channels(holed, ["output"])
    [gap] = export.gaps
    x = export.channels["output"]
    assert gap.channel == "output" and gap.samples_missing == np.isnan(x).sum() > 0
    first = int(round(gap.start * 100e6))
    assert np.isnan(x[first : first + gap.samples_missing]).all() and not np.isnan(x[first - 1])
    assert gap.end == pytest.approx(gap.start + gap.samples_missing / 100e6)
    np.testing.assert_array_equal(
        x[~np.isnan(x)], np.delete(record.channels["output"], np.s_[first : first + gap.samples_missing])
    )
    done = granchain("export", str(holed), "--format", "csv", "--topics", "output")
    assert done.returncode == 0 and f"gap in output: {gap.samples_missing} samples missing" in done.stdout
    text = (tmp_path / "holed.csv").read_text()
    assert "# gaps: 1 " in text and f"#   output, {gap.start!r}, {gap.end!r}, {gap.samples_missing}" in text
    with h5py.File(_h5(holed), "r") as f:
        assert list(f["gaps/samples_missing"][()]) == [gap.samples_missing]


def _h5(session):
    assert granchain("export", str(session)).returncode == 0
    return session.with_suffix(".h5")


def test_a_truncated_session_is_refused_in_one_line(recorded, tmp_path):
    folder, _ = recorded
    cut = tmp_path / "cut.mcap"
    data = (folder / "s.mcap").read_bytes()
    cut.write_bytes(data[: len(data) // 2])
    done = granchain("export", str(cut))
    assert done.returncode == 2 and done.stderr.strip().count("\n") == 0
    assert "granchain recover" in done.stderr and "finished sessions only" in done.stderr
    assert not (tmp_path / "cut.h5").exists()


@pytest.mark.parametrize(
    ("args", "allowed"),
    [
        (["--format", "xlsx"], "csv, mat, h5, parquet"),
        (["--topics", "velocity"], "input, output, twin_output, residual, innovation, spread, spectrum, chain_state"),
        (["--format", "csv", "--topics", "spectrum"], "as h5 or mat"),
    ],
)
def test_bad_format_or_topics_is_one_line_naming_what_is_allowed(recorded, args, allowed, tmp_path):
    folder, _ = recorded
    done = granchain("export", str(folder / "s.mcap"), *args, "--out", str(tmp_path / "x"))
    assert done.returncode == 2 and done.stderr.strip().count("\n") == 0 and allowed in done.stderr
