"""Reading the run catalog: the rows of one case, a cell as a number, the actuators. Written once for the report's
sections and the figures (sepipe.rendering)."""
from __future__ import annotations

import math

import pandas as pd

from ..physics.control.actuator import SITES

ACTUATORS = SITES  # ("anchor", "counterweight"): the control study's actuators, in report order


def case_rows(catalog: pd.DataFrame, case: str, by: str | None = None) -> pd.DataFrame:
    """The rows of ``case`` (none if the catalog has no ``case`` column), sorted by column ``by`` if given."""
    rows = catalog[catalog["case"] == case] if "case" in catalog else catalog.iloc[:0]
    return rows.sort_values(by) if by is not None and not rows.empty else rows


def number(x) -> float:
    """A catalog cell as a float; NaN for an empty, missing or non-numeric cell."""
    try:
        return float(x)
    except (TypeError, ValueError):
        return math.nan


def cell(row, key) -> float:
    """``row[key]`` as a float (NaN when the row has no such column)."""
    return number(row.get(key, math.nan))
