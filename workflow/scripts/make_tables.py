"""Snakemake rule make_tables: Tables 4.1-4.4 and the design table of one preset, CSV and Markdown."""
import logging
from pathlib import Path

import pandas as pd

from sepipe import compose
from sepipe.analysis import tables
from sepipe.physics.design import counterweight_mass
from sepipe.physics.design import summary as design_summary
from sepipe.physics.params import KM
from sepipe.pipeline.parameters import to_params
from sepipe.rendering.markdown import markdown

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
preset = sm.wildcards.preset
station = pd.read_csv(sm.input.station_mass)
cw = pd.read_csv(sm.input.counterweight_mass)
climber = pd.read_csv(sm.input.climber_mass)

p = to_params(compose([f"constants={preset}"]))
numbers = design_summary(p)
numbers["counterweight_mass_144000km_t"] = counterweight_mass(p, 144000.0 * KM) / 1e3

built = {
    "table_4_1": tables.table_4_1(station),
    "table_4_2": tables.table_4_2(station),
    "table_4_3": tables.table_4_3(climber),
    "table_4_4": tables.table_4_4(station, cw),
    "design": tables.design_table(numbers),
}
for name, df in built.items():
    csv = Path(sm.output[f"{name}_csv"])
    csv.parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(csv, index=False)
    text = markdown(df, f"{tables.CAPTIONS[name]} Preset: {preset}.", tables.NOTES[name])
    Path(sm.output[f"{name}_md"]).write_text(text)
    logging.info("%s: %d rows -> %s", name, len(df), csv)
