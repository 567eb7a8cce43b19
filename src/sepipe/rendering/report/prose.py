"""The report's wording: templates in ``src/sepipe/rendering/templates/<section>.md``, filled from records.

Template files
--------------
A file holds named blocks. A block starts with a line ``<!-- name -->`` (name: letters, digits, ``_ . -``)
and runs to the next such line; text before the first block is a comment for the reader. Lines of a
paragraph are joined with one space and a blank line separates paragraphs, so a template can be wrapped
freely: the text it produces is the same.

Fields are :meth:`str.format` fields, ``{name}`` or ``{name:spec}`` (``{name:+.2f}``); ``{{`` and ``}}`` are
literal braces. :func:`fill` writes a missing number (None, NaN, infinity) as ``—`` whatever the spec and a
list of numbers as ``a, b, c`` with the spec applied to each. Which block is used, and the numbers in it, is
decided by the code (:mod:`sepipe.analysis.verdicts` and the section modules); the templates only word it.
"""
from __future__ import annotations

import functools
import math
import re
import string
from pathlib import Path

import numpy as np

from ..markdown import NOT_APPLICABLE

__all__ = ["TEMPLATE_DIR", "blocks", "fill", "join"]

TEMPLATE_DIR = Path(__file__).resolve().parents[1] / "templates"
_MARKER = re.compile(r"^<!-- ([\w.-]+) -->$")


class _Formatter(string.Formatter):
    """str.format with "—" for a missing number and comma-separated lists."""

    def format_field(self, value, format_spec):
        if isinstance(value, (list, tuple, np.ndarray)):
            return ", ".join(self.format_field(v, format_spec) for v in value)
        if value is None or (isinstance(value, (float, np.floating)) and not math.isfinite(value)):
            return NOT_APPLICABLE
        return format(value, format_spec)


_FORMATTER = _Formatter()


def _unwrap(lines: list[str]) -> str:
    paragraphs, current = [], []
    for line in lines + [""]:
        if line.strip():
            current.append(line.strip())
        elif current:
            paragraphs.append(" ".join(current))
            current = []
    return "\n\n".join(paragraphs)


@functools.cache
def blocks(section: str) -> dict[str, str]:
    """The blocks of ``templates/<section>.md``.

    Parameters
    ----------
    section : str
        File name without ``.md``.

    Returns
    -------
    dict of str to str
        Block name -> template text (paragraphs unwrapped).
    """
    out, name, lines = {}, None, []
    for line in (TEMPLATE_DIR / f"{section}.md").read_text(encoding="utf-8").splitlines():
        m = _MARKER.match(line.strip())
        if m:
            if name is not None:
                out[name] = _unwrap(lines)
            name, lines = m.group(1), []
            if name in out:
                raise ValueError(f"templates/{section}.md: block {name!r} defined twice")
        elif name is not None:
            lines.append(line)
    if name is not None:
        out[name] = _unwrap(lines)
    return out


def fill(section: str, name: str, /, **fields) -> str:
    """Block ``name`` of ``templates/<section>.md`` with its fields filled.

    Parameters
    ----------
    section, name : str
        Template file (without ``.md``) and block.
    **fields
        Values of the block's fields; numbers, lists of numbers or text.

    Returns
    -------
    str
        The text. KeyError names a block or field that does not exist.
    """
    try:
        template = blocks(section)[name]
    except KeyError:
        raise KeyError(f"templates/{section}.md has no block {name!r}") from None
    return _FORMATTER.vformat(template, (), fields)


def join(section: str, name: str, records, sep: str = "; ", **common) -> str:
    """:func:`fill` of block ``name`` for each record (a mapping of fields, plus ``common``), joined by ``sep``."""
    return sep.join(fill(section, name, **{**common, **record}) for record in records)
