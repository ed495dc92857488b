"""The studies, near the top floor: sweeps on Dask, the stress cases, the paper report and the regime map, the
benchmarks. They compose the floors below (physics, analysis, viz, and the node graph for the benchmarks) and are
what the `granchain sweep`, `report`, `regime-map` and `bench` commands run."""
