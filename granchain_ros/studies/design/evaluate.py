"""One round of candidates: scenes in one `simulate_batch` call, measured against a target.

`evaluate_scenes` runs in this process or on a Dask worker (module level, picklable). The search's
elastic screen (and the margin grid's) reads every contact from the batch: each contact's largest
overlap at the output samples (`BatchOutput.peak_overlap`), the same samples a full run's
`full_contacts` reads. The finalists are still checked on full runs and the verification run checks
every contact again, on another method.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from ...physics.contact import chain_constants, flat_contact_modulus
from ...physics.materials import YIELD_ONSET
from ...physics.scene import Scene, scene_from_dict

if TYPE_CHECKING:
    from ...analysis.spectrum import Spectrum


def _pressure_excess(modulus: float, radius: float, delta: float, materials: tuple) -> float:
    """Peak Hertz pressure of a contact over the lowest onset of yield of its materials (1: at the onset)."""
    if delta <= 0:
        return 0.0
    pressure = 2.0 * modulus / math.pi * math.sqrt(delta / radius)
    onsets = [YIELD_ONSET * m.yield_strength for m in materials if m.yield_strength is not None]
    return pressure / min(onsets) if onsets else 0.0


def contact_excess(scene: Scene, peaks: dict[str, float]) -> dict[str, float]:
    """{contact: peak pressure / onset of yield} for the peak overlaps [m] given (horn, sphere, wall)."""
    r, sphere = scene.radius, scene.sphere_material
    laws = {
        "horn": (flat_contact_modulus(sphere, scene.horn_material), r, (sphere, scene.horn_material)),
        "sphere": (sphere.plane_modulus / 2.0, r / 2.0, (sphere,)),
        "wall": (flat_contact_modulus(sphere, scene.wall_material), r, (sphere, scene.wall_material)),
    }
    return {name: _pressure_excess(*laws[name][:2], delta, laws[name][2]) for name, delta in peaks.items()}


def _integral(v: np.ndarray, dt: float) -> np.ndarray:
    u = np.zeros_like(v)
    u[1:] = np.cumsum(0.5 * (v[1:] + v[:-1])) * dt
    return u


def peak_contacts(scene: Scene, peak_overlap: np.ndarray) -> dict:
    """Every contact's excess over the yield onset from each contact's largest overlap (N+1, horn contact first:
    `BatchOutput.peak_overlap`); the sphere contacts as one, the most loaded, as `full_contacts` gives them."""
    peaks = {"horn": float(peak_overlap[0]), "wall": float(peak_overlap[-1])}
    if scene.spheres > 1:
        peaks["sphere"] = float(np.max(peak_overlap[1:-1]))
    return contact_excess(scene, peaks)


def screen_contacts(scene: Scene, t: np.ndarray, horn_v: np.ndarray, first_v: np.ndarray, last_v: np.ndarray) -> dict:
    """Horn and wall contacts' excess over the yield onset from the three channels alone (tip, sphere 1, sphere N
    velocities, integrated; and the sphere contact of a 2-sphere chain): for outputs that lack each contact's
    largest overlap."""
    d0 = chain_constants(scene).static_overlap
    dt = float(t[1] - t[0]) if len(t) > 1 else 0.0
    horn = float(np.max(d0[0] + _integral(horn_v, dt) - _integral(first_v, dt)))
    wall = float(np.max(d0[-1] + _integral(last_v, dt)))
    peaks = {"horn": horn, "wall": wall}
    if scene.spheres == 2:  # the one interior contact is between the two channels kept
        peaks["sphere"] = float(np.max(d0[1] + _integral(first_v, dt) - _integral(last_v, dt)))
    return contact_excess(scene, peaks)


def full_contacts(scene: Scene, u: np.ndarray, horn_u: np.ndarray) -> dict:
    """Every contact's excess over the yield onset from a full run (u: T x N, horn_u: T)."""
    d0 = chain_constants(scene).static_overlap
    horn = float(np.max(d0[0] + horn_u - u[:, 0]))
    wall = float(np.max(d0[-1] + u[:, -1]))
    inner = float(np.max(d0[None, 1:-1] + u[:, :-1] - u[:, 1:])) if scene.spheres > 1 else 0.0
    peaks = {"horn": horn, "wall": wall} | ({"sphere": inner} if scene.spheres > 1 else {})
    return contact_excess(scene, peaks)


def measure(scene: Scene, t: np.ndarray, horn_v: np.ndarray, first_v: np.ndarray, output: np.ndarray,
            peak_overlap: np.ndarray | None = None, spectrum: Spectrum | None = None) -> dict:  # fmt: skip
    """The numbers a target is checked on: `run_metrics`', the largest impulse's band (`band_centre`, `band_width`
    [Hz], None without a train: analysis/band.py) and the contacts' excess over the yield onset (every contact
    when `peak_overlap` is given, else the horn and wall ones from the channels); `spectrum`: the output's, when
    computed with the batch's (`batch_spectra`)."""
    from ...analysis.band import impulse_band
    from ...analysis.metrics import run_metrics

    m = run_metrics(scene, scene.output_rate, horn_v, first_v, output, spectrum)
    band = impulse_band(output, scene.output_rate)
    m["band_centre"] = band.centre if band else None
    m["band_width"] = band.width if band else None
    if peak_overlap is not None:
        m["contacts"] = peak_contacts(scene, peak_overlap)
    else:
        m["contacts"] = screen_contacts(scene, t, horn_v, first_v, output)
    return m


def evaluate_scenes(scene_dicts: list[dict[str, Any]], numba_threads: int | None = None) -> list[dict]:
    """Measure each scene (its keys as written): one `simulate_batch` call; a failure is {"error": ...}."""
    import numba

    from ...analysis.metrics import batch_spectra
    from ...physics.batch import simulate_batch

    if numba_threads is not None:
        numba.set_num_threads(max(1, min(numba_threads, numba.config.NUMBA_NUM_THREADS)))
    scenes = [scene_from_dict(d) for d in scene_dicts]
    results = simulate_batch(scenes)
    spectra = batch_spectra(scenes, [r.output for r in results], numba.get_num_threads())
    out = []
    for scene, r, spectrum in zip(scenes, results, spectra, strict=True):
        if not r.finite:
            out.append({"error": "the state became non-finite"})
            continue
        try:
            out.append(_plain(measure(scene, r.t, r.horn_v, r.first_v, r.output, r.peak_overlap, spectrum)))
        except (ValueError, FloatingPointError) as exc:
            out.append({"error": f"analysis failed: {exc}"})
    return out


def _plain(m: dict) -> dict:
    """JSON-able numbers (Optuna's user attributes)."""
    clean: dict[str, Any] = {}
    for k, v in m.items():
        if isinstance(v, dict):
            clean[k] = _plain(v)
        elif isinstance(v, (np.integer,)):
            clean[k] = int(v)
        elif isinstance(v, (np.floating, float)):
            clean[k] = float(v) if math.isfinite(v) else None
        else:
            clean[k] = v
    return clean
