"""Open the instruments a lab.yaml names, simulated or real, behind one interface per kind."""

from __future__ import annotations

from typing import TYPE_CHECKING

from .digitizer import Digitizer, KeysightInfiniiVision, SimulatedDigitizer
from .function_generator import FunctionGenerator, SimulatedFunctionGenerator
from .lab import DigitizerConfig, GeneratorConfig, LabConfig
from .visa import InstrumentError, VisaLink, resource_manager

if TYPE_CHECKING:
    from ..physics.scene import Scene


def open_generator(config: GeneratorConfig) -> FunctionGenerator:
    """Connect to the generator and check its identity; nothing else is sent yet."""
    if config.driver == "simulated":
        return SimulatedFunctionGenerator()
    from .agilent33120a import Agilent33120A

    link = VisaLink("function generator", config.address, resource_manager(config.visa_library), config.timeout)
    generator = Agilent33120A(link, config)
    try:
        generator.identify()
    except InstrumentError:
        link.close()
        raise
    return generator


def open_digitizer(config: DigitizerConfig, scene: Scene | None = None) -> Digitizer:
    """Connect to the digitizer and check its identity (the simulated one records `scene`)."""
    if config.driver == "simulated":
        if scene is None:
            raise ValueError("the simulated digitizer needs a scene")
        return SimulatedDigitizer(config, scene)
    link = VisaLink("digitizer", config.address, resource_manager(config.visa_library), config.timeout)
    digitizer = KeysightInfiniiVision(link, config)
    try:
        digitizer.identify()
    except InstrumentError:
        link.close()
        raise
    return digitizer


def query_identities(lab: LabConfig) -> list[tuple[str, str, str]]:
    """The wiring check: (instrument, address, *IDN? answer or the fault) for each instrument; sends only *IDN?."""
    rows = []
    from .agilent33120a import Agilent33120A

    for kind, config, driver_class in (
        ("function generator", lab.function_generator, Agilent33120A),
        ("digitizer", lab.digitizer, KeysightInfiniiVision),
    ):
        if config is None or config.driver == "simulated":
            continue
        try:
            link = VisaLink(kind, config.address, resource_manager(config.visa_library), config.timeout)
        except InstrumentError as exc:
            rows.append((kind, config.address, f"FAULT {exc.reason}"))
            continue
        try:
            rows.append((kind, config.address, driver_class(link, config).identify()))
        except InstrumentError as exc:
            rows.append((kind, config.address, f"FAULT {exc.command}: {exc.reason}"))
        finally:
            link.close()
    return rows
