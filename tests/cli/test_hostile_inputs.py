"""Every command against a corpus of hostile inputs made here: one line, exit 2, bounded time and memory, nothing lost.

Most cases run in batches: one child process calls `granchain_ros.cli.main` once per case, with
its stdout and stderr (the file descriptors, so that rcl's own logging is caught too) captured
per case; the child's peak memory is its own VmHWM (/proc/self/status; not `wait4`'s ru_maxrss, which
starts at the forking parent's peak: pytest's own, once earlier tests have compiled big kernels).
Each refused case must answer exit 2 with exactly one line ``granchain: <kind> error: ...``
naming what was wrong, print nothing else (no progress bar, no [WARN], no traceback) and take
less than 30 s; each batch must stay under 2 GB. Outputs that existed before a refused command
must be unchanged after it.
Node executables, concurrent writers and signals need processes of their own.
"""

from __future__ import annotations

import io
import json
import os
import random
import signal
import struct
import subprocess
import sys
import time
import wave
from pathlib import Path

import numpy as np
import pytest

SECONDS = 30.0  # per case
MEMORY = 2 * 2**30  # bytes, per batch (a batch holds many cases)
PYTHON = sys.executable
BIN = Path(sys.executable).parent

RUNNER = """
import json, os, sys, tempfile, time
from granchain_ros.cli import main

cases = json.load(open(sys.argv[1]))
results = []
for case in cases:
    saved_env = {k: os.environ.get(k) for k in case.get("env", {})}
    os.environ.update(case.get("env", {}))
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        sys.stdout.flush(); sys.stderr.flush()
        fds = os.dup(1), os.dup(2)
        os.dup2(out.fileno(), 1); os.dup2(err.fileno(), 2)
        started = time.perf_counter()
        try:
            rc = main(case["argv"])
        except SystemExit as exc:
            rc = exc.code
        except BaseException as exc:
            rc = f"raised {type(exc).__name__}: {exc}"
        finally:
            sys.stdout.flush(); sys.stderr.flush()
            os.dup2(fds[0], 1); os.dup2(fds[1], 2)
            os.close(fds[0]); os.close(fds[1])
        seconds = time.perf_counter() - started
        out.seek(0); err.seek(0)
        results.append({"rc": rc, "out": out.read().decode("utf-8", "replace"),
                        "err": err.read().decode("utf-8", "replace"), "seconds": seconds})
    for k, v in saved_env.items():
        os.environ.pop(k, None) if v is None else os.environ.__setitem__(k, v)
peak = int(open("/proc/self/status").read().split("VmHWM:")[1].split()[0]) * 1024  # kB
json.dump({"results": results, "peak_bytes": peak}, open(sys.argv[2], "w"))
"""


def case(*argv: str, expect: str | tuple[str, ...] = (), ok: bool = False, env: dict | None = None) -> dict:
    """One command line; `expect`: text the error line must hold; `ok`: a valid input (exit 0) is allowed too."""
    return {"argv": [str(a) for a in argv], "expect": [expect] if isinstance(expect, str) else list(expect),
            "ok": ok, "env": env or {}}  # fmt: skip


def run_batch(cases: list[dict], folder: Path) -> list[dict]:
    """Run `cases` in one child process; returns each case's result (rc, out, err, seconds)."""
    spec, answers = folder / "cases.json", folder / "results.json"
    spec.write_text(json.dumps([{"argv": c["argv"], "env": c["env"]} for c in cases]))
    proc = subprocess.Popen([PYTHON, "-c", RUNNER, str(spec), str(answers)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)  # fmt: skip
    started = time.perf_counter()
    out, err = (text.decode() for text in proc.communicate())
    assert proc.returncode == 0 and answers.exists(), out + err
    answer = json.loads(answers.read_text())
    peak = answer["peak_bytes"]
    assert peak < MEMORY, f"the batch took {peak / 2**30:.2f} GB"
    assert time.perf_counter() - started < SECONDS * len(cases)
    return answer["results"]


def check(cases: list[dict], results: list[dict]) -> None:
    """Every refused case: exit 2, one line naming what is wrong, nothing else; valid ones may exit 0."""
    problems = []
    for c, r in zip(cases, results, strict=True):
        shown = " ".join(c["argv"])
        lines = r["err"].splitlines()
        if r["seconds"] > (SECONDS if not c["ok"] else 10 * SECONDS):  # a refusal is fast; a valid run may compile
            problems.append(f"{shown}: took {r['seconds']:.1f} s")
        if "np.float" in r["err"] + r["out"] or "np.int" in r["err"] + r["out"]:
            problems.append(f"{shown}: a number printed as numpy's repr: {r['err'][-300:]!r}")
        if c["ok"] and r["rc"] == 0:
            if "Traceback" in r["err"]:
                problems.append(f"{shown}: exit 0 with a traceback")
            continue
        if r["rc"] != 2:
            problems.append(f"{shown}: exit {r['rc']}: {r['err'][-600:]}")
        elif len(lines) != 1 or not lines[0].startswith("granchain: ") or " error: " not in lines[0]:
            problems.append(f"{shown}: not one error line: {r['err'][-600:]!r}")
        elif r["out"]:
            problems.append(f"{shown}: printed {r['out'][-300:]!r} before its error")
        elif not all(e in lines[0] for e in c["expect"]):
            problems.append(f"{shown}: {lines[0]!r} does not say {c['expect']}")
    assert not problems, "\n".join(problems)


# --------------------------------------------------------------------------- the corpus

SCENE = (Path(__file__).resolve().parents[2] / "granchain_ros" / "scenes" / "paper-3.yaml").read_text()
#: A billion laughs inside `effects`: nine levels of ten aliases each.
ALIAS_BOMB = "effects:\n  - &l0 [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"  - &l{i} [{', '.join([f'*l{i - 1}'] * 10)}]\n" for i in range(1, 9)
)

#: Hostile YAML documents: name -> (bytes, what the line must say). A said text: the reader refuses the file (its
#: line names the file); "" : the contents are refused (the line names the key).
YAML_CASES = {
    "non-utf8": (b"name: x\nchain: {spheres: 3\xff}\n", "is not UTF-8 text"),
    "random": (random.Random(18).randbytes(400), ""),
    "nul": (b"name: x\x00\n", "binary file"),
    "empty": (b"", ""),
    "bomb": (ALIAS_BOMB.encode(), "through its aliases"),
    "duplicate": (b"name: x\nduration: 1.0e-4\nduration: 2.0e-4\n", "duration"),
    "octal": (SCENE.replace("spheres: 3", "spheres: 010").encode(), "octal"),
    "sexagesimal": (SCENE.replace("cycles: 20", "cycles: 1:20").encode(), "base-60"),
    "wrong type": (SCENE.replace("spheres: 3", "spheres: three").encode(), ""),
    "a list": (b"- 1\n- 2\n", ""),
    "bad syntax": (b"chain: {spheres: [3\n", "is not valid YAML"),
}  # fmt: skip


def write(folder: Path, name: str, data: bytes | str) -> Path:
    path = folder / name
    path.write_bytes(data.encode() if isinstance(data, str) else data)
    return path


@pytest.fixture(scope="module")
def corpus(tmp_path_factory) -> Path:
    """A folder of hostile files, a recorded session and its damaged copies, and outputs that must survive."""
    folder = tmp_path_factory.mktemp("corpus")
    from granchain_ros.cli import main

    assert main(["run", "paper-3", "--duration", "60e-6", "--record", str(folder / "session.mcap")]) == 0
    write(folder, "keep.npz", b"an earlier result that must survive")
    write(folder, "keep.parquet", b"earlier sweep rows that must survive")
    write(folder, "keep.png", b"an earlier figure")
    (folder / "a-folder").mkdir()
    write(folder, "a-file", b"x")
    return folder


def survivors(folder: Path) -> dict[str, bytes]:
    return {name: (folder / name).read_bytes() for name in ("keep.npz", "keep.parquet", "keep.png")}


def test_scene_sweep_and_lab_files(corpus, tmp_path):
    f, keep = corpus, corpus / "keep.npz"
    before = survivors(f)
    cases = []
    for label, (data, said) in YAML_CASES.items():
        name = label.replace(" ", "_")
        scene = write(tmp_path, f"scene-{name}.yaml", data)
        expect = (scene.name, said) if said else ()
        cases += [case("simulate", scene, "--out", keep, expect=expect),
                  case("figures", scene, "--out", f / "figs", expect=expect),
                  case("run", scene, "--out", keep, expect=expect)]  # fmt: skip
        sweep = write(tmp_path, f"sweep-{name}.yaml", data)
        cases.append(case("sweep", sweep, "--out", f / "keep.parquet", expect=sweep.name if said else ()))
        lab = write(tmp_path, f"lab-{name}.yaml", data)
        cases.append(case("run", "paper-3", "--instruments", lab, "--dry-run", expect=()))
    for offset in (5, 30, 47, 120, 200, 333, 401, len(SCENE) - 3):  # truncations: refused, or a valid prefix
        cut = write(tmp_path, f"cut-{offset}.yaml", SCENE[:offset])
        cases.append(case("simulate", cut, "--set", "duration=20e-6", "--out", tmp_path / f"cut-{offset}.npz",
                          ok=True))  # fmt: skip
    cases += [
        case("simulate", tmp_path / "missing.yaml", expect="missing.yaml"),
        case("simulate", f / "a-folder", expect="a-folder"),
        case("simulate", "paper-3", "--set", "chain.spheres=010", expect="octal"),
        case("simulate", "paper-3", "--set", "horn.drive.cycles=1:20", expect="base-60"),
        case("simulate", "paper-3", "--set", "effects=[contact_damping, telepathy]", expect="telepathy"),
        case("simulate", "paper-3", "--set", "nonsense", expect="nonsense"),
    ]
    lab_text = (Path(__file__).resolve().parents[2] / "docs" / "lab.example.yaml").read_text()
    for label, text, said in (
        ("missing-library", lab_text.replace('visa_library: ""', "visa_library: /nonexistent/libvisa.so"),
         "/nonexistent/libvisa.so"),
        ("missing-sim", lab_text.replace('visa_library: ""', "visa_library: missing.yaml@sim"), "missing.yaml"),
        ("bad-backend", lab_text.replace('visa_library: ""', 'visa_library: "@nonsense"'), "unknown backend"),
        ("amplitude", lab_text.replace("max_amplitude: 1.5", "max_amplitude: loud"), "max_amplitude"),
        ("timeout", lab_text.replace("timeout: 2.0", "timeout: 010"), "octal"),
        ("driver", lab_text.replace("driver: agilent_33120a", "driver: toaster"), "toaster"),
        ("duplicate", lab_text.replace("  timeout: 2.0", "  timeout: 2.0\n  timeout: 3.0"), "timeout"),
    ):  # fmt: skip
        lab = write(tmp_path, f"lab-{label}.yaml", text)
        cases += [case("run", "paper-3", "--instruments", lab, "--dry-run", expect=said),
                  case("run", "paper-3", "--instruments", lab, "--out", keep, expect=said)]  # fmt: skip
    check(cases, run_batch(cases, tmp_path))
    assert survivors(f) == before
    assert not (f / "figs").exists()  # nothing was begun


def test_sweep_grids_and_dask_options(corpus, tmp_path):
    f = corpus
    before = survivors(f)
    sweeps = {
        "letters": ("grid: {horn.drive.amplitude: {linear: [a, b, 3]}}", "start 'a' is not a number"),
        "huge": ("grid: {horn.drive.amplitude: {linear: [1e-7, 1e-6, 100000000]}}", "more than the limit"),
        "huge-product": ("grid: {chain.spheres: {linear: [2, 9, 1000]}, damping: {log: [0.1, 1, 1000]}}",
                         "1000000 rows"),
        "count-zero": ("grid: {damping: {linear: [0.1, 1, 0]}}", "count a whole number"),
        "count-float": ("grid: {damping: {linear: [0.1, 1, 2.5]}}", "count a whole number"),
        "count-bool": ("grid: {damping: {linear: [0.1, 1, true]}}", "count a whole number"),
        "log-zero": ("grid: {damping: {log: [0, 1, 3]}}", "start and stop > 0"),
        "mixed-types": ("grid: {chain.spheres: [2, x]}", "different types"),
        "mixed-struct": ("list: [{solver: {method: verlet, dt: 1.0e-9}}, {solver: 3}]", "different types"),
        "unknown-key": ("grid: {damping: [0.1]}\nworkers: 3", "unknown key"),
        "both": ("grid: {damping: [0.1]}\nlist: [{damping: 0.2}]", "exactly one of grid"),
        "batch": ("grid: {damping: [0.1]}\nbatch: 0", "batch"),
        "octal": ("grid: {chain.spheres: [2, 010]}", "octal"),
        "sexagesimal": ("grid: {horn.drive.cycles: [1:20]}", "base-60"),
        "no-scene": ("scene: nowhere.yaml\ngrid: {damping: [0.1]}", "nowhere"),
        "memory": ("grid: {chain.spheres: [2, 3]}\nset: {duration: 0.5, output.every: 1}", "memory"),
    }  # fmt: skip
    cases = []
    for name, (body, said) in sweeps.items():
        text = body if body.startswith("scene:") else f"scene: paper-3\n{body}\n"
        path = write(tmp_path, f"{name}.yaml", text)
        cases.append(case("sweep", path, "--out", tmp_path / "new.parquet", expect=said))
    good = write(tmp_path, "good.yaml", "scene: paper-3\ngrid: {chain.spheres: [2, 3]}\nset: {duration: 20.0e-6}\n")
    cases += [
        case("sweep", good, "--workers", "-1", expect="--workers"),
        case("sweep", good, "--workers", "0", expect="--workers"),
        case("sweep", good, "--workers", "100000", expect="--workers"),
        case("sweep", good, "--workers", "two", expect="--workers"),
        case("sweep", good, "--scheduler", "notaurl", expect=("--scheduler", "tcp://HOST:PORT")),
        case("sweep", good, "--scheduler", "tcp://127.0.0.1", expect="--scheduler"),
        case("sweep", good, "--scheduler", "http://127.0.0.1:8786", expect="--scheduler"),
        case("sweep", good, "--out", f / "a-folder", expect="is a folder"),
        case("sweep", good, "--out", f"{f}/a-folder/", expect="ends with '/'"),
        case("sweep", good, "--out", f / "missing" / "r.parquet", expect="does not exist"),
        case("sweep", good, "--out", f / "a-file" / "r.parquet", expect="is not a folder"),
        case("sweep", good, "--out", "/dev/null", expect="not a regular file"),
        case("sweep", good, "--out", "/proc/version/r.parquet", expect="/proc/version/r.parquet"),
        case("sweep", good, "--out", f / "keep.parquet", expect="not a readable Parquet file"),
        case("sweep", write(tmp_path, "rows.yaml", "scene: paper-3\ngrid: {damping: [0.1, 0.2, 0.3]}\n"),
             "--out", tmp_path / "new.parquet", env={"GRANCHAIN_SWEEP_MAX_ROWS": "2"}, expect="limit of 2 rows"),
        case("sweep", good, env={"GRANCHAIN_SWEEP_MAX_ROWS": "many"}, expect="GRANCHAIN_SWEEP_MAX_ROWS"),
        case("report", "paper", "--out", "/dev/null", expect="not a folder"),
        case("report", "paper", "--out", f / "rep", "--workers", "0", expect="--workers"),
        case("report", "regime-map", "--out", f / "rep", "--scheduler", "notaurl", expect="--scheduler"),
        case("regime-map", "--out", f / "a-file", expect="not a folder"),
    ]  # fmt: skip
    check(cases, run_batch(cases, tmp_path))
    assert survivors(f) == before
    assert not (f / "rep").exists() and not (tmp_path / "new.parquet").exists()


def test_outputs_options_and_memory(corpus, tmp_path):
    f, keep = corpus, corpus / "keep.npz"
    before = survivors(f)
    session = f / "session.mcap"
    cases = [
        case("simulate", "paper-3", "--plot", tmp_path / "x.xyz", expect=("--plot", ".xyz", ".png")),
        case("simulate", "paper-3", "--plot", tmp_path / "noending", expect=("--plot", "no ending")),
        case("simulate", "paper-3", "--out", f / "a-folder", expect="is a folder"),
        case("simulate", "paper-3", "--out", f / "missing" / "x.npz", expect="does not exist"),
        case("simulate", "paper-3", "--out", "/dev/null", expect="not a regular file"),
        case("simulate", "paper-3", "--out", "/proc/version/x.npz", expect="/proc/version"),
        case("simulate", "paper-3", "--out", "/proc/x.npz", expect="cannot write into the folder /proc"),
        case("sweep", write(tmp_path, "s.yaml", "scene: paper-3\ngrid: {damping: [0.1]}\n"), "--out", "/sys/r.parquet",
             expect="cannot write into the folder /sys"),
        case("figures", "paper-3", "--out", "/proc/figures", expect="cannot write into the folder /proc"),
        case("report", "paper", "--out", "/sys/report", expect="cannot write into the folder /sys"),
        case("simulate", "paper-3", "--out", keep, "--plot", f / "keep.png", "--set", "chain.spheres=0",
             expect="chain.spheres"),
        case("simulate", "paper-3", "--out", tmp_path / "same.png", "--plot", tmp_path / "same.png",
             expect="each output its own name"),
        case("simulate", "paper-10", "--set", "duration=0.5", "--set", "solver={method: dopri5, rtol: 1.0e-11}",
             "--out", keep, expect=("50000001 output samples", "GB", "budget", "output.every")),
        case("simulate", "paper-3", "--out", keep, env={"GRANCHAIN_MEMORY_BUDGET": "1MB"}, expect="budget of 1 MB"),
        case("simulate", "paper-3", env={"GRANCHAIN_MEMORY_BUDGET": "lots"}, expect="GRANCHAIN_MEMORY_BUDGET"),
        case("simulate", "paper-3", env={"GRANCHAIN_MEMORY_BUDGET": "150%"}, expect="GRANCHAIN_MEMORY_BUDGET"),
        case("figures", "paper-10", "--set", "duration=0.5", "--out", f / "figs", expect="budget"),
        case("figures", "paper-3", "--out", "/dev/null", expect="not a folder"),
        case("figures", "paper-3", "--out", f / "a-file", expect="not a folder"),
        case("run", "paper-3", "--plot", tmp_path / "x.xyz", expect="--plot"),
        case("run", "paper-3", "--out", f / "a-folder", expect="is a folder"),
        case("run", "paper-3", "--rerun", f / "missing" / "x.rrd", expect="its folder does not exist"),
        case("run", "paper-3", "--rerun", f / "a-folder", expect="is a folder"),
        case("run", "paper-3", "--dry-run", expect="--instruments"),
        case("run", "paper-3", "--source", "tape:x", expect="--source"),
        case("run", "paper-3", "--duration", "-1", expect="--duration"),
        case("view", session, "--out", f / "a-folder", expect="is a folder"),
        case("view", session, "--out", f / "missing" / "x.rrd", expect="does not exist"),
        case("view", tmp_path / "missing.mcap", "--out", tmp_path / "x.rrd", expect="missing.mcap"),
        case("recover", session, f / "a-folder", expect="is a folder"),
        case("recover", session, session, expect="is the file being recovered"),
        case("recover", tmp_path / "missing.mcap", tmp_path / "r.mcap", expect="missing.mcap"),
        case("inspect", f / "a-folder", expect="a-folder"),
        case("bench", "effects", "--repeats", "0", expect="--repeats"),
        case("bench", "throughput", "--sizes", "0", expect="--sizes"),
        case("bench", "throughput", "--markdown", tmp_path / "table.txt", expect=("--markdown", ".md")),
        case("bench", "sweep", "--markdown", f / "a-folder" / "missing" / "t.md", expect="does not exist"),
        case("bench", "accuracy", "paper-3", "--out", f / "a-file", expect="not a folder"),
        case("bench", "pipeline", "--duration", "0", expect="--duration"),
        case("replay", session, "--rate", "fast", expect="--rate"),
        case("scenes", "extra", expect="unrecognized"),
        case("nonsense", expect="invalid choice"),
        case("launch", write(tmp_path, "bad.launch.yaml", b"launch: [\xff\n"), expect="bad.launch.yaml"),
        case("launch", tmp_path / "missing.launch.yaml", expect="missing.launch.yaml"),
    ]  # fmt: skip
    check(cases, run_batch(cases, tmp_path))
    assert survivors(f) == before
    assert not (f / "figs").exists() and not any(tmp_path.glob("*.png")) and not any(tmp_path.glob("*.rrd"))


def _uff(folder: Path) -> bytes:
    import pyuff

    rate, n = 10e6, 2000
    t = np.arange(n) / rate
    path = folder / "whole.uff"
    writer = pyuff.UFF(str(path))
    for name, node in (("input", 0), ("output", 6)):
        writer.write_sets(pyuff.prepare_58(func_type=1, id1=name, rsp_node=node, rsp_dir=1, ref_node=0, ref_dir=0,
                                           data=np.sin(t * 1e5 * (node + 1)), x=t, abscissa_spacing=1,
                                           abscissa_min=0.0, abscissa_inc=1 / rate, orddenom_spec_data_type=17,
                                           ordinate_spec_data_type=11), mode="add")  # fmt: skip
    return path.read_bytes()


def _wav(rate: int = 1_000_000, n: int = 4000) -> bytes:
    buffer = io.BytesIO()
    with wave.open(buffer, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(rate)
        w.writeframes((np.sin(np.arange(n) / 10) * 20000).astype("<i2").tobytes())
    return buffer.getvalue()


def _npz(**arrays: np.ndarray) -> bytes:
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    return buffer.getvalue()


def test_vibrometer_exports_and_session_files(corpus, tmp_path):
    from scipy.io import savemat

    f = corpus
    before = survivors(f)
    t = np.arange(1000) * 1e-7
    exports = {
        "random.csv": random.Random(1).randbytes(2000),
        "non-utf8.csv": b"t,v\n0,1\n1e-7,\xff\n",
        "letters.csv": b"t,v\n0,one\n1e-7,two\n",
        "rate0.wav": _wav()[:24] + struct.pack("<I", 0) + _wav()[28:],
        "string-t.npz": _npz(t=np.array(["a", "b"]), output=np.zeros(2)),
        "complex.npz": _npz(t=t, output=np.exp(1j * t * 1e6)),
        "input-only.npz": _npz(t=t, input=np.sin(t * 1e6)),
        "random.npz": random.Random(2).randbytes(3000),
        "random.mat": random.Random(3).randbytes(3000),
        "random.uff": random.Random(4).randbytes(3000),
        "random.wav": random.Random(5).randbytes(3000),
        "empty.csv": b"",
        "unknown.xyz": b"1,2,3\n",
    }
    cell = io.BytesIO()
    savemat(cell, {"t": t, "output": np.array([np.zeros(3), "text"], dtype=object)})
    exports["cell.mat"] = cell.getvalue()
    whole = {
        "cut.uff": _uff(tmp_path),
        "cut.wav": _wav(),
        "cut.npz": _npz(t=t, output=np.sin(t * 1e6)),
        "cut.mat": (lambda b: (savemat(b, {"t": t, "output": np.sin(t * 1e6)}), b.getvalue())[1])(io.BytesIO()),
    }
    cases = []
    for name, data in exports.items():
        path = write(tmp_path, name, data)
        sensitivity = ["--sensitivity", "1.0"] if name.endswith(".wav") else []
        cases += [case("ingest", path, *sensitivity, expect=name),
                  case("run", "paper-3", "--source", f"file:{path}", *sensitivity, "--out", f / "keep.npz",
                       expect=name)]  # fmt: skip
    for name, data in whole.items():  # cut at several offsets: refused (never a shorter "good" file)
        for fraction in (0.0, 0.01, 0.3, 0.77, 0.999):
            cut = int(len(data) * fraction)
            path = write(tmp_path, f"{cut}-{name}", data[:cut])
            sensitivity = ["--sensitivity", "1.0"] if name.endswith(".wav") else []
            cases.append(case("ingest", path, *sensitivity, expect=path.name))
    cases.append(case("ingest", tmp_path / "missing.csv", expect="missing.csv"))
    cases.append(case("run", "paper-3", "--source", f"file:{tmp_path / 'missing.csv'}", expect="missing.csv"))

    # Session files: cut anywhere, random bytes, a channel without a schema.
    data = (f / "session.mcap").read_bytes()
    from mcap.writer import CompressionType, Writer

    schemaless = tmp_path / "schemaless.mcap"
    with open(schemaless, "wb") as out:
        writer = Writer(out, compression=CompressionType.NONE)
        writer.start("ros2", "test")
        writer.add_message(writer.register_channel("/vibrometer/output/velocity", "cdr", 0), 1, b"\x00\x01\x00\x00", 1)
        writer.finish()
    sessions = [schemaless, write(tmp_path, "random.mcap", random.Random(6).randbytes(5000))]
    for cut in (0, 1, 4, 8, 9, 40, len(data) // 3, len(data) // 2, len(data) - 9, len(data) - 1):
        sessions.append(write(tmp_path, f"cut-{cut}.mcap", data[:cut]))
    for path in sessions:
        cases += [
            case("inspect", path, expect=path.name),
            case("figures", path, "--out", f / "figs", expect=path.name),
            case("view", path, "--out", tmp_path / "v.rrd", expect=path.name),
            case("replay", path, "--rate", "0", expect=path.name),  # refused before anything is replayed
            case("run", "paper-3", "--source", f"replay:{path}", "--out", f / "keep.npz", expect=path.name),
            case("recover", path, tmp_path / "salvaged.mcap", expect=path.name, ok=True),  # salvages a cut file
        ]  # fmt: skip
    results = run_batch(cases, tmp_path)
    check(cases, results)
    recovered = [r for c, r in zip(cases, results, strict=True) if c["argv"][0] == "recover" and r["rc"] == 0]
    assert recovered and all(r["out"].startswith("recovered ") and "intact chunks copied" in r["out"]
                             for r in recovered)  # fmt: skip
    assert survivors(f) == before and not (f / "figs").exists() and not (tmp_path / "v.rrd").exists()


SECRET = "TOP-SECRET-CONTENT: do not print me"  # YAML: a mapping whose one key is no known key


def test_paths_inside_files_stay_where_they_belong_and_wrong_files_are_not_quoted(corpus, tmp_path):
    f, keep = corpus, corpus / "keep.npz"
    before = survivors(f)
    secret = write(tmp_path, "secret.txt", SECRET + "\n")
    write(tmp_path, "secret.yaml", SECRET.replace(":", "") + "\n")  # YAML that is one string, not a mapping
    (tmp_path / "sub").mkdir()
    cases = []
    depth = "../" * len(tmp_path.parts)
    sweeps = {
        "passwd": (f"scene: {depth}etc/passwd\ngrid: {{damping: [0.1]}}", ("scene", "scene file (ending .yaml")),
        "secret": ("scene: secret.txt\ngrid: {damping: [0.1]}", ("scene", "secret.txt")),
        "secret-yaml": ("scene: ../secret.yaml\ngrid: {damping: [0.1]}", ("secret.yaml", "holds a str, not a scene")),
        "secret-map": ("scene: ../secret.txt.yaml\ngrid: {damping: [0.1]}", ("secret.txt.yaml", "is not a scene file")),
        "a-folder": ("scene: sub.yaml\ngrid: {damping: [0.1]}", "no such file"),
        "device": ("scene: /dev/zero\ngrid: {damping: [0.1]}", "ending .yaml"),
        "not-relative-to-cwd": ("scene: paper-3.yaml\ngrid: {damping: [0.1]}", "no such file"),
    }  # fmt: skip
    (tmp_path / "sub.yaml").mkdir()
    for name, (body, said) in sweeps.items():
        cases.append(case("sweep", write(tmp_path / "sub", f"sweep-{name}.yaml", body), "--out", tmp_path / "n.parquet",
                          expect=said))  # fmt: skip
    write(tmp_path, "secret.txt.yaml", SECRET + "\n")
    cases.append(case("sweep", secret, "--out", tmp_path / "n.parquet", expect=("secret.txt", "is not a sweep file")))
    cases.append(case("simulate", tmp_path / "secret.yaml", expect=("secret.yaml", "holds a str")))
    cases.append(case("simulate", tmp_path / "secret.txt.yaml", expect=("secret.txt.yaml", "is not a scene file")))
    lab_text = (Path(__file__).resolve().parents[2] / "docs" / "lab.example.yaml").read_text()
    not_visa = write(tmp_path, "evil.so", b"\x7fELF" + b"\x00" * 60)  # a shared-library header, no VISA in it
    import _json  # a real shared object (CPython's _json extension) that is not a VISA library

    labs = {
        "passwd-sim": (f'visa_library: "{depth}etc/passwd@sim"', ("visa_library", "FILE.yaml@sim")),
        "secret-sim": ('visa_library: "secret.txt@sim"', ("visa_library", "ending .yaml")),
        "evil-so": (f'visa_library: "{not_visa}"', ("visa_library", "is not a VISA library", "not loaded")),
        "real-so": (f'visa_library: "{_json.__file__}"', ("visa_library", "is not a VISA library")),
        "text-so": (f'visa_library: "{secret}"', ("visa_library", "is not a VISA library")),
        "folder-so": (f'visa_library: "{tmp_path / "sub"}"', ("visa_library", "is a folder")),
        "relative-so": ('visa_library: "./libvisa.so"', ("visa_library", "no such file")),
        # A bare name is looked up where the system's loader would find it, and that file checked (never loaded).
        "bare-unknown": ('visa_library: "evil"', ("visa_library = 'evil'", "no shared library of that name")),
        "bare-libvisa": ('visa_library: "libvisanothere.so.7"', ("libvisanothere.so.7", "no shared library")),
        "bare-libc": ('visa_library: "libc.so.6"', ("visa_library = 'libc.so.6'", "is not a VISA library",
                                                    "not loaded")),
        "short-libc": ('visa_library: "c"', ("visa_library = 'c'", "libc.so", "is not a VISA library")),
        "bare-odd": ('visa_library: "lib visa; rm"', ("visa_library", "is not a library name")),
    }  # fmt: skip
    for name, (line, said) in labs.items():
        lab = write(tmp_path, f"lab-{name}.yaml", lab_text.replace('visa_library: ""', line))
        cases += [case("run", "paper-3", "--instruments", lab, "--dry-run", expect=said),
                  case("run", "paper-3", "--instruments", lab, "--out", keep, expect=said)]  # fmt: skip
    cases.append(case("run", "paper-3", "--instruments", secret, "--dry-run", expect=("secret.txt", "is not lab.yaml")))
    cases.append(case("run", "paper-3", "--instruments", tmp_path / "secret.yaml", "--dry-run",
                      expect=("secret.yaml", "holds a str")))  # fmt: skip
    for address in ("NOT A VISA ADDRESS!!", "GPIB0::", "TCPIP0::::INSTR"):
        text = lab_text.replace("address: GPIB0::10::INSTR", f'address: "{address}"')
        lab = write(tmp_path, f"lab-address-{len(cases)}.yaml", text)
        cases.append(case("run", "paper-3", "--instruments", lab, "--dry-run",
                          expect=("lab error", "function_generator.address", "is not a VISA address")))  # fmt: skip
    # A bag's files lie inside its folder: ../, an absolute path or a link out are refused, not read.
    outside = write(tmp_path, "outside.mcap", (f / "session.mcap").read_bytes())
    for name, listed in (("up", "../outside.mcap"), ("absolute", str(outside)), ("link", "link.mcap")):
        bag = tmp_path / f"bag-{name}"
        bag.mkdir()
        (bag / "link.mcap").symlink_to(outside)
        write(bag, "metadata.yaml", "rosbag2_bagfile_information:\n  version: 8\n  storage_identifier: mcap\n"
              f"  relative_file_paths: ['{listed}']\n")  # fmt: skip
        replay = ("run", "paper-3", "--source", f"replay:{bag}", "--out", keep)
        figures = ("figures", bag, "--out", f / "figs")
        for argv in (("inspect", bag), ("view", bag, "--out", tmp_path / "v.rrd"), figures, replay):
            cases.append(case(*argv, expect=("outside the bag folder", f"bag-{name}")))
    bomb = tmp_path / "bag-bomb"  # an alias bomb in a bag's metadata: refused, never expanded
    bomb.mkdir()
    laughs = "".join(f"l{i}: &l{i} [{', '.join([f'*l{i - 1}'] * 10)}]\n" for i in range(1, 9))
    write(bomb, "metadata.yaml", f"l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n{laughs}rosbag2_bagfile_information:\n"
          "  storage_identifier: *l8\n  relative_file_paths: *l8\n")  # fmt: skip
    cases += [case("inspect", bomb, expect="is not a rosbag2 metadata file"),
              case("view", bomb, "--out", tmp_path / "v.rrd", expect="is not a rosbag2 metadata file")]  # fmt: skip
    # A measured drive that is not a record: refused by its kind, not quoted.
    for name, record in (("text", secret), ("passwd", f"{depth}etc/passwd"), ("folder", tmp_path / "sub")):
        scene = write(tmp_path, f"measured-{name}.yaml", "chain: {spheres: 3, radius: 0.5e-3, material: chrome_steel}\n"
                      f"horn: {{material: chrome_steel, drive: {{measured: '{record}', frequency: 73.0e3}}}}\n"
                      "wall: {material: acrylic}\nduration: 100.0e-6\n")  # fmt: skip
        cases.append(case("simulate", scene, expect=Path(record).name))
        cases.append(case("run", scene, "--out", keep, expect=Path(record).name))  # run reads it as simulate does
    results = run_batch(cases, tmp_path)
    check(cases, results)
    leaked = [" ".join(c["argv"]) for c, r in zip(cases, results, strict=True) if SECRET[:10] in r["err"] + r["out"]]
    assert not leaked, f"quoted the content of a file that is not what was expected: {leaked}"
    assert not any("root:" in r["err"] for r in results)
    assert survivors(f) == before and not (f / "figs").exists() and not (tmp_path / "v.rrd").exists()


def test_a_bare_visa_library_name_is_the_file_the_loader_finds_checked_and_that_file_is_used(tmp_path, monkeypatch):
    """`visa_library: libfakevisa.so.1` found on LD_LIBRARY_PATH (a file with a shared library's header naming the
    VISA functions: never loaded here) becomes that file's path, so the library loaded is the one checked; a node's
    instrument_yaml is checked by the same rule."""
    import yaml

    from granchain_ros.base.errors import LabError
    from granchain_ros.instruments.lab import generator_from_yaml, parse_lab
    from granchain_ros.instruments.visa import VISA_SYMBOLS

    folder = tmp_path / "vendor"
    folder.mkdir()
    fake = write(folder, "libfakevisa.so.1", b"\x7fELF" + b"\x00" * 60 + b"\x00".join(VISA_SYMBOLS) + b"\x00")
    monkeypatch.setenv("LD_LIBRARY_PATH", f"/nonexistent:{folder}")
    lab = yaml.safe_load((Path(__file__).resolve().parents[2] / "docs" / "lab.example.yaml").read_text())
    lab["visa_library"] = "libfakevisa.so.1"
    config = parse_lab(lab, str(tmp_path / "lab.yaml"))
    assert config.function_generator.visa_library == str(fake.resolve()) == config.digitizer.visa_library
    monkeypatch.setenv("LD_LIBRARY_PATH", "")
    with pytest.raises(LabError, match="libfakevisa.so.1.*no shared library of that name"):
        parse_lab(lab, str(tmp_path / "lab.yaml"))
    section = yaml.safe_dump({**lab["function_generator"], "visa_library": "evil"})
    with pytest.raises(LabError, match="visa_library = 'evil': no shared library"):
        generator_from_yaml(section)


def test_no_silent_success(corpus, tmp_path):
    f, keep = corpus, corpus / "keep.npz"
    before = survivors(f)
    both = write(tmp_path, "both.yaml", "scene: paper-3\nset: {chain.spheres: 4}\ngrid: {chain.spheres: [2, 3]}\n")
    both_list = write(tmp_path, "both-list.yaml", "scene: paper-3\nset: {damping: 0.1}\nlist: [{damping: 0.2}]\n")
    good = write(tmp_path, "good.yaml", "scene: paper-3\ngrid: {chain.spheres: [2, 3]}\nset: {duration: 20.0e-6}\n")
    cases = [
        case("simulate", "paper-6", "--set", "duration=2e-5", "--set", "output.every=100001", "--out",
             tmp_path / "o.npz", expect=("scene error", "output.every = 100001", "keeps no sample")),
        case("simulate", "paper-3", "--set", "duration=2e-5", "--set", "output.every=20001", "--out", keep,
             expect="output.every"),
        case("figures", "paper-3", "--set", "duration=2e-5", "--set", "output.every=20001", "--out", f / "figs",
             expect="output.every"),
        case("simulate", "paper-3", "--out", "", expect=("option error", "--out = ''", "is empty")),
        case("simulate", "paper-3", "--plot", " ", expect=("--plot", "is empty")),
        case("run", "paper-3", "--out", "", expect=("--out", "is empty")),
        case("run", "paper-3", "--record", "", expect=("--record", "is empty")),
        case("figures", "paper-3", "--out", "", expect=("--out", "is empty")),
        case("view", f / "session.mcap", "--out", "", expect=("--out", "is empty")),
        case("sweep", good, "--out", "", expect=("--out", "is empty")),
        case("report", "paper", "--out", "", expect=("--out", "is empty")),
        case("sweep", both, "--out", tmp_path / "n.parquet", expect=("sweep error", "set.chain.spheres = 4", "grid")),
        case("sweep", both_list, "--out", tmp_path / "n.parquet", expect=("set.damping", "also swept by list")),
        case("sweep", good, "--dashboard", "0.0.0.0:8787", expect=("--dashboard", "127.0.0.1:PORT")),
        case("sweep", good, "--dashboard", "eighty", expect="--dashboard"),
        case("sweep", good, "--dashboard", "70000", expect="--dashboard"),
        case("sweep", good, "--dashboard", "0", "--scheduler", "tcp://127.0.0.1:1", expect="goes with the local"),
    ]  # fmt: skip
    check(cases, run_batch(cases, tmp_path))
    assert survivors(f) == before and not (f / "figs").exists()
    assert not (tmp_path / "o.npz").exists() and not (tmp_path / "n.parquet").exists()


# --------------------------------------------------------------------------- node executables


def _node(name: str, *ros_args: str) -> subprocess.Popen:
    return subprocess.Popen([str(BIN / name), "--ros-args", *ros_args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)  # fmt: skip


def test_node_executables_refuse_bad_parameters_in_one_line_and_run_good_ones(corpus, tmp_path):
    session = corpus / "session.mcap"
    cut = write(tmp_path, "cut.mcap", session.read_bytes()[:100])
    output_only = write(
        tmp_path, "output-only.csv", "time [s],output [m/s]\n" + "".join(f"{k}e-7,0\n" for k in range(99))
    )
    refused = {
        ("granchain-function-generator", "-p", "frequency:=-73000.0"): "frequency = -73000.0",
        ("granchain-function-generator", "-p", "frequency:=abc"): "frequency = 'abc'",
        ("granchain-vibrometer", "-p", "bits:=99"): "bits = 99",
        ("granchain-horn", "-p", "duration"): "--ros-args",
        ("granchain-replay", "-p", f"path:={tmp_path / 'missing.mcap'}"): "missing.mcap: no such file",
        ("granchain-replay",): "path = '': must name the session file",
        ("granchain-replay", "-p", f"path:={cut}"): "cut.mcap",
        ("granchain-file-source", "-p", f"path:={tmp_path / 'missing.csv'}"): "missing.csv: no such file",
        ("granchain-file-source",): "path = '': must name the vibrometer export file",
        ("granchain-chain", "--params-file", str(tmp_path / "missing.yaml")): "missing.yaml: no such file",
        ("granchain-chain", "-p", "scene:=nowhere"): "scene",
        ("granchain-visualiser", "-p", f"rrd:={tmp_path / 'missing' / 'v.rrd'}"): "rrd",
        (
            "granchain-vibrometer",
            "-p",
            "nosuchparam:=3",
            "-p",
            "strict_parameters:=true",
        ): "vibrometer: nosuchparam = 3: is not a parameter of this node",
        ("granchain-horn", "-p", "duraton:=1.0", "-p", "strict_parameters:=true"): "the nearest it has is duration",
        ("granchain-horn", "-p", "strict_parameters:=3"): "strict_parameters = 3: must be true or false",
        ("granchain-horn", "-p", f"measured:={tmp_path / 'missing.csv'}"): "horn: measured = ",
        ("granchain-horn", "-p", f"measured:={output_only}"): "has no input channel",
    }
    valid = [("granchain-function-generator", "-p", "frequency:=73000"), ("granchain-horn", "-p", "duration:=1"),
             ("granchain-spectrum", "-p", "window:=1")]  # fmt: skip
    started = {args: _node(*args) for args in [*refused, *valid]}
    # They all start at once: on a loaded 2-core machine their imports (about 2 s of CPU each) take 17 x that
    # together (measured 28-31 s for 14 refusals and 3 nodes), so the bound is per batch, not per case.
    batch_seconds = SECONDS * 4
    try:
        problems = []
        for args, said in refused.items():
            proc = started[args]
            out, err = proc.communicate(timeout=batch_seconds)
            lines = err.splitlines()
            if proc.returncode != 2 or len(lines) != 1 or not lines[0].startswith("granchain: ") or said not in err:
                # a crash (a signal: a negative exit) ends with faulthandler's module list; its traceback comes first
                shown = err[:3000] if proc.returncode < 0 else err[-500:]
                problems.append(f"{' '.join(args)}: exit {proc.returncode}: {shown!r} (wanted {said!r})")
        time.sleep(3)  # the valid ones must still be running
        for k, args in enumerate(valid):
            proc = started[args]
            if proc.poll() is not None:
                problems.append(f"{' '.join(args)} stopped: exit {proc.returncode}: {proc.stderr.read()[-500:]}")
                continue
            sig = (signal.SIGINT, signal.SIGTERM)[k % 2]  # the signal contract: either is exit 130 and one line
            proc.send_signal(sig)
            out, err = proc.communicate(timeout=batch_seconds)
            said = [line for line in err.splitlines() if line.startswith("granchain: ")]
            if proc.returncode != 130 or "Traceback" in err or "error" in err.lower() or len(said) != 1:
                problems.append(f"{' '.join(args)}: after {sig.name} exit {proc.returncode}: {err[-500:]}")
    finally:  # a failure above must not leave nodes running (they would answer the next tests' calls)
        for proc in started.values():
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    assert not problems, "\n".join(problems)


def test_an_unknown_node_parameter_is_a_warning_naming_the_nearest_one(tmp_path):
    params = write(tmp_path, "lab.yaml", "/**:\n  ros__parameters:\n    bitz: 12\n")  # a typo in a params file
    proc = subprocess.Popen([str(BIN / "granchain-vibrometer"), "--ros-args", "-p", "nosuchparam:=3", "--params-file",
                             str(params)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)  # fmt: skip
    try:
        warned = [wait_for(proc, "\n") for _ in range(2)]
    finally:
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=SECONDS)
    assert "[WARN]" in warned[0] and "unknown parameter bitz is ignored (the nearest it has is bits)" in warned[0]
    assert "unknown parameter nosuchparam is ignored" in warned[1] and "strict_parameters:=true" in warned[1]
    # the node is up (it has reported): a clean stop, exit 130 and one line (the signal contract)
    assert proc.returncode == 130 and "Traceback" not in err
    assert err.splitlines()[-1] == "granchain: interrupted; granchain-vibrometer stopped cleanly", err


def test_the_dask_dashboard_is_off_unless_asked_for_and_then_one_line_on_loopback(tmp_path):
    import socket

    sweep = write(tmp_path, "s.yaml", "scene: paper-3\ngrid: {chain.spheres: [2, 3]}\nset: {duration: 20.0e-6}\n")
    with socket.socket() as taken:  # Dask's default port taken: no warning, for no dashboard is served
        try:
            taken.bind(("127.0.0.1", 8787))
            taken.listen()
        except OSError:
            pass  # taken already, by another process: the same case
        off = granchain("sweep", str(sweep), "--out", str(tmp_path / "off.parquet"), "--workers", "1")
        out, err = off.communicate(timeout=120)
    assert off.returncode == 0, err
    assert "dashboard:" not in (out + err).lower() and "8787" not in err
    assert all(line.startswith("sweep s.yaml [") for line in err.splitlines()), err  # the progress bar only
    on = granchain("sweep", str(sweep), "--out", str(tmp_path / "on.parquet"), "--workers", "1", "--dashboard", "0")
    out, err = on.communicate(timeout=120)
    assert on.returncode == 0, err
    said = [line for line in err.splitlines() if "dashboard" in line.lower()]
    assert len(said) == 1 and said[0].startswith("Dask dashboard: http://127.0.0.1:"), err
    assert all(line.startswith(("sweep s.yaml [", "Dask dashboard: ")) for line in err.splitlines()), err


# --------------------------------------------------------------------------- concurrency and signals

LONG_SIMULATE = ["paper-10", "--set", "duration=0.1", "--set", "output.every=10000"]  # a few seconds (about 5 here)


def granchain(*args: str, **kwargs) -> subprocess.Popen:
    return subprocess.Popen([PYTHON, "-m", "granchain_ros.cli", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kwargs)  # fmt: skip


def wait_for(proc: subprocess.Popen, text: str) -> str:
    """Read the child's stderr until `text` appears (the progress bar's first line, 100%, ...)."""
    seen = ""
    while text not in seen:
        char = proc.stderr.read(1)
        if not char:
            pytest.fail(f"{text!r} never came: {seen[-800:]}")
        seen += char
    return seen


def ended_already(proc: subprocess.Popen) -> bool:
    """Whether the child has exited (not yet reaped): a loaded machine can let it finish before the test's signal."""
    return os.waitid(os.P_PID, proc.pid, os.WEXITED | os.WNOHANG | os.WNOWAIT) is not None


def one_line(err: str, *said: str) -> None:
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("granchain: file error: "), err
    assert all(s in lines[0] for s in said), err


def test_a_second_writer_of_one_output_refuses_and_the_first_finishes(tmp_path):
    out = tmp_path / "v.npz"
    first = granchain("simulate", *LONG_SIMULATE, "--out", str(out))
    wait_for(first, "simulating ")
    second = granchain("simulate", "paper-3", "--out", str(out))
    _, err = second.communicate(timeout=SECONDS)
    assert second.returncode == 2
    one_line(err, str(out), "is being written by another granchain process", f"pid {first.pid}")
    stdout, stderr = first.communicate(timeout=60)
    assert first.returncode == 0, stderr
    assert np.load(out)["t"][-1] == pytest.approx(0.1, rel=1e-6)  # the first writer's whole result

    sweep = write(tmp_path, "s.yaml", "scene: paper-3\ngrid: {horn.drive.amplitude: {linear: [0.5e-6, 2.0e-6, 6]}}\n"
                  "set: {duration: 1.0e-3}\nbatch: 1\n")  # fmt: skip
    results = tmp_path / "s.parquet"
    a = granchain("sweep", str(sweep), "--out", str(results), "--workers", "1")
    wait_for(a, "sweep s.yaml [")
    b = granchain("sweep", str(sweep), "--out", str(results), "--workers", "1")
    _, err = b.communicate(timeout=SECONDS)
    assert b.returncode == 2
    one_line(err, str(results), "is being written by another granchain process")
    stdout, stderr = a.communicate(timeout=120)
    assert a.returncode == 0 and "6 rows, 0 already done, 6 run (0 failed)" in stdout, stderr
    from granchain_ros.studies.sweep import read_results

    assert [r["status"] for r in read_results(results)] == ["ok"] * 6


def test_sigkill_during_an_overwrite_leaves_the_old_file_and_the_next_writer_cleans_up(tmp_path):
    out = tmp_path / "v.npz"
    small = granchain("simulate", "paper-3", "--set", "duration=50e-6", "--out", str(out))
    assert small.wait(timeout=60) == 0
    old = out.read_bytes()
    big = granchain("simulate", "paper-10", "--set", "duration=0.6e-3", "--set", "output.every=1", "--out", str(out))
    deadline = time.monotonic() + 60
    while not any(p.name.endswith(".tmp.npz") for p in tmp_path.iterdir()):  # the overwrite has begun
        assert big.poll() is None and time.monotonic() < deadline, big.stderr.read()
        time.sleep(0.002)
    big.send_signal(signal.SIGKILL)
    big.wait(timeout=30)
    assert out.read_bytes() == old and np.load(out)["t"][-1] == pytest.approx(50e-6)
    again = granchain("simulate", "paper-3", "--set", "duration=60e-6", "--out", str(out))
    assert again.wait(timeout=60) == 0
    assert np.load(out)["t"][-1] == pytest.approx(60e-6)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["v.npz"]  # the killed writer's temporary is gone


@pytest.mark.parametrize("sig, when", [(signal.SIGTERM, "simulating "), (signal.SIGINT, "100.0%")])
def test_a_simulate_signalled_with_its_process_group_saves_and_exits_130(tmp_path, sig, when):
    out = tmp_path / "v.npz"
    # Enough samples (900000) that joining, saving and the summary still have work to do after 100%, and a run
    # long enough (about 2 s here) that the first progress line (after 1 s) comes well before its end.
    proc = granchain("simulate", "paper-3", "--set", "duration=9e-3", "--set", "output.every=1",
                     "--set", "horn.drive.cycles=500", "--out", str(out), start_new_session=True)  # fmt: skip
    wait_for(proc, when)
    late = ended_already(proc)  # then it finished everything, and says so with exit 0
    os.killpg(proc.pid, sig)
    time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGTERM)  # and a second signal: the saving is not cut short
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == (0 if late else 130), stdout + stderr
    assert "Traceback" not in stderr and f"wrote {out}" in stdout
    data = np.load(out)
    assert data["v"].shape == (len(data["t"]), 3) and np.isfinite(data["v"]).all()
    if when == "100.0%":
        assert data["t"][-1] == pytest.approx(9e-3, rel=1e-9)  # everything computed was kept
    else:
        assert 0 < data["t"][-1] < 9e-3


@pytest.mark.parametrize("sig, when", [(signal.SIGTERM, "25.0%"), (signal.SIGINT, "100.0%")])
def test_a_sweep_signalled_with_its_process_group_saves_every_finished_row(tmp_path, sig, when):
    sweep = write(tmp_path, "s.yaml", "scene: paper-3\ngrid: {horn.drive.amplitude: {linear: [0.5e-6, 2.0e-6, 16]}}\n"
                  "set: {duration: 1.5e-3}\nbatch: 1\n")  # fmt: skip
    results = tmp_path / "s.parquet"
    proc = granchain("sweep", str(sweep), "--out", str(results), "--workers", "2", start_new_session=True)
    wait_for(proc, when)
    late = ended_already(proc)  # then it finished every row, and says so with exit 0
    os.killpg(proc.pid, sig)
    time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGTERM)  # the workers too, and a second signal for this process
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == (0 if late else 130), stdout + stderr
    assert "Traceback" not in stderr
    assert "while starting" not in stderr, stderr  # the workers are not entry points that were starting
    from granchain_ros.studies.sweep import read_results

    rows = read_results(results)
    assert " already done, " in stdout, stdout + stderr  # the summary of what was saved
    ran = int(stdout.split(" already done, ")[1].split(" run")[0])
    assert len(rows) == ran and all(r["status"] == "ok" for r in rows)  # every finished row, none failed
    assert (ran == 16) if when == "100.0%" else (4 <= ran < 16)


def test_two_private_ingests_recording_at_once_do_not_mix(tmp_path):
    t = np.arange(40000) * 1e-7
    files = {}
    for name, value in (("a", 1.0), ("b", -1.0)):
        files[name] = write(tmp_path, f"{name}.npz", _npz(t=t, output=np.full(len(t), value)))
    procs = {n: granchain("ingest", str(p), "--record", str(tmp_path / f"{n}.mcap")) for n, p in files.items()}
    for proc in procs.values():
        stdout, stderr = proc.communicate(timeout=60)
        assert proc.returncode == 0, stderr
    from rclpy.serialization import deserialize_message

    from granchain_ros.io.sessions.reader import iter_session_messages
    from granchain_ros.nodes.convert import from_field

    for name, value in (("a", 1.0), ("b", -1.0)):
        from granchain_msgs.msg import WaveformBlock

        samples = [from_field(deserialize_message(data, WaveformBlock).samples)
                   for topic, *_, data in iter_session_messages(tmp_path / f"{name}.mcap")
                   if topic == "/vibrometer/output/velocity"]  # fmt: skip
        joined = np.concatenate(samples)
        assert len(joined) == len(t) and (joined == value).all(), name  # its own stream, whole, and nothing else


def test_a_full_disk_is_one_line_naming_the_file_and_keeps_the_old_one(tmp_path, monkeypatch, capsys):
    import errno

    import granchain_ros.base.outputs as outputs
    from granchain_ros.cli import main

    out = tmp_path / "v.npz"
    out.write_bytes(b"old")
    real_open = open

    class Full(io.FileIO):
        def write(self, data):  # noqa: ANN001, ANN202
            raise OSError(errno.ENOSPC, "No space left on device")

    def full_open(path, mode="r", *args, **kwargs):  # noqa: ANN001, ANN202
        return Full(path, "wb") if "w" in mode else real_open(path, mode, *args, **kwargs)

    monkeypatch.setattr(outputs, "open", full_open, raising=False)
    assert main(["simulate", "paper-3", "--set", "duration=30e-6", "--out", str(out)]) == 2
    captured = capsys.readouterr()
    assert (
        captured.err == f"granchain: file error: {out}: cannot be written: the disk is full (no space left on device)\n"
    )
    assert "wrote" not in captured.out
    assert out.read_bytes() == b"old" and sorted(p.name for p in tmp_path.iterdir()) == ["v.npz"]


def test_out_writes_exactly_the_name_given(tmp_path, capsys):
    from granchain_ros.cli import main

    out = tmp_path / "run.dat"
    assert main(["simulate", "paper-3", "--set", "duration=30e-6", "--out", str(out)]) == 0
    assert f"wrote {out} " in capsys.readouterr().out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.dat"]  # no run.dat.npz, no lock or temporary left
    data = np.load(out)
    assert data["t"][-1] == pytest.approx(30e-6) and data["v"].shape == (len(data["t"]), 3)
