"""Analysis: the paper's amplitude spectrum, spectral lines, impulse periods, long-wave theory, energy."""
