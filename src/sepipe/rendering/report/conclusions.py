"""Report section "Verdicts on the thesis' conclusions": the records of
:func:`sepipe.analysis.verdicts.conclusions` worded by ``templates/conclusions.md``."""
from __future__ import annotations

import numpy as np

from ...analysis import published as pub
from ..labels import fem_name
from ..markdown import md_table
from .prose import fill

__all__ = ["conclusion_text", "conclusions_markdown"]

T = "conclusions"
# the thesis' published numbers its claims quote
CLAIM_FIELDS = {"offset_start_km": pub.OFFSET_START_KM, "offset_max_above_km": pub.OFFSET_MAX_ABOVE_KM,
                "offset_max_below_km": pub.OFFSET_MAX_BELOW_KM, "offset_amplitude_km": pub.OFFSET_AMPLITUDE_KM}


def _part_block(item: str, part: dict) -> str:
    if item == "4":
        return f"part.4.{part['kind']}"
    if item == "5" and part["no_climber_amplitude_km"] is None:
        return "part.5.no_baseline"
    return f"part.{item}"


def conclusion_text(record: dict) -> tuple[str, str]:
    """Claim and evidence of one verdict record.

    Parameters
    ----------
    record : dict
        One record of :func:`sepipe.analysis.verdicts.conclusions`.

    Returns
    -------
    claim, evidence : str
    """
    item = record["item"]
    fields = {**CLAIM_FIELDS, **record}
    if "parts" in record:
        fields["parts"] = "; ".join(fill(T, _part_block(item, p), **{**fields, **p}) for p in record["parts"])
    block = f"evidence.{item}"
    if item == "2" and record["consistent_at_rest"]:
        block += ".consistent_at_rest"
    if item == "4.1":
        fields["target_is"] = fem_name(record["target_source"], record["target_resolution"])
        fields["within"] = fill(T, "within.4.1" if np.isfinite(record["within_n"]) else "within.4.1.never",
                                **fields)
    return fill(T, f"claim.{item}", **fields), fill(T, block, **fields)


def conclusions_markdown(items) -> str:
    """The verdict table: thesis item, claim, verdict, deciding numbers.

    Parameters
    ----------
    items : list of dict
        :func:`sepipe.analysis.verdicts.conclusions`.

    Returns
    -------
    str
        A markdown table.
    """
    rows = []
    for c in items:
        claim, evidence = conclusion_text(c)
        rows.append([c["item"], claim, f"**{c['verdict']}**", evidence])
    return md_table(["thesis", "claim", "verdict", "deciding numbers"], rows)
