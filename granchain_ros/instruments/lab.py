"""lab.yaml: which real instruments stand in for the simulated ones, where they are, and their safety limits.

Every key is checked before anything is sent to an instrument; an error names the dotted
key, the value and what is allowed (`LabError`). Units are SI, except the generator's
amplitudes, which are volts peak-to-peak at its output (as its front panel shows them).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Any, Mapping

import yaml

from ..base import validation
from ..base.errors import LabError
from .visa import check_library

number = partial(validation.number, error=LabError)
whole_number = partial(validation.whole_number, error=LabError)

GENERATOR_DRIVERS = ("agilent_33120a", "simulated")
DIGITIZER_DRIVERS = ("keysight_infiniivision", "simulated")


@dataclass(frozen=True)
class GeneratorLimits:
    """What the generator may be asked for; a burst outside these is refused before anything is sent."""

    max_amplitude: float = 1.0  # Vpp at the generator output
    min_frequency: float = 50.0e3  # Hz
    max_frequency: float = 100.0e3  # Hz
    max_cycles: int = 1000


@dataclass(frozen=True)
class GeneratorConfig:
    driver: str = "agilent_33120a"
    address: str = ""
    timeout: float = 2.0  # s, every VISA read
    load: str = "50"  # output termination: "50" (ohm) or "INF"
    #: Tip displacement amplitude per volt of generator amplitude [m/V] (power amplifier + horn,
    #: calibrated on the rig): a burst of tip amplitude A is driven at 2 A / horn_gain Vpp.
    horn_gain: float = 1.0e-6
    limits: GeneratorLimits = field(default_factory=GeneratorLimits)
    visa_library: str = ""


@dataclass(frozen=True)
class DigitizerChannel:
    channel: int  # the scope's analogue input, 1..4
    sensitivity: float  # (m/s)/V of the vibrometer's velocity output
    volts_per_division: float = 0.2  # V/div (8 divisions full scale)


@dataclass(frozen=True)
class DigitizerConfig:
    driver: str = "keysight_infiniivision"
    address: str = ""
    timeout: float = 5.0  # s, every VISA read (a long record takes a while to transfer)
    acquisition_timeout: float = 10.0  # s from arming to a finished acquisition
    sample_rate: float = 2.0e6  # Hz
    points: int = 2000  # samples per channel and acquisition
    trigger_level: float = 1.0  # V on the external trigger input (the generator's SYNC output)
    channels: Mapping[str, DigitizerChannel] = field(default_factory=dict)  # "input"/"output" -> channel
    visa_library: str = ""

    @property
    def record_length(self) -> float:
        """Seconds per acquisition."""
        return self.points / self.sample_rate


@dataclass(frozen=True)
class LabConfig:
    function_generator: GeneratorConfig | None = None
    digitizer: DigitizerConfig | None = None
    path: str = ""


def _mapping(value: Any, key: str) -> dict:
    if not isinstance(value, dict):
        raise LabError(key, value, "must be a mapping of keys to values")
    return value


def _unknown(section: dict, allowed: tuple[str, ...], prefix: str) -> None:
    for key in section:
        if key not in allowed:
            raise LabError(f"{prefix}{key}", section[key], f"unknown key; known keys: {', '.join(allowed)}")


def _text(value: Any, key: str) -> str:
    if not isinstance(value, str) or not value.strip():
        raise LabError(key, value, "must be a non-empty string")
    return value.strip()


#: A VISA alias (a name the VISA library's configuration maps to an address).
_ALIAS = re.compile(r"[A-Za-z_][A-Za-z0-9_.\-]*")


def _address(value: Any, key: str) -> str:
    """A VISA resource address (GPIB0::10::INSTR, USB0::...::INSTR, TCPIP0::host::INSTR, ...) or a VISA alias."""
    from pyvisa import rname

    text = _text(value, key)
    if "::" not in text and _ALIAS.fullmatch(text):
        return text
    try:
        rname.parse_resource_name(text)
    except rname.InvalidResourceName as exc:
        reason = str(exc).removeprefix(f"Could not parse {text}: ").strip() or "not a VISA resource name"
        examples = "GPIB0::10::INSTR, USB0::0x0957::0x0407::SERIAL::INSTR or TCPIP0::192.168.1.10::inst0::INSTR"
        raise LabError(key, text, f"is not a VISA address ({reason}); for example {examples}") from None
    return text


def _choice(value: Any, key: str, allowed: tuple[str, ...]) -> str:
    if value not in allowed:
        raise LabError(key, value, f"must be one of {', '.join(allowed)}")
    return value


def _generator(raw: dict, library: str) -> GeneratorConfig:
    p = "function_generator."
    _unknown(raw, ("driver", "address", "timeout", "load", "horn_gain", "limits"), p)
    driver = _choice(raw.get("driver", "agilent_33120a"), p + "driver", GENERATOR_DRIVERS)
    address = _address(raw.get("address"), p + "address") if driver != "simulated" else str(raw.get("address", ""))
    load = str(raw.get("load", "50")).upper()
    if load not in ("50", "INF"):
        raise LabError(p + "load", raw.get("load"), "must be 50 (ohm) or INF (high impedance)")
    lim = _mapping(raw.get("limits", {}), p + "limits")
    _unknown(lim, ("max_amplitude", "min_frequency", "max_frequency", "max_cycles"), p + "limits.")
    # The 33120A's own range: 50 mVpp..10 Vpp into 50 ohm, twice that into high impedance.
    top = 10.0 if load == "50" else 20.0
    limits = GeneratorLimits(
        max_amplitude=number(lim.get("max_amplitude", 1.0), p + "limits.max_amplitude", "Vpp", 0.0, top),
        min_frequency=number(lim.get("min_frequency", 50.0e3), p + "limits.min_frequency", "Hz", 0.0, 15.0e6),
        max_frequency=number(lim.get("max_frequency", 100.0e3), p + "limits.max_frequency", "Hz", 0.0, 15.0e6),
        max_cycles=whole_number(lim.get("max_cycles", 1000), p + "limits.max_cycles", 1, 50000),
    )
    if limits.min_frequency > limits.max_frequency:
        raise LabError(p + "limits.min_frequency", limits.min_frequency,
                         f"must not exceed limits.max_frequency = {limits.max_frequency:g} Hz")  # fmt: skip
    return GeneratorConfig(
        driver=driver,
        address=address,
        timeout=number(raw.get("timeout", 2.0), p + "timeout", "s", 0.0, 600.0),
        load=load,
        horn_gain=number(raw.get("horn_gain", 1.0e-6), p + "horn_gain", "m/V", 0.0, 1.0),
        limits=limits,
        visa_library=library,
    )


def _digitizer(raw: dict, library: str) -> DigitizerConfig:
    p = "digitizer."
    keys = ("driver", "address", "timeout", "acquisition_timeout", "sample_rate", "points", "trigger_level", "channels")
    _unknown(raw, keys, p)
    driver = _choice(raw.get("driver", "keysight_infiniivision"), p + "driver", DIGITIZER_DRIVERS)
    address = _address(raw.get("address"), p + "address") if driver != "simulated" else str(raw.get("address", ""))
    chans = _mapping(raw.get("channels"), p + "channels")
    if not chans:
        raise LabError(p + "channels", chans, "must name at least the output channel")
    channels: dict[str, DigitizerChannel] = {}
    for name, spec in chans.items():
        q = f"{p}channels.{name}"
        _choice(name, q, ("input", "output"))
        spec = _mapping(spec, q)
        _unknown(spec, ("channel", "sensitivity", "volts_per_division"), q + ".")
        channels[name] = DigitizerChannel(
            channel=whole_number(spec.get("channel"), q + ".channel", 1, 4),
            sensitivity=number(spec.get("sensitivity"), q + ".sensitivity", "(m/s)/V", 0.0, 1.0e4),
            volts_per_division=number(spec.get("volts_per_division", 0.2), q + ".volts_per_division", "V", 0.0, 100.0),
        )
    if "output" not in channels:
        raise LabError(p + "channels", sorted(channels), "must include output (the last sphere)")
    used = [c.channel for c in channels.values()]
    if len(set(used)) != len(used):
        raise LabError(p + "channels", used, "input and output must be different scope channels")
    return DigitizerConfig(
        driver=driver,
        address=address,
        timeout=number(raw.get("timeout", 5.0), p + "timeout", "s", 0.0, 600.0),
        acquisition_timeout=number(raw.get("acquisition_timeout", 10.0), p + "acquisition_timeout", "s", 0.0, 3600.0),
        sample_rate=number(raw.get("sample_rate", 2.0e6), p + "sample_rate", "Hz", 0.0, 1.0e11),
        points=whole_number(raw.get("points", 2000), p + "points", 16, 8_000_000),
        trigger_level=number(raw.get("trigger_level", 1.0), p + "trigger_level", "V", -100.0, 100.0),
        channels=channels,
        visa_library=library,
    )


LAB_KEYS = ("visa_library", "function_generator", "digitizer")


def parse_lab(data: Any, path: str = "") -> LabConfig:
    """A checked `LabConfig` from parsed YAML."""
    if not isinstance(data, dict):  # not a lab file: named, its content not quoted
        raise LabError(f"{path or 'lab'}: holds a {type(data).__name__}, not lab.yaml (a mapping of keys to values)")
    raw = data
    if raw and not any(key in LAB_KEYS for key in raw):  # not a lab file at all: named, its content not quoted
        raise LabError(f"{path or 'lab'}: is not lab.yaml (none of its keys is {', '.join(LAB_KEYS)})")
    _unknown(raw, ("visa_library", "function_generator", "digitizer"), "")
    library = raw.get("visa_library", "") or ""
    if not isinstance(library, str):
        raise LabError(
            "visa_library", library, 'must be a string ("" : the default VISA; @py : pyvisa-py; @ivi; FILE.yaml@sim)'
        )
    folder = str(Path(path).parent) if path else None
    library = check_library(library, folder)  # checked before anything reads or loads it (a bare name: its file)
    if library not in ("@sim", "@py", "@ivi", "") and path:  # a path relative to lab.yaml, like every other in it
        if library.endswith("@sim"):
            library = f"{(Path(folder) / library[: -len('@sim')]).resolve()}@sim"
        elif "/" in library or "\\" in library:
            library = str((Path(folder) / library).resolve())
    gen = raw.get("function_generator")
    dig = raw.get("digitizer")
    if gen is None and dig is None:
        raise LabError("lab", sorted(raw), "must name a function_generator, a digitizer, or both")
    return LabConfig(
        function_generator=_generator(_mapping(gen, "function_generator"), library) if gen is not None else None,
        digitizer=_digitizer(_mapping(dig, "digitizer"), library) if dig is not None else None,
        path=path,
    )


def load_lab(path: str | Path) -> LabConfig:
    """Read and check a lab.yaml."""
    data = validation.read_yaml_file(path, "--instruments", error=LabError)
    try:
        return parse_lab(data, str(path))
    except LabError as exc:  # name the file, as a reader with several lab files needs
        if exc.value is None and not exc.allowed:
            raise LabError(f"{path}: {exc.key}") from None
        raise LabError(f"{path}: {exc.key}", exc.value, exc.allowed) from None


def section_yaml(config: GeneratorConfig | DigitizerConfig) -> str:
    """One instrument's checked configuration as YAML (a node parameter: `instrument_yaml`)."""
    from dataclasses import asdict

    return yaml.safe_dump(asdict(config), sort_keys=False)


def _section(text: str, address: str) -> tuple[dict, str]:
    """An `instrument_yaml` parameter as (keys, VISA library), its address replaced by `address` when given."""
    raw = dict(yaml.safe_load(text) or {})
    if address:
        raw["address"] = address
    return raw, check_library(raw.pop("visa_library", "") or "")  # a node's instrument_yaml is checked the same way


def generator_from_yaml(text: str, address: str = "") -> GeneratorConfig:
    """The generator's checked configuration from a node's `instrument_yaml` (and `resource`) parameter."""
    return _generator(*_section(text, address))


def digitizer_from_yaml(text: str, address: str = "") -> DigitizerConfig:
    """The digitizer's checked configuration from a node's `instrument_yaml` (and `resource`) parameter."""
    return _digitizer(*_section(text, address))


def drive_amplitude(tip_amplitude: float, config: GeneratorConfig) -> float:
    """Generator amplitude [Vpp] for a tip displacement amplitude [m]: 2 A / horn_gain."""
    return 2.0 * tip_amplitude / config.horn_gain


def check_burst(frequency: float, cycles: int, vpp: float, config: GeneratorConfig) -> None:
    """Refuse a burst outside the configured limits (LabError naming the limit); nothing is sent before this."""
    lim = config.limits
    if not math.isfinite(vpp) or vpp > lim.max_amplitude:
        raise LabError("amplitude", f"{vpp:.4g} Vpp",
                         f"above function_generator.limits.max_amplitude = {lim.max_amplitude:g} Vpp "
                         f"(horn_gain {config.horn_gain:g} m/V); nothing was sent")  # fmt: skip
    if vpp < 0.05 * (1 if config.load == "50" else 2):
        raise LabError("amplitude", f"{vpp:.4g} Vpp", "below the 33120A's minimum of 50 mVpp (into 50 ohm)")
    if not lim.min_frequency <= frequency <= lim.max_frequency:
        raise LabError("frequency", frequency, f"outside function_generator.limits "
                         f"[{lim.min_frequency:g}, {lim.max_frequency:g}] Hz; nothing was sent")  # fmt: skip
    if cycles > lim.max_cycles:
        raise LabError("cycles", cycles, f"above function_generator.limits.max_cycles = {lim.max_cycles}")
