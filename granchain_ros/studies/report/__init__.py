"""The regime map and the paper reproduction report (`granchain report paper`, `granchain regime-map`).

The regime map is a sweep (N = 2..12 spheres x 48 tip amplitudes from 0.05 to 3 um at 73 kHz,
with the paper's damping, precompression and horn), run on Dask like any sweep, twice: a
20-cycle burst (the paper's experiment), whose locking order k is where the spectrum (lowest
line at f/k) and the impulse timing (period k/f) agree, a reading of a transient train; and a
60-cycle drive, whose sustained order is where the output repeats every kT over the drive's last
periods (`analysis.periodicity`). The report reproduces the paper's analyses with this model,
runs the paper's chains at the paper's own drive for a list of effect sets (`EFFECT_SETS`), and
says where and by how much the model and the paper differ.

The studies: regime.py (the two sweeps), builtin_drives.py (the chains as shipped), drive_search.py
(the root finder) and paper_drive.py (the chains at the paper's drive, per effect set: effect_sets.py),
over the paper's numbers (paper.py). Their figures: figures.py. Their Markdown: markdown.py (tables
and readings) and template.py (the report's prose, filled from `PaperReport`). writer.py runs them in
order and writes the files.
"""

from .drive_search import DriveSearch, drive_for_peak
from .effect_sets import EFFECT_SETS, EffectSet
from .paper_drive import paper_drive

#: The Python API docs/sweeps.md names (`report.drive_for_peak`, `report.paper_drive`, `report.EFFECT_SETS`).
__all__ = ["EFFECT_SETS", "DriveSearch", "EffectSet", "drive_for_peak", "paper_drive"]
