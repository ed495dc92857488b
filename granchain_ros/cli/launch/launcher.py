"""Running a launch description: one process per node, output relayed with its name, stopped together."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, TextIO

from .description import NodeAction

#: Seconds a node gets to stop after SIGINT, then after SIGTERM, before the next signal.
SIGINT_TIMEOUT = 5.0
SIGTERM_TIMEOUT = 5.0


@dataclass
class _Running:
    node: NodeAction
    process: subprocess.Popen
    reader: threading.Thread


def _exit_code(returncode: int) -> int:
    """A process's exit status as a shell reports it (128 + N for a process killed by signal N)."""
    return 128 - returncode if returncode < 0 else returncode


class Launcher:
    """Start the nodes of a launch description as processes, relay their output, stop them together."""

    def __init__(
        self,
        nodes: Sequence[NodeAction],
        out: TextIO | None = None,
        err: TextIO | None = None,
        sigint_timeout: float = SIGINT_TIMEOUT,
        sigterm_timeout: float = SIGTERM_TIMEOUT,
    ) -> None:
        self.nodes = list(nodes)
        self.out = out or sys.stdout
        self.err = err or sys.stderr
        self.sigint_timeout, self.sigterm_timeout = sigint_timeout, sigterm_timeout
        self.running: list[_Running] = []
        self.stop = threading.Event()
        self.stop_signal: int | None = None
        self._lock = threading.Lock()

    def say(self, message: str) -> None:
        with self._lock:
            self.err.write(f"granchain launch: {message}\n")
            self.err.flush()

    def _relay(self, label: str, stream: TextIO) -> None:
        for line in stream:
            with self._lock:
                self.out.write(f"[{label}] {line.rstrip()}\n")
                self.out.flush()
        stream.close()

    def _on_signal(self, signum: int, frame: object) -> None:
        self.stop_signal = signum
        self.stop.set()

    def start(self, commands: Sequence[list[str]]) -> None:
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        for node, command in zip(self.nodes, commands, strict=True):
            # Each node in a session of its own: a Ctrl-C in the terminal reaches the launcher only,
            # which passes it on once (two SIGINTs would cut short a node's own clean-up).
            process = subprocess.Popen(
                command,
                stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT,
                stdin=subprocess.DEVNULL,
                text=True,
                bufsize=1,
                env=env,
                start_new_session=True,
            )
            reader = threading.Thread(target=self._relay, args=(node.label, process.stdout), daemon=True)
            reader.start()
            self.running.append(_Running(node, process, reader))
            self.say(f"started {node.full_name} [pid {process.pid}]")

    def _signal_all(self, signum: int) -> None:
        for r in self.running:
            if r.process.poll() is None:
                try:
                    os.killpg(r.process.pid, signum)
                except ProcessLookupError:
                    pass

    def _wait_all(self, timeout: float) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if all(r.process.poll() is not None for r in self.running):
                return True
            time.sleep(0.02)
        return all(r.process.poll() is not None for r in self.running)

    def shutdown(self) -> None:
        """SIGINT to every node still running; SIGTERM, then SIGKILL, to those that do not stop in time."""
        for signum, timeout in ((signal.SIGINT, self.sigint_timeout), (signal.SIGTERM, self.sigterm_timeout)):
            self._signal_all(signum)
            if self._wait_all(timeout):
                break
            late = ", ".join(r.node.full_name for r in self.running if r.process.poll() is None)
            self.say(f"{late} still running after {signal.Signals(signum).name}")
        else:
            self._signal_all(signal.SIGKILL)
            self._wait_all(5.0)
        for r in self.running:
            r.reader.join(timeout=2.0)

    def run(self, commands: Sequence[list[str]]) -> int:
        """Start, relay and supervise; the exit code: 0, a failed node's code, or 130 when a signal stopped it."""
        previous: dict[int, Any] = {}
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                previous[sig] = signal.signal(sig, self._on_signal)
        try:
            self.start(commands)
            return self._supervise()
        finally:
            self.shutdown()
            for sig, handler in previous.items():
                signal.signal(sig, handler)

    def _supervise(self) -> int:
        reported: set[int] = set()
        while not self.stop.wait(0.05):
            for r in self.running:
                code = r.process.poll()
                if code is None or r.process.pid in reported:
                    continue
                reported.add(r.process.pid)
                r.reader.join(timeout=1.0)  # its last lines before the verdict
                if code != 0:
                    self.say(f"{r.node.full_name} exited with code {_exit_code(code)}; stopping the other nodes")
                    return _exit_code(code)
                self.say(f"{r.node.full_name} finished (exit code 0)")
            if len(reported) == len(self.running):
                return 0
        name = signal.Signals(self.stop_signal or signal.SIGINT).name
        self.say(f"{name}: stopping every node")
        return 130  # interrupted (SIGINT or SIGTERM), as every granchain command exits
