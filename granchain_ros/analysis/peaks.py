"""Peaks of a sampled signal: scipy.signal.find_peaks's height, distance and prominence rules, without its import.

Written by hand for one reason, measured: importing scipy.signal costs 0.85 s on the 2-core development
machine (its array-API wrappers parse every docstring at import), half of a cached `granchain simulate`
end to end (1.8 s), and every summary needs peaks. The three rules granchain uses are a few lines of numpy;
tests/analysis/test_peaks.py holds them to scipy.signal.find_peaks itself on random, plateau-rich signals.

- A peak is a sample (or a flat run of equal samples, taken at its middle, rounded down) higher than the samples
  on either side; the first and last samples are never peaks.
- `height`: peaks whose value is at least `height`.
- `distance` [samples, >= 1]: peaks at least ceil(distance) apart, the higher kept first (ties as numpy's
  argsort orders them, as scipy does).
- `prominence`: peaks that stand at least `prominence` above the higher of the lowest points between them and
  the nearest higher sample on each side (or the signal's end).
"""

from __future__ import annotations

import math

import numpy as np


def local_maxima(x: np.ndarray) -> np.ndarray:
    """Indices of the local maxima of `x` (a flat top at its middle, rounded down), first and last samples excluded."""
    x = np.asarray(x, dtype=float)
    if len(x) < 3:
        return np.zeros(0, dtype=np.intp)
    starts = np.flatnonzero(np.concatenate(([True], x[1:] != x[:-1])))  # the runs of equal samples
    ends = np.concatenate((starts[1:] - 1, [len(x) - 1]))
    v = x[starts]
    top = np.zeros(len(starts), dtype=bool)
    top[1:-1] = (v[:-2] < v[1:-1]) & (v[2:] < v[1:-1])
    return ((starts[top] + ends[top]) // 2).astype(np.intp)


def _by_distance(peaks: np.ndarray, priority: np.ndarray, distance: float) -> np.ndarray:
    keep = np.ones(len(peaks), dtype=bool)
    spacing = math.ceil(distance)
    for j in np.argsort(priority)[::-1]:  # the highest first
        if not keep[j]:
            continue
        k = j - 1
        while k >= 0 and peaks[j] - peaks[k] < spacing:
            keep[k] = False
            k -= 1
        k = j + 1
        while k < len(peaks) and peaks[k] - peaks[j] < spacing:
            keep[k] = False
            k += 1
    return keep


def prominences(x: np.ndarray, peaks: np.ndarray) -> np.ndarray:
    """Each peak's prominence: its height above the higher of its two bases (the lowest points between it and
    the nearest higher sample on each side, or the signal's end)."""
    x = np.asarray(x, dtype=float)
    out = np.empty(len(peaks))
    for n, p in enumerate(peaks):
        higher_left = np.flatnonzero(x[:p] > x[p])
        higher_right = np.flatnonzero(x[p + 1 :] > x[p])
        lo = higher_left[-1] + 1 if len(higher_left) else 0
        hi = p + 1 + higher_right[0] if len(higher_right) else len(x)
        out[n] = x[p] - max(x[lo : p + 1].min(), x[p:hi].min())
    return out


def find_peaks(x: np.ndarray, height: float | None = None, distance: float | None = None,
               prominence: float | None = None) -> np.ndarray:  # fmt: skip
    """Indices of the peaks of `x` that pass the rules asked for, in the order scipy applies them (height,
    distance, prominence)."""
    if distance is not None and distance < 1:
        raise ValueError(f"distance = {distance}: must be at least 1 sample")
    x = np.asarray(x, dtype=float)
    peaks = local_maxima(x)
    if height is not None:
        peaks = peaks[x[peaks] >= height]
    if distance is not None:
        peaks = peaks[_by_distance(peaks, x[peaks], distance)]
    if prominence is not None:
        peaks = peaks[prominences(x, peaks) >= prominence]
    return peaks
