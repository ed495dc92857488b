"""Scenes: the problem a simulation solves, read from YAML and checked key by key.

A scene describes the rig (chain, horn, wall), the effects the simulation is asked to
include, the drive, the duration and the output grid (one sample every `output_interval`
seconds). The integrator is not part of the problem: a scene file's `solver:` section is
read into a `Solver` (physics.solver) that the scene keeps as `default_solver`, the one
`simulate` uses when it is given none. The output interval is `solver.dt x output.every`
of the file. Every number is in SI units. Every error names the dotted key, the offending
value and what is allowed (`SceneError`).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from ..base.errors import InputError, SceneError
from ..base.text_files import read_text
from ..base.validation import number as _number
from ..base.validation import whole_number as _integer
from ..base.yaml_input import MAX_BYTES, dump_yaml, load_yaml
from .drive import Horn, ToneBurst
from .materials import MATERIALS, Material
from .measured import MeasuredDrive, SampledDrive
from .solver import ADAPTIVE_METHODS, Solver, TimeGrid, solver_from_dict, time_grid

#: Effects a scene can call for, and the scene keys that belong to each.
EFFECTS: dict[str, tuple[str, ...]] = {
    "contact_damping": ("damping",),
    "precompression": ("precompression",),
    "horn_resonance": ("horn.q_factor", "horn.resonance_frequency"),
    # Contact effects beyond the paper (docs/scenes.md, "Contact effects beyond the paper").
    "nontensile_damping": (),  # the contact force never pulls: max(k delta^1.5 + lambda dv, 0)
    "plasticity": (),  # Thornton's elastic-perfectly plastic contacts; yield strengths are material keys
    "holder_friction": ("holder.drag", "holder.friction", "holder.slip_velocity"),
    # Instrument effects of the virtual laser vibrometer (they never touch the chain kernel).
    "vibrometer_sampling": ("vibrometer.sample_rate",),
    "vibrometer_bandwidth": ("vibrometer.bandwidth",),
    "vibrometer_noise": ("vibrometer.noise_floor", "vibrometer.seed"),
    "vibrometer_quantisation": ("vibrometer.range", "vibrometer.bits"),
}

#: Values used when an effect is listed but its key is not given (the paper's numbers).
EFFECT_DEFAULTS: dict[str, float] = {
    "damping": 0.32,  # N s/m, Sec. III A
    "precompression": 0.012,  # N, Sec. III B
    "horn.q_factor": 40.0,  # 1
    "holder.drag": 0.0,  # N s/m (holder_friction needs a drag or a friction above 0)
    "holder.friction": 0.0,  # N
    "holder.slip_velocity": 1.0e-4,  # m/s: the vibrometer's noise floor, 3-4 orders below the chain's speeds
    "vibrometer.sample_rate": 10.0e6,  # Hz, a digitiser behind the vibrometer's analogue output
    "vibrometer.bandwidth": 1.5e6,  # Hz, analogue low-pass of the velocity decoder
    "vibrometer.noise_floor": 1.0e-4,  # m/s rms over the bandwidth
    "vibrometer.seed": 0,
    "vibrometer.range": 2.0,  # m/s full scale (+/-)
    "vibrometer.bits": 12,
}


def yaml_load(text: str) -> Any:
    """Parse scene YAML text strictly (`granchain_ros.base.yaml_input`); a refusal is a `SceneError`."""
    return load_yaml(text, "scene YAML", SceneError)


_TOP_KEYS = (
    "name",
    "description",
    "chain",
    "horn",
    "wall",
    "precompression",
    "damping",
    "holder",
    "effects",
    "solver",
    "duration",
    "output",
    "vibrometer",
    "calibration",  # provenance of a calibrated scene (granchain calibrate); read, kept, its window checked
    "design",  # provenance of a designed scene (granchain design); read, kept, not checked
)


@dataclass(frozen=True)
class VibrometerSettings:
    """The virtual vibrometer's instrument effects; a None field is an effect the scene does not call for."""

    sample_rate: float | None = None  # Hz; None: the chain's output rate
    bandwidth: float | None = None  # Hz, 2nd-order Butterworth low-pass
    noise_floor: float | None = None  # m/s rms, white over the sample band
    seed: int = 0
    range: float | None = None  # m/s, full scale +/- range
    bits: int | None = None


@dataclass(frozen=True)
class Scene:
    """A fully validated scene. Build it with `load_scene` or `scene_from_dict`."""

    name: str
    spheres: int
    radius: float  # m
    sphere_material: Material
    horn_material: Material
    wall_material: Material
    drive: ToneBurst
    effects: frozenset[str]
    precompression: float  # N (0 without the precompression effect)
    damping: float  # N s/m (0 without the contact_damping effect)
    q_factor: float  # 1 (inf without horn_resonance)
    resonance_frequency: float  # Hz
    duration: float  # s
    output_interval: float  # s between output samples (solver.dt x output.every of the file)
    vibrometer: VibrometerSettings = field(default_factory=lambda: VibrometerSettings())
    drive_start: float = 0.0  # s, when the model drive's burst starts (horn.drive.start)
    #: The measured tip velocity that drives the chain instead of the model (horn.drive.measured); None: the model.
    measured: MeasuredDrive | None = None
    holder_drag: float = 0.0  # N s/m, viscous drag of the holder on each sphere (0 without holder_friction)
    holder_friction: float = 0.0  # N, Coulomb friction of the holder on each sphere (0 without holder_friction)
    slip_velocity: float = 1.0e-4  # m/s, v_r of the regularised Coulomb force F_c tanh(v / v_r)
    #: The solver the scene file asks for; `simulate` uses it when given none. Not part of the problem.
    default_solver: Solver = field(default_factory=Solver, compare=False)
    raw: Mapping[str, Any] = field(repr=False, compare=False, default_factory=dict)

    @property
    def output_rate(self) -> float:
        """Sample rate of the decimated output [Hz]."""
        return 1.0 / self.output_interval

    def has(self, effect: str) -> bool:
        """True when the scene calls for `effect`."""
        return effect in self.effects

    def horn(self) -> Horn:
        """The horn this scene drives the chain with (resonant only when it lists `horn_resonance`)."""
        if self.has("horn_resonance"):
            return Horn(self.drive, self.q_factor, self.resonance_frequency)
        return Horn(self.drive)

    def drive_schedule(self) -> np.ndarray:
        """The model drive as a schedule (`drive.Horn.schedule`): this scene's horn, its burst at `drive_start`."""
        return self.horn().schedule(self.drive_start)

    @property
    def sampled_drive(self) -> SampledDrive | None:
        """The measured drive's samples (None for the model drive); a record not yet read is a SceneError."""
        if self.measured is None:
            return None
        if self.measured.samples is None:
            raise SceneError("horn.drive.measured", self.measured.path, "the record has not been read "
                             "(granchain_ros.io.records.with_measured_drive reads it)")  # fmt: skip
        return self.measured.samples

    def with_samples(self, samples: SampledDrive) -> Scene:
        """The scene with its measured drive's samples, checked against the drive frequency and the duration.

        The burst the analysis sees (`drive`) keeps the frequency; its amplitude becomes the one
        whose tone burst has the record's peak velocity, its cycles the periods the record covers.
        """
        if self.measured is None:
            raise SceneError("horn.drive.measured", None, "is not set: the scene has the model drive")
        f = self.drive.frequency
        samples.check(f, self.duration, self.default_solver.dt)
        burst = ToneBurst(f, max(1, round(samples.covered * f)), samples.peak_velocity() / (2.0 * math.pi * f))
        return replace(self, drive=burst, measured=replace(self.measured, samples=samples))

    def driven_by(self, samples: SampledDrive) -> Scene:
        """The scene with its model drive replaced by the measured tip velocity `samples` (the record is the tip,
        so horn_resonance and its keys go; the drive frequency stays for the analysis)."""
        data = copy.deepcopy(dict(self.raw))
        data["effects"] = [e for e in data.get("effects", []) if e != "horn_resonance"]
        data["horn"].pop("q_factor", None)
        data["horn"].pop("resonance_frequency", None)
        data["horn"]["drive"] = {"measured": samples.source, "frequency": self.drive.frequency}
        return scene_from_dict(data).with_samples(samples)

    def time_grid(self, solver: Solver | None = None) -> TimeGrid:
        """Steps and output samples of this scene integrated by `solver` (default: the file's), checked."""
        return time_grid(self.duration, self.output_interval, solver or self.default_solver)

    def replaced(self, overrides: Mapping[str, Any]) -> Scene:
        """The scene with dotted-key overrides (``{"duration": 1e-4}``), checked again."""
        data = copy.deepcopy(dict(self.raw))
        for key, value in overrides.items():
            set_dotted(data, key, value)
        scene = scene_from_dict(data)
        if scene.measured is not None and self.measured is not None and self.measured.samples is not None:
            if scene.measured == self.measured:  # the same record: it is not read again
                return scene.with_samples(self.measured.samples)
        return scene

    def to_yaml(self, solver: Solver | None = None) -> str:
        """The scene as a scene file (validated keys, defaults filled in) with `solver` (default: the file's)."""
        raw = dict(self.raw)
        if solver is not None and solver != self.default_solver:
            raw["solver"] = solver.to_dict()
            raw["output"] = {**raw.get("output", {}), "every": self.time_grid(solver).every}
        return dump_yaml(raw)


# --------------------------------------------------------------------------- loading


def builtin_scenes() -> list[str]:
    """Names of the scenes shipped with granchain."""
    folder = resources.files("granchain_ros") / "scenes"
    return sorted(p.name[: -len(".yaml")] for p in folder.iterdir() if p.name.endswith(".yaml"))


def _read_yaml(text: str, where: str) -> dict[str, Any]:
    data = load_yaml(text, where, SceneError)
    if data is None:
        raise SceneError(f"{where}: the scene is empty; it needs at least chain, horn and wall")
    if not isinstance(data, dict):
        raise SceneError(f"{where}: holds a {type(data).__name__}, not a scene (a mapping of keys to values)")
    if data and not any(key in _TOP_KEYS for key in data):  # not a scene at all: named, its content not quoted
        raise SceneError(f"{where}: is not a scene file (none of its keys is a scene key: {', '.join(_TOP_KEYS)})")
    return data


def load_scene(path_or_name: str | Path, overrides: Mapping[str, Any] | None = None) -> Scene:
    """Load a built-in scene by name (`paper-6`) or a YAML file, apply dotted-key overrides, validate.

    `overrides` maps dotted keys to values, for example ``{"chain.spheres": 7}``.
    """
    data = scene_source(path_or_name)
    for key, value in (overrides or {}).items():
        set_dotted(data, key, value)
    folder = None if str(path_or_name) in builtin_scenes() else Path(path_or_name).parent
    return scene_from_dict(data, folder)


def scene_source(path_or_name: str | Path) -> dict[str, Any]:
    """The scene's keys as written (a built-in by name, or a YAML file), not yet checked; `name` filled in."""
    name = str(path_or_name)
    if name in builtin_scenes():
        text = (resources.files("granchain_ros") / "scenes" / f"{name}.yaml").read_text()
        default_name, where = name, f"built-in scene {name}"
    else:
        path = Path(name)
        if not path.is_file():
            raise SceneError(
                "scene", name, f"is neither a built-in scene ({', '.join(builtin_scenes())}) nor a readable file"
            )
        text = read_text(path, SceneError, MAX_BYTES)
        default_name, where = path.stem, name
    data = _read_yaml(text, where)
    data.setdefault("name", default_name)
    return data


def set_dotted(data: dict[str, Any], key: str, value: Any) -> None:
    """Set `data[a][b][c] = value` for key "a.b.c", creating mappings on the way."""
    parts = key.split(".")
    if not key or any(not p for p in parts):
        raise SceneError(key, value, "an override key is a dotted scene key such as chain.spheres")
    node = data
    for i, part in enumerate(parts[:-1]):
        child = node.get(part)
        if child is None:
            child = node[part] = {}
        if not isinstance(child, dict):
            raise SceneError(".".join(parts[: i + 1]), child, "is a value, not a section; cannot set keys inside it")
        node = child
    node[parts[-1]] = value


def parse_override(text: str) -> tuple[str, Any]:
    """Parse a command-line `KEY=VALUE`; the value is read as YAML (numbers, lists, strings)."""
    if "=" not in text:
        raise SceneError("--set", text, "must look like KEY=VALUE, for example chain.spheres=7")
    key, _, value = text.partition("=")
    parsed = load_yaml(value, "--set", SceneError, key=key.strip(), invalid_as_text=True) if value.strip() else None
    return key.strip(), parsed


# --------------------------------------------------------------------------- validation


def _section(data: Mapping[str, Any], key: str, allowed: tuple[str, ...], required: bool = True) -> dict[str, Any]:
    value = data.get(key.rsplit(".", 1)[-1])
    if value is None:
        if required:
            raise SceneError(key, None, f"is required: a mapping with keys {', '.join(allowed)}")
        return {}
    if not isinstance(value, dict):
        raise SceneError(key, value, f"must be a mapping with keys {', '.join(allowed)}")
    for sub in value:
        if sub not in allowed:
            raise SceneError(f"{key}.{sub}", value[sub], f"is not a known key; {key} takes {', '.join(allowed)}")
    return value


def _material(section: Mapping[str, Any], key: str, need_density: bool) -> Material:
    """A named material, optionally with some constants overridden, or fully explicit constants."""
    name = section.get("material")
    if name is not None:
        if not isinstance(name, str) or name not in MATERIALS:
            raise SceneError(f"{key}.material", name, f"must be one of {', '.join(sorted(MATERIALS))}")
        base = MATERIALS[name]
        density, modulus, ratio = base.density, base.youngs_modulus, base.poisson_ratio
    else:
        needed = ("density", "youngs_modulus", "poisson_ratio") if need_density else ("youngs_modulus", "poisson_ratio")
        missing = [k for k in needed if section.get(k) is None]
        if missing:
            raise SceneError(
                f"{key}.{missing[0]}",
                None,
                f"is required when {key}.material is not given (one of {', '.join(sorted(MATERIALS))})",
            )
        name, density, modulus, ratio = "custom", math.nan, math.nan, math.nan
    if section.get("density") is not None:
        density = _number(section["density"], f"{key}.density", "kg/m^3", 0.0, 1.0e5)
    if section.get("youngs_modulus") is not None:
        modulus = _number(section["youngs_modulus"], f"{key}.youngs_modulus", "Pa", 0.0, 1.0e13)
    if section.get("poisson_ratio") is not None:
        ratio = _number(section["poisson_ratio"], f"{key}.poisson_ratio", "", -1.0, 0.5)
        if ratio >= 0.5:
            raise SceneError(f"{key}.poisson_ratio", section["poisson_ratio"], "must lie in (-1, 0.5)")
    strength = MATERIALS[name].yield_strength if name in MATERIALS else None
    if section.get("yield_strength") is not None:
        strength = _number(section["yield_strength"], f"{key}.yield_strength", "Pa", 0.0, 1.0e12)
    return Material(name, density, modulus, ratio, strength)


def check_vibrometer(
    settings: VibrometerSettings, chain_rate: float, prefix: str = "vibrometer.", error: type[InputError] = SceneError
) -> VibrometerSettings:
    """The settings checked against the chain's output rate [Hz] (the one place this is checked).

    The sample rate must divide the chain's rate by a whole number (it is snapped to exactly
    chain_rate / m) and the bandwidth must lie below half the chain's rate. Keys are named
    `prefix` + field (``vibrometer.sample_rate`` in a scene, ``sample_rate`` for the node).
    """
    if settings.sample_rate is not None:
        rate = settings.sample_rate
        ratio = chain_rate / rate
        if ratio < 1.0 - 1e-9 or abs(ratio - round(ratio)) > 1e-9 * ratio:
            raise error(
                f"{prefix}sample_rate",
                rate,
                f"must divide the chain's output rate {chain_rate:g} Hz (1 / (solver.dt * output.every)) "
                "by a whole number",
            )
        settings = replace(settings, sample_rate=chain_rate / round(ratio))
    if settings.bandwidth is not None and not settings.bandwidth < chain_rate / 2:
        raise error(
            f"{prefix}bandwidth",
            settings.bandwidth,
            f"must be below half the chain's output rate, {chain_rate / 2:g} Hz",
        )
    return settings


def _vibrometer(effects: frozenset[str], given: Mapping[str, Any], chain_rate: float) -> VibrometerSettings:
    def value(key: str) -> Any:
        return given.get(key) if given.get(key) is not None else EFFECT_DEFAULTS[key]

    settings: dict[str, Any] = {}
    if "vibrometer_sampling" in effects:
        settings["sample_rate"] = _number(value("vibrometer.sample_rate"), "vibrometer.sample_rate", "Hz", 0.0, 1.0e15)
    if "vibrometer_bandwidth" in effects:
        settings["bandwidth"] = _number(value("vibrometer.bandwidth"), "vibrometer.bandwidth", "Hz", 0.0, 1.0e15)
    if "vibrometer_noise" in effects:
        settings["noise_floor"] = _number(
            value("vibrometer.noise_floor"), "vibrometer.noise_floor", "m/s", 0.0, 1.0e3, low_open=False
        )
        settings["seed"] = _integer(value("vibrometer.seed"), "vibrometer.seed", 0, 2**63 - 1)
    if "vibrometer_quantisation" in effects:
        settings["range"] = _number(value("vibrometer.range"), "vibrometer.range", "m/s", 0.0, 1.0e4)
        settings["bits"] = _integer(value("vibrometer.bits"), "vibrometer.bits", 1, 32)
    return check_vibrometer(VibrometerSettings(**settings), chain_rate)


def scene_from_dict(data: Mapping[str, Any], folder: str | Path | None = None) -> Scene:
    """Validate a scene mapping (as read from YAML) and return the `Scene`.

    A relative `horn.drive.measured` path is relative to `folder` (the scene file's; None: the
    current folder); the scene keeps it absolute. Its samples are read by io.records.
    """
    if not isinstance(data, Mapping):
        raise SceneError("scene", data, "a scene must be a mapping of keys to values")
    data = copy.deepcopy(dict(data))
    for key in data:
        if key not in _TOP_KEYS:
            raise SceneError(str(key), data[key], f"is not a known scene key; known keys: {', '.join(_TOP_KEYS)}")
    name = data.get("name", "scene")
    if not isinstance(name, str) or not name.strip():
        raise SceneError("name", name, "must be a non-empty string")
    effects_raw = _effect_list(data)  # effects first: they decide which other keys may be given
    effects = frozenset(effects_raw)
    sections = _sections(data)
    given = _effect_keys_given(data, sections, effects)
    chain, horn, wall, drive = sections["chain"], sections["horn"], sections["wall"], sections["horn.drive"]
    spheres = _integer(chain.get("spheres"), "chain.spheres", 1, 100_000)
    radius = _number(chain.get("radius"), "chain.radius", "m", 0.0, 1.0)
    sphere_material = _material(chain, "chain", need_density=True)
    horn_material = _material(horn, "horn", need_density=False)
    wall_material = _material(wall, "wall", need_density=False)
    frequency = _number(drive.get("frequency"), "horn.drive.frequency", "Hz", 0.0, 1.0e9)
    measured = _measured(drive, effects, folder)
    if measured is None:
        cycles = _integer(drive.get("cycles"), "horn.drive.cycles", 1, 10_000_000)
        amplitude = _number(drive.get("amplitude"), "horn.drive.amplitude", "m", 0.0, radius, low_open=False)
        start = _number(drive.get("start", 0.0), "horn.drive.start", "s", 0.0, 10.0, low_open=False)
    else:
        cycles, amplitude, start = 1, 0.0, 0.0  # the record's, once read (Scene.with_samples)
    values = _effect_values(given, effects, frequency, sections["holder"])
    default_solver = solver_from_dict(sections["solver"])
    if measured is not None and default_solver.method != "verlet":
        raise SceneError("solver.method", default_solver.method, "a measured drive (horn.drive.measured) is "
                         "integrated with verlet, which takes the tip at its steps")  # fmt: skip
    dt = default_solver.dt
    duration = _number(data.get("duration"), "duration", "s", 0.0, 10.0)
    if duration < dt:
        raise SceneError("duration", data.get("duration"), f"must be at least one step (solver.dt = {dt:g} s)")
    every = _integer(sections["output"].get("every", 1), "output.every", 1, 10_000_000)
    output_interval = dt * every
    vibrometer_settings = _vibrometer(effects, given, 1.0 / output_interval)
    raw = _recorded(data, effects_raw, default_solver, every, measured, values, vibrometer_settings)
    return Scene(
        name=name,
        spheres=spheres,
        radius=radius,
        sphere_material=sphere_material,
        horn_material=horn_material,
        wall_material=wall_material,
        drive=ToneBurst(frequency, cycles, amplitude),
        effects=effects,
        duration=duration,
        output_interval=output_interval,
        vibrometer=vibrometer_settings,
        drive_start=start,
        measured=measured,
        default_solver=default_solver,
        raw=raw,
        **values,
    )


def _effect_list(data: dict) -> list[str]:
    """The scene's `effects`, checked: a list of known effects, each once."""
    effects_raw = data.get("effects", [])
    if effects_raw is None:
        effects_raw = []
    if not isinstance(effects_raw, list):
        raise SceneError("effects", effects_raw, f"must be a list drawn from {', '.join(EFFECTS)}")
    for effect in effects_raw:
        if not isinstance(effect, str) or effect not in EFFECTS:
            raise SceneError("effects", effect, f"is not a known effect; known effects: {', '.join(EFFECTS)}")
    if len(set(effects_raw)) != len(effects_raw):
        raise SceneError("effects", effects_raw, "lists an effect twice")
    return effects_raw


def _sections(data: dict) -> dict[str, dict]:
    """The scene's sections, each checked for its keys (`_section`), by their dotted names."""
    chain = _section(
        data, "chain", ("spheres", "radius", "material", "density", "youngs_modulus", "poisson_ratio", "yield_strength")
    )
    horn = _section(
        data,
        "horn",
        ("material", "youngs_modulus", "poisson_ratio", "yield_strength", "drive", "q_factor", "resonance_frequency"),
    )
    wall = _section(data, "wall", ("material", "youngs_modulus", "poisson_ratio", "yield_strength"))
    holder = _section(data, "holder", ("drag", "friction", "slip_velocity"), required=False)
    drive = _section(horn, "horn.drive", ("frequency", "cycles", "amplitude", "start", "measured", "sensitivity"))
    solver = _section(data, "solver", ("method", "dt", "rtol", "accuracy", "damping_velocity"), required=False)
    output = _section(data, "output", ("every",), required=False)
    vibrometer = _section(
        data, "vibrometer", ("sample_rate", "bandwidth", "noise_floor", "seed", "range", "bits"), required=False
    )
    return {"chain": chain, "horn": horn, "wall": wall, "holder": holder, "horn.drive": drive, "solver": solver,
            "output": output, "vibrometer": vibrometer}  # fmt: skip


def _effect_keys_given(data: dict, sections: dict[str, dict], effects: frozenset[str]) -> dict[str, Any]:
    """The values given for the effects' keys; a value for an effect the scene does not list is an error, never
    silently ignored."""
    horn, holder, vibrometer = sections["horn"], sections["holder"], sections["vibrometer"]
    given = {
        "damping": data.get("damping"),
        "precompression": data.get("precompression"),
        "horn.q_factor": horn.get("q_factor"),
        "horn.resonance_frequency": horn.get("resonance_frequency"),
        **{f"holder.{k}": v for k, v in holder.items()},
        **{f"vibrometer.{k}": v for k, v in vibrometer.items()},
    }
    for effect, keys in EFFECTS.items():
        for key in keys:
            if given.get(key) is not None and effect not in effects:
                raise SceneError(key, given[key], f"belongs to the effect {effect}; add {effect} to effects to use it")
    return given


def _effect_values(given: dict[str, Any], effects: frozenset[str], frequency: float, holder: dict) -> dict[str, float]:
    """The effects' constants of the `Scene` (damping, precompression, the horn's Q and resonance, the holder's):
    checked, with the defaults of the effects listed and 0 (or none) for those not listed."""

    def effect_value(key: str, effect: str, unit: str, low: float, high: float, low_open: bool) -> float:
        if effect not in effects:
            return 0.0
        value = given[key] if given.get(key) is not None else EFFECT_DEFAULTS[key]
        return _number(value, key, unit, low, high, low_open=low_open)

    damping = effect_value("damping", "contact_damping", "N s/m", 0.0, 1.0e6, low_open=False)
    precompression = effect_value("precompression", "precompression", "N", 0.0, 1.0e6, low_open=True)
    if "horn_resonance" in effects:
        q_factor = effect_value("horn.q_factor", "horn_resonance", "", 0.5, 1.0e9, low_open=True)
        resonance = given["horn.resonance_frequency"]
        resonance_frequency = (
            frequency if resonance is None else _number(resonance, "horn.resonance_frequency", "Hz", 0.0, 1.0e9)
        )
    else:
        q_factor, resonance_frequency = math.inf, frequency
    holder_drag = effect_value("holder.drag", "holder_friction", "N s/m", 0.0, 1.0e6, low_open=False)
    holder_friction = effect_value("holder.friction", "holder_friction", "N", 0.0, 1.0e6, low_open=False)
    slip_velocity = EFFECT_DEFAULTS["holder.slip_velocity"]
    if "holder_friction" in effects:
        slip_velocity = effect_value("holder.slip_velocity", "holder_friction", "m/s", 0.0, 1.0e3, low_open=True)
        if holder_drag == 0.0 and holder_friction == 0.0:
            raise SceneError("holder", holder or None,
                             "holder_friction needs holder.drag [N s/m] or holder.friction [N] above 0")  # fmt: skip
    return {"damping": damping, "precompression": precompression, "q_factor": q_factor,
            "resonance_frequency": resonance_frequency, "holder_drag": holder_drag, "holder_friction": holder_friction,
            "slip_velocity": slip_velocity}  # fmt: skip


def _recorded(data: dict, effects_raw: list[str], default_solver: Solver, every: int, measured: Any,  # noqa: ANN401
              values: dict[str, float], vibrometer_settings: Any) -> dict:  # noqa: ANN401  # fmt: skip
    """What was validated, with defaults filled in, as a scene mapping: a saved scene reproduces the run."""
    effects = frozenset(effects_raw)
    raw = copy.deepcopy(data)
    raw["effects"] = list(effects_raw)
    raw.setdefault("solver", {}).update({"method": default_solver.method, "dt": default_solver.dt})
    if default_solver.method in ADAPTIVE_METHODS:
        raw["solver"]["rtol"] = default_solver.rtol
    if default_solver.half_step:
        raw["solver"]["damping_velocity"] = default_solver.damping_velocity
    raw.setdefault("output", {})["every"] = every
    if measured is not None:
        raw["horn"]["drive"]["measured"] = measured.path
    if data.get("calibration") is not None and not isinstance(data["calibration"], dict):
        raise SceneError("calibration", data["calibration"], "is the provenance granchain calibrate writes: a mapping")
    if (raw.get("calibration") or {}).get("window") is not None:  # the twin's summaries read it: a number of seconds
        raw["calibration"]["window"] = _number(raw["calibration"]["window"], "calibration.window", "s", 0.0)
    if data.get("design") is not None and not isinstance(data["design"], dict):
        raise SceneError("design", data["design"], "is the provenance granchain design writes: a mapping")
    if "contact_damping" in effects:
        raw["damping"] = values["damping"]
    if "precompression" in effects:
        raw["precompression"] = values["precompression"]
    if "horn_resonance" in effects:
        raw["horn"]["q_factor"] = values["q_factor"]
    if "holder_friction" in effects:
        raw["holder"] = {"drag": values["holder_drag"], "friction": values["holder_friction"],
                         "slip_velocity": values["slip_velocity"]}  # fmt: skip
    for effect, keys in EFFECTS.items():
        if effect.startswith("vibrometer_") and effect in effects:
            for key in keys:
                raw.setdefault("vibrometer", {})[key.split(".", 1)[1]] = getattr(vibrometer_settings, key.split(".")[1])
    return raw


#: Keys of horn.drive that only the model drive (the tone burst) has.
MODEL_DRIVE_KEYS = ("cycles", "amplitude", "start")


def _measured(drive: Mapping[str, Any], effects: frozenset[str], folder: str | Path | None) -> MeasuredDrive | None:
    """horn.drive.measured (and sensitivity), checked; None for the model drive."""
    path = drive.get("measured")
    if path is None:
        if drive.get("sensitivity") is not None:
            raise SceneError("horn.drive.sensitivity", drive["sensitivity"], "goes with horn.drive.measured (a "
                             "record of volts)")  # fmt: skip
        return None
    if not isinstance(path, str) or not path.strip():
        raise SceneError("horn.drive.measured", path, "must be the path of a record (an export or a session) with "
                         "an input channel")  # fmt: skip
    for key in MODEL_DRIVE_KEYS:
        if drive.get(key) is not None:
            raise SceneError(f"horn.drive.{key}", drive[key], "belongs to the model drive (a tone burst); a measured "
                             "drive takes measured, frequency and sensitivity")  # fmt: skip
    if "horn_resonance" in effects:
        raise SceneError("effects", "horn_resonance", "shapes the model drive; a measured drive is the tip's motion "
                         "itself: remove horn_resonance (and its keys)")  # fmt: skip
    sensitivity = None
    if drive.get("sensitivity") is not None:
        sensitivity = _number(drive["sensitivity"], "horn.drive.sensitivity", "(m/s)/V", 0.0, 1.0e6)
    resolved = Path(path).expanduser()
    if not resolved.is_absolute():
        resolved = Path(folder or ".") / resolved
    return MeasuredDrive(str(resolved.resolve()), sensitivity)
