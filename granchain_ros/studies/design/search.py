"""The inverse problem: Optuna proposes chains and drives, the batch kernel runs them a round at a time.

Each round asks the study for `round_size` candidates with a sampler seeded from (seed, round number)
(Optuna keeps no sampler state in its storage, so a resumed study proposes what an uninterrupted one
would), runs them in one `simulate_batch` call (or one per Dask worker) and tells the study each
candidate's score: -peak output when it meets the target, 1 + its violations otherwise (NSGA-II: the
violation and -peak as two objectives). The measurements stay in the study (user attributes), so a
resumed design re-evaluates nothing. After the search the best candidates that meet the target are
checked on full runs (every contact), re-run on a grid of drive amplitude and precompression around
them (the margin), and the chosen one is re-simulated with dop853 at a tight tolerance (verification).
"""

from __future__ import annotations

import copy
import hashlib
import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ...physics.scene import Scene, scene_from_dict, scene_source, set_dotted
from .constraints import Candidate, band_words, binding_constraint, train_name, violations
from .evaluate import evaluate_scenes, full_contacts, measure
from .target import Target, TargetError, band_range, load_target

#: Levels of the robustness grid, as fractions of the asked box (each axis: -1 .. 1 of its fraction).
MARGIN_LEVELS = (-1.0, -0.5, 0.0, 0.5, 1.0)
#: The verification run: another method at a tight tolerance; peaks must agree within PEAK_AGREEMENT.
VERIFY_METHOD, VERIFY_RTOL, PEAK_AGREEMENT = "dop853", 1.0e-9, 0.05
DEFAULT_ROUND = 64
SAMPLERS = ("tpe", "nsga2")


@dataclass
class Margin:
    level: float  # fraction of the asked box inside which the target holds (1: all of it)
    amplitude: float  # the drive amplitude's fraction it holds for (+-)
    precompression: float
    grid: np.ndarray  # (levels, levels) peak output [m/s] where the target holds, NaN where it does not
    meets: np.ndarray  # (levels, levels) bool
    levels: tuple = MARGIN_LEVELS  # rows: drive amplitude, columns: precompression


@dataclass
class Verification:
    method: str
    rtol: float
    metrics: dict[str, Any]
    contacts: dict[str, float]
    agrees: bool
    reasons: list[str]
    t: np.ndarray | None = None  # the verification run's output grid [s] and velocities [m/s], for the figures
    horn_v: np.ndarray | None = None
    output: np.ndarray | None = None


@dataclass
class DesignResult:
    """What `design` found: `found` and `design` (with margin and verification), or the closest and why not."""

    target: Target
    found: bool
    design: Candidate | None
    margin: Margin | None
    verification: Verification | None
    closest: Candidate | None
    binding: str | None  # the constraint that binds when nothing met the target
    candidates: list[Candidate]
    finalists: list[tuple[Candidate, str]]  # (candidate, what became of it)
    margins: dict[int, Margin]
    seed: int
    study_url: str
    study_name: str
    evaluated: int  # candidates simulated by this call
    rounds: int
    interrupted: bool
    wall_time: float
    timings: dict[str, float] = field(default_factory=dict)
    scene: Scene | None = None  # the design's scene (with its design: section)
    closest_scene: Scene | None = None

    def design_yaml(self) -> str | None:
        return self.scene.to_yaml() if self.scene else None


# -- the study ----------------------------------------------------------------------------------
def round_seed(seed: int, round_number: int) -> int:
    """The sampler seed of one round: a function of --seed and the round alone (resumable)."""
    digest = hashlib.sha256(f"granchain design {seed} {round_number}".encode()).digest()
    return int.from_bytes(digest[:4], "little")


def _sampler(kind: str, seed: int, round_size: int) -> Any:
    import optuna

    if kind == "nsga2":
        return optuna.samplers.NSGAIISampler(seed=seed, population_size=max(2, round_size))
    return optuna.samplers.TPESampler(seed=seed, n_startup_trials=min(round_size, 16))


def log_scale(axis: Any) -> bool:
    """A continuous range searched (and gridded) on a log scale: positive, spanning a factor of 4 or more."""
    return axis.low is not None and axis.low > 0 and axis.high / axis.low >= 4


def _distributions(target: Target) -> tuple[dict[str, Any], dict[str, Any]]:
    """(searched scene keys -> Optuna distribution, fixed scene keys -> value)."""
    import optuna.distributions as d

    searched, fixed = {}, {}
    for axis in target.axes:
        if axis.fixed is not None:
            fixed[axis.key] = axis.fixed
        elif axis.low is not None:
            searched[axis.key] = d.FloatDistribution(axis.low, axis.high, log=log_scale(axis))
        else:
            searched[axis.key] = d.CategoricalDistribution(list(axis.values))
    return searched, fixed


def study_name_of(target: Target, sampler: str) -> str:
    text = json.dumps({"target": target.raw, "scene": target.scene, "sampler": sampler}, sort_keys=True, default=str)
    return "design-" + hashlib.sha1(text.encode()).hexdigest()[:12]  # noqa: S324 - a name, not security


def base_data(target: Target) -> tuple[dict[str, Any], Path | None]:
    from ...physics.scene import builtin_scenes

    data = scene_source(target.scene)
    if data.get("horn", {}).get("drive", {}).get("measured") is not None:
        raise TargetError("scene", target.scene, "drives its horn with a measured record; a design needs the model "
                          "drive (a tone burst), whose amplitude it sets")  # fmt: skip
    if target.duration is not None:
        data["duration"] = target.duration
    data.pop("design", None)
    folder = None if target.scene in builtin_scenes() else Path(target.scene).parent
    return data, folder


def scene_data(base: dict[str, Any], params: dict[str, Any]) -> dict[str, Any]:
    data = copy.deepcopy(base)
    for key, value in params.items():
        set_dotted(data, key, value)
    return data


def _evaluate(datas: list[dict], client: Any, workers: int) -> list[dict]:
    if client is None:
        return evaluate_scenes(datas)
    chunks = [datas[i::workers] for i in range(workers)]
    futures = [client.submit(evaluate_scenes, chunk, 1, pure=False) for chunk in chunks if chunk]
    parts = client.gather(futures)
    out: list[dict | None] = [None] * len(datas)
    for i, part in enumerate(parts):
        for j, m in enumerate(part):
            out[i + j * workers] = m
    return out  # type: ignore[return-value]


def _candidates(study: Any, target: Target) -> list[Candidate]:
    from optuna.trial import TrialState

    out = []
    for t in study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,)):
        m = t.user_attrs.get("metrics", {})
        out.append(Candidate(t.number, dict(t.user_attrs.get("scene", t.params)), m, violations(target, m)))
    return out


def _values(c: Candidate, sampler: str) -> Any:
    if sampler == "nsga2":
        return [0.0 if c.meets else sum(c.violations.values()), -c.peak]
    return c.score


def design(
    target: Target | str | Path,
    budget: int = 200,
    seed: int = 0,
    study: str | None = None,
    study_name: str | None = None,
    round_size: int | None = None,
    sampler: str = "tpe",
    workers: int | None = None,
    scheduler: str | None = None,
    scene: str | None = None,
    finalists: int = 4,
    progress: Callable[[int, int, float | None], None] | None = None,
    keep_going: Callable[[], bool] | None = None,
    verify: bool = True,
) -> DesignResult:
    """Search for the chain and drive that meet `target` (a Target or a target file) with `budget` candidates.

    `study`: an Optuna storage URL (default sqlite:///design.db); a study already there with the same name
    (default: one derived from the target and sampler) is resumed: its finished candidates count towards the
    budget and are not run again. `keep_going()` is asked after each round (False: stop there, the study
    kept; the result says interrupted). `progress(candidates done, budget, best peak so far)`.
    """
    import optuna
    from optuna.trial import TrialState

    from ..cluster import close_client, open_client

    started = time.perf_counter()
    target = _checked(target, scene, sampler, workers, scheduler)
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    url = study or "sqlite:///design.db"
    name = study_name or study_name_of(target, sampler)
    round_size = round_size or target.round or min(DEFAULT_ROUND, budget)
    base, folder = base_data(target)
    searched, fixed = _distributions(target)
    scene_from_dict(scene_data(base, {**fixed, **{k: _first(v) for k, v in searched.items()}}), folder)  # checked
    directions = ["minimize", "minimize"] if sampler == "nsga2" else ["minimize"]
    opened = _open_study(url, name, directions)

    # The sampler works on an in-memory copy of the study (Optuna's RDB storage reads every trial back on each
    # ask: 0.1 s a candidate at a few hundred trials); each finished round is written to the storage in one go.
    def mirror() -> Any:
        copy_ = optuna.create_study(directions=directions)
        copy_.add_trials(opened.get_trials(deepcopy=False, states=(TrialState.COMPLETE,)))
        return copy_

    def stored() -> int:
        return opened._storage.get_n_trials(opened._study_id, state=(TrialState.COMPLETE,))

    memory = mirror()
    evaluated, rounds, interrupted = 0, 0, False
    timings = {"search": 0.0, "sampler": 0.0, "storage": 0.0}
    client = cluster = None
    try:
        if workers or scheduler:
            client, cluster = open_client(scheduler, workers or 1)
            workers = workers or max(1, len(client.scheduler_info().get("workers", {})))
        while True:
            done = stored()
            if done != len(memory.get_trials(deepcopy=False)):  # another client added trials: read them in
                memory = mirror()
            best = max((c.peak for c in _candidates(memory, target) if c.meets), default=None)
            if progress:
                progress(min(done, budget), budget, best)
            if done >= budget:
                break
            if keep_going is not None and rounds and not keep_going():
                interrupted = True
                break
            memory.sampler = _sampler(sampler, round_seed(seed, done // round_size), round_size)
            evaluated += _round(memory, opened, target, searched, fixed, base, sampler,
                                min(round_size, budget - done), client, workers or 1, timings)  # fmt: skip
            rounds += 1
    finally:
        close_client(client, cluster)
    candidates = _candidates(memory if len(memory.get_trials(deepcopy=False)) == stored() else mirror(), target)
    result = DesignResult(target, False, None, None, None, None, None, candidates, [], {}, seed, url, name,
                          evaluated, rounds, interrupted, 0.0, timings)  # fmt: skip
    if not interrupted:
        _choose(result, base, folder, finalists, verify)
    result.wall_time = time.perf_counter() - started
    return result


def _checked(target: Target | str | Path, scene: str | None, sampler: str, workers: int | None,
             scheduler: str | None) -> Target:  # fmt: skip
    """The target read (from its file when a path) and the search's options checked, before anything runs."""
    from ..cluster import check_scheduler, check_workers

    if not isinstance(target, Target):
        target = load_target(target, scene)
    if sampler not in SAMPLERS:
        raise TargetError("--sampler", sampler, f"must be one of {', '.join(SAMPLERS)}")
    check_workers(workers)
    check_scheduler(scheduler)
    return target


def _open_study(url: str, name: str, directions: list[str]) -> Any:
    """The Optuna study `name` at `url`, made or resumed; trials another client asked but never told are failed."""
    import optuna
    from optuna.trial import TrialState

    opened = optuna.create_study(storage=_storage(url), study_name=name, directions=directions, load_if_exists=True)
    for stale in opened.get_trials(deepcopy=False, states=(TrialState.RUNNING, TrialState.WAITING)):
        opened.tell(stale.number, state=TrialState.FAIL)  # asked by another client that stopped mid-round
    return opened


def _round(memory: Any, opened: Any, target: Target, searched: dict, fixed: dict, base: dict, sampler: str,
           count: int, client: Any, workers: int, timings: dict[str, float]) -> int:  # fmt: skip
    """One round: `count` candidates asked of the in-memory study, evaluated in one batch, told, and written to the
    storage in one go; returns how many were evaluated."""
    step = time.perf_counter()
    trials = [memory.ask(searched) for _ in range(count)]
    params = [{**fixed, **t.params} for t in trials]
    timings["sampler"] += time.perf_counter() - step
    step = time.perf_counter()
    metrics = _evaluate([scene_data(base, p) for p in params], client, workers)
    timings["search"] += time.perf_counter() - step
    step = time.perf_counter()
    for t, p, m in zip(trials, params, metrics, strict=True):
        c = Candidate(t.number, p, m, violations(target, m))
        t.set_user_attr("metrics", m)
        t.set_user_attr("scene", p)
        memory.tell(t, _values(c, sampler))
    finished = memory.get_trials(deepcopy=False)  # (Study.trials deep-copies every trial: O(n) a call)
    opened.add_trials([finished[t.number] for t in trials])
    timings["storage"] += time.perf_counter() - step
    return len(trials)


def _storage(url: str) -> Any:
    """The study's storage; SQLite files in WAL mode with normal syncing (a round's trials in a few ms each
    instead of tens: the default journal syncs the disk on every transaction)."""
    import optuna

    storage = optuna.storages.RDBStorage(url)
    if url.startswith("sqlite:"):
        from sqlalchemy import event

        def pragmas(connection: Any, _record: Any) -> None:
            cursor = connection.cursor()
            cursor.execute("PRAGMA journal_mode=WAL")
            cursor.execute("PRAGMA synchronous=NORMAL")
            cursor.close()

        event.listen(storage.engine, "connect", pragmas)
        storage.engine.dispose()
    return storage


def _first(dist: Any) -> Any:
    return dist.choices[0] if hasattr(dist, "choices") else dist.low


# -- after the search: full contacts, margin, verification -------------------------------------------
def _scene(base: dict, folder: Path | None, params: dict, provenance: dict | None = None) -> Scene:
    data = scene_data(base, params)
    if provenance is not None:
        data["design"] = provenance
        what = "The closest candidate of" if provenance.get("closest_candidate") else "Designed by"
        data["name"] = f"{data.get('name', 'scene')}-design"
        data["description"] = (
            f"{what} granchain design for {provenance['target_summary']} on {base.get('name')} "
            "(its design: section holds the target, the margin and the verification)."
        )
    return scene_from_dict(data, folder)


def _margin_params(target: Target, params: dict) -> list[dict]:
    out = []
    for la in MARGIN_LEVELS:
        for lp in MARGIN_LEVELS:
            p = dict(params)
            p["horn.drive.amplitude"] = params["horn.drive.amplitude"] * (1 + la * target.robust_amplitude)
            pre = params.get("precompression")
            if pre is not None:
                p["precompression"] = pre * (1 + lp * target.robust_precompression)
            out.append(p)
    return out


def _margin(target: Target, metrics: list[dict]) -> Margin:
    n = len(MARGIN_LEVELS)
    meets = np.zeros((n, n), dtype=bool)
    grid = np.full((n, n), np.nan)
    for i in range(n):
        for j in range(n):
            m = metrics[i * n + j]
            ok = all(v <= 0 for v in violations(target, m).values())
            meets[i, j] = ok
            if ok:
                grid[i, j] = m.get("peak_output_velocity") or np.nan
    level = 0.0
    for candidate_level in sorted({abs(x) for x in MARGIN_LEVELS if x != 0}):
        inside = [i for i, x in enumerate(MARGIN_LEVELS) if abs(x) <= candidate_level]
        if meets[np.ix_(inside, inside)].all():
            level = candidate_level
        else:
            break
    return Margin(level, level * target.robust_amplitude, level * target.robust_precompression, grid, meets)


def _full_check(scene: Scene) -> dict[str, float]:
    from ...physics.simulate import simulate

    r = simulate(scene)
    return full_contacts(scene, r.u, r.horn_u)


def verify_scene(target: Target, scene: Scene, searched: Candidate) -> Verification:
    """Re-simulate with dop853 at VERIFY_RTOL, measure the target again, and compare with the search's numbers."""
    from ...physics.simulate import simulate
    from ...physics.solver import Solver

    solver = Solver(method=VERIFY_METHOD, dt=scene.default_solver.dt, rtol=VERIFY_RTOL)
    r = simulate(scene, solver)
    m = measure(scene, r.t, r.horn_v, r.v[:, 0], r.output)
    contacts = full_contacts(scene, r.u, r.horn_u)
    m["contacts"] = contacts
    reasons = disagreements(target, m, searched)
    return Verification(VERIFY_METHOD, VERIFY_RTOL, m, contacts, not reasons, reasons, r.t, r.horn_v, r.output)


def disagreements(target: Target, m: dict, searched: Candidate) -> list[str]:
    """Why the verification run's measurements `m` (with every contact) do not stand behind the search's candidate:
    another order or period, a band outside its range, a peak more than PEAK_AGREEMENT apart, a contact past the
    yield onset; [] when they agree."""
    reasons = []
    v = violations(target, m)
    shape = "order" if target.order else "period"
    if v[shape] > 0:
        got = m.get("locking_order") if target.order else m.get("impulse_period")
        reasons.append(f"{shape}: {got} on the verification run")
    if v.get("band", 0.0) > 0:
        reasons.append(f"band: {band_words(m)} on the verification run; asked " + ", ".join(
            f"{part} {band_range(*bounds)}" for part, bounds in target.band.items()))  # fmt: skip
    peak = float(m.get("peak_output_velocity") or 0.0)
    if abs(peak - searched.peak) > PEAK_AGREEMENT * searched.peak:
        reasons.append(f"peak: {peak:.4g} m/s against {searched.peak:.4g} m/s (more than {PEAK_AGREEMENT:.0%} apart)")
    contacts = m.get("contacts", {})
    if target.elastic and max(contacts.values(), default=0.0) > 1.0:
        where = max(contacts, key=contacts.get)
        reasons.append(f"elastic: {contacts[where]:.3g}x the yield onset at the {where} contact")
    return reasons


def _choose(result: DesignResult, base: dict, folder: Path | None, finalists: int, verify: bool) -> None:
    target = result.target
    meeting = sorted((c for c in result.candidates if c.meets), key=lambda c: -c.peak)
    ran = [c for c in result.candidates if not c.metrics.get("error")] or result.candidates
    result.closest = min(ran, key=lambda c: c.score) if ran else None
    started = time.perf_counter()
    top = []
    # The highest peaks sit at the yield onset, where a margin has no room: the candidates with the most headroom
    # below the onset are finalists too. Full runs until 2 x `finalists` pass every contact (at most 3x that many).
    headroom = sorted(meeting, key=lambda c: max(c.metrics.get("contacts", {}).values(), default=0.0))
    pool = list({c.number: c for c in meeting[:finalists] + headroom[:finalists] + meeting[finalists:]}.values())
    for c in pool[: 3 * finalists]:
        if len(top) >= 2 * finalists:
            break
        contacts = _full_check(_scene(base, folder, c.params)) if target.elastic else {}
        if target.elastic and max(contacts.values(), default=0.0) > 1.0:
            where = max(contacts, key=contacts.get)
            result.finalists.append((c, f"past the yield onset inside the chain: {contacts[where]:.3g}x at the "
                                        f"{where} contact"))  # fmt: skip
            continue
        if contacts:
            c.metrics["contacts"] = contacts
        top.append(c)
    result.timings["full contacts"] = time.perf_counter() - started
    started = time.perf_counter()
    robust = target.robust_amplitude > 0 or target.robust_precompression > 0
    if top and robust:
        grids = [_margin_params(target, c.params) for c in top]
        metrics = evaluate_scenes([scene_data(base, p) for g in grids for p in g])
        size = len(MARGIN_LEVELS) ** 2
        for i, c in enumerate(top):
            result.margins[c.number] = _margin(target, metrics[i * size : (i + 1) * size])
    result.timings["margin"] = time.perf_counter() - started
    ranked = sorted(top, key=lambda c: (-(result.margins[c.number].level if robust else 1.0), -c.peak))
    started = time.perf_counter()
    for c in ranked:
        margin = result.margins.get(c.number)
        if robust and margin.level < 1.0:
            result.finalists.append((c, f"margin only {margin.level:.0%} of the box asked"))
            continue
        scene = _scene(base, folder, c.params)
        verification = verify_scene(target, scene, c) if verify else None
        if verification is not None and not verification.agrees:
            result.finalists.append((c, "verification disagrees: " + "; ".join(verification.reasons)))
            continue
        result.found, result.design, result.margin, result.verification = True, c, margin, verification
        result.finalists.append((c, "chosen"))
        result.scene = _scene(base, folder, c.params, provenance(result))
        break
    result.timings["verification"] = time.perf_counter() - started
    if not result.found:
        result.binding = _binding_after(result, meeting, top, robust)
        if ranked:  # a finalist that passed every contact, with the largest margin: closer than the screen's best
            result.closest = ranked[0]
        if result.closest is not None:
            section = {"closest_candidate": True, **provenance(result, result.closest)}
            result.closest_scene = _scene(base, folder, result.closest.params, section)


def _binding_after(result: DesignResult, meeting: list, top: list, robust: bool) -> str:
    target = result.target
    if not meeting:
        return binding_constraint(target, result.candidates)
    if not top:
        return "elastic: " + "; ".join(f"candidate {c.number} {why}" for c, why in result.finalists[:3])
    if robust and all(result.margins[c.number].level < 1.0 for c in top):
        best = max(top, key=lambda c: result.margins[c.number].level)
        m = result.margins[best.number]
        return (
            f"robustness: the best {train_name(target)} found holds for +-{m.amplitude:.0%} drive amplitude and "
            f"+-{m.precompression:.0%} precompression; +-{target.robust_amplitude:.0%} and "
            f"+-{target.robust_precompression:.0%} were asked"
        )
    return "verification: " + "; ".join(why for _, why in result.finalists if why.startswith("verification"))


def provenance(result: DesignResult, c: Candidate | None = None) -> dict[str, Any]:
    """The scene's `design:` section: target, achieved values, margin, verification, seed, study, version."""
    from ... import __version__

    c = c or result.design
    t = result.target
    section: dict[str, Any] = {
        "target": {k: t.raw[k] for k in ("target", "constraints", "robustness", "search") if k in t.raw},
        "target_file": t.path or None,
        "target_summary": t.describe(),
        "achieved": {
            "locking_order": c.metrics.get("locking_order"),
            "impulse_period": c.metrics.get("impulse_period"),
            "peak_output_velocity": c.peak,
            "band": {"centre": c.metrics.get("band_centre"), "width": c.metrics.get("band_width")},
            "yield_onset_fraction": {k: round(float(v), 4) for k, v in c.metrics.get("contacts", {}).items()},
        },
        "seed": result.seed,
        "study": {
            "url": result.study_url,
            "name": result.study_name,
            "trial": c.number,
            "candidates": len(result.candidates),
        },  # fmt: skip
        "version": __version__,
    }
    axes = getattr(result, "axes", None)
    if axes is not None:  # an exhaustive grid (grid.GridResult): its axes and the cell, instead of a study
        del section["seed"], section["study"]
        section["grid"] = {"levels": result.levels, "cells": result.cells, "cell": c.number,
                           "axes": {k: list(v) for k, v in axes.items()}}  # fmt: skip
    margin = result.margins.get(c.number)
    if margin is not None:
        section["margin"] = {"amplitude": margin.amplitude, "precompression": margin.precompression,
                             "fraction_of_box": margin.level}  # fmt: skip
    if c is result.design and result.verification is not None:
        v = result.verification
        section["verification"] = {"method": v.method, "rtol": v.rtol, "locking_order": v.metrics.get("locking_order"),
                                   "impulse_period": v.metrics.get("impulse_period"),
                                   "peak_output_velocity": v.metrics.get("peak_output_velocity"),
                                   "band": {"centre": v.metrics.get("band_centre"),
                                            "width": v.metrics.get("band_width")},
                                   "yield_onset_fraction": {k: round(float(x), 4) for k, x in v.contacts.items()},
                                   "agrees": v.agrees}  # fmt: skip
    return json.loads(json.dumps(section, default=float))
