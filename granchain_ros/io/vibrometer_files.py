"""Vibrometer exports: CSV, UFF dataset 58/58b, WAV, NPZ and MAT, read into uniformly sampled channels.

Every reader returns the same thing: a start time [s], a sample rate [Hz] and one or two
velocity channels [m/s] named `input` (horn tip) and `output` (last sphere). With one
velocity column or dataset the channel is `output`; with two, `input` then `output` unless
names say otherwise. WAV samples are scaled to volts (full scale = 1 V) and then by the
vibrometer's sensitivity [(m/s)/V]. Bad files raise `ExportError` naming the file and what
is wrong: wrong columns, unknown dataset types, truncated or empty files, NaN or Inf,
time that does not increase, or non-uniform sampling.

What cannot be read faithfully is refused, never guessed: a file cut short (a CSV whose last
line has no line break, a UFF dataset without its end tag, a WAV shorter than its header says),
complex values with a non-zero imaginary part, text or cell arrays where numbers belong, a
single channel named as the input (horn tip), a WAV with no sample rate, and text that is not
UTF-8 (naming the byte offset). A CSV may be delimited by commas, semicolons (then decimal
commas are read: ``0,5`` is 0.5), tabs or blanks, and may start with a byte-order mark (UTF-8
or UTF-16).
"""

from __future__ import annotations

import csv
import math
import re
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..base.errors import FileError
from ..base.text_files import decode_text, read_bytes

FORMATS = (".csv", ".txt", ".uff", ".unv", ".wav", ".npz", ".mat", ".h5", ".hdf5", ".parquet")


class ExportError(FileError):
    """A vibrometer export that cannot be used; the message names the file and the problem."""


@dataclass
class Export:
    path: Path
    start: float  # s
    sample_rate: float  # Hz
    channels: dict[str, np.ndarray]  # "input" / "output" -> m/s

    @property
    def samples(self) -> int:
        return min(len(x) for x in self.channels.values())


def _fail(path: Path, problem: str) -> ExportError:
    return ExportError(f"{path}: {problem}")


#: The lowest sample rate read as a vibrometer's [Hz]: a slower time column is in another unit, or not a vibrometer's.
MIN_SAMPLE_RATE = 100e3
#: Time units a column's header may name (`time_us`, `t [ms]`, `Time (s)`), in seconds.
TIME_UNITS = {"s": 1.0, "sec": 1.0, "ms": 1e-3, "us": 1e-6, "µs": 1e-6, "μs": 1e-6, "usec": 1e-6, "ns": 1e-9}
#: Units a header may name that are no unit granchain reads a vibrometer's time in: refused, never read as seconds.
_OTHER_UNITS = ("min", "mins", "minutes", "h", "hr", "hrs", "hours", "ps", "fs", "ks", "d", "days", "samples")


def time_unit(path: Path, header: str) -> float:
    """Seconds per unit of a time column whose header is `header` (`time_us`, `t [ms]`, `Zeit (s)`: 1 when it names
    no unit); a unit granchain does not know is refused, never read as seconds."""
    bracketed = re.search(r"[\[(]\s*([^\])]*?)\s*[\])]\s*$", header)
    suffix = re.fullmatch(r"\s*[A-Za-z]+_([^\W_]+)\s*", header)
    unit = bracketed.group(1) if bracketed else suffix.group(1) if suffix else ""
    if not unit or (not bracketed and unit.lower() not in TIME_UNITS and unit.lower() not in _OTHER_UNITS):
        return 1.0
    factor = None if unit in ("Ms", "MS") else TIME_UNITS.get(unit.lower())
    if factor is None:
        raise _fail(path, f"its time column's header {header!r} names a unit granchain does not read; name it in "
                    "s, ms, us or ns (time_us, t [ms], ...)")  # fmt: skip
    return factor


def _uniform(path: Path, t: np.ndarray) -> tuple[float, float]:
    """(start, sample rate) of a time column [s], after checking it increases at a constant step that a vibrometer
    samples at (at least MIN_SAMPLE_RATE)."""
    if len(t) < 2:
        raise _fail(path, f"needs at least two samples, has {len(t)}")
    steps = np.diff(t)
    if not np.all(steps > 0):
        i = int(np.flatnonzero(steps <= 0)[0])
        raise _fail(path, f"time does not increase at sample {i + 1} ({float(t[i])!r} s then {float(t[i + 1])!r} s)")
    dt = float((t[-1] - t[0]) / (len(t) - 1))
    if np.max(np.abs(steps - dt)) > 1e-6 * dt + 1e-15:
        i = int(np.argmax(np.abs(steps - dt)))
        raise _fail(path, f"sampling is not uniform: step {float(steps[i])!r} s at sample {i + 1}, mean {dt!r} s")
    if 1.0 / dt < MIN_SAMPLE_RATE:
        raise _fail(path, f"its time column steps {dt:g} s ({1.0 / dt:g} Hz), slower than any vibrometer samples "
                    f"(at least {MIN_SAMPLE_RATE / 1e3:g} kHz): is the time in another unit? In seconds, or with a "
                    "header naming its unit (time_us, t [ms])")  # fmt: skip
    # Time stamps written as decimals carry about 12 significant digits of the rate; rounding there
    # gives back the instrument's rate (10 MHz, not 9.99999999999e6).
    return float(t[0]), float(f"{1.0 / dt:.12g}")


def _one_line(exc: BaseException) -> str:
    return " ".join(f"{exc.__class__.__name__}: {exc}".split())


def _real_numbers(path: Path, name: str, x: np.ndarray) -> np.ndarray:
    """`x` as floats: integers and reals as they are, complex only with every imaginary part zero."""
    x = np.asarray(x)
    kind = x.dtype.kind
    if kind in "fiu":
        return x.astype(float, copy=False)
    if kind == "c":
        imaginary = np.count_nonzero(x.imag)
        if imaginary:
            raise _fail(
                path,
                f"{name} holds complex values ({imaginary} of {x.size} with a non-zero imaginary part); a measured "
                "velocity or time is real: store the real part (or the magnitude) you mean",
            )
        return x.real.astype(float)
    what = {
        "O": "objects (a MATLAB cell array or a pickled object array)",
        "U": "text",
        "S": "bytes (text)",
        "V": "records (a MATLAB struct)",
        "b": "true/false values",
        "M": "dates",
        "m": "time differences (timedelta)",
    }.get(kind, f"values of type {x.dtype}")
    raise _fail(path, f"{name} holds {what}, not numbers; store it as a numeric vector")


def _vector(path: Path, name: str, x: np.ndarray) -> np.ndarray:
    """A 1-D numeric vector (a MATLAB 1xN or Nx1 matrix counts) of finite reals."""
    x = np.asarray(x)
    if x.ndim > 1 and sum(n > 1 for n in x.shape) > 1:
        raise _fail(path, f"{name} is a {'x'.join(map(str, x.shape))} matrix; a vector (one row or column) is needed")
    return _finite(path, name, np.ravel(x))


def _finite(path: Path, name: str, x: np.ndarray) -> np.ndarray:
    x = _real_numbers(path, name, x)
    bad = ~np.isfinite(x)
    if bad.any():
        raise _fail(
            path, f"{name} has {int(bad.sum())} NaN or Inf values, the first at sample {int(np.flatnonzero(bad)[0])}"
        )
    return x


_INPUT_NAME = re.compile(r"(^|[^a-z])(input|horn)([^a-z]|$)")


def _name_channels(path: Path, columns: list[np.ndarray], names: list[str] | None) -> dict[str, np.ndarray]:
    if not columns:
        raise _fail(path, "has no velocity column (it needs a time column and one or two velocity columns)")
    if len(columns) > 2:
        raise _fail(path, f"has {len(columns)} velocity columns; one (output) or two (input, output) are allowed")
    if names and len(columns) == 1:
        name = names[0].strip().lower()
        if _INPUT_NAME.search(name) and "out" not in name:
            raise _fail(
                path,
                f"holds only the channel {names[0].strip()!r}, the input (horn tip); the output (last sphere) is "
                "missing (a file cut short?): one channel is the output, two are input and output",
            )
    if names:
        lowered = [n.lower() for n in names]
        if len(columns) == 2 and any("out" in n for n in lowered[:1]) and any("in" in n for n in lowered[1:]):
            columns = columns[::-1]  # named output first
    keys = ["output"] if len(columns) == 1 else ["input", "output"]
    return {k: _finite(path, k, c) for k, c in zip(keys, columns, strict=True)}


def _delimiter(line: str) -> str | None:
    """The column delimiter of a CSV line: semicolon, tab or comma (in that order); None: blanks."""
    for sep in (";", "\t", ","):
        if sep in line:
            return sep
    return None


def _read_csv(path: Path) -> Export:
    text = decode_text(read_bytes(path, ExportError), str(path), ExportError, utf16=True)
    if text and not text.endswith(("\n", "\r")):
        raise _fail(path, "ends in the middle of a line: the file looks cut short (every row of an export ends with "
                    "a line break; add one if the file is complete)")  # fmt: skip
    lines = [(n, line) for n, line in enumerate(text.splitlines(), 1) if line.strip() and not line.startswith("#")]
    if not lines:
        raise _fail(path, "is empty")
    sep = _delimiter(lines[0][1])
    if sep is None:
        rows = [(n, line.split()) for n, line in lines]
    else:
        rows = list(zip((n for n, _ in lines), csv.reader((line for _, line in lines), delimiter=sep), strict=True))
    decimal_comma = sep != ","  # with ; (or tabs, blanks) between columns, 0,5 is 0.5

    def value(cell: str) -> float:
        cell = cell.strip()
        return float(cell.replace(",", ".") if decimal_comma else cell)

    header = None
    try:
        [value(v) for v in rows[0][1]]
    except ValueError:
        header, rows = [h.strip() for h in rows[0][1]], rows[1:]
    if not rows:
        raise _fail(path, "has a header but no data rows")
    width = len(rows[0][1])
    if width < 2:
        raise _fail(path, f"has {width} column; it needs a time column and one or two velocity columns")
    for n, row in rows:
        if len(row) != width:
            raise _fail(path, f"line {n} has {len(row)} columns, the first data row has {width} (truncated?)")
    data = np.empty((len(rows), width))
    for i, (n, row) in enumerate(rows):
        for j, cell in enumerate(row):
            try:
                data[i, j] = value(cell)
            except ValueError:
                raise _fail(path, f"line {n}, column {j + 1} holds {cell.strip()!r}, which is not a number") from None
    t = _finite(path, "time", data[:, 0]) * (time_unit(path, header[0]) if header else 1.0)
    start, rate = _uniform(path, t)
    return Export(path, start, rate, _name_channels(path, list(data[:, 1:].T), header[1:] if header else None))


def _read_arrays(path: Path, arrays: dict[str, np.ndarray]) -> Export:
    keys = set(arrays)
    if "t" not in keys:
        raise _fail(path, f"has no 't' array (found {', '.join(sorted(keys)) or 'nothing'}); expected t with "
                    "input/output (granchain run --out) or v (granchain simulate --out)")  # fmt: skip
    t = _vector(path, "t", arrays["t"])
    start, rate = _uniform(path, t)
    if "output" in keys or "input" in keys:
        if "output" not in keys:
            raise _fail(path, "holds input (horn tip) but no output (last sphere) array")
        channels = {k: _vector(path, k, arrays[k]) for k in ("input", "output") if k in keys}
    elif "v" in keys:
        v = np.atleast_2d(_real_numbers(path, "v", arrays["v"]))
        channels = {"output": _finite(path, "v", v[:, -1])}
        if "horn_v" in keys:
            channels["input"] = _vector(path, "horn_v", arrays["horn_v"])
    else:
        raise _fail(path, f"has no velocity arrays (found {', '.join(sorted(keys))}); expected input/output or v")
    for k, x in channels.items():
        if len(x) != len(t):
            raise _fail(path, f"{k} has {len(x)} samples but t has {len(t)}")
    return Export(path, start, rate, channels)


def _read_npz(path: Path) -> Export:
    with open(path, "rb") as f:
        magic = f.read(4)
    if magic not in (b"PK\x03\x04", b"PK\x05\x06"):
        raise _fail(path, "is not an NPZ file (it does not start as a zip archive, as numpy.savez writes one)")
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {k: data[k] for k in data.files}
    except Exception as exc:  # zip errors, truncation, pickled content
        raise _fail(path, f"is not a readable NPZ file ({_one_line(exc)})") from None
    return _read_arrays(path, arrays)


def _read_mat(path: Path) -> Export:
    from scipy.io import loadmat

    try:
        data = loadmat(path)
    except Exception as exc:
        raise _fail(path, f"is not a readable MAT file ({_one_line(exc)})") from None
    return _read_arrays(path, {k: v for k, v in data.items() if not k.startswith("__")})


def _read_h5(path: Path) -> Export:
    """HDF5 (what `granchain export --format h5` writes): root datasets t and input/output (or v)."""
    import h5py

    try:
        with h5py.File(path, "r") as f:
            arrays = {k: f[k][()] for k in f if isinstance(f[k], h5py.Dataset)}
    except Exception as exc:
        raise _fail(path, f"is not a readable HDF5 file ({_one_line(exc)})") from None
    return _read_arrays(path, arrays)


def _read_parquet(path: Path) -> Export:
    """Parquet (what `granchain export --format parquet` writes): columns t and input/output (or v)."""
    import pyarrow.parquet as pq

    try:
        table = pq.read_table(path)
    except Exception as exc:
        raise _fail(path, f"is not a readable Parquet file ({_one_line(exc)})") from None
    return _read_arrays(path, {k: table.column(k).to_numpy() for k in table.column_names})


def _read_wav(path: Path, sensitivity: float | None) -> Export:
    from scipy.io import wavfile

    if sensitivity is None:
        raise _fail(path, "is a WAV file: give the vibrometer's sensitivity in (m/s)/V (--sensitivity)")
    size = path.stat().st_size
    with open(path, "rb") as f:
        head = f.read(12)
    if len(head) < 12 or head[:4] not in (b"RIFF", b"RIFX", b"RF64") or head[8:12] != b"WAVE":
        raise _fail(path, "is not a WAV file (it does not start with a RIFF/WAVE header)")
    announced = int.from_bytes(head[4:8], "little" if head[:4] != b"RIFX" else "big") + 8
    if head[:4] != b"RF64" and size < announced:
        raise _fail(path, f"is cut short: {size} bytes of the {announced} its header announces")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", wavfile.WavFileWarning)
        try:
            rate, data = wavfile.read(path)
        except Exception as exc:
            raise _fail(path, f"is not a readable WAV file ({_one_line(exc)})") from None
    for warning in caught:
        if "EOF" in str(warning.message):
            raise _fail(path, f"is cut short ({' '.join(str(warning.message).split())})")
    if not rate > 0:
        raise _fail(path, f"has a sample rate of {rate} Hz in its header; it must be > 0")
    if data.size == 0:
        raise _fail(path, "is empty")
    if np.issubdtype(data.dtype, np.integer):
        info = np.iinfo(data.dtype)
        volts = (data.astype(float) - (info.max + 1 + info.min) / 2) / ((info.max - info.min + 1) / 2)
    else:
        volts = data.astype(float)
    columns = [volts] if volts.ndim == 1 else list(volts.T)
    channels = _name_channels(path, [c * sensitivity for c in columns], None)
    return Export(path, 0.0, float(rate), channels)


def _uff_tags(raw: bytes) -> list[int]:
    """Byte offsets of the ``    -1`` lines that open and close UFF datasets (as pyuff finds them)."""
    tags, i = [], -1
    while (i := raw.find(b"    -1", i + 1)) != -1:
        end = i + 6
        if end == len(raw) or raw[end] in (10, 13) or raw[end : i + 80].strip(b" ") in (b"", b"\r", b"\n"):
            if i == 0 or raw[i - 1] in (10, 13):
                tags.append(i)
    return tags


#: UFF 58 function types read as a time series: 0 general, 1 time response.
_UFF_TIME_FUNCTIONS = (0, 1)


def _read_uff(path: Path) -> Export:
    import pyuff

    raw = read_bytes(path, ExportError)
    tags = _uff_tags(raw)
    if len(tags) % 2:
        raise _fail(path, f"is cut short: its dataset {len(tags) // 2 + 1} (from byte {tags[-1]}) has no end tag "
                    "'    -1'")  # fmt: skip
    if tags and raw[tags[-1] + 6 :].strip():
        raise _fail(path, f"has {len(raw) - tags[-1] - 6} bytes after the end of its last dataset "
                    "(a dataset cut short, or not a UFF file?)")  # fmt: skip
    try:
        sets = pyuff.UFF(str(path)).read_sets()
    except Exception as exc:
        raise _fail(path, f"is not a readable UFF file ({_one_line(exc)})") from None
    sets = [sets] if isinstance(sets, dict) else list(sets)
    if not sets:
        raise _fail(path, "holds no UFF dataset")
    if len(sets) != len(tags) // 2:
        raise _fail(path, f"holds {len(tags) // 2} datasets, of which {len(sets)} could be read")
    for s in sets:
        if s.get("type") != 58:
            raise _fail(path, f"holds a UFF dataset of type {s.get('type')}; only 58 (and 58b) are read")
    columns, names, start, rate = [], [], None, None
    for s in sets:
        label = f"dataset '{str(s.get('id1', '')).strip()}'"
        if s.get("func_type", 1) not in _UFF_TIME_FUNCTIONS:
            raise _fail(path, f"{label} has function type {s.get('func_type')} (a spectrum or response function); "
                        "only time series (function type 1, time response) are read")  # fmt: skip
        x = _real_numbers(path, f"{label} abscissa", np.asarray(s.get("x", [])))
        data = _real_numbers(path, label, np.asarray(s.get("data", [])))
        if len(data) == 0:
            raise _fail(path, f"{label} has no samples")
        expected = s.get("num_pts")
        if expected is not None and int(expected) != len(data):
            raise _fail(path, f"{label} has {len(data)} samples, its header announces {int(expected)} (cut short?)")
        if len(x) != len(data):
            raise _fail(path, f"{label} has {len(data)} samples and {len(x)} abscissa values")
        s_start, s_rate = _uniform(path, _finite(path, "abscissa", x))
        if rate is not None and (abs(s_rate - rate) > 1e-9 * rate or abs(s_start - start) > 0.5 / rate):
            raise _fail(path, "its datasets are not sampled alike (start or rate differ)")
        start, rate = s_start, s_rate
        columns.append(data)
        names.append(str(s.get("id1", "")))
    n = min(len(c) for c in columns)
    return Export(path, start, rate, _name_channels(path, [c[:n] for c in columns], names))


def read_export(path: str | Path, sensitivity: float | None = None) -> Export:
    """Read a vibrometer export by its file ending; see the module text for what each holds."""
    path = Path(path)
    if not path.is_file():
        raise ExportError(f"{path}: no such file")
    if path.stat().st_size == 0:
        raise _fail(path, "is empty")
    if sensitivity is not None and not (math.isfinite(sensitivity) and sensitivity > 0):
        raise _fail(path, f"sensitivity = {sensitivity!r}: must be a finite number > 0 (m/s)/V")
    suffix = path.suffix.lower()
    if suffix in (".csv", ".txt"):
        export = _read_csv(path)
    elif suffix == ".npz":
        export = _read_npz(path)
    elif suffix == ".mat":
        export = _read_mat(path)
    elif suffix in (".h5", ".hdf5"):
        export = _read_h5(path)
    elif suffix == ".parquet":
        export = _read_parquet(path)
    elif suffix == ".wav":
        return _read_wav(path, sensitivity)
    elif suffix in (".uff", ".unv"):
        export = _read_uff(path)
    else:
        raise _fail(path, f"has an unknown ending {suffix!r}; readable: {', '.join(FORMATS)}")
    if sensitivity is not None:  # the file holds volts
        export.channels = {k: v * sensitivity for k, v in export.channels.items()}
    return export
