"""granchain: digital twin of an ultrasonic granular-chain test rig (Yang, Hutchins et al. 2016)."""

__version__ = "0.1.0"


def _started_as_a_command() -> bool:
    """Whether this process is one of granchain's entry points (`granchain`, `granchain-horn`, ...,
    `python -m granchain_ros.cli`), not a program that imports the package."""
    import os
    import sys

    multiprocessing = sys.modules.get("multiprocessing")
    if multiprocessing is not None and multiprocessing.parent_process() is not None:
        return False  # a worker process (a sweep's Dask worker) that inherited the command's argv
    given = getattr(sys, "orig_argv", [])
    if "--multiprocessing-fork" in given:  # a spawned worker, running the command's script as its __mp_main__
        return False  # (its parent_process() is set only after that script ran)
    name = os.path.basename(sys.argv[0]) if sys.argv else ""
    if name == "granchain" or name.startswith("granchain-"):
        return True
    return any(a == "-m" and b.startswith("granchain_ros.cli") for a, b in zip(given, given[1:], strict=False))


def _leave_on_signal(signum: int, frame: object) -> None:
    """SIGINT or SIGTERM while an entry point starts (its imports): one line, exit 130, nothing begun."""
    import os
    import sys

    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except Exception:  # noqa: BLE001, S110 - a stream being written when the signal came: leave it
            pass
    os.write(2, b"granchain: interrupted while starting; nothing was begun\n")
    os._exit(130)


def _install_start_up_handler() -> None:
    """From the first instant of an entry point, before the heavy imports (numpy, numba, rclpy, dask):
    a signal is one line and exit 130, not a KeyboardInterrupt traceback (or 143 for SIGTERM). The
    commands replace the handler with their own (`base.outputs.Interrupts`, the nodes' rclpy) once
    they have work to save."""
    import signal
    import threading

    if _started_as_a_command() and threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            if signal.getsignal(sig) in (signal.default_int_handler, signal.SIG_DFL):
                signal.signal(sig, _leave_on_signal)


_install_start_up_handler()
