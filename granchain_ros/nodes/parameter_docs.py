"""docs/nodes.md's parameter tables, generated from the nodes' declarations (`nodes.parameters`).

python -m granchain_ros.nodes.parameter_docs --markdown docs/nodes.md           # rewrite the tables
python -m granchain_ros.nodes.parameter_docs --markdown docs/nodes.md --check   # exit 1 when out of date
"""

from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Sequence
from pathlib import Path

from ..base.outputs import write_atomic
from . import chain, function_generator, horn, recorder, sources, spectrum, twin, vibrometer, visualiser
from .parameters import Table, markdown_table


def node_tables() -> dict[str, tuple[str, Table]]:
    """Every node's (entry point, parameter table), by node name, in the order docs/nodes.md shows them."""
    return {
        "function_generator": ("granchain-function-generator", function_generator.PARAMETERS),
        "horn": ("granchain-horn", horn.PARAMETERS),
        "chain": ("granchain-chain", chain.PARAMETERS),
        "vibrometer": ("granchain-vibrometer", vibrometer.PARAMETERS),
        "spectrum": ("granchain-spectrum", spectrum.PARAMETERS),
        "recorder": ("granchain-recorder", recorder.PARAMETERS),
        "file_source": ("granchain-file-source", sources.FILE_SOURCE_PARAMETERS),
        "replay": ("granchain-replay", sources.REPLAY_PARAMETERS),
        "visualiser": ("granchain-visualiser", visualiser.PARAMETERS),
        "twin": ("granchain-twin", twin.PARAMETERS),
    }


_BLOCK = re.compile(r"(<!-- parameters: (\w+) -->\n)(.*?)(<!-- end parameters: \2 -->)", re.DOTALL)


def update_markdown(text: str) -> str:
    """`text` with each node's table rewritten between its marker comments.

    The markers are ``<!-- parameters: NODE -->`` and ``<!-- end parameters: NODE -->``.

    Every node must have its block; a block for an unknown node is an error.
    """
    tables = node_tables()
    found: list[str] = []

    def table_for(match: re.Match) -> str:
        node = match.group(2)
        if node not in tables:
            raise ValueError(f"docs block for an unknown node: {node}")
        found.append(node)
        return f"{match.group(1)}{markdown_table(tables[node][1])}\n{match.group(4)}"

    updated = _BLOCK.sub(table_for, text)
    missing = [n for n in tables if n not in found]
    if missing:
        raise ValueError(f"no <!-- parameters: NODE --> block for {', '.join(missing)}")
    return updated


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m granchain_ros.nodes.parameter_docs", description=__doc__.split("\n")[0]
    )
    parser.add_argument("--markdown", metavar="FILE.md", required=True, help="the docs file whose tables to rewrite")
    parser.add_argument("--check", action="store_true", help="only say whether the file is up to date (exit 1 if not)")
    args = parser.parse_args(argv)
    path = Path(args.markdown)
    text = path.read_text()
    try:
        updated = update_markdown(text)
    except ValueError as exc:
        print(f"granchain: {path}: {exc}", file=sys.stderr)
        return 2
    if args.check:
        if updated != text:
            print(f"granchain: {path}: parameter tables differ from the nodes' declarations; run without --check")
            return 1
        return 0
    if updated != text:
        write_atomic(path, updated)
        print(f"rewrote the parameter tables in {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
