"""Benchmarks, one module per benchmark (`granchain bench NAME`: the table of them is cli/bench.py's BENCHMARKS).

Each measures ratios side by side in the same run (the machines are noisy) and writes its
findings as Markdown through `emit` (the terminal by default; `granchain bench ... --markdown FILE`
also puts them into FILE, stamped with the machine and the date). common.py holds what they share:
the `Emit` type, the timers and the plain scalar loop that is the yardstick of the kernel.
"""
