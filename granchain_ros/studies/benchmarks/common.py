"""What the benchmarks share: where they write (`Emit`), the timers, and the yardstick loop."""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np
from numba import njit

from ...physics.drive import drive_steps

#: Where a benchmark writes its Markdown lines.
Emit = Callable[[str], None]


#: Steps whose tip the plain loop evaluates at a time (as the kernels do: the buffers stay in L1).
_TIP_CHUNK = 512


@njit(cache=True, nogil=True, error_model="numpy")
def reference_loop(u, v, a, force, schedule, steps, k, d0, lam, inv_m, dt):  # noqa: ANN001, ANN201
    """The yardstick: the tightest scalar loop of the same physics, the paper's Eq. 2 with damping and
    precompression, velocity Verlet from rest.

    Per step one fused pass over the chain (sphere j's new position, contact j's force, then sphere j-1's new
    acceleration and velocity), branch-free (the force of an open contact is a select, so the pass vectorises
    where it can), the damping on the predicted velocity; the tip from the drive's closed form,
    computed in the loop a chunk of steps at a time (`drive.drive_steps`, the cheapest exact evaluation);
    no output, no effect switches, no state kept between calls.
    """
    n = u.shape[0]
    half_dt, half_dt2 = 0.5 * dt, 0.5 * dt * dt
    horn_u, horn_v = np.empty(_TIP_CHUNK), np.empty(_TIP_CHUNK)
    done = 0
    while done < steps:
        count = min(_TIP_CHUNK, steps - done)
        drive_steps(schedule, dt, done + 1, count, horn_u, horn_v)
        for s in range(count):
            u_left = u[0] + (dt * v[0] + half_dt2 * a[0])
            p_left = v[0] + dt * a[0]
            u[0] = u_left
            d = max(d0[0] + horn_u[s] - u_left, 0.0)
            f_left = k[0] * d * math.sqrt(d) + lam * (horn_v[s] - p_left) * (1.0 if d > 0.0 else 0.0)
            for j in range(1, n):
                uj = u[j] + (dt * v[j] + half_dt2 * a[j])
                pj = v[j] + dt * a[j]
                u[j] = uj
                d = max(d0[j] + u_left - uj, 0.0)
                f = k[j] * d * math.sqrt(d) + lam * (p_left - pj) * (1.0 if d > 0.0 else 0.0)
                a_new = (f_left - f) * inv_m
                v[j - 1] += half_dt * (a[j - 1] + a_new)
                a[j - 1] = a_new
                u_left, p_left, f_left = uj, pj, f
            d = max(d0[n] + u_left, 0.0)  # the wall
            f = k[n] * d * math.sqrt(d) + lam * p_left * (1.0 if d > 0.0 else 0.0)
            a_new = (f_left - f) * inv_m
            v[n - 1] += half_dt * (a[n - 1] + a_new)
            a[n - 1] = a_new
        done += count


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
