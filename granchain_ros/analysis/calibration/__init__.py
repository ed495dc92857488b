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

At the optimum: the covariance s^2 (J^T J)^-1 with s^2 the residual variance (sum r^2 / (n - p)),
plus, with a measured drive, the scatter of `INPUT_REFITS` refits whose input channel carries
another noise at its floor (the input channel drives the model, so its noise moves the fit as
much as the output's); sigma and the correlation matrix from their sum. A key with sigma above
`UNDETERMINED_SIGMA` of its value, or
correlated beyond `UNDETERMINED_CORRELATION` with another while its sigma exceeds
`CORRELATED_SIGMA`, is reported as undetermined, never as a precise value. The noise floor of
each channel is estimated from its spectrum above a quarter of its sample rate (the chain's
impulses hold almost no power there: white noise is the rest); a residual rms above
`WARN_RATIO` x the floor after the fit is a warning: the model is missing something.

The modules, bottom first:

- keys.py: which keys can be fitted and their search bounds (`BOUNDS`, `FitKey`, `fit_keys`, `parse_bounds`).
- data.py: the record (`Data`), its noise floors and first arrival, and `calibration_scene`.
- result.py: `FittedKey`, `Landscape`, `Calibration`.
- model.py: the residuals of points (`Model`), the Jacobian and one least-squares run; `local_evaluator`.
- grid.py: the global stage's points and starts, and the misfit landscape.
- uncertainty.py: the covariance, the input-noise refits, each key's sigma and whether it is determined.
- fit.py: `calibrate`, the stages together.
- drive_gain.py: `fit_drive_gain`, the generator's volts to the horn tip's motion.
"""
