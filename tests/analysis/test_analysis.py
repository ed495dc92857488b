"""Spectra, lines and periods on signals whose answers are known by hand."""

import numpy as np
import pytest

from granchain_ros.analysis.nesterenko import long_wave_speed, solitary_wave_speed, solitary_wave_width
from granchain_ros.analysis.spectrum import amplitude_spectrum, impulse_period, locking_order, spectral_lines

RATE = 10e6


def test_amplitude_spectrum_gives_fourier_series_magnitudes():
    t = np.arange(20000) / RATE  # 2 ms: 1 kHz resolution
    x = 0.3 + 0.5 * np.cos(2 * np.pi * 73e3 * t) + 0.2 * np.sin(2 * np.pi * 146e3 * t + 0.4)
    s = amplitude_spectrum(x, RATE)
    at = {f: s.amplitudes[np.argmin(abs(s.frequencies - f))] for f in (0.0, 73e3, 146e3)}
    assert at[0.0] == pytest.approx(0.3, rel=1e-9)
    assert at[73e3] == pytest.approx(0.5, rel=1e-9)
    assert at[146e3] == pytest.approx(0.2, rel=1e-9)


def test_a_batchs_spectra_in_one_call_equal_one_spectrum_a_record_bit_for_bit():
    """`batch_spectra`: records of one length and rate share one 2-D FFT call (two threads here); records of
    another length, an odd and an even one, a second rate, and one too short for a spectrum (None: `run_metrics`
    raises for it alone) are grouped apart. Every spectrum is `amplitude_spectrum`'s, bit for bit, with the
    Fourier-series magnitudes of the test above where the signal is known."""
    from types import SimpleNamespace

    from granchain_ros.analysis.metrics import batch_spectra

    rng = np.random.default_rng(3)
    t = np.arange(20000) / RATE
    known = 0.3 + 0.5 * np.cos(2 * np.pi * 73e3 * t)
    records = [known, rng.standard_normal(20000), rng.standard_normal(20001), rng.standard_normal(20000),
               rng.standard_normal(60001), np.zeros(1)]  # fmt: skip
    rates = [RATE, RATE, RATE, 2 * RATE, RATE, RATE]
    scenes = [SimpleNamespace(output_rate=r) for r in rates]
    spectra = batch_spectra(scenes, records, workers=2)
    assert spectra[-1] is None
    for x, rate, got in zip(records[:-1], rates[:-1], spectra[:-1], strict=True):
        want = amplitude_spectrum(x, rate)
        np.testing.assert_array_equal(got.amplitudes, want.amplitudes)
        np.testing.assert_array_equal(got.frequencies, want.frequencies)
    assert spectra[0].amplitudes[np.argmin(abs(spectra[0].frequencies - 73e3))] == pytest.approx(0.5, rel=1e-9)


def test_lines_and_period_of_an_impulse_train_locked_at_f_over_3():
    f = 73e3
    period = 3 / f
    t = np.arange(int(RATE * 40 * period)) / RATE
    phase = (t % period) - period / 2
    x = np.exp(-0.5 * (phase / 1.5e-6) ** 2)  # Gaussian impulses every 3/f
    lines = spectral_lines(amplitude_spectrum(x, RATE))
    assert lines.lowest == pytest.approx(f / 3, rel=2e-3)
    assert np.allclose(lines.frequencies[:4], f / 3 * np.arange(1, 5), rtol=2e-3)
    assert impulse_period(x, RATE) == pytest.approx(period, rel=1e-3)
    assert locking_order(lines.lowest, f) == 3
    assert locking_order(0.37 * f, f) is None


def test_nesterenko_numbers_by_hand():
    c = long_wave_speed(201e9, 7833.0, 0.3)
    assert c == pytest.approx(np.sqrt(2 * 201e9 / (np.pi * 7833 * 0.91)))
    assert c == pytest.approx(4237.0, rel=1e-3)
    assert solitary_wave_speed(0.5, c) == pytest.approx(0.64**0.2 * c**0.8 * 0.5**0.2)
    assert solitary_wave_width(1e-3) == pytest.approx(4.967e-3, rel=1e-3)
