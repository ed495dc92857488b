"""Sweeps: many scenes from one base scene, run on Dask, one Parquet row per scene.

A sweep file names a base scene and the scene keys to vary, as a Cartesian `grid` or an
explicit `list` of rows:

    scene: paper-6                     # built-in name or a scene YAML (relative to the sweep file)
    grid:
      chain.spheres: [2, 3, 4, 5]
      horn.drive.amplitude: {log: [0.05e-6, 3.0e-6, 12]}    # or {linear: [start, stop, count]}
    set: {duration: 400.0e-6}          # fixed overrides for every row (optional)
    batch: 8                           # scenes per task (optional)

Rows are checked up front (a bad row is recorded as failed with the reason, the others
run). Verlet scenes run in batches through the batch kernel (`physics.batch`), others one
at a time through `simulate`. Tasks go to a Dask LocalCluster on this machine (loopback
only) or to a scheduler the user names. The Parquet file is rewritten (atomically) as rows
finish, so an interrupted sweep keeps what finished; a rerun skips the rows already `ok`.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import os
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..base.errors import FileError, SceneError, SweepError, shown
from ..base.limits import ROWS_VARIABLE, check_memory, max_sweep_rows, size
from ..base.outputs import Interrupts, atomic_path, check_output, hold_output
from ..base.validation import read_yaml_file
from ..physics.scene import Scene, scene_from_dict, scene_source, set_dotted
from ..physics.solver import Solver
from .cluster import check_scheduler, check_workers, close_client, open_client

#: Columns every row has, besides the swept keys.
METRICS = (
    "status", "error", "spheres", "drive_frequency", "tip_amplitude", "locking_order", "spectral_order",
    "impulse_order", "impulse_count", "sustained_order", "sustained_residual", "lowest_line", "impulse_period",
    "peak_input_velocity", "peak_first_velocity", "peak_output_velocity", "solver", "solver_setting", "seconds",
)  # fmt: skip


@dataclass
class Sweep:
    """The problem of a sweep: a base scene (its keys as written) and one override mapping per row."""

    base: dict[str, Any]
    rows: list[dict[str, Any]]
    keys: list[str]  # the swept keys, in order
    batch: int = 8
    path: str = ""
    fixed: dict[str, Any] = field(default_factory=dict)


def _axis_length(spec: Any, key: str) -> int:
    """How many values one grid axis has, checked (before any is made: a count may be huge)."""
    if isinstance(spec, dict):
        if len(spec) != 1 or next(iter(spec)) not in ("linear", "log"):
            raise SweepError(f"grid.{key}", spec, "must be a list, a value, {linear: [a, b, n]} or {log: [a, b, n]}")
        kind, args = next(iter(spec.items()))
        allowed = "must be [start, stop, count]: start and stop numbers, count a whole number >= 1"
        if not (isinstance(args, list) and len(args) == 3):
            raise SweepError(f"grid.{key}.{kind}", args, allowed)
        for name, value in zip(("start", "stop"), args[:2], strict=False):
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise SweepError(f"grid.{key}.{kind}", args, f"{allowed} ({name} {shown(value)} is not a number)")
        count = args[2]
        if isinstance(count, bool) or not isinstance(count, int) or count < 1:
            raise SweepError(f"grid.{key}.{kind}", args, allowed)
        return count
    if isinstance(spec, list):
        return len(spec)
    return 1


def _values(spec: Any, key: str) -> list:
    """The values of one grid axis: a list, a single value, {linear: [a, b, n]} or {log: [a, b, n]}."""
    _axis_length(spec, key)
    if isinstance(spec, dict):
        kind, args = next(iter(spec.items()))
        start, stop, count = float(args[0]), float(args[1]), args[2]
        if kind == "log":
            if start <= 0 or stop <= 0:
                raise SweepError(f"grid.{key}.log", args, "needs start and stop > 0")
            return [float(v) for v in np.geomspace(start, stop, count)]
        return [float(v) for v in np.linspace(start, stop, count)]
    if isinstance(spec, list):
        if not spec:
            raise SweepError(f"grid.{key}", spec, "must hold at least one value")
        return list(spec)
    return [spec]


SWEEP_KEYS = ("scene", "grid", "list", "set", "batch")


def parse_sweep(data: Any, path: str = "") -> Sweep:
    """A checked `Sweep` from parsed YAML (every row's scene is checked too, in `check_rows`)."""
    if not isinstance(data, dict):
        kind = type(data).__name__
        raise SweepError(f"{path or 'sweep'}: holds a {kind}, not a sweep (a mapping with scene and grid or list)")
    if data and not any(key in SWEEP_KEYS for key in data):  # not a sweep at all: named, its content not quoted
        raise SweepError(f"{path or 'sweep'}: is not a sweep file (none of its keys is {', '.join(SWEEP_KEYS)})")
    for key in data:
        if key not in SWEEP_KEYS:
            raise SweepError(key, data[key], "unknown key; known keys: scene, grid, list, set, batch")
    if "scene" not in data:
        raise SweepError("scene", None, "must name the base scene (built-in name or YAML file)")
    scene_path = _scene_path(data["scene"], path)
    base = _anchored(scene_source(scene_path), scene_path)
    fixed = data.get("set") or {}
    if not isinstance(fixed, dict):
        raise SweepError("set", fixed, "must map scene keys to values")
    if ("grid" in data) == ("list" in data):
        raise SweepError("grid", data.get("grid"), "give exactly one of grid (Cartesian) or list (explicit rows)")
    if "grid" in data:
        grid = data["grid"]
        if not isinstance(grid, dict) or not grid:
            raise SweepError("grid", grid, "must map scene keys to their values")
        keys = list(grid)
        _check_row_count(math.prod(_axis_length(grid[k], k) for k in keys), "grid", path)
        axes = [_values(grid[k], k) for k in keys]
        rows = [dict(zip(keys, combo, strict=True)) for combo in _product(axes)]
    else:
        rows = data["list"]
        if not isinstance(rows, list) or not rows or not all(isinstance(r, dict) for r in rows):
            raise SweepError("list", rows, "must be a list of mappings of scene keys to values")
        _check_row_count(len(rows), "list", path)
        keys = list(dict.fromkeys(k for r in rows for k in r))
    both = [k for k in keys if k in fixed]
    if both:  # the row's value would silently win over the fixed one
        swept = "grid" if "grid" in data else "list"
        raise SweepError(f"set.{both[0]}", fixed[both[0]], f"is also swept by {swept}; a key is either fixed in set "
                         f"or swept in {swept}, not both")  # fmt: skip
    batch = data.get("batch", 8)
    if isinstance(batch, bool) or not isinstance(batch, int) or not 1 <= batch <= 10_000:
        raise SweepError("batch", batch, "must be a whole number from 1 to 10000")
    here = Path(path).parent if path else Path.cwd()
    rows, fixed = [_measured_in(dict(r), here) for r in rows], _measured_in(dict(fixed), here)
    return Sweep(base=base, rows=rows, keys=keys, batch=batch, path=path, fixed=fixed)


#: The scene key of a measured drive's record (a path: relative to the file that names it).
MEASURED_KEY = "horn.drive.measured"


def _anchored(base: dict[str, Any], scene_path: str) -> dict[str, Any]:
    """The base scene's keys with a relative `horn.drive.measured` made absolute from the scene file's folder (as
    load_scene reads it): the rows' scenes are built elsewhere (`scene_for_row`, in the workers)."""
    drive = (base.get("horn") or {}).get("drive") if isinstance(base.get("horn"), dict) else None
    if not isinstance(drive, dict) or not isinstance(drive.get("measured"), str) or not drive["measured"].strip():
        return base
    anchored = copy.deepcopy(base)
    anchored["horn"]["drive"]["measured"] = str(Path(scene_path).parent / Path(drive["measured"]).expanduser())
    return anchored


def _measured_in(row: dict[str, Any], folder: Path) -> dict[str, Any]:
    """A row (or set) whose `horn.drive.measured` is a relative path: made absolute from the sweep file's folder."""
    value = row.get(MEASURED_KEY)
    if isinstance(value, str) and value.strip() and not Path(value).expanduser().is_absolute():
        row[MEASURED_KEY] = str(folder / Path(value).expanduser())
    return row


def _scene_path(name: Any, path: str) -> str:
    """The sweep's `scene:`: a built-in scene's name, or a scene file (.yaml) relative to the sweep file, checked
    to be a regular file before it is read."""
    from ..base.paths import resolve_in_file
    from ..physics.scene import builtin_scenes

    if not isinstance(name, str):
        raise SweepError("scene", name, "must name the base scene (built-in name or YAML file)")
    if name in builtin_scenes():
        return name
    folder = Path(path).parent if path else Path.cwd()
    kind = f"a built-in scene ({', '.join(builtin_scenes())}) or a scene file"
    return str(resolve_in_file(name, folder, "scene", kind, SweepError, suffixes=(".yaml", ".yml")))


def _check_row_count(count: int, key: str, path: str) -> None:
    """Refuse a sweep of more rows than the limit (`limits.max_sweep_rows`), before a row is made."""
    limit = max_sweep_rows()
    if count > limit:
        raise SweepError(f"{path + ': ' if path else ''}{key} makes {count} rows, more than the limit of {limit} "
                         f"rows; sweep fewer values (split the sweep), or set {ROWS_VARIABLE}")  # fmt: skip


def _product(axes: list[list]) -> Iterable[tuple]:
    import itertools

    return itertools.product(*axes)


def load_sweep(path: str | Path) -> Sweep:
    return parse_sweep(read_yaml_file(path, "sweep", error=SweepError), str(path))


def row_id(overrides: dict[str, Any]) -> str:
    """A stable id of a row's overrides (what resuming matches on)."""
    text = json.dumps(overrides, sort_keys=True, default=float)
    return hashlib.sha1(text.encode()).hexdigest()[:16]  # noqa: S324 - an id, not security


def scene_for_row(base: dict[str, Any], overrides: dict[str, Any], records: dict | None = None) -> Scene:
    """The checked scene of one row: the base scene's keys with the row's overrides.

    A measured drive (`horn.drive.measured`) is read and checked against the row's duration and
    step (`io.records.with_measured_drive`; a record that cannot drive the row is a FileError):
    once per record and sensitivity when `records` (a dict the caller keeps) is given, so the
    rows of a task share one read of it.
    """
    data = copy.deepcopy(base)
    for key, value in overrides.items():
        set_dotted(data, key, value)
    scene = scene_from_dict(data)
    if scene.measured is None:
        return scene
    from ..io.records import with_measured_drive

    if records is None:
        return with_measured_drive(scene)
    if scene.measured not in records:
        records[scene.measured] = with_measured_drive(scene).sampled_drive
    return scene.with_samples(records[scene.measured])


# -- one task ---------------------------------------------------------------------------------
def _row(rid: str, overrides: dict, status: str, error: str = "", **values: Any) -> dict:
    row = {"row_id": rid, **overrides, **dict.fromkeys(METRICS)}
    row.update(status=status, error=error, **values)
    return row


def run_rows(
    base: dict[str, Any],
    rows: list[tuple[str, dict]],
    numba_threads: int = 1,
    solvers: dict[str, Solver] | None = None,
) -> list[dict]:
    """One task: run `rows` ((row id, overrides) pairs) and return their result rows. Never raises for a row.

    `solvers` gives the solver of a row whose scene asks for `auto` (resolved once by `run_sweep`);
    other rows use their scene file's solver.
    """
    import numba

    from ..analysis.metrics import batch_spectra, run_metrics
    from ..base.errors import SimulationError
    from ..physics.batch import simulate_batch
    from ..physics.simulate import simulate
    from ..physics.stability import check_step

    numba.set_num_threads(max(1, min(numba_threads, numba.config.NUMBA_NUM_THREADS)))
    out: dict[str, dict] = {}
    batch: list[tuple[str, dict, Scene, Solver]] = []
    records: dict = {}  # a measured drive's samples, read once for the task's rows
    for rid, overrides in rows:
        try:
            scene = scene_for_row(base, overrides, records)
            solver = (solvers or {}).get(rid) or scene.default_solver
            if solver.method == "auto":
                solver = resolve_auto([scene])[0]
            check_step(scene, solver)
        except (SceneError, FileError) as exc:
            out[rid] = _row(rid, overrides, "failed", exc.line())
            continue
        if solver.method == "verlet":
            batch.append((rid, overrides, scene, solver))
            continue
        started = time.perf_counter()
        try:
            r = simulate(scene, solver)
            out[rid] = _row(rid, overrides, "ok", solver=solver.method, solver_setting=solver.setting,
                            seconds=time.perf_counter() - started,
                            **run_metrics(scene, scene.output_rate, r.horn_v, r.v[:, 0], r.output))  # fmt: skip
        except (SimulationError, ValueError, FloatingPointError) as exc:
            out[rid] = _row(rid, overrides, "failed", f"simulation stopped: {exc}")
    if batch:
        started = time.perf_counter()
        results = simulate_batch([scene for _, _, scene, _ in batch], [solver for _, _, _, solver in batch])
        each = (time.perf_counter() - started) / len(batch)
        spectra = batch_spectra([scene for _, _, scene, _ in batch], [r.output for r in results],
                                numba.get_num_threads())  # fmt: skip
        for (rid, overrides, scene, solver), r, spectrum in zip(batch, results, spectra, strict=True):
            if not r.finite:
                out[rid] = _row(rid, overrides, "failed", "simulation stopped: the state became non-finite")
                continue
            try:
                metrics = run_metrics(scene, scene.output_rate, r.horn_v, r.first_v, r.output, spectrum)
            except (ValueError, FloatingPointError) as exc:
                out[rid] = _row(rid, overrides, "failed", f"analysis failed: {exc}")
                continue
            out[rid] = _row(rid, overrides, "ok", solver="verlet batch", solver_setting=solver.dt, seconds=each,
                            **metrics)  # fmt: skip
    return [out[rid] for rid, _ in rows]


def resolve_auto(scenes: list[Scene]) -> list[Solver]:
    """Each scene's solver with `auto` resolved: one calibration per distinct physics of the calibration window
    and accuracy target (scenes that differ only in what follows the window, or in the vibrometer, share one)."""
    from ..analysis.accuracy import calibration_window, choose_solver, physics_key

    chosen: dict[tuple[str, float], Solver] = {}
    solvers = []
    for scene in scenes:
        solver = scene.default_solver
        if solver.method == "auto":
            key = (physics_key(calibration_window(scene)), solver.accuracy)
            if key not in chosen:
                chosen[key] = choose_solver(scene, solver.accuracy).solver
            solver = chosen[key]
        solvers.append(solver)
    return solvers


# -- results on disk -------------------------------------------------------------------------
def read_results(path: str | Path) -> list[dict]:
    """The rows of a results file (empty when there is none)."""
    import pyarrow.parquet as pq

    if not Path(path).exists():
        return []
    try:
        return pq.read_table(path).to_pylist()
    except Exception as exc:  # noqa: BLE001 - pyarrow raises several kinds for a damaged file
        raise FileError(f"{path}: is not a readable Parquet file ({exc}); move it away to start over") from None


def _table(rows: list[dict]) -> Any:
    import pyarrow as pa

    columns = list(dict.fromkeys(k for r in rows for k in r))
    return pa.Table.from_pylist([{c: r.get(c) for c in columns} for r in rows])


def write_results(path: str | Path, rows: list[dict]) -> None:
    """Write `rows` as Parquet, atomically and under the output's lock (a crash mid-write leaves the previous file)."""
    import pyarrow.parquet as pq

    table = _table(rows)
    with atomic_path(path) as temporary:
        pq.write_table(table, temporary)


def check_columns(rows: list[dict], keys: list[str]) -> None:
    """Refuse (before any row runs) swept values that one Parquet column cannot hold: a number in one row and text
    or a mapping in another. `rows` are the rows' overrides, and the rows already in the results file."""
    import pyarrow as pa

    try:
        _table(rows)
        return
    except (pa.ArrowException, TypeError, ValueError):
        pass
    for key in keys:
        values = [r[key] for r in rows if r.get(key) is not None]
        try:
            pa.array(values)
        except (pa.ArrowException, TypeError, ValueError):
            kinds: dict[str, Any] = {}
            for v in values:
                kinds.setdefault(type(v).__name__, v)
            first, *others = kinds.items()
            said = ", ".join(f"{name} ({shown(v)})" for name, v in others)
            raise SweepError(key, others[0][1] if others else first[1],
                             f"rows give this key values of different types ({first[0]} ({shown(first[1])}), "
                             f"{said}), which one results column cannot hold; give every row a value of one "
                             "type") from None  # fmt: skip
    raise SweepError("sweep", [r for r in rows[:3]], "its rows cannot be stored as one Parquet table")


@dataclass
class SweepReport:
    rows: list[dict]
    ran: int
    skipped: int
    failed: int
    interrupted: bool
    wall_time: float


def _row_bytes(scene: Scene, solver: Solver | None) -> int:
    """Memory [bytes] one row takes while it runs: the batch kernel keeps 3 channels; simulate the whole state."""
    from ..base.limits import simulation_bytes

    samples = int(scene.duration / scene.output_interval * (1 + 1e-12)) + 1
    if (solver or scene.default_solver).method == "verlet":
        return 2 * 8 * 3 * samples
    return simulation_bytes(samples, scene.spheres)


def run_sweep(
    sweep: Sweep,
    out: str | Path,
    scheduler: str | None = None,
    workers: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    save_every: float = 2.0,
) -> SweepReport:
    """Run every row not yet `ok` in `out`, on Dask; rewrite `out` every `save_every` s and at the end.

    Before any row runs: `out` is checked (`outputs.check_output`) and locked for the whole
    sweep (a second sweep on it refuses), the workers and scheduler are checked, every row's
    values must fit one results column per key, every row's scene is checked (a refused one is
    recorded as failed), and the rows that run at the same time must fit the memory budget.
    SIGINT or SIGTERM (to the process group too) stops the sweep and saves every finished
    row; a signal after the last row only is counted (the report says interrupted).
    """
    check_workers(workers)
    check_scheduler(scheduler)
    target = check_output(out)
    with hold_output(target), Interrupts() as signals:
        return _run_sweep(sweep, target, scheduler, workers, progress, save_every, signals)


def _run_sweep(
    sweep: Sweep,
    out: Path,
    scheduler: str | None,
    workers: int | None,
    progress: Callable[[int, int], None] | None,
    save_every: float,
    signals: Interrupts,
) -> SweepReport:
    started = time.perf_counter()
    results: dict[str, dict] = {r["row_id"]: r for r in read_results(out) if r.get("status") == "ok"}
    rows = [{**sweep.fixed, **r} for r in sweep.rows]  # every row's overrides, fixed ones included
    check_columns(list(results.values()) + rows, list(dict.fromkeys(k for r in rows for k in r)))
    order = [row_id(r) for r in rows]
    todo = [(rid, r) for rid, r in zip(order, rows, strict=True) if rid not in results]
    skipped = len(rows) - len(todo)
    runnable, chunks, n, solvers = _tasks(sweep, todo, results, scheduler, workers)

    def save() -> None:
        write_results(out, [results[rid] for rid in order if rid in results])

    done, total, interrupted = 0, len(todo), False
    cluster = client = None
    try:
        if chunks:
            client, cluster = open_client(scheduler, n)
        if progress:  # once the workers are there (a scheduler that does not answer is one line, no bar)
            progress(len(todo) - len(runnable), total)
        if chunks:
            futures = {}
            for chunk in chunks:
                resolved = {rid: solvers[rid] for rid, _ in chunk if rid in solvers}
                futures[client.submit(run_rows, sweep.base, chunk, solvers=resolved, pure=False)] = chunk
            last_save = time.perf_counter()
            for chunk, finished in _finished(futures):
                for (rid, _), row in zip(chunk, finished, strict=True):
                    results[rid] = row
                done += len(chunk)
                if progress:
                    progress(len(todo) - len(runnable) + done, total)
                if time.perf_counter() - last_save > save_every:
                    save()
                    last_save = time.perf_counter()
    except KeyboardInterrupt:
        interrupted = True
    finally:
        signals.saving()  # what finished is saved below, whatever signal comes next
        close_client(client, cluster)
    save()
    ran_rows = [results[rid] for rid, _ in todo if rid in results]
    return SweepReport(
        rows=[results[rid] for rid in order if rid in results],
        ran=len(ran_rows),
        skipped=skipped,
        failed=sum(1 for r in ran_rows if r["status"] != "ok"),
        interrupted=interrupted or signals.received > 0,
        wall_time=time.perf_counter() - started,
    )


def _tasks(sweep: Sweep, todo: list[tuple[str, dict]], results: dict[str, dict], scheduler: str | None,
           workers: int | None) -> tuple[list, list[list], int, dict[str, Solver]]:  # fmt: skip
    """(rows to run, their chunks (one task each), workers, the solvers `auto` resolves to). Rows that fail the scene
    checks are recorded in `results` here; the tasks that run at the same time must fit the memory budget."""
    runnable, auto, scenes, records = [], {}, {}, {}
    for rid, overrides in todo:
        try:
            scene = scene_for_row(sweep.base, overrides, records)
        except (SceneError, FileError) as exc:  # (a measured drive that cannot drive the row: a file error)
            results[rid] = _row(rid, overrides, "failed", exc.line())
            continue
        runnable.append((rid, overrides))
        scenes[rid] = scene
        if scene.default_solver.method == "auto":
            auto[rid] = scene
    chunks = [runnable[i : i + sweep.batch] for i in range(0, len(runnable), sweep.batch)]
    n = workers or max(1, min(os.cpu_count() or 1, len(chunks)))
    n = min(n, max(1, len(chunks)))
    if chunks:  # the tasks that run at the same time (one per worker) must fit the memory budget
        task = max(sum(_row_bytes(scenes[rid], None) for rid, _ in chunk) for chunk in chunks)
        at_once = 1 if scheduler else n
        largest = max(len(chunk) for chunk in chunks)
        check_memory(task * at_once, f"{sweep.path or 'the sweep'}: {at_once} task{'s' * (at_once > 1)} of up to "
                     f"{largest} rows ({size(task)} each)", "shorten duration, keep fewer samples (a larger "
                     "output.every), lower batch or --workers", error=SweepError)  # fmt: skip
    # `auto` is resolved here, once per distinct physics, so the rows record the method actually used.
    solvers = dict(zip(auto, resolve_auto(list(auto.values())), strict=True))
    return runnable, chunks, n, solvers


def _finished(futures: dict) -> Iterator[tuple[list, list[dict]]]:
    """(chunk, its rows) as each task finishes; a task that failed (a lost worker, a bug) gives failed rows."""
    from dask.distributed import as_completed

    for future in as_completed(futures):
        chunk = futures[future]
        try:
            finished = future.result()
        except Exception as exc:  # noqa: BLE001 - a lost worker or a bug: record it, go on
            finished = [_row(rid, overrides, "failed", f"task failed: {type(exc).__name__}: {exc}")
                        for rid, overrides in chunk]  # fmt: skip
        yield chunk, finished
