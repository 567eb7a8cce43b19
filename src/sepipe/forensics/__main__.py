"""Command line of the printed-equations forensics: ``python -m sepipe.forensics [--no-search]``.

Prints the markdown report of :func:`sepipe.forensics.render.report` (about 4 min with the subset search).
"""
from __future__ import annotations

import argparse

from .render import report


def main(argv: list[str] | None = None) -> None:
    """Command line: print the markdown report."""
    ap = argparse.ArgumentParser(prog="python -m sepipe.forensics",
                                 description="Thesis eq. (3.57) as printed: hypotheses vs Tables 4.1-4.4")
    ap.add_argument("--no-search", action="store_true", help="skip the exhaustive subset search")
    args = ap.parse_args(argv)
    print(report(search=not args.no_search))


if __name__ == "__main__":
    main()
