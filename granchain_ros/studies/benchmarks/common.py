"""What the benchmarks share: where they write (`Emit`), the timers, and the yardstick loop."""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np
from numba import njit

#: Where a benchmark writes its Markdown lines.
Emit = Callable[[str], None]


@njit(cache=True, nogil=True, error_model="numpy")
def reference_loop(u, v, a, force, horn_u, horn_v, k, d0, lam, inv_m, dt):  # noqa: ANN001, ANN201
    """The yardstick: the paper's Eq. 2 with damping and precompression as one plain scalar loop.

    No output, no effect switches; one force evaluation per step.
    """
    n = u.shape[0]
    for s in range(horn_u.shape[0]):
        for i in range(n):
            u[i] += dt * v[i] + 0.5 * dt * dt * a[i]
        for j in range(n + 1):
            left_u = horn_u[s] if j == 0 else u[j - 1]
            left_v = horn_v[s] if j == 0 else v[j - 1] + dt * a[j - 1]
            right_u = 0.0 if j == n else u[j]
            right_v = 0.0 if j == n else v[j] + dt * a[j]
            d = d0[j] + left_u - right_u
            if d > 0.0:
                force[j] = k[j] * d * math.sqrt(d) + lam * (left_v - right_v)
            else:
                force[j] = 0.0
        for i in range(n):
            a_new = (force[i] - force[i + 1]) * inv_m
            v[i] += 0.5 * dt * (a[i] + a_new)
            a[i] = a_new


def best_time(fn: Callable[[], None], repeats: int) -> float:
    """Minimum wall time of `repeats` runs after a warm-up run (compilation, caches)."""
    fn()
    return min_time(fn, repeats)


def timed_rounds(fns: dict[str, Callable[[], None]], rounds: int) -> dict[str, np.ndarray]:
    """Wall times of each function, timed in turn `rounds` times (after one warm-up each): side by side."""
    for fn in fns.values():
        fn()
    times = {label: np.empty(rounds) for label in fns}
    for r in range(rounds):
        for label, fn in fns.items():
            start = time.perf_counter()
            fn()
            times[label][r] = time.perf_counter() - start
    return times


def ratio_of(times: dict[str, np.ndarray], top: str, bottom: str) -> tuple[float, float, float]:
    """(ratio of the minimum times, lowest and highest ratio of one round's times) of `top` over `bottom`."""
    per_round = times[top] / times[bottom]
    return float(times[top].min() / times[bottom].min()), float(per_round.min()), float(per_round.max())


def min_time(fn: Callable[[], None], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)
