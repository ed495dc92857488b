"""twin node: the simulated chain driven by the rig's measured input channel, and its departure from the rig.

It subscribes to `vibrometer/input/velocity` (whatever feeds it: the simulated vibrometer, a
file source, a replay, the digitizer), drives its own chain with it block by block
(`physics.measured.DriveStream`: the same cubic and the same numbers as `granchain simulate`
on a scene with that record as `horn.drive.measured`), and publishes the last sphere's
velocity on `twin/output/velocity` (WaveformBlock, source simulated) and measured - twin
on `twin/residual` (at the measured output channel's rate, once both are there). Names are
relative to the rig's namespace. The twin's t = 0 is the first input sample (the tip at rest
there); it steps while the samples so far determine the tip (two samples ahead), up to its
scene's duration.

With `assimilate` (granchain run --twin C.yaml --assimilate) the twin is an ensemble Kalman filter
(analysis/assimilation.py, docs/twin.md "Assimilation"): its members are driven by the input
channel and corrected by the measured output block by block; it publishes, at the measured output's
rate, the forecast (the ensemble mean before the update that uses the sample) on
`twin/output/velocity`, measured - forecast on `twin/residual`, the normalised innovation on
`twin/innovation` and the ensemble's spread of the output on `twin/spread`; its diagnostics go WARN
when the change detector says the rig no longer behaves as the scene.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from granchain_msgs.msg import WaveformBlock

from ..analysis.assimilation import AssimilationSettings, EnsembleTwin, TwinSamples
from ..analysis.calibration.data import noise_floor
from ..base.errors import SceneError
from ..base.numbers import plus_minus
from ..physics import Block, ChainStepper
from ..physics.measured import MIN_SAMPLES_PER_PERIOD, DriveStream
from ..physics.scene import Scene, scene_from_dict, yaml_load
from ..physics.stability import check_step
from .common import ERROR, OK, WARN, GranchainNode, reader_qos, spin_node, stream_qos
from .convert import from_field, seconds, stamp, to_field
from .parameters import Changes, NodeParameters, Others, param
from .vibrometer import channel_topic

TWIN_OUTPUT_TOPIC = "twin/output/velocity"
RESIDUAL_TOPIC = "twin/residual"
INNOVATION_TOPIC = "twin/innovation"  # the assimilating twin's normalised innovation (dimensionless)
SPREAD_TOPIC = "twin/spread"  # its ensemble's standard deviation of the output [m/s]
#: What the twin publishes: its `published` key -> topic.
TWIN_PUBLISHED = {"output": TWIN_OUTPUT_TOPIC, "residual": RESIDUAL_TOPIC, "innovation": INNOVATION_TOPIC,
                  "spread": SPREAD_TOPIC}  # fmt: skip
#: Samples of a channel the assimilating twin estimates its noise floor from when not given.
NOISE_SAMPLES = 1024
#: The assimilating twin feeds its ensemble this many samples of each channel at a time, checking between slices
#: whether the run is stopping (`stop_event`): a file source's whole record arrives as one block, and 300 us of it
#: at 256 members is 10 s of work that Ctrl-C would otherwise wait for (64 samples: 0.2-1 s at 256 members). The
#: numbers do not depend on the slicing.
FEED_SLICE = 64


def twin_scene(scene_yaml: str) -> Scene:
    """The twin's scene from its YAML: a verlet scene whose chain is the twin's (its drive is the input channel)."""
    scene = scene_from_dict(yaml_load(scene_yaml))
    if scene.default_solver.method != "verlet":
        raise SceneError("solver.method", scene.default_solver.method, "the twin steps with verlet")
    check_step(scene)
    return scene


def _check_scene_yaml(value: str, others: Others) -> str:
    if value:
        twin_scene(value)
    return value


def twin_metadata(scene: Scene, parameters: dict[str, Any] | None = None) -> dict[str, str]:
    """The session's record of the twin (metadata `granchain_twin`): its scene as it ran (with the calibration
    section, the provenance) and a one-line summary of what it is."""
    calibration = scene.raw.get("calibration") or {}
    parameters = dict(parameters or {})
    how = (f"assimilating ({parameters.get('members', 32)} members, update every {parameters.get('block', 5)} "
           "samples)" if parameters.get("assimilate") else "open loop")  # fmt: skip
    if calibration:
        fitted = ", ".join(f"{k} = {plus_minus(v.get('value'), v.get('sigma'))}"
                           for k, v in (calibration.get("fitted") or {}).items() if isinstance(v, dict))  # fmt: skip
        window = calibration.get("window")
        span = f"window {window * 1e6:.1f} us" if window else "no window recorded"
        origin = (f"calibrated from {calibration.get('source', '?')} (sha256 {str(calibration.get('sha256', '?'))[:12]}"
                  f", {span}: {fitted})")  # fmt: skip
    else:
        origin = "not calibrated (no calibration section)"
    return {"summary": f"{scene.name}, {origin}, {how}", "scene": scene.to_yaml(),
            "parameters": yaml_dump_parameters(parameters)}  # fmt: skip


def yaml_dump_parameters(parameters: dict[str, Any]) -> str:
    import yaml

    return yaml.safe_dump(parameters, sort_keys=True)


class TwinParameters(NodeParameters):
    """The twin node's parameter (docs/nodes.md shows it)."""

    scene_yaml: str = param(
        "",
        "the twin's scene as YAML text (a calibrated scene, or the rig's); its chain is driven by the input channel",
        changes=Changes.UNTIL_RUN,
        allowed="a scene that loads, solver verlet",
        check=_check_scene_yaml,
    )
    assimilate: bool = param(False, "an ensemble Kalman filter keeps the twin on the measured output",
                             changes=Changes.UNTIL_RUN)  # fmt: skip
    members: int = param(32, "ensemble members (with assimilate)", "", 4, 1024, changes=Changes.UNTIL_RUN)
    block: int = param(5, "measured output samples per update (with assimilate)", "", 1, 1000,
                       changes=Changes.UNTIL_RUN)  # fmt: skip
    seed: int = param(0, "seed of the members' drive noise (with assimilate)", "", 0, 2**63 - 1,
                      changes=Changes.UNTIL_RUN)  # fmt: skip
    output_noise: float = param(0.0, f"the output channel's noise floor; 0: estimated from its first {NOISE_SAMPLES} "
                                "samples (with assimilate)", "m/s", 0.0, 1.0e3, changes=Changes.UNTIL_RUN)  # fmt: skip
    input_noise: float = param(0.0, f"the input channel's noise floor; 0: estimated from its first {NOISE_SAMPLES} "
                               "samples (with assimilate)", "m/s", 0.0, 1.0e3, changes=Changes.UNTIL_RUN)  # fmt: skip


PARAMETERS = TwinParameters.table


#: The parameters only the assimilating twin reads.
ENSEMBLE_PARAMETERS = ("members", "block", "seed", "output_noise", "input_noise")


class TwinNode(GranchainNode):
    """The live twin; its parameter is `PARAMETERS` (the table in docs/nodes.md)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("twin", sim_time=False, **kwargs)
        self.params = self.declare_params(TwinParameters)
        ignored = sorted(set(self.given_parameters()) & set(ENSEMBLE_PARAMETERS)) if not self.params.assimilate else []
        if ignored:  # as an unknown parameter is: a WARN line, not silence
            self.get_logger().warning(f"{', '.join(ignored)} ignored: {'they go' if len(ignored) > 1 else 'it goes'} "
                                      "with assimilate (the open-loop twin has no ensemble)")  # fmt: skip
        text = self.params.scene_yaml
        if not text:
            raise SceneError("scene_yaml", "", "the twin needs its scene (granchain run --twin [CALIBRATED.yaml])")
        self.scene = twin_scene(text)
        self.stepper = ChainStepper(self.scene)
        self.dt = self.stepper.grid.dt
        self.stream: DriveStream | None = None
        self.start = 0.0  # s, stamp of the first input sample (the twin's t = 0)
        self._expected = {"input": 0, "output": 0}
        self.twin_output: list[np.ndarray] = []  # m/s, the last sphere at the twin's output rate
        self.twin_samples = 0
        self.measured: list[np.ndarray] = []  # m/s, the measured output channel
        self.measured_samples = 0
        self.measured_rate = 0.0  # Hz
        self.input_rate = 0.0  # Hz
        self.measured_offset = 0  # measured output samples before the twin's t = 0 (not compared)
        self.residual_done = 0  # residual samples published up to (index from the twin's t = 0)
        self.residual_count = 0  # residual samples published
        self.residual_sum2 = 0.0  # m^2/s^2, sum of residual^2 published
        self.output_sum2 = 0.0  # m^2/s^2, sum of measured output^2 at those samples
        self.done = False
        self.residuals: list[np.ndarray] = []  # m/s, the residual published, in order (the run's summary)
        self.flagged_at: float | None = None  # s from the twin's t = 0, where the change flag rose (assimilate)
        self.ensemble: EnsembleTwin | None = None
        self._held = {"input": [], "output": []}  # samples held until the noise floors are estimated (assimilate)
        self.stop_event: Any = None  # a threading.Event set when the run stops (nodes/graph.py): feeding stops there
        self._sequence = {key: 0 for key in TWIN_PUBLISHED}
        self._pubs = {key: self.create_publisher(WaveformBlock, topic, stream_qos())
                      for key, topic in TWIN_PUBLISHED.items()}  # fmt: skip
        self.create_subscription(WaveformBlock, channel_topic("input"), self._on_input, reader_qos())
        self.create_subscription(WaveformBlock, channel_topic("output"), self._on_output, reader_qos())
        kind = f", assimilating ({self.params.members} members)" if self.params.assimilate else ""
        self.report(OK, f"ready: {self.scene.name}, {self.scene.spheres} spheres, {self.stepper.grid.steps} steps"
                    f"{kind}")  # fmt: skip

    @property
    def published(self) -> dict[str, int]:
        """Blocks published so far on each of `TWIN_PUBLISHED`'s topics, by its key."""
        return dict(self._sequence)

    @property
    def residual(self) -> np.ndarray:
        """The residual published so far [m/s], from the twin's t = 0 (open loop: measured - twin; assimilating:
        measured - forecast), at the measured output's rate."""
        return np.concatenate(self.residuals) if self.residuals else np.zeros(0)

    def done_with(self, input_blocks: int, output_blocks: int) -> bool:
        """Whether the twin has taken `input_blocks` input and `output_blocks` output blocks (or has stopped)."""
        return self.done or (self._expected["input"] >= input_blocks and self._expected["output"] >= output_blocks)

    @property
    def residual_rms(self) -> float:
        """rms of measured - twin over the residual published so far [m/s] (NaN before any)."""
        return math.sqrt(self.residual_sum2 / self.residual_count) if self.residual_count else math.nan

    @property
    def output_rms(self) -> float:
        """rms of the measured output over the same samples [m/s]."""
        return math.sqrt(self.output_sum2 / self.residual_count) if self.residual_count else math.nan

    def _continues(self, channel: str, msg: WaveformBlock) -> bool:
        if msg.sequence != self._expected[channel]:
            self.report(ERROR, f"vibrometer/{channel}/velocity block {msg.sequence} does not continue block "
                        f"{self._expected[channel] - 1}: the twin stops")  # fmt: skip
            self.done = True
            return False
        self._expected[channel] += 1
        return True

    def _on_input(self, msg: WaveformBlock) -> None:
        if self.done or not self._continues("input", msg):
            return
        if self.stream is None:
            per_period = msg.sample_rate / self.scene.drive.frequency
            if not per_period >= MIN_SAMPLES_PER_PERIOD:
                self.report(ERROR, f"the input channel has {per_period:.3g} samples per drive period at "
                            f"{msg.sample_rate:g} Hz; the twin needs at least {MIN_SAMPLES_PER_PERIOD}")  # fmt: skip
                self.done = True
                return
            self.begin_run()
            self.stream = DriveStream(msg.sample_rate)
            self.start = seconds(msg.header.stamp)
            self.input_rate = msg.sample_rate
        if self.params.assimilate:
            self._assimilate(from_field(msg.samples).copy(), None)
            return
        self.stream.extend(from_field(msg.samples))
        try:
            self._step()
        except Exception as exc:  # a non-finite state: report, stay up
            self.report(ERROR, f"the twin stopped at step {self.stepper.step}: {exc}")
            self.done = True
            return
        self._publish_residual()

    def _step(self) -> None:
        """Take every step the input so far determines, up to the scene's duration; publish the output."""
        ready = min(self.stream.ready_steps(self.dt), self.stepper.grid.steps + 1)
        pieces = []
        if not self.stepper.started and ready > 0:
            u0, v0 = self.stream.tip_steps(self.dt, 0, 1)
            pieces.append(self.stepper.start(u0[0], v0[0]))
        first = self.stepper.step + 1
        if self.stepper.started and ready > first:
            pieces.append(self.stepper.advance(*self.stream.tip_steps(self.dt, first, ready - first)))
        if pieces:
            block = Block.concatenate(pieces, self.scene.spheres)
            if len(block):
                self._publish_output(block.v[:, -1].copy())
        if self.stepper.step >= self.stepper.grid.steps:
            self.done = True
            self.report(OK, "done", simulated_time=self.stepper.time, residual_rms=self.residual_rms)

    def _publish_output(self, velocity: np.ndarray) -> None:
        msg = WaveformBlock(sequence=self._sequence["output"], sample_rate=self.scene.output_rate,
                            quantity="velocity", unit="m/s", source=WaveformBlock.SOURCE_SIMULATED,
                            target=f"sphere_{self.scene.spheres}", samples=to_field(velocity))  # fmt: skip
        msg.header.stamp = stamp(self.start + self.twin_samples * self.scene.output_interval)
        msg.header.frame_id = msg.target
        self._pubs["output"].publish(msg)
        self._sequence["output"] += 1
        self.twin_output.append(velocity)
        self.twin_samples += len(velocity)

    def _on_output(self, msg: WaveformBlock) -> None:
        if not self._continues("output", msg):
            return
        if not self.measured_rate:
            self.measured_rate = msg.sample_rate
            ratio = self.scene.output_rate / msg.sample_rate
            if abs(ratio - round(ratio)) > 1e-9 * ratio or round(ratio) < 1:
                self.report(ERROR, f"the measured output ({msg.sample_rate:g} Hz) is not the twin's output rate "
                            f"({self.scene.output_rate:g} Hz) divided by a whole number: no residual")  # fmt: skip
                return
            self._first_output = seconds(msg.header.stamp)
        if self.params.assimilate:
            self._assimilate(None, from_field(msg.samples).copy())
            return
        self.measured.append(from_field(msg.samples).copy())
        self.measured_samples += len(msg.samples)
        self._publish_residual()

    def _publish_residual(self) -> None:
        """measured - twin at the measured output's samples both cover (the twin's output decimated, never
        interpolated: every k-th sample, k = twin rate / measured rate)."""
        if not self.measured_rate or self.stream is None or not self.twin_samples:
            return
        k = round(self.scene.output_rate / self.measured_rate)
        offset = round((self.start - self._first_output) * self.measured_rate)  # measured samples before t = 0
        first = max(self.residual_done, -offset)
        last = min(self.measured_samples - offset, (self.twin_samples - 1) // k + 1)
        if last <= first:
            return
        measured = np.concatenate(self.measured)
        twin = np.concatenate(self.twin_output)
        self.measured, self.twin_output = [measured], [twin]
        j = np.arange(first, last)
        residual = measured[j + offset] - twin[j * k]
        self.residual_count += len(residual)
        self.residual_sum2 += float(residual @ residual)
        self.output_sum2 += float(measured[j + offset] @ measured[j + offset])
        msg = WaveformBlock(sequence=self._sequence["residual"], sample_rate=self.measured_rate, quantity="velocity",
                            unit="m/s", source=WaveformBlock.SOURCE_SIMULATED,
                            target=f"sphere_{self.scene.spheres}", samples=to_field(residual))  # fmt: skip
        msg.header.stamp = stamp(self.start + first / self.measured_rate)
        msg.header.frame_id = msg.target
        self._pubs["residual"].publish(msg)
        self._sequence["residual"] += 1
        self.residuals.append(residual)
        self.residual_done = last

    # ----------------------------------------------------------------------------- assimilating

    def _assimilate(self, inputs: np.ndarray | None, outputs: np.ndarray | None) -> None:
        """Feed the ensemble (started once both channels are there and their noise floors known); publish."""
        if self.done:
            return
        for key, samples in (("input", inputs), ("output", outputs)):
            if samples is not None:
                self._held[key].append(samples)
        if self.stopping or (self.ensemble is None and not self._start_ensemble()):
            return
        held = {key: np.concatenate(pieces) if pieces else np.zeros(0) for key, pieces in self._held.items()}
        self._held = {"input": [], "output": []}
        for lo in range(0, max(len(held["input"]), len(held["output"]), 1), FEED_SLICE):
            if self.stopping:  # the rest is not fed
                self._held = {key: [samples[lo:]] for key, samples in held.items()}
                return
            try:
                out = self.ensemble.feed(held["input"][lo : lo + FEED_SLICE], held["output"][lo : lo + FEED_SLICE])
            except Exception as exc:  # a non-finite state: report, stay up
                self.report(ERROR, f"the assimilating twin stopped at sample {self.ensemble.done}: {exc}")
                self.done = True
                return
            if out is not None:
                self._publish_samples(out)
        if self.ensemble.done > self.ensemble.last_sample:
            self.done = True
            if self.flagged_at is None:
                self.report(OK, "done", simulated_time=self.ensemble.done / self.measured_rate,
                            residual_rms=self.residual_rms)  # fmt: skip

    @property
    def stopping(self) -> bool:
        """Whether the run this twin is part of is stopping (Ctrl-C): it then feeds its ensemble nothing more."""
        return self.stop_event is not None and self.stop_event.is_set()

    def _start_ensemble(self) -> bool:
        """The ensemble, once the input and output rates agree and the noise floors are known (given or estimated
        from the first `NOISE_SAMPLES` of each channel); False: not yet (or refused, reported)."""
        if not self.measured_rate or self.stream is None:
            return False
        if abs(self.measured_rate - self.input_rate) > 1e-9 * self.input_rate:
            self.report(ERROR, f"the measured output ({self.measured_rate:g} Hz) and input ({self.input_rate:g} Hz) "
                        "are not sampled alike: the assimilating twin needs both at one rate")  # fmt: skip
            self.done = True
            return False
        offset = round((self.start - self._first_output) * self.measured_rate)  # output samples before t = 0
        if offset < 0:
            self.report(ERROR, "the measured output starts after the input: the assimilating twin needs both from "
                        "its t = 0")  # fmt: skip
            self.done = True
            return False
        held = {key: np.concatenate(pieces) for key, pieces in self._held.items()}
        held["output"] = held["output"][offset:]
        noises = [self.params.output_noise, self.params.input_noise]
        for i, key in enumerate(("output", "input")):
            if not noises[i]:
                if len(held[key]) < NOISE_SAMPLES:
                    return False
                noises[i] = noise_floor(held[key][:NOISE_SAMPLES], self.measured_rate)
        settings = AssimilationSettings(members=self.params.members, block=self.params.block, seed=self.params.seed)
        try:
            self.ensemble = EnsembleTwin(self.scene, self.measured_rate, noises[0], noises[1], settings)
        except ValueError as exc:
            self.report(ERROR, f"the assimilating twin cannot start: {exc}")
            self.done = True
            return False
        self._held = {key: [held[key]] for key in held}
        return True

    def _publish_samples(self, out: TwinSamples) -> None:
        """The forecast, residual, normalised innovation and spread of the samples `out` holds; the change flag."""
        rate = self.measured_rate
        stamp_at = stamp(self.start + out.first / rate)
        for key, values, unit in (("output", out.forecast, "m/s"), ("residual", out.residual, "m/s"),
                                  ("innovation", out.innovation, "1"), ("spread", out.spread, "m/s")):  # fmt: skip
            msg = WaveformBlock(sequence=self._sequence[key], sample_rate=rate, quantity="velocity", unit=unit,
                                source=WaveformBlock.SOURCE_SIMULATED, target=f"sphere_{self.scene.spheres}",
                                samples=to_field(np.ascontiguousarray(values)))  # fmt: skip
            msg.header.stamp = stamp_at
            msg.header.frame_id = msg.target
            self._pubs[key].publish(msg)
            self._sequence[key] += 1
        self.residuals.append(out.residual)
        measured = out.forecast + out.residual
        self.twin_samples += len(out.forecast)
        self.residual_count += len(out.residual)
        self.residual_sum2 += float(out.residual @ out.residual)
        self.output_sum2 += float(measured @ measured)
        flagged = self.ensemble.flagged_at
        if flagged is not None and self.flagged_at is None:
            self.flagged_at = flagged / rate
            self.report(WARN, f"the rig has changed: the twin's normalised innovation passed the change detector's "
                        f"threshold at {self.flagged_at * 1e6:.1f} us (the scene no longer explains the output)",
                        change_time=self.flagged_at)  # fmt: skip


def main(args: list[str] | None = None) -> int:
    return spin_node(TwinNode, args)
