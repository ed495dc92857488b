"""Numbers as text with the confidence they have: a value beside its sigma to the sigma's second digit."""

from __future__ import annotations

import math


def plus_minus(value: float, sigma: float) -> str:
    """``value +/- sigma``, the sigma to two significant digits and the value to the same decimal place (0.381775 with
    sigma 0.002 is 0.3818 +/- 0.002: the digits past the sigma's are noise); a value or sigma that is not a finite
    number (and a sigma of 0) is shown as it is, to 6 digits."""
    try:
        value, sigma = float(value), float(sigma)
    except (TypeError, ValueError):
        return f"{value} +/- {sigma}"
    if not (math.isfinite(value) and math.isfinite(sigma) and sigma > 0):
        return f"{value:.6g} +/- {sigma:.2g}"
    place = math.floor(math.log10(sigma)) - 1  # the decimal place of the sigma's second significant digit
    if value == 0:
        return f"0 +/- {sigma:.2g}"
    digits = math.floor(math.log10(abs(value))) - place + 1  # the value's significant digits down to that place
    return f"{value:.{min(max(digits, 1), 15)}g} +/- {sigma:.2g}"
