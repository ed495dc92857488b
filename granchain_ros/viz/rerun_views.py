"""Rerun views of a run: waveforms, spectrum with its lines, spectrogram, per-sphere traces, the chain in 3-D.

Everything is logged on one timeline, `sim_time` (simulated seconds, a duration), in
batches with `send_columns`: one call per block of samples, never one per sample. The
views are laid out by `blueprint()` the way the paper's figures are: Fig. 2 (input and
output velocity), Fig. 3 (output spectrum), Figs. 9-11 (every sphere's velocity and
displacement), plus the chain itself. No ROS here: the visualiser node and `granchain view`
feed the same `RunViews` from messages; `granchain run --rerun` does so live.

Entity paths:
  waveforms/input, waveforms/output          vibrometer channels [m/s] (Scalars)
  spectrum/amplitude, spectrum/lines         output amplitude spectrum and its lines [m/s] (BarChart, abscissa Hz)
  spectrum/summary                           lowest line, locking order, impulse period (TextDocument)
  spectrogram                                output, dB re 1 m/s, frequency x time (Tensor)
  spheres/velocity, spheres/displacement     every sphere [m/s], [m] (Scalars, one series per sphere, at most 10 MS/s)
  chain/spheres                              3-D chain, displacement x `exaggeration`, coloured by contact force
  chain/contacts                             segments between neighbours (contact: coloured; open: grey)
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..base.errors import SceneError

#: Rerun's application id for granchain recordings.
APPLICATION_ID = "granchain"
TIMELINE = "sim_time"
#: Frames of the 3-D chain per second of simulated time (one every 1 us; a solitary wave takes
#: about 1.6 us to cross a 1 mm sphere).
CHAIN_FRAME_RATE = 1.0e6
#: Rate [Hz] of the per-sphere traces: every k-th chain sample, k the whole number that brings the
#: chain's output rate (100 MHz in the built-in scenes) down to at most this. An impulse lasts a few us.
SPHERE_TRACE_RATE = 10.0e6
#: Displacements are tiny against the 1 mm spheres; the 3-D view multiplies them by this.
DEFAULT_EXAGGERATION = 50.0


def _colour_table() -> np.ndarray:
    """256 RGBA colours, dark blue -> yellow (viridis-like); entry 0 is grey (an open contact)."""
    stops = np.array([[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]], dtype=float)
    x = np.linspace(0.0, len(stops) - 1, 256)
    i = np.minimum(x.astype(int), len(stops) - 2)
    frac = (x - i)[:, None]
    table = np.empty((256, 4), dtype=np.uint8)
    table[:, :3] = stops[i] * (1 - frac) + stops[i + 1] * frac
    table[:, 3] = 255
    table[0, :3] = 160
    return table


COLOURS = _colour_table()


def _force_colors(force: np.ndarray, full_scale: float) -> np.ndarray:
    """RGBA uint8 colours for contact forces [N]: grey when open (<= 0), else by force / full_scale."""
    index = np.clip(np.ceil(force * (255.0 / full_scale)), 0, 255).astype(np.uint8)
    return COLOURS[index]


def _time_column(t: np.ndarray) -> Any:
    """The sim_time index of `t` [s], as whole nanoseconds (timedelta64: Rerun takes these without converting)."""
    import rerun as rr

    return rr.TimeColumn(TIMELINE, duration=np.round(np.asarray(t) * 1e9).astype(np.int64).view("timedelta64[ns]"))


def blueprint() -> Any:
    """The layout: Fig. 2 and Fig. 3 on top, the spectrogram and the chain, then Figs. 9-11's per-sphere traces."""
    import rerun.blueprint as rrb

    return rrb.Blueprint(
        rrb.Vertical(
            rrb.Horizontal(
                rrb.TimeSeriesView(origin="waveforms", name="Fig. 2: input and output velocity [m/s]"),
                rrb.BarChartView(origin="spectrum", name="Fig. 3: output amplitude spectrum [m/s] vs Hz"),
            ),
            rrb.Horizontal(
                rrb.TensorView(origin="spectrogram", name="output spectrogram [dB re 1 m/s]"),
                rrb.Spatial3DView(origin="chain", name="the chain (displacement exaggerated)"),
            ),
            rrb.TimeSeriesView(origin="residual", name="twin residual: measured - twin output [m/s] (--twin)"),
            rrb.Horizontal(
                rrb.TimeSeriesView(origin="spheres/velocity", name="Figs. 9-10: sphere velocities [m/s]"),
                rrb.TimeSeriesView(origin="spheres/displacement", name="Fig. 11: sphere displacements [m]"),
            ),
        ),
        collapse_panels=True,
    )


#: The twin's series: kind -> (entity, label, colour).
TWIN_SERIES = {
    "output": ("waveforms/twin_output", "twin output (last sphere)", [220, 40, 40]),
    "residual": ("residual/measured_minus_twin", "measured - twin output", [30, 90, 200]),
    "innovation": ("residual/normalised_innovation", "normalised innovation (dimensionless)", [120, 60, 160]),
    "spread": ("residual/ensemble_spread", "ensemble spread of the output", [40, 160, 80]),
}


class RunViews:
    """Logs one run into a Rerun recording stream (`recording`), block by block."""

    def __init__(self, recording: Any, exaggeration: float = DEFAULT_EXAGGERATION) -> None:
        import rerun as rr

        self.rr = rr
        self.recording = recording
        self.exaggeration = exaggeration
        self.counts: dict[str, int] = {}
        self._output: list[tuple[float, float, np.ndarray]] = []  # (start [s], rate [Hz], samples) for spectrograms
        self._series_named: set[str] = set()
        self._chain_next_frame = 0.0
        self._force_scale: float | None = None
        self._trace_offset = 0  # chain samples seen so far
        recording.log("waveforms/input", rr.SeriesLines(names="input (horn tip)", colors=[150, 150, 150]), static=True)
        recording.log(
            "waveforms/output", rr.SeriesLines(names="output (last sphere)", colors=[20, 20, 20]), static=True
        )

    def _columns(self, entity: str, t: np.ndarray, values: np.ndarray) -> None:
        rr = self.rr
        self.recording.send_columns(entity, indexes=[_time_column(t)], columns=rr.Scalars.columns(scalars=values))
        self.counts[entity] = self.counts.get(entity, 0) + len(t)

    # -- vibrometer channels --------------------------------------------------------------------
    def waveform(self, channel: str, start: float, sample_rate: float, samples: np.ndarray) -> None:
        """A block of a vibrometer channel ("input" or "output") [m/s], first sample at `start` [s]."""
        samples = np.asarray(samples, dtype=float)
        if not len(samples):
            return
        t = start + np.arange(len(samples)) / sample_rate
        self._columns(f"waveforms/{channel}", t, samples)
        if channel == "output":
            self._output.append((start, sample_rate, samples))

    def twin(self, kind: str, start: float, sample_rate: float, samples: np.ndarray) -> None:
        """A block of the live twin [m/s]: its output ("output", overlaid on the measured output in
        waveforms/twin_output), measured - twin ("residual", in residual/measured_minus_twin), and the
        assimilating twin's normalised innovation ("innovation", dimensionless, residual/normalised_innovation)
        and ensemble spread of the output ("spread", residual/ensemble_spread)."""
        samples = np.asarray(samples, dtype=float)
        if not len(samples):
            return
        entity, label, colour = TWIN_SERIES[kind]
        if entity not in self._series_named:
            self.recording.log(entity, self.rr.SeriesLines(names=label, colors=[colour]), static=True)
            self._series_named.add(entity)
        self._columns(entity, start + np.arange(len(samples)) / sample_rate, samples)

    # -- spectrum -------------------------------------------------------------------------------
    def spectrum(
        self,
        time: float,
        frequencies: np.ndarray,
        amplitudes: np.ndarray,
        line_frequencies: np.ndarray,
        line_amplitudes: np.ndarray,
        summary: str = "",
        max_frequency: float = 500.0e3,
    ) -> None:
        """The output spectrum of a window ending at `time` [s], its lines marked; then that window's spectrogram."""
        rr = self.rr
        self.recording.set_time(TIMELINE, duration=time)
        keep = frequencies <= max_frequency
        self.recording.log("spectrum/amplitude", rr.BarChart(amplitudes[keep], abscissa=frequencies[keep],
                                                             color=[30, 30, 30]))  # fmt: skip
        widths = [2000.0] * len(line_frequencies)  # Hz: narrow bars that mark the lines
        lines = rr.BarChart(line_amplitudes, abscissa=line_frequencies, color=[214, 39, 40], widths=widths)
        self.recording.log("spectrum/lines", lines)
        if summary:
            self.recording.log("spectrum/summary", rr.TextDocument(summary))
        self.counts["spectrum/amplitude"] = self.counts.get("spectrum/amplitude", 0) + 1
        self._spectrogram(time)

    def _spectrogram(self, time: float) -> None:
        from ..analysis.spectrum import spectrogram_db

        if not self._output:
            return
        start, rate = self._output[0][0], self._output[0][1]
        samples = np.concatenate([s for _, _, s in self._output])
        self._output = []
        result = spectrogram_db(samples, rate)
        if result is None:
            return
        f, t, db = result
        rr = self.rr
        self.recording.set_time(TIMELINE, duration=time)
        self.recording.log("spectrogram", rr.Tensor(db[::-1].astype(np.float32), dim_names=["frequency", "time"]))
        self.recording.log(
            "spectrogram/axes",
            rr.TextDocument(f"rows: {f[-1] / 1e3:.0f} kHz (top) to 0 Hz (bottom), {f[1] / 1e3:.2f} kHz apart; "
                            f"columns: {start * 1e6 + t[0] * 1e6:.1f} to {start * 1e6 + t[-1] * 1e6:.1f} us"),
        )  # fmt: skip
        self.counts["spectrogram"] = self.counts.get("spectrogram", 0) + 1

    # -- the chain ------------------------------------------------------------------------------
    def chain(
        self,
        start: float,
        sample_rate: float,
        radius: float,
        displacement: np.ndarray,
        velocity: np.ndarray,
        force: np.ndarray,
    ) -> None:
        """A block of the chain state: displacement, velocity (T x N) [m, m/s], contact forces (T x N+1) [N]."""
        rr = self.rr
        samples, n = displacement.shape
        if not samples:
            return
        t = start + np.arange(samples) / sample_rate
        every = max(1, int(sample_rate // SPHERE_TRACE_RATE))
        first = (-self._trace_offset) % every  # keep one sample grid across blocks
        self._trace_offset += samples
        for quantity, data in (("velocity", velocity[first::every]), ("displacement", displacement[first::every])):
            entity = f"spheres/{quantity}"
            if entity not in self._series_named:
                names = [f"sphere {i + 1}" for i in range(n)]
                self.recording.log(entity, rr.SeriesLines(names=names), static=True)
                self._series_named.add(entity)
            self._columns(entity, t[first::every], data)
        self._chain_frames(t, radius, displacement, force)

    def _chain_frames(self, t: np.ndarray, radius: float, u: np.ndarray, force: np.ndarray) -> None:
        rr = self.rr
        # Frames every 1 / CHAIN_FRAME_RATE of simulated time, continuing across blocks: at each
        # frame time, the first sample at or after it.
        step = 1.0 / CHAIN_FRAME_RATE
        if t[-1] < self._chain_next_frame:
            return
        count = int(np.floor((t[-1] - self._chain_next_frame) / step + 1e-9)) + 1
        times = self._chain_next_frame + step * np.arange(count)
        rows = np.unique(np.minimum(np.searchsorted(t, times - 1e-12), len(t) - 1))
        self._chain_next_frame = float(times[-1]) + step
        frames, n = len(rows), u.shape[1]
        if self._force_scale is None:
            # Full colour scale: the larger of 2x the largest force in the first block's frames and 0.1 N (of the
            # frames, so that the chain state at every sample and the decimated one colour alike).
            self._force_scale = max(0.1, 2.0 * float(np.max(force[rows])))
        x = 2.0 * radius * np.arange(n)[None, :] + self.exaggeration * u[rows]
        positions = np.zeros((frames, n, 3), dtype=np.float32)
        positions[..., 0] = x
        f = force[rows]
        sphere_force = np.maximum(f[:, :-1], f[:, 1:])  # the stronger of each sphere's two contacts
        colors = _force_colors(sphere_force, self._force_scale)
        index = [_time_column(t[rows])]
        self.recording.send_columns(
            "chain/spheres",
            indexes=index,
            columns=rr.Points3D.columns(positions=positions.reshape(-1, 3), colors=colors.reshape(-1, 4),
                                        radii=np.full(frames * n, radius, dtype=np.float32)).partition([n] * frames),
        )  # fmt: skip
        # Segments between neighbouring spheres' centres: coloured by their contact force, grey when open.
        if n > 1:
            a, b = positions[:, :-1, :], positions[:, 1:, :]
            strips = np.stack([a, b], axis=2).reshape(-1, 2, 3)
            seg_colors = _force_colors(f[:, 1:-1], self._force_scale).reshape(-1, 4)
            self.recording.send_columns(
                "chain/contacts",
                indexes=index,
                columns=rr.LineStrips3D.columns(strips=strips, colors=seg_colors,
                                                radii=np.full(len(strips), 0.1 * radius, dtype=np.float32)
                                                ).partition([n - 1] * frames),
            )  # fmt: skip
        self.counts["chain/spheres"] = self.counts.get("chain/spheres", 0) + frames

    def describe(self, scene_name: str, spheres: int, extra: Sequence[str] = ()) -> None:
        """A static note of what is shown (the exaggeration factor above all)."""
        lines = [f"granchain run of {scene_name}: {spheres} spheres",
                 f"3-D chain: displacements x {self.exaggeration:g}; colour = contact force (grey: open)",
                 *extra]  # fmt: skip
        self.recording.log("description", self.rr.TextDocument("\n".join(lines)), static=True)


def check_rrd(path: str | Path) -> None:
    """Refuse an .rrd path whose folder does not exist (the visualiser's rrd parameter, `run --rerun`)."""
    if not Path(path).parent.is_dir():
        raise SceneError("rrd", str(path), "cannot be written: its folder does not exist")


def open_recording(
    path: str | None = None,
    spawn: bool = False,
    connect: str | None = None,
    recording_id: str | None = None,
) -> Any:
    """A Rerun recording stream with the blueprint, writing to `path` (.rrd), a spawned viewer, and/or `connect` URL."""
    import rerun as rr

    if path:
        check_rrd(path)
    recording = rr.RecordingStream(APPLICATION_ID, recording_id=recording_id)
    bp = blueprint()
    sinks = []
    if path:
        sinks.append(rr.FileSink(str(path)))
    if connect:
        sinks.append(rr.GrpcSink(connect))
    if spawn:
        recording.spawn(connect=False, default_blueprint=bp)
        sinks.append(rr.GrpcSink())
    if not sinks:
        raise ValueError("no Rerun sink: give a file, spawn or connect")
    try:
        recording.set_sinks(*sinks, default_blueprint=bp)
    except RuntimeError as exc:  # Rerun's own error for a file it cannot create or a URL it cannot use
        raise SceneError("rrd" if path else "connect", path or connect, f"cannot be used: {exc}") from None
    return recording
