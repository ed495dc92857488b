"""The rig as a table: which nodes a run needs for its source, and with which parameters.

`granchain run` (nodes/graph.py) starts what this module describes, and the shipped launch files
(nodes/rig_launch.py writes them) express the same description, one process per node. A run's
nodes are

- the source of the vibrometer topics (`source_rig`), upstream first:
  sim: function_generator -> horn -> chain -> vibrometer; instruments: the lab's function generator
  behind function_generator, its digitizer behind vibrometer (no horn, no chain); file: file_source;
  replay: replay;
- the spectrum of the whole record (`spectrum_node`), once the source says how long it is;
- what a run adds: the recorder (`recorder_node`), the visualiser (`visualiser_node`), the twin
  (`twin_node`).

`node_parameters` is what the simulated rig's nodes are given for a scene (what a params file for
the graph would hold); every default comes from the scene or from the node's declaration.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from rclpy.context import Context
from rclpy.node import Node
from rclpy.parameter import Parameter

from ..instruments.lab import LabConfig, section_yaml
from ..physics.scene import EFFECT_DEFAULTS, Scene
from ..physics.simulate import BLOCK_STEPS
from .chain import ChainNode
from .function_generator import FunctionGeneratorNode
from .horn import HornNode
from .recorder import RecorderNode
from .sources import FileSourceNode, ReplayNode
from .spectrum import SpectrumNode
from .twin import TwinNode
from .vibrometer import CHANNELS, VibrometerNode, channel_topic
from .visualiser import VisualiserNode


def vibrometer_samples(scene: Scene) -> tuple[int, float]:
    """(samples per channel, sample rate [Hz]) the vibrometer produces for a whole run."""
    chain_samples = scene.time_grid().samples
    rate = scene.vibrometer.sample_rate or scene.output_rate
    decimation = int(round(scene.output_rate / rate))
    return -(-chain_samples // decimation), scene.output_rate / decimation


def node_parameters(scene: Scene) -> dict[str, list[Parameter]]:
    """Parameters of each node of the simulated rig for a scene (what a params file for the graph would hold)."""
    v = scene.vibrometer
    samples, rate = vibrometer_samples(scene)
    resonant = scene.has("horn_resonance")
    return {
        "function_generator": [
            Parameter("frequency", value=scene.drive.frequency),
            Parameter("cycles", value=scene.drive.cycles),
            Parameter("amplitude", value=scene.drive.amplitude),
            Parameter("fire_at", value=-1.0),  # fired by run_graph once the graph is connected
        ],
        "horn": [
            Parameter("resonance", value=resonant),
            Parameter("q_factor", value=scene.q_factor if resonant else EFFECT_DEFAULTS["horn.q_factor"]),
            Parameter("resonance_frequency", value=scene.resonance_frequency),
            Parameter("time_step", value=scene.time_grid().dt),
            Parameter("block_steps", value=BLOCK_STEPS),
            Parameter("duration", value=scene.duration),
            *_measured_horn(scene),
        ],
        "chain": [Parameter("scene_yaml", value=scene.to_yaml())],
        "vibrometer": [  # an effect the scene does not list is the parameter's "off" (0, false)
            Parameter("sample_rate", value=v.sample_rate or 0.0),
            Parameter("bandwidth", value=v.bandwidth or 0.0),
            Parameter("noise", value=v.noise_floor is not None),
            Parameter("noise_floor", value=v.noise_floor or 0.0),
            Parameter("seed", value=v.seed),
            Parameter("range", value=v.range or EFFECT_DEFAULTS["vibrometer.range"]),
            Parameter("bits", value=v.bits or 0),
        ],
        "spectrum": [
            Parameter("window", value=samples / rate),
            Parameter("drive_frequency", value=scene.drive.frequency),
        ],
    }


def _measured_horn(scene: Scene) -> list[Parameter]:
    """The horn's parameters for a measured drive (horn.drive.measured): the tip is that record, as samples."""
    if scene.measured is None:
        return []
    return [Parameter("publish", value="samples"), Parameter("measured", value=scene.measured.path),
            Parameter("sensitivity", value=float(scene.measured.sensitivity or 0.0))]  # fmt: skip


@dataclass
class RigNode:
    """One node of a run: its name (as docs/nodes.md and the launch files name it), its class, its parameters.

    `managed`: the run takes it through its lifecycle transitions (it is started with autostart
    false); `instrument`: it is on a real instrument, so a fault of its stops the run; `options`:
    the class's other keyword arguments.
    """

    name: str
    node: Callable[..., Node]
    parameters: list[Parameter]
    managed: bool = False
    instrument: bool = False
    options: dict[str, Any] = field(default_factory=dict)

    def build(self, context: Context, private: bool) -> Node:
        """The node, in `context` (private: with none of the interfaces only other processes use)."""
        overrides = self.parameters + ([Parameter("autostart", value=False)] if self.managed else [])
        return self.node(context=context, private=private, parameter_overrides=overrides, **self.options)


@dataclass(frozen=True)
class Expected:
    """What the collector waits for: `samples` per channel at `rate` [Hz] on each of `channels`."""

    samples: int
    rate: float | None
    channels: list[str]


@dataclass
class SourceRig:
    """The nodes that feed the vibrometer topics (upstream first) and how long a record they make.

    `expected` is known once the nodes are built (a file or a session says so itself): it is given
    them by name.
    """

    nodes: list[RigNode]
    expected: Callable[[Mapping[str, Node]], Expected]


def source_rig(
    scene: Scene,
    source: tuple[str, str] | None = None,
    sensitivity: float | None = None,
    instruments: LabConfig | None = None,
) -> SourceRig:
    """The source of a run: the simulated rig, the lab's instruments, a vibrometer export or a session.

    `source` ("file", PATH) or ("replay", SESSION) replaces the rig by a file or a recorded session
    on the same topics; `instruments` puts the lab's function generator behind function_generator
    and its digitizer behind vibrometer (which then replaces horn, chain and virtual vibrometer).
    """
    digitizer = instruments.digitizer if instruments is not None else None
    if digitizer is not None and source is not None:
        raise ValueError("a digitizer in the lab file and a source cannot both feed the vibrometer topics")
    if source is None:
        return _driven_rig(scene, instruments)
    if source[0] == "file":
        return _file_rig(scene, source[1], sensitivity)
    if source[0] == "replay":
        return _replay_rig(source[1])
    raise ValueError(f"unknown source {source[0]!r}: file or replay")


def _driven_rig(scene: Scene, instruments: LabConfig | None) -> SourceRig:
    """A drive (the function generator, simulated or the lab's) and what it drives: the simulated horn, chain and
    vibrometer, or the lab's digitizer."""
    params = node_parameters(scene)
    lab_fg = instruments.function_generator if instruments is not None else None
    lab_dig = instruments.digitizer if instruments is not None else None
    generator = params["function_generator"]
    if lab_fg is not None:
        generator = generator + [Parameter("backend", value="visa"),
                                 Parameter("instrument_yaml", value=section_yaml(lab_fg))]  # fmt: skip
    nodes = [
        RigNode("function_generator", FunctionGeneratorNode, generator, managed=True, instrument=lab_fg is not None)
    ]
    if lab_dig is not None:
        nodes.append(RigNode("vibrometer", VibrometerNode, [
            Parameter("backend", value="visa"), Parameter("instrument_yaml", value=section_yaml(lab_dig)),
            Parameter("scene_yaml", value=scene.to_yaml()), Parameter("records", value=1),
            Parameter("output_target", value=f"sphere_{scene.spheres}")], managed=True, instrument=True))  # fmt: skip
        return SourceRig(nodes, lambda built: Expected(lab_dig.points, lab_dig.sample_rate, list(lab_dig.channels)))
    nodes += [
        RigNode("horn", HornNode, params["horn"]),
        RigNode("chain", ChainNode, params["chain"]),
        RigNode("vibrometer", VibrometerNode, params["vibrometer"], managed=True),
    ]
    return SourceRig(nodes, lambda built: Expected(*vibrometer_samples(scene), list(CHANNELS)))


def _file_rig(scene: Scene, path: str, sensitivity: float | None) -> SourceRig:
    node = RigNode("file_source", FileSourceNode, [
        Parameter("path", value=path), Parameter("sensitivity", value=float(sensitivity or 0.0)),
        Parameter("output_target", value=f"sphere_{scene.spheres}")])  # fmt: skip

    def expected(built: Mapping[str, Node]) -> Expected:
        export = built["file_source"].export
        return Expected(export.samples, export.sample_rate, list(export.channels))

    return SourceRig([node], expected)


def _replay_rig(path: str) -> SourceRig:
    node = RigNode("replay", ReplayNode, [Parameter("path", value=path), Parameter("rate", value=0.0)],
                   options={"topics": [channel_topic(c) for c in CHANNELS], "log_skipped": False})  # fmt: skip

    def expected(built: Mapping[str, Node]) -> Expected:
        replay = built["replay"]
        samples = replay.channel_samples()
        if not samples:
            from ..base.errors import FileError

            raise FileError(f"{path}: holds no vibrometer channel to replay (vibrometer/input/velocity, "
                            "vibrometer/output/velocity)")  # fmt: skip
        channels = list(samples)
        # The spectrum covers the whole replayed record.
        return Expected(min(samples.values()), replay.sample_rate(channels[-1]), channels)

    return SourceRig([node], expected)


def spectrum_node(scene: Scene, expected: Expected) -> RigNode:
    """The spectrum node: one spectrum of the whole record."""
    params = node_parameters(scene)["spectrum"]
    if expected.rate is not None:
        window = Parameter("window", value=expected.samples / expected.rate)
        params = [window if p.name == "window" else p for p in params]
    return RigNode("spectrum", SpectrumNode, params)


def recorder_node(
    path: str, scene_yaml: str, overwrite: bool = False, topics: Sequence[str] = (), compression: str = "none"
) -> RigNode:
    """The recorder: the topics a lab keeps (or `topics`) into the session at `path`."""
    extra = [Parameter("topics", value=list(topics))] if topics else []
    return RigNode("recorder", RecorderNode, [
        Parameter("path", value=str(path)), Parameter("scene_yaml", value=scene_yaml),
        Parameter("overwrite", value=bool(overwrite)), Parameter("compression", value=compression),
        *extra])  # fmt: skip


def visualiser_node(rerun: Mapping[str, Any]) -> RigNode:
    """The visualiser with its parameters (rrd, spawn, connect, exaggeration)."""
    return RigNode("visualiser", VisualiserNode, [Parameter(k, value=v) for k, v in rerun.items()])


def twin_node(twin: Scene, parameters: Mapping[str, Any] | None = None) -> RigNode:
    """The live twin of `twin` (a verlet scene), driven by the input channel; `parameters`: its others (assimilate,
    members, block, seed, output_noise, input_noise: nodes/twin.py)."""
    others = [Parameter(k, value=v) for k, v in (parameters or {}).items()]
    return RigNode("twin", TwinNode, [Parameter("scene_yaml", value=twin.to_yaml()), *others])
