"""Calibration: scene keys fitted to a record of the rig, so the twin reproduces what the rig measured.

The misfit is the model's output velocity (the last sphere) against the record's output
channel, compared at the record's own sample times (the model's output grid is made to hold
them: no interpolation). With the model drive (`drive="model"`) the input channel is compared
too, since it is what the horn keys shape. Residuals are weighted by each channel's noise floor.

Once the chain clatters the misfit has many minima (a least-squares start from the paper's
values on the full 300 us of a session ends in a wrong one), so the fit goes in two stages:

1. Global: a grid over the keys' search bounds (log-spaced for scale keys; up to 2 keys a
   full grid of `GRID_POINTS` points, more keys a scrambled Sobol set of as many), every
   point evaluated with the batch kernel (`physics.batch`), on Dask when the caller passes a
   Dask evaluator, and scored on the first window: the first impulses at the output.
2. Local: scipy.optimize.least_squares (trust region, bounds), its Jacobian by central
   differences evaluated as one batch, from the best `STARTS` distinct grid points, on a
   window that grows from the first impulses by `GROWTH` per stage to the full window
   (continuation: each stage starts where the last ended). The lowest final misfit wins.

Before the fit (data.py `prepare`, docs/twin.md "Offsets and drift"): each channel's noise, its level
and colour, from its quiet start (noise.py); the input channel's offset and drift from the tip's
period-averaged displacement, removed before the model integrates it (levels.py). The output is
compared anti-aliased at about `COMPARE_RATE` (a decoder's low-pass above that band leaves the
compared noise white), its own offset and drift fitted with the keys as a projected line.

At the optimum: the covariance of the output noise's part, (J^T J)^-1 J^T R J (J^T J)^-1 with the
residuals in units of the noise rms estimated from the record and R its correlation, plus, with a
measured drive, the scatter of `INPUT_REFITS` refits whose input channel carries another draw of
its noise (the input channel drives the model, so its noise moves the fit as much as the output's);
sigma and the correlation matrix from their sum. A key with sigma above `UNDETERMINED_SIGMA` of its
value, or correlated beyond `UNDETERMINED_CORRELATION` with another while its sigma exceeds
`CORRELATED_SIGMA`, is reported as undetermined, never as a precise value. The residual is then
tested for structure (misfit.py: Ljung-Box against null residuals at a 1% false-alarm rate), and a
residual that is not noise is a warning saying what it looks like.

The modules, bottom first:

- keys.py: which keys can be fitted and their search bounds (`BOUNDS`, `FitKey`, `fit_keys`, `parse_bounds`).
- noise.py: a channel's noise, level and colour (`Noise`, `estimate_noise`).
- levels.py: each channel's offset and drift (`Level`, `input_level`, `LineProjector`).
- misfit.py: the misfit test (`misfit_test`).
- data.py: the record (`Data`, `prepare`), its first arrival, the compared output, and `calibration_scene`.
- result.py: `FittedKey`, `Landscape`, `Calibration`.
- model.py: the residuals of points (`Model`), the Jacobian and one least-squares run; `local_evaluator`.
- grid.py: the global stage's points and starts, and the misfit landscape.
- uncertainty.py: the covariance, the input-noise refits, each key's sigma and whether it is determined.
- fit.py: `calibrate`, the stages together.
- drive_gain.py: `fit_drive_gain`, the generator's volts to the horn tip's motion.
"""
