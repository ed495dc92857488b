"""`granchain export SESSION`: a session's channels as CSV, MAT, HDF5 or Parquet, with units and what made them."""

from __future__ import annotations

import argparse

FORMAT_HELP = "csv (commented header), mat (MATLAB 5: t, input, output), h5 (HDF5 with attributes), parquet"


def register(sub: argparse._SubParsersAction) -> None:
    from ..io.exports import DEFAULT_TOPICS, TOPICS

    p = sub.add_parser("export", help="write a session's channels as csv, mat, h5 or parquet for lab software")
    p.add_argument("session", metavar="SESSION", help="a session file (.mcap) or a bag folder")
    p.add_argument("--format", metavar="FORMAT", help=f"{FORMAT_HELP} (default: the ending of --out, else h5)")
    p.add_argument("--topics", nargs="+", metavar="NAME", help=f"what to export: {', '.join(TOPICS)} "
                   f"(default {' '.join(DEFAULT_TOPICS)}; spectrum and chain_state in h5 and mat)")  # fmt: skip
    p.add_argument("--out", metavar="PATH", help="the file to write (default: SESSION with the format's ending)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..io.exports import FORMATS, check_topics, output_path, read_session_channels, write_export
    from ..io.sessions.common import SessionError

    fmt = _format(args, FORMATS)
    names = check_topics(args.topics, fmt)
    out = output_path(args.session, fmt, args.out)
    try:
        export = read_session_channels(args.session, names)
    except SessionError as exc:
        raise SessionError(f"{exc} (export reads finished sessions only: `granchain recover` salvages the "
                           "complete chunks, then export the salvage)") from None  # fmt: skip
    write_export(export, out, fmt)
    n = len(export.t)
    print(f"wrote {out}: {', '.join(export.channels)} ({n} samples at {export.sample_rate:g} Hz from "
          f"{export.start:g} s){', spectrum' if export.spectrum is not None else ''}"
          f"{', chain_state' if export.chain_state is not None else ''}")  # fmt: skip
    if export.metadata.get("missing_topics"):
        print(f"  not in the session: {export.metadata['missing_topics']}")
    for gap in export.gaps:
        print(f"  gap in {gap.channel}: {gap.samples_missing} samples missing from {gap.start:.9g} s to "
              f"{gap.end:.9g} s (NaN in the file, in its gap table)")  # fmt: skip
    return 0


def _format(args: argparse.Namespace, formats: tuple[str, ...]) -> str:
    """--format, else the one --out's ending names, else h5; a --format that --out's ending contradicts is refused
    (`--out x.csv` wrote HDF5 under a .csv name)."""
    import os

    from ..base.errors import OptionError

    ending = os.path.splitext(str(args.out or ""))[1].lower().lstrip(".")
    named = {"hdf5": "h5"}.get(ending, ending) if ending in (*formats, "hdf5") else None
    if args.format is None:
        return named or "h5"
    fmt = args.format.lower().lstrip(".")
    if fmt not in formats:
        raise OptionError("--format", args.format, f"is not one of {', '.join(formats)}")
    if named is not None and named != fmt:
        raise OptionError("--out", args.out, f"ends in .{ending}, which is not the --format {fmt} file it would hold")
    return fmt
