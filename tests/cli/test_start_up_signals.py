"""SIGINT and SIGTERM from the first instant of every entry point: one line, exit 130, no traceback.

The signal is sent at a state, not after a time: `python -X importtime` writes a line to stderr as each
module's import finishes, so the test waits for the line of a heavy import (numpy, rclpy, the command's
own package) and signals then, while the rest of the imports are still to come. A node that is already
spinning stops cleanly, with exit 130 and one line too (test_every_running_entry_point_exits_130_on_a_signal
below, tests/cli/test_hostile_inputs.py); here it is still starting.
"""

from __future__ import annotations

import signal
import subprocess
import sys

import pytest

NODE = "import sys; sys.argv[0] = {name!r}; from granchain_ros.nodes.{module} import main; sys.exit(main())"
ENTRY_POINTS = {
    "simulate": ["-m", "granchain_ros.cli", "simulate", "paper-10", "--set", "duration=0.1", "--out", "{tmp}/v.npz"],
    "run --record": ["-m", "granchain_ros.cli", "run", "paper-3", "--record", "{tmp}/r.mcap"],
    "sweep": ["-m", "granchain_ros.cli", "sweep", "{tmp}/s.yaml", "--out", "{tmp}/s.parquet"],
    "launch": ["-m", "granchain_ros.cli", "launch", "{tmp}/none.launch.yaml"],
    "granchain-horn": ["-c", NODE.format(name="granchain-horn", module="horn")],
    "granchain-recorder": ["-c", NODE.format(name="granchain-recorder", module="recorder")],
}
#: The import whose line the signal waits for (each is imported by every entry point above).
STATES = [(" numpy", signal.SIGINT), (" numpy", signal.SIGTERM), (" granchain_ros.base.errors", signal.SIGTERM)]


def signalled_at(argv: list[str], state: str, sig: signal.Signals) -> tuple[int, list[str], str]:
    proc = subprocess.Popen([sys.executable, "-X", "importtime", *argv], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)  # fmt: skip
    seen = []
    for line in proc.stderr:
        seen.append(line)
        if line.rstrip().endswith(state):
            break
    else:
        pytest.fail(f"{state!r} was never imported: {''.join(seen)[-800:]}")
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=60)
    lines = [line for line in "".join(seen).splitlines() + err.splitlines() if not line.startswith("import time:")]
    return proc.returncode, lines, out


@pytest.mark.parametrize("state, sig", STATES, ids=[f"{s.name}-at{st.replace(' ', '-')}" for st, s in STATES])
@pytest.mark.parametrize("entry", list(ENTRY_POINTS))
def test_a_signal_while_an_entry_point_starts_is_one_line_and_exit_130(tmp_path, entry, state, sig):
    (tmp_path / "s.yaml").write_text("scene: paper-3\ngrid: {chain.spheres: [2, 3]}\n")
    (tmp_path / "none.launch.yaml").write_text("launch: []\n")
    argv = [a.format(tmp=tmp_path) for a in ENTRY_POINTS[entry]]
    code, lines, out = signalled_at(argv, state, sig)
    assert code == 130, lines
    assert lines == ["granchain: interrupted while starting; nothing was begun"], lines
    assert "Traceback" not in out
    assert not (tmp_path / "v.npz").exists() and not (tmp_path / "s.parquet").exists()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_a_recording_signalled_as_soon_as_it_exists_is_a_valid_session(tmp_path, sig):
    import time

    from granchain_ros.io.sessions.inspection import inspect_session

    path = tmp_path / "r.mcap"
    argv = [sys.executable, "-m", "granchain_ros.cli", "run", "paper-3", "--duration", "50e-3", "--record", str(path)]
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not path.exists():  # the state: the recorder has opened its file
        assert proc.poll() is None and time.monotonic() < deadline, proc.stderr.read()
        time.sleep(0.002)
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "Traceback" not in err, err
    assert inspect_session(path).complete  # finished, not merely recoverable


def _entry_points() -> list[str]:
    """Every console script setup.py installs (so that a new one cannot be left out of the test below)."""
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parents[2] / "setup.py").read_text()
    return re.findall(r'"(granchain(?:-[a-z-]+)?) = granchain_ros\.', text)


#: Entry points whose running process tests/cli/test_hostile_inputs.py signals already (and checks as below).
SIGNALLED_ELSEWHERE = ("granchain-function-generator", "granchain-horn", "granchain-spectrum", "granchain-vibrometer")


def test_every_running_entry_point_exits_130_on_a_signal(tmp_path):
    """The signal contract once an entry point is up (each node has made its first report, `granchain run` its
    first progress line): SIGINT and SIGTERM give exit 130 and one line, no traceback; a recording is kept whole.
    Each node runs alone (discovery off), so none drives another. Every console script of setup.py is signalled
    here or in tests/cli/test_hostile_inputs.py (`SIGNALLED_ELSEWHERE`), each there with the same checks."""
    import os
    from pathlib import Path

    import yaml

    from granchain_ros.io.sessions.inspection import inspect_session
    from granchain_ros.physics import load_scene

    csv = tmp_path / "s.csv"
    csv.write_text("time [s],input [m/s],output [m/s]\n" + "".join(f"{k * 1e-7:.9e},0,0\n" for k in range(200)))
    session = tmp_path / "session.mcap"
    twin = tmp_path / "twin.yaml"
    twin.write_text(yaml.safe_dump({"twin": {"ros__parameters": {"scene_yaml": load_scene("paper-3").to_yaml()}}}))
    given = {
        "granchain-chain": ["-p", "scene:=paper-3"],
        "granchain-recorder": ["-p", f"path:={tmp_path / 'r.mcap'}"],
        "granchain-file-source": ["-p", f"path:={csv}"],
        "granchain-replay": ["-p", f"path:={session}"],
        "granchain-visualiser": ["-p", f"rrd:={tmp_path / 'v.rrd'}"],
        "granchain-twin": ["--params-file", str(twin)],
    }
    bin_folder = Path(sys.executable).parent
    ingest = subprocess.run([str(bin_folder / "granchain"), "ingest", str(csv), "--record", str(session)],
                            capture_output=True, text=True, timeout=120)  # fmt: skip
    assert ingest.returncode == 0, ingest.stderr
    env = {**os.environ, "ROS_AUTOMATIC_DISCOVERY_RANGE": "OFF", "RCUTILS_LOGGING_BUFFERED_STREAM": "0"}
    names = _entry_points()
    assert len(names) == 11 and "granchain" in names, names
    started = {}
    for name in [n for n in names if n not in SIGNALLED_ELSEWHERE]:
        argv = ["run", "paper-3", "--duration", "0.5"] if name == "granchain" else ["--ros-args", *given.get(name, [])]
        started[name] = subprocess.Popen([str(bin_folder / name), *argv], stdout=subprocess.PIPE,
                                         stderr=subprocess.PIPE, text=True, env=env)  # fmt: skip
    problems = []
    try:
        for k, (name, proc) in enumerate(started.items()):
            first = proc.stderr.readline()  # the state: a node's first report, the run's first progress line
            up = first.startswith("running paper-3 [") if name == "granchain" else first.startswith("[INFO]")
            if not up:
                problems.append(f"{name} did not come up: {first}{proc.stderr.read()[-500:] if proc.poll() else ''}")
                proc.kill()
                continue
            sig = (signal.SIGINT, signal.SIGTERM)[k % 2]
            proc.send_signal(sig)
            out, err = proc.communicate(timeout=60)
            said = [line for line in (first + err).splitlines() if line.startswith("granchain: ")]
            if name == "granchain":  # the run: its summary says so (stdout), the rest of stderr is the progress bar
                said = [line for line in out.splitlines() if "(interrupted)" in line]
                others = [line for line in err.splitlines() if not line.startswith("running paper-3 [")]
            else:
                others = [] if said == [f"granchain: interrupted; {name} stopped cleanly"] else said
            if proc.returncode != 130 or len(said) != 1 or others or "Traceback" in err:
                problems.append(f"{name} after {sig.name}: exit {proc.returncode}: {out[-300:]} {err[-600:]}")
    finally:  # a failure above must not leave an entry point running
        for proc in started.values():
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    assert not problems, "\n".join(problems)
    assert inspect_session(tmp_path / "r.mcap").complete  # the recorder's session, finished on the signal


def test_a_task_half_built_by_a_signal_is_collected_without_a_traceback_and_other_failures_still_print():
    """The case a loaded run once showed after a node's one line: a KeyboardInterrupt inside rclpy's Task
    constructor leaves a Task whose `Future.__del__` fails when it is collected. A node process drops exactly that
    unraisable exception (nodes.common, installed by spin_node); a failing __del__ of anything else still prints."""
    code = (
        "import gc, rclpy.task\n"
        "from granchain_ros.nodes.common import _quiet_half_built_tasks\n"
        "_quiet_half_built_tasks()\n"
        "half = rclpy.task.Task.__new__(rclpy.task.Task)\n"  # the constructor never ran: no _exception
        "del half; gc.collect()\n"
        "class Other:\n"
        "    def __del__(self):\n"
        "        raise AttributeError('other')\n"
        "o = Other(); del o; gc.collect()\n"
    )
    err = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60).stderr
    assert "_exception" not in err and "Future.__del__" not in err
    assert "Other.__del__" in err and "AttributeError: other" in err
