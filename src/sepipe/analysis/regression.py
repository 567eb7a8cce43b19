"""CI regression check of the reproduction report's numbers on a reduced grid.

``pytest tests/test_report.py`` rebuilds the report's frames on a reduced grid (:data:`REDUCED`: N = 3, 12 h
runs, a few sweep members and sensitivity items, FEM with 50 elements; about 30 s) and compares them with
the committed ``data/reference/report_*.csv`` (:data:`COMPARED` columns). After an intended physics change
regenerate the references with::

    .venv/bin/python -m sepipe.analysis.regression --write-reference

and without the flag the command compares and prints the mismatches (exit status 1 if there are any).
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from .verdicts import PRESETS, convergence_table, thesis_tables

__all__ = ["COMPARED", "REDUCED", "REFERENCE_DIR", "compare", "main", "read_reference", "reduced_frames",
           "reduced_inputs", "write_reference"]

REFERENCE_DIR = Path(__file__).resolve().parents[3] / "data" / "reference"
PROG = "python -m sepipe.analysis.regression"

REDUCED = {
    "extra": ["model.n_modes=3", "sim.duration_h=12"],
    "members": {"station_mass": ["mass_t-50", "mass_t-200", "mass_t-500"],
                "counterweight_mass": ["scale-0.909091", "scale-1.09091"],
                "climber_mass": ["mass_kg-100", "mass_kg-1000"], "station_offset": ["run"],
                "convergence": ["n_modes-1", "n_modes-2", "n_modes-3"],
                "convergence_legendre": ["n_modes-1", "n_modes-2", "n_modes-3"], "convergence_fem": ["n_elements-25"]},
    "sensitivity": ["baseline", "day_sidereal", "geo_radius_derived", "offset_static_load", "all_consistent"],
}
# Columns compared with the references, per frame: (key columns, value columns)
COMPARED = {
    "tables": (["table", "preset", "row", "quantity"], ["ours", "deviation_pct"]),
    "convergence": (["preset", "source", "resolution"], ["first_mode_period_h", "station_period_h",
                                                          "station_amplitude_km"]),
    "sensitivity": (["label"], ["station_amplitude_km", "station_min_km", "station_max_km", "station_period_h",
                                "first_mode_period_h", "station_equilibrium_km", "station_equilibrium_above_sync_km",
                                "residual_at_zero_N", "counterweight_mass_t", "upper_amplitude_km",
                                "counterweight_amplitude_km"]),
    "attribution": (["direction", "change"], ["station_equilibrium_km", "counterweight_equilibrium_km",
                                              "counterweight_mass_t", "synchronous_radius_km"]),
    "design": (["preset", "quantity"], ["ours"]),
    "linear": (["preset", "station_mass_t", "method", "n"], ["first_mode_period_h"]),
}


def reduced_inputs(workdir) -> dict:
    """Runs, sensitivity and checks on the reduced grid (:data:`REDUCED`).

    Parameters
    ----------
    workdir : str or pathlib.Path
        Folder for the runs (``<preset>/<case>/``).

    Returns
    -------
    dict of str to pandas.DataFrame
        ``cat``, ``sens``, ``attr``, ``design``, ``linear``: the frames
        :func:`sepipe.rendering.report.build_report` takes.
    """
    from . import sensitivity as S
    from .catalog import catalog_case

    workdir = Path(workdir)
    for preset in PRESETS:
        for case, labels in REDUCED["members"].items():
            catalog_case([f"constants={preset}", f"case={case}", *REDUCED["extra"]], workdir / preset / case,
                         only=labels)
    cat = pd.concat([pd.read_csv(workdir / p / c / "catalog.csv") for p in PRESETS for c in REDUCED["members"]],
                    ignore_index=True)
    items = [it for it in S.ITEMS if it[0] in REDUCED["sensitivity"]]
    return {"cat": cat, "sens": S.sensitivity_table(items, extra=REDUCED["extra"]),
            "attr": S.attribution_table(extra=REDUCED["extra"][:1]),
            "design": S.design_table(n_elements=50, n_modes=5),
            "linear": S.linear_periods(station_masses=(200.0,), n_modes=(3,), n_elements=(50,))}


def reduced_frames(inputs: dict) -> dict:
    """The frames that are compared with ``data/reference/report_<name>.csv``.

    Parameters
    ----------
    inputs : dict
        :func:`reduced_inputs`.

    Returns
    -------
    dict of str to pandas.DataFrame
        One frame per key of :data:`COMPARED`.
    """
    return {"tables": thesis_tables(inputs["cat"]), "convergence": convergence_table(inputs["cat"], inputs["linear"]),
            "sensitivity": inputs["sens"], "attribution": inputs["attr"], "design": inputs["design"],
            "linear": inputs["linear"]}


def compare(name: str, new: pd.DataFrame, ref: pd.DataFrame, rtol: float, atol: float) -> list[str]:
    """Mismatches of frame ``name`` against its reference.

    Parameters
    ----------
    name : str
        Key of :data:`COMPARED` (its key and value columns).
    new, ref : pandas.DataFrame
        The recomputed frame and the reference.
    rtol, atol : float
        Tolerances of :func:`numpy.isclose` (NaN equals NaN).

    Returns
    -------
    list of str
        Missing and extra rows and values outside the tolerances; empty if they match.
    """
    keys, values = COMPARED[name]
    a = new.set_index(keys)[values]
    b = ref.set_index(keys)[values]
    problems = [f"{name}: row {k} missing" for k in b.index.difference(a.index)]
    problems += [f"{name}: row {k} not in the reference" for k in a.index.difference(b.index)]
    common = b.index.intersection(a.index)
    for col in values:
        x, y = a.loc[common, col].to_numpy(float), b.loc[common, col].to_numpy(float)
        bad = ~np.isclose(x, y, rtol=rtol, atol=atol, equal_nan=True)
        problems += [f"{name}: {k} {col} = {xv!r}, reference {yv!r}" for k, xv, yv in
                     zip(common[bad], x[bad], y[bad])]
    return problems


def write_reference(frames: dict, folder=REFERENCE_DIR) -> list[Path]:
    """Write ``report_<name>.csv`` for every frame (only the compared columns, 12 significant digits).

    Parameters
    ----------
    frames : dict of str to pandas.DataFrame
        :func:`reduced_frames`.
    folder : str or pathlib.Path
        Where to write; default :data:`REFERENCE_DIR`.

    Returns
    -------
    list of pathlib.Path
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, df in frames.items():
        keys, values = COMPARED[name]
        path = folder / f"report_{name}.csv"
        df[keys + values].to_csv(path, index=False, float_format="%.12g")
        paths.append(path)
    return paths


def read_reference(name: str, folder=REFERENCE_DIR) -> pd.DataFrame:
    """The reference ``report_<name>.csv`` (column ``table`` read as text: "4.1", not 4.1)."""
    return pd.read_csv(Path(folder) / f"report_{name}.csv", dtype={"table": str})


def main(argv=None) -> int:
    """``python -m sepipe.analysis.regression [--write-reference]``: recompute the reduced grid and compare it
    with the references, or overwrite them."""
    import tempfile

    ap = argparse.ArgumentParser(prog=PROG, description=main.__doc__)
    ap.add_argument("--write-reference", action="store_true", help="overwrite data/reference/report_*.csv")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        frames = reduced_frames(reduced_inputs(tmp))
    if args.write_reference:
        for p in write_reference(frames):
            print(p)
        return 0
    problems = [m for name, df in frames.items() for m in compare(name, df, read_reference(name), 1e-6, 1e-5)]
    print("\n".join(problems) or "reduced grid matches the references")
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main())
