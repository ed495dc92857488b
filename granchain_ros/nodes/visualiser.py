"""visualiser node: the vibrometer channels, the output spectrum and the chain state, into Rerun.

Its parameters (the sinks: a file, a spawned viewer, a running viewer) are `PARAMETERS`.
`log_message` turns one message into views; `granchain view` feeds a recorded session
through the same function: the chain state at every output sample where the session has it
(`--record-all`), else the decimated one a default recording keeps (the per-sphere traces are
then at its 1 MS/s, the 3-D chain the same as live).

The callbacks only queue the messages; one worker thread logs them, so logging overlaps the
chain kernel (which releases the GIL) instead of holding up the executor.
"""

from __future__ import annotations

import queue
import threading
from typing import Any

from granchain_msgs.msg import ChainState, Spectrum, WaveformBlock

from ..base.errors import ParameterError, SceneError
from ..viz.rerun_views import DEFAULT_EXAGGERATION, RunViews, open_recording
from .chain import DECIMATED_STATE_TOPIC, STATE_TOPIC
from .common import OK, WARN, GranchainNode, reader_qos, spin_node
from .convert import from_field, seconds
from .parameters import Changes, NodeParameters, param
from .spectrum import SPECTRUM_TOPIC
from .twin import INNOVATION_TOPIC, RESIDUAL_TOPIC, SPREAD_TOPIC, TWIN_OUTPUT_TOPIC
from .vibrometer import CHANNELS, channel_topic

#: What the visualiser shows: topic -> message type.
VIEWED_TOPICS = {channel_topic(c): WaveformBlock for c in CHANNELS} | {
    SPECTRUM_TOPIC: Spectrum,
    STATE_TOPIC: ChainState,
    TWIN_OUTPUT_TOPIC: WaveformBlock,  # the live twin (granchain run --twin): overlaid on the measured output
    RESIDUAL_TOPIC: WaveformBlock,
    INNOVATION_TOPIC: WaveformBlock,  # the assimilating twin's normalised innovation and ensemble spread
    SPREAD_TOPIC: WaveformBlock,
}
#: The twin's topics and what `RunViews.twin` calls each.
TWIN_KINDS = {TWIN_OUTPUT_TOPIC: "output", RESIDUAL_TOPIC: "residual", INNOVATION_TOPIC: "innovation",
              SPREAD_TOPIC: "spread"}  # fmt: skip


def spectrum_summary(msg: Spectrum) -> str:
    order = f"f/{msg.locking_order}" if msg.locking_order else "not locked to f/k"
    return (f"{msg.source} {msg.target}: lowest line {msg.lowest_line / 1e3:.2f} kHz ({order}), "
            f"impulse period {msg.impulse_period * 1e6:.2f} us, window {msg.window_duration * 1e6:.1f} us")  # fmt: skip


def chain_arrays(msg: ChainState) -> tuple[Any, Any, Any]:
    """Displacement, velocity (T x N) [m, m/s] and contact forces (T x N+1) [N] of a chain-state block (views)."""
    n, k = msg.spheres, msg.samples
    return (from_field(msg.displacement).reshape(k, n), from_field(msg.velocity).reshape(k, n),
            from_field(msg.contact_force).reshape(k, n + 1))  # fmt: skip


def channel_of(topic: str) -> str:
    """The vibrometer channel (input, output) of a channel topic, relative or absolute (/rig1/vibrometer/...)."""
    return topic.rstrip("/").split("/")[-2]


def log_message(views: RunViews, topic: str, msg: Any) -> None:
    """Log one message of a viewed topic."""
    twin = [kind for suffix, kind in TWIN_KINDS.items() if topic.rstrip("/").endswith(suffix)]
    if isinstance(msg, WaveformBlock) and twin:
        views.twin(twin[0], seconds(msg.header.stamp), msg.sample_rate, from_field(msg.samples))
    elif isinstance(msg, WaveformBlock):
        channel = channel_of(topic)
        views.waveform(channel, seconds(msg.header.stamp), msg.sample_rate, from_field(msg.samples))
    elif isinstance(msg, Spectrum):
        end = seconds(msg.header.stamp) + (msg.samples - 1) / msg.sample_rate  # the window's last sample
        views.spectrum(end, from_field(msg.frequencies), from_field(msg.amplitudes), from_field(msg.line_frequencies),
                       from_field(msg.line_amplitudes), spectrum_summary(msg))  # fmt: skip
    elif isinstance(msg, ChainState):
        views.chain(seconds(msg.header.stamp), msg.sample_rate, msg.radius, *chain_arrays(msg))


class VisualiserParameters(NodeParameters):
    """The visualiser node's parameters (docs/nodes.md shows them)."""

    rrd: str = param("", "the .rrd file to write (the default sink, no viewer needed)", changes=Changes.NEVER)
    spawn: bool = param(False, "open a local Rerun viewer", changes=Changes.NEVER)
    connect: str = param(
        "", "URL of a running Rerun viewer, e.g. rerun+http://127.0.0.1:9876/proxy", changes=Changes.NEVER
    )
    exaggeration: float = param(
        DEFAULT_EXAGGERATION,
        "factor on the displacements in the 3-D chain",
        "",
        0.0,
        1.0e6,
        low_open=True,
        changes=Changes.NEVER,
    )


PARAMETERS = VisualiserParameters.table


class VisualiserNode(GranchainNode):
    """Logs into Rerun; its parameters are `PARAMETERS` (the table in docs/nodes.md). One sink at least."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("visualiser", **kwargs)
        self.params = p = self.declare_params(VisualiserParameters)
        rrd, spawn, connect, factor = p.rrd, p.spawn, p.connect, p.exaggeration
        if not (rrd or spawn or connect):
            raise ParameterError("visualiser.rrd", rrd, "give a file (rrd), spawn or connect")
        self.recording = open_recording(rrd or None, spawn=spawn, connect=connect or None)
        self.views = RunViews(self.recording, factor)
        self.received: dict[str, int] = dict.fromkeys(VIEWED_TOPICS, 0)  # queued for logging
        self.logged = 0
        self._queue: queue.Queue = queue.Queue()
        self._worker = threading.Thread(target=self._log_queued, name="rerun-logger", daemon=True)
        self._worker.start()
        for topic, kind in VIEWED_TOPICS.items():
            self.create_subscription(kind, topic, self._receiver(topic), reader_qos())
        self.report(OK, f"logging to {rrd or connect or 'a spawned viewer'}")

    def _receiver(self, topic: str):  # noqa: ANN202
        def receive(msg: Any) -> None:
            self.received[topic] += 1
            self._queue.put((topic, msg))

        return receive

    def _log_queued(self) -> None:
        while True:
            item = self._queue.get()
            try:
                if item is None:
                    return
                topic, msg = item
                log_message(self.views, topic, msg)
                self.logged += 1
            except Exception as exc:  # noqa: BLE001 - a view that fails must not stop the others
                self.report(WARN, f"could not log a message of {topic}: {exc}")
            finally:
                self._queue.task_done()

    def drain(self) -> None:
        """Wait until every message received so far is logged."""
        self._queue.join()

    def count(self, topic: str) -> int:
        """Messages of `topic` received so far (`drain` waits until they are logged)."""
        return self.received.get(topic, 0)

    def describe(self, scene_name: str, spheres: int) -> None:
        self.views.describe(scene_name, spheres)

    def destroy_node(self) -> None:
        recording = getattr(self, "recording", None)  # absent when the parameters were refused
        if recording is not None:
            self._queue.put(None)  # log what is queued, then stop the worker
            self._worker.join()
            recording.flush()
            recording.disconnect()  # finishes the .rrd file
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return spin_node(VisualiserNode, args)


def _session_messages(path: str, skipped: Any = None) -> Any:
    """(viewed topic, message) of a session, in log-time order; the session's namespace taken off the names.

    Messages that do not decode (garbled CDR, a channel without a schema or not in CDR) are
    counted per topic in `skipped` (an `io.sessions.reader.Skipped`) and left out, never shown.
    """
    from rclpy.serialization import deserialize_message

    from ..io.sessions.inspection import inspect_session
    from ..io.sessions.reader import Skipped, iter_session_messages
    from .sources import replayed_name

    skipped = skipped if skipped is not None else Skipped()
    summary = inspect_session(path, strict=False)
    namespace = summary.namespace
    recorded = {replayed_name(topic, namespace) for topic in summary.topics}
    # The chain: its state at every output sample when recorded, else the decimated state in its place.
    viewed = dict(VIEWED_TOPICS)
    if STATE_TOPIC not in recorded and DECIMATED_STATE_TOPIC in recorded:
        viewed[DECIMATED_STATE_TOPIC] = viewed.pop(STATE_TOPIC)
    for topic, type_name, _log, _pub, data in iter_session_messages(path, None, skipped):
        name = replayed_name(topic, namespace)
        kind = viewed.get(name)
        if kind is None:
            continue
        if type_name != f"granchain_msgs/msg/{kind.__name__}":
            skipped.add(topic, f"is of type {type_name}, not granchain_msgs/msg/{kind.__name__}")
            continue
        try:
            msg = deserialize_message(data, kind)
        except Exception as exc:  # noqa: BLE001 - rclpy raises its own errors for bad CDR
            skipped.add(topic, f"does not decode as {type_name} ({' '.join(str(exc).split())[:120]})")
            continue
        yield name, msg


def _session_scene(path: str) -> Any:
    """The scene stored in a session file (None when it holds none)."""
    from ..io.sessions.inspection import inspect_session
    from ..physics.scene import scene_from_dict, yaml_load

    stored = inspect_session(path, strict=False).scene
    return scene_from_dict(yaml_load(stored)) if stored else None


def view_session(path: str, out: str, exaggeration: float = DEFAULT_EXAGGERATION, skipped: Any = None) -> RunViews:
    """Turn a recorded (or replayed) session into the visualiser's views in `out` (.rrd), through `log_message`.

    `skipped` (an `io.sessions.reader.Skipped`) counts the messages left out because they do not decode.
    """
    from ..base.errors import FileError
    from ..io.sessions.reader import Skipped

    skipped = skipped if skipped is not None else Skipped()
    scene = _session_scene(path)
    recording = open_recording(out)
    views = RunViews(recording, exaggeration)
    if scene is not None:
        views.describe(scene.name, scene.spheres, [f"from session {path}"])
    logged = 0
    for topic, msg in _session_messages(path, skipped):
        log_message(views, topic, msg)
        logged += 1
    recording.flush()
    recording.disconnect()
    if not logged and skipped:  # nothing left to view: what was skipped is the reason, in one line
        raise FileError(f"{path}: holds nothing that can be viewed ({'; '.join(skipped.lines())})")
    return views


def session_data(path: str, skipped: Any = None) -> Any:
    """The figures' `RunData` from a session: its vibrometer channels and chain states.

    `skipped` (an `io.sessions.reader.Skipped`) counts the messages left out because they do not decode.
    """
    import numpy as np

    from ..viz.figures import RunData

    scene = _session_scene(path)
    blocks: dict[str, list] = {"input": [], "output": [], "chain": []}
    start, rate, chain_start, chain_rate = None, None, None, None
    for topic, msg in _session_messages(path, skipped):
        if isinstance(msg, WaveformBlock):
            channel = channel_of(topic)
            blocks[channel].append(from_field(msg.samples).copy())
            if channel == "output" and start is None:
                start, rate = seconds(msg.header.stamp), msg.sample_rate
        elif isinstance(msg, ChainState):
            blocks["chain"].append((*(a.copy() for a in chain_arrays(msg)), msg.radius))
            if chain_start is None:
                chain_start, chain_rate = seconds(msg.header.stamp), msg.sample_rate
    if not blocks["output"]:
        raise SceneError("session", path, "holds no vibrometer/output/velocity blocks to draw")
    output = np.concatenate(blocks["output"])
    inp = np.concatenate(blocks["input"]) if blocks["input"] else np.zeros(0)
    n = min(len(output), len(inp)) if len(inp) else len(output)
    data = RunData(title=scene.name if scene else str(path), t=start + np.arange(n) / rate, input=inp[:n],
                   output=output[:n], drive_frequency=scene.drive.frequency if scene else None)  # fmt: skip
    if blocks["chain"]:
        u, v, f = (np.concatenate([b[i] for b in blocks["chain"]]) for i in range(3))
        data.chain_t = chain_start + np.arange(len(u)) / chain_rate
        data.displacement, data.velocity, data.force, data.radius = u, v, f, blocks["chain"][0][3]
    return data
