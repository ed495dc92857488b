"""`granchain export`: a session's channels as files that lab software opens (CSV, MAT, HDF5, Parquet).

`read_session_channels(session, topics)` reads a finished session (a file or a bag folder) into
`SessionExport`: the waveform channels (`vibrometer/input/velocity`, `vibrometer/output/velocity`,
and with `--topics` the twin's `twin/output/velocity`, `twin/residual` and, assimilating, `twin/innovation`
and `twin/spread`) on one time base (the
first channel's start and sample rate, each block placed by its stamp), in SI units; a block
missing (its sequence number skipped) stays a run of NaN and a row of the gap table (channel,
start [s], end [s], samples missing), never bridged. Asked for, the last spectrum (`spectrum`:
frequencies [Hz], amplitudes [m/s]) and the chain state at 1 MS/s (`chain_state`: t [s],
velocity [m/s] and displacement [m] per sphere) come along. The metadata: the session, the
scene YAML, its calibration provenance (its `calibration` section, YAML), the instruments
record (`granchain_instruments`), granchain's version and the namespace the rig ran in.

`write_export(export, path, format)` writes it atomically (`base.outputs.atomic_path`: a temporary
beside it, renamed when whole):

- `h5`: datasets `t`, `input`, `output`, ... at the root, each with attributes `unit`, `quantity`,
  `sample_rate` [Hz], `start` [s], `topic`; the metadata as root attributes; the gap table as the
  group `gaps` (`channel`, `start`, `end`, `samples_missing`); `spectrum/` and `chain_state/` groups.
- `mat` (scipy.io.savemat, MATLAB 5): top-level `t`, `input`, `output`, ... (what `ingest` and
  `run --source file:` read), `units` and `metadata` structs, `gaps` struct, `spectrum_*`, `chain_*`.
- `parquet`: one table, a column per channel (each field's metadata: unit), key/value metadata
  `granchain.*` (units, sample rate, start, gaps as JSON, scene, ...).
- `csv`: `#` comment lines (the metadata, units, gap table, scene), a header `t,input,output,...`
  and one row per sample (`%.17g`: every float64 back exactly).

CSV and Parquet hold one table: the spectrum and the chain state go to h5 or mat.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..base.errors import FileError, OptionError

FORMATS = ("csv", "mat", "h5", "parquet")
SUFFIXES = {"csv": ".csv", "mat": ".mat", "h5": ".h5", "parquet": ".parquet"}
#: What --topics names: the channel names and the topics (relative to the session's namespace) they come from.
WAVEFORMS = {
    "input": "vibrometer/input/velocity",
    "output": "vibrometer/output/velocity",
    "twin_output": "twin/output/velocity",
    "residual": "twin/residual",
    "innovation": "twin/innovation",  # the assimilating twin's (--assimilate): normalised, unit 1
    "spread": "twin/spread",
}
EXTRAS = {"spectrum": "spectrum/output", "chain_state": "chain/state_decimated"}
TOPICS = {**WAVEFORMS, **EXTRAS}
DEFAULT_TOPICS = ("input", "output")
TABLE_FORMATS = ("csv", "parquet")  # one table: waveform channels only


@dataclass
class Gap:
    channel: str
    start: float  # s, time of the first missing sample
    end: float  # s, time just after the last missing sample (the next block's stamp)
    samples_missing: int


@dataclass
class SessionExport:
    session: str
    start: float  # s
    sample_rate: float  # Hz
    channels: dict[str, np.ndarray]  # name -> m/s (NaN where a block is missing)
    topics: dict[str, str]  # name -> topic as recorded
    units: dict[str, str]  # name -> SI unit
    gaps: list[Gap] = field(default_factory=list)
    spectrum: dict[str, np.ndarray] | None = None  # frequencies [Hz], amplitudes [m/s]
    chain_state: dict[str, np.ndarray] | None = None  # t [s], velocity [m/s], displacement [m] (samples x spheres)
    metadata: dict[str, str] = field(default_factory=dict)

    @property
    def t(self) -> np.ndarray:
        n = len(next(iter(self.channels.values())))
        return self.start + np.arange(n) / self.sample_rate


def check_topics(names: list[str] | None, fmt: str) -> list[str]:
    """The channel names --topics asks for (names or topics); OptionError naming what is allowed."""
    if not names:
        return list(DEFAULT_TOPICS)
    by_topic = {t: n for n, t in TOPICS.items()}
    out = []
    for given in names:
        name = given if given in TOPICS else by_topic.get(given.strip("/"))
        if name is None:
            raise OptionError("--topics", given, f"is not one of {', '.join(TOPICS)} (or their topics "
                              f"{', '.join(TOPICS.values())})")  # fmt: skip
        if name in EXTRAS and fmt in TABLE_FORMATS:
            raise OptionError("--topics", given, f"is not a waveform: {fmt} holds one table of waveforms "
                              f"({', '.join(WAVEFORMS)}); export {name} as h5 or mat")  # fmt: skip
        if name not in out:
            out.append(name)
    if not any(n in WAVEFORMS for n in out):
        raise OptionError("--topics", " ".join(names), f"needs a waveform channel ({', '.join(WAVEFORMS)}) too")
    return out


def read_session_channels(session: str | Path, names: list[str]) -> SessionExport:
    """The channels `names` of a finished session (see the module text); FileError/SessionError naming it."""
    from granchain_msgs.msg import ChainState, Spectrum, WaveformBlock
    from rclpy.serialization import deserialize_message

    from .sessions.inspection import inspect_session
    from .sessions.reader import iter_session_messages

    summary = inspect_session(session)
    prefix = summary.namespace.rstrip("/") + "/"
    wanted = {prefix + TOPICS[n]: n for n in names}
    blocks: dict[str, list] = {n: [] for n in names if n in WAVEFORMS}
    spectrum = states = None
    states_list = []
    for topic, _type, _log, _publish, data in iter_session_messages(session, list(wanted)):
        name = wanted[topic]
        if name in WAVEFORMS:
            blocks[name].append(deserialize_message(data, WaveformBlock))
        elif name == "spectrum":
            spectrum = deserialize_message(data, Spectrum)
        else:
            states_list.append(deserialize_message(data, ChainState))
    present = {n: b for n, b in blocks.items() if b}
    if not present:
        raise FileError(f"{session}: holds none of {', '.join(prefix + TOPICS[n] for n in blocks)} (it holds "
                        f"{', '.join(sorted(summary.topics))})")  # fmt: skip
    missing = [prefix + TOPICS[n] for n in names if n not in present and n in WAVEFORMS]
    for b in present.values():
        b.sort(key=lambda m: m.sequence)
    first = present.get("output") or next(iter(present.values()))
    start, rate = _seconds(first[0].header.stamp), first[0].sample_rate
    if not rate > 0:
        raise FileError(f"{session}: {first[0].header.frame_id or 'a channel'} has a sample rate of {rate!r} Hz")
    channels, units, gaps = _placed_channels(session, present, prefix, start, rate)
    if spectrum is not None:
        spectrum = {"frequencies": np.asarray(spectrum.frequencies, dtype=np.float64),
                    "amplitudes": np.asarray(spectrum.amplitudes, dtype=np.float64)}  # fmt: skip
    if states_list:
        states = _chain_states(states_list)
    metadata = _metadata(session, summary, start, rate, missing, wanted)
    return SessionExport(str(session), float(start), float(rate), channels,
                         {n: prefix + TOPICS[n] for n in channels}, units, gaps, spectrum, states,
                         metadata)  # fmt: skip


def _placed_channels(session: str | Path, present: dict[str, list], prefix: str, start: float,
                     rate: float) -> tuple[dict[str, np.ndarray], dict[str, str], list[Gap]]:  # fmt: skip
    """Each channel's blocks placed on one sample grid from `start` at `rate` (NaN where a block is missing), its
    unit, and the gaps between blocks."""
    placed: dict[str, list[tuple[int, np.ndarray]]] = {}
    gaps: list[Gap] = []
    length = 0
    units = {}
    for name, found in present.items():
        if abs(found[0].sample_rate - rate) > 1e-9 * rate:
            raise FileError(f"{session}: {prefix + TOPICS[name]} is sampled at {found[0].sample_rate:g} Hz, the "
                            f"other channels at {rate:g} Hz; export them apart (--topics)")  # fmt: skip
        units[name] = found[0].unit or "m/s"
        rows, expected_seq, end = [], found[0].sequence, None
        for msg in found:
            offset = int(round((_seconds(msg.header.stamp) - start) * rate))
            samples = np.frombuffer(msg.samples, dtype=np.float64) if len(msg.samples) else np.zeros(0)
            if msg.sequence != expected_seq and end is not None and offset > end:
                gaps.append(Gap(name, start + end / rate, start + offset / rate, offset - end))
            rows.append((offset, samples))
            expected_seq, end = msg.sequence + 1, offset + len(samples)
            length = max(length, end)
        placed[name] = rows
    channels = {}
    for name, rows in placed.items():
        x = np.full(length, np.nan)
        for offset, samples in rows:
            x[max(0, offset) : offset + len(samples)] = samples[max(0, -offset) :]
        channels[name] = x
    return channels, units, gaps


def _chain_states(states_list: list) -> dict[str, np.ndarray]:
    """The chain state messages as arrays: t [s], velocity [m/s] and displacement [m] (T x N)."""
    states_list.sort(key=lambda m: m.sequence)
    spheres = states_list[0].spheres
    velocity = np.concatenate([np.asarray(m.velocity) for m in states_list]).reshape(-1, spheres)
    displacement = np.concatenate([np.asarray(m.displacement) for m in states_list]).reshape(-1, spheres)
    s0, srate = _seconds(states_list[0].header.stamp), states_list[0].sample_rate
    return {"t": s0 + np.arange(len(velocity)) / srate, "velocity": velocity, "displacement": displacement}


def _metadata(session: str | Path, summary: object, start: float, rate: float, missing: list[str],
              wanted: dict[str, str]) -> dict[str, str]:  # fmt: skip
    """The export's key/value metadata: the session, the scene, its calibration and the instruments, the gaps."""
    import yaml

    scene = yaml.safe_load(summary.scene) if summary.scene else None
    calibration = scene.get("calibration") if isinstance(scene, dict) else None
    instruments = summary.metadata.get("granchain_instruments", {})
    metadata = {
        "session": str(session),
        "granchain_version": summary.version,
        "namespace": summary.namespace,
        "start": repr(float(start)),
        "sample_rate": repr(float(rate)),
        "scene_yaml": summary.scene,
        "calibration_yaml": yaml.safe_dump(calibration, sort_keys=False) if calibration else "",
        "instruments_lab_yaml": instruments.get("lab_yaml", ""),
        "instruments_bursts": instruments.get("bursts", ""),
        "missing_topics": ", ".join(missing),
        # The blocks the recorder counted missing per exported topic: a block lost at the very end leaves no
        # hole between stamps, so only this count shows it.
        "recorded_gaps": json.dumps({t: summary.gaps.get(t, 0) for t in wanted if t in summary.topics}),
    }
    return metadata


def _seconds(stamp: object) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def output_path(session: str | Path, fmt: str, out: str | None) -> Path:
    """--out, or the session's name with the format's ending beside it."""
    if out:
        return Path(out)
    p = Path(session)
    return p.with_name((p.stem if p.suffix.lower() == ".mcap" else p.name) + SUFFIXES[fmt])


def write_export(export: SessionExport, path: str | Path, fmt: str) -> Path:
    """Write `export` as `fmt` to `path`, atomically (the whole file or nothing)."""
    from ..base.outputs import atomic_path

    writer = {"csv": _write_csv, "mat": _write_mat, "h5": _write_h5, "parquet": _write_parquet}[fmt]
    with atomic_path(str(path)) as temporary:
        writer(export, str(temporary))
    return Path(path)


def _gap_table(export: SessionExport) -> dict[str, np.ndarray]:
    g = export.gaps
    return {"channel": np.array([x.channel for x in g], dtype=object), "start": np.array([x.start for x in g]),
            "end": np.array([x.end for x in g]), "samples_missing": np.array([x.samples_missing for x in g],
                                                                             dtype=np.int64)}  # fmt: skip


def _write_h5(export: SessionExport, f: str) -> None:
    import h5py

    with h5py.File(f, "w") as h5:
        for key, value in export.metadata.items():
            h5.attrs[key] = value
        h5.attrs["units"] = json.dumps({"t": "s", **export.units})
        t = h5.create_dataset("t", data=export.t)
        t.attrs.update({"unit": "s", "quantity": "time"})
        for name, x in export.channels.items():
            d = h5.create_dataset(name, data=x)
            d.attrs.update({"unit": export.units[name], "quantity": "velocity", "sample_rate": export.sample_rate,
                            "start": export.start, "topic": export.topics[name]})  # fmt: skip
        gaps = h5.create_group("gaps")
        table = _gap_table(export)
        gaps.create_dataset("channel", data=table["channel"].astype(object), dtype=h5py.string_dtype())
        for key in ("start", "end", "samples_missing"):
            gaps.create_dataset(key, data=table[key])
        gaps["start"].attrs["unit"] = gaps["end"].attrs["unit"] = "s"
        if export.spectrum is not None:
            s = h5.create_group("spectrum")
            s.create_dataset("frequencies", data=export.spectrum["frequencies"]).attrs["unit"] = "Hz"
            s.create_dataset("amplitudes", data=export.spectrum["amplitudes"]).attrs["unit"] = "m/s"
        if export.chain_state is not None:
            c = h5.create_group("chain_state")
            for key, unit in (("t", "s"), ("velocity", "m/s"), ("displacement", "m")):
                c.create_dataset(key, data=export.chain_state[key]).attrs["unit"] = unit


def _write_mat(export: SessionExport, f: str) -> None:
    from scipy.io import savemat

    data: dict[str, object] = {"t": export.t, **export.channels}
    data["units"] = {"t": "s", **export.units}
    data["metadata"] = dict(export.metadata)
    table = _gap_table(export)
    data["gaps"] = {"channel": np.array(table["channel"].tolist() or [], dtype=object), "start": table["start"],
                    "end": table["end"], "samples_missing": table["samples_missing"]}  # fmt: skip
    if export.spectrum is not None:
        data["spectrum_frequencies"] = export.spectrum["frequencies"]
        data["spectrum_amplitudes"] = export.spectrum["amplitudes"]
    if export.chain_state is not None:
        for key in ("t", "velocity", "displacement"):
            data[f"chain_{key}"] = export.chain_state[key]
    savemat(f, data, appendmat=False, oned_as="column", do_compression=False)


def _write_parquet(export: SessionExport, f: str) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    fields = [pa.field("t", pa.float64(), metadata={"unit": "s"})]
    fields += [pa.field(n, pa.float64(), metadata={"unit": export.units[n], "topic": export.topics[n]})
               for n in export.channels]  # fmt: skip
    meta = {f"granchain.{k}": v for k, v in export.metadata.items()}
    meta["granchain.units"] = json.dumps({"t": "s", **export.units})
    meta["granchain.gaps"] = json.dumps([g.__dict__ for g in export.gaps])
    schema = pa.schema(fields, metadata=meta)
    table = pa.table([export.t, *export.channels.values()], schema=schema)
    pq.write_table(table, f)


def _write_csv(export: SessionExport, f: str) -> None:
    names = list(export.channels)
    lines = [f"# granchain export of {export.session}",
             f"# sample_rate: {export.sample_rate!r} Hz", f"# start: {export.start!r} s",
             "# units: " + ", ".join(["t [s]"] + [f"{n} [{export.units[n]}]" for n in names]),
             "# topics: " + ", ".join(f"{n} = {export.topics[n]}" for n in names)]  # fmt: skip
    for key in ("granchain_version", "namespace", "missing_topics", "recorded_gaps"):
        if export.metadata.get(key):
            lines.append(f"# {key}: {export.metadata[key]}")
    lines.append(f"# gaps: {len(export.gaps)} (channel, start [s], end [s], samples missing; NaN rows in the data)")
    lines += [f"#   {g.channel}, {g.start!r}, {g.end!r}, {g.samples_missing}" for g in export.gaps]
    for key in ("scene_yaml", "calibration_yaml", "instruments_lab_yaml", "instruments_bursts"):
        text = export.metadata.get(key, "")
        if text:
            lines.append(f"# {key.removesuffix('_yaml')}:")
            lines += [f"#   {line}" for line in text.splitlines()]
    with open(f, "wb") as out:
        out.write(("\n".join(lines) + "\n" + ",".join(["t", *names]) + "\n").encode())
        np.savetxt(out, np.column_stack([export.t, *export.channels.values()]), fmt="%.17g", delimiter=",")
