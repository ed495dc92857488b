"""Dask for the studies: checking --workers, --scheduler and --dashboard, and opening and closing a client on a named
scheduler or a local cluster of worker processes on 127.0.0.1 (sweeps, the regime map, calibrate, design)."""

from __future__ import annotations

import os
import signal
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from ..base.errors import OptionError

#: Local worker processes allowed per core (more only share the cores and take memory: about 150 MB each).
WORKERS_PER_CORE = 4
#: Seconds to wait for a named Dask scheduler to answer.
CONNECT_TIMEOUT = 10


def check_workers(workers: int | None) -> None:
    """Refuse a local worker count below 1 or above `WORKERS_PER_CORE` per core of this machine."""
    limit = WORKERS_PER_CORE * (os.cpu_count() or 1)
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or not 1 <= workers <= limit):
        raise OptionError("--workers", workers, f"must be a whole number from 1 to {limit} "
                          f"({WORKERS_PER_CORE} per core of this machine)")  # fmt: skip


def check_scheduler(address: str | None) -> None:
    """Refuse a --scheduler that is not a Dask address (PROTOCOL://HOST:PORT or HOST:PORT), before anything runs."""
    if address is None:
        return
    from urllib.parse import urlsplit

    allowed = "must be a Dask scheduler address tcp://HOST:PORT (e.g. tcp://127.0.0.1:8786)"
    text = address if "://" in address else f"tcp://{address}"
    try:
        parts = urlsplit(text)
        port = parts.port
    except ValueError:
        raise OptionError("--scheduler", address, allowed) from None
    if parts.scheme not in ("tcp", "tls", "ws", "wss", "ucx") or not parts.hostname or port is None:
        raise OptionError("--scheduler", address, allowed)
    if parts.path not in ("", "/") or parts.query or parts.fragment:
        raise OptionError("--scheduler", address, allowed)


@contextmanager
def _workers_ignore_sigint() -> Iterator[None]:
    """Start worker processes with SIGINT ignored (a disposition that survives their exec): a Ctrl-C to the process
    group then reaches this process only, which stops the sweep and saves it, instead of killing the workers
    mid-task with a traceback each. SIGINT is ignored here while they start (a second or two)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


#: The local cluster's dashboard: None (off) or the port on 127.0.0.1 it serves (0: any free one); `use_dashboard`.
DASHBOARD: int | None = None
LOOPBACK_HOSTS = ("127.0.0.1", "localhost")


def check_dashboard(text: str | None) -> int | None:
    """`--dashboard [127.0.0.1:]PORT` as the port (0: a free one); None: not given. Only loopback is served."""
    if text is None:
        return None
    host, sep, port = text.rpartition(":")
    if sep and host not in LOOPBACK_HOSTS:
        raise OptionError("--dashboard", text, "serves on this machine only: PORT or 127.0.0.1:PORT (0: a free port)")
    if not port.isdigit() or not 0 <= int(port) <= 65535:
        raise OptionError("--dashboard", text, "must be PORT or 127.0.0.1:PORT, a port from 0 to 65535")
    if int(port):
        import socket

        with socket.socket() as probe:
            try:
                probe.bind(("127.0.0.1", int(port)))
            except OSError as exc:
                raise OptionError("--dashboard", text, f"cannot serve there ({exc.strerror}); give another port, "
                                  "or 0 for a free one") from None  # fmt: skip
    return int(port)


def use_dashboard(port: int | None) -> None:
    """Serve the local cluster's dashboard on 127.0.0.1:`port` (0: a free port) from now on; None: no dashboard."""
    global DASHBOARD
    DASHBOARD = port


def open_client(scheduler: str | None, workers: int) -> tuple[Any, Any]:
    """(client, local cluster or None): the Dask scheduler named, or `workers` local processes on 127.0.0.1.

    A scheduler that does not answer within CONNECT_TIMEOUT is an OptionError. Close both with
    `close_client`. The local cluster has no dashboard unless `use_dashboard` asked for one: Dask's
    scheduler then still listens for HTTP, on a free port of 127.0.0.1, and serves no page there
    (never 8787, so no warning that the port is taken); with a dashboard, its address is printed in
    one line on stderr.
    """
    import dask
    from dask.distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout=f"{CONNECT_TIMEOUT}s"), None
        except (OSError, ValueError, TimeoutError) as exc:
            raise OptionError("--scheduler", scheduler, f"no Dask scheduler answered within "
                              f"{CONNECT_TIMEOUT} s ({type(exc).__name__}: {exc})") from None  # fmt: skip
    if DASHBOARD is None:
        served = {"distributed.scheduler.http.routes": []}
        http = {"dashboard_address": None, "scheduler_kwargs": {"dashboard": False, "dashboard_address": "127.0.0.1:0"}}
    else:
        served, http = {}, {"dashboard_address": f"127.0.0.1:{DASHBOARD}"}
    with _workers_ignore_sigint(), dask.config.set(served):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                               silence_logs=50, **http)  # fmt: skip
    client = Client(cluster)
    if DASHBOARD is not None:
        print(f"Dask dashboard: {client.dashboard_link}", file=sys.stderr, flush=True)
    return client, cluster


def close_client(client: Any, cluster: Any) -> None:
    """Close the client and the local cluster; workers an interrupt already killed make no noise."""
    import logging

    quiet = [logging.getLogger(name) for name in ("distributed", "tornado", "asyncio")]
    levels = [logger.level for logger in quiet]
    for logger in quiet:
        logger.setLevel(logging.CRITICAL + 1)
    try:
        for closing in (client, cluster):
            if closing is None:
                continue
            try:
                closing.close()
            except Exception:  # noqa: BLE001, S110 - a cluster whose workers died while closing: nothing to keep
                pass
    finally:
        for logger, level in zip(quiet, levels, strict=True):
            logger.setLevel(level)
