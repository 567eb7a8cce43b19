"""`make bench`: timings of the simulation, the modal solvers and the full reproduction.

Prints one JSON record and appends it, with machine, date, commit and load average, as one line to
bench/history.jsonl (the history; docs/performance.md quotes the current figures).
Never run by the tests. Usage: python bench/run_bench.py [--no-pipeline]
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

import sepipe
from sepipe.physics.longitudinal.integrate import integrate
from sepipe.physics.longitudinal.modal import linear_modes
from sepipe.pipeline.api import build_model
from sepipe.pipeline.provenance import git_commit

ROOT = Path(__file__).resolve().parents[1]
CASE = ["constants=consistent", "station.mass_t=200", "counterweight.scale=0.95"]
DAY = 86400.0
N_OUT = 721  # 2-minute samples, the pipeline's default


def timed(fn, repeat=5):
    """Median wall time (s) of ``repeat`` calls after one warm-up, and the last result."""
    fn()
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times)), out


def bench_simulation(n_modes: int) -> dict:
    cfg = sepipe.compose(CASE + [f"model.n_modes={n_modes}"])
    m = build_model(cfg)
    z = np.zeros(m.n)
    s = cfg.sim
    ref = integrate(m, z, z, DAY, N_OUT, rtol=1e-12, atol_m=1e-7, backend="scipy")
    wall, tr = timed(lambda: integrate(m, z, z, DAY, N_OUT, method=s.solver, rtol=s.rtol, atol_m=s.atol_m,
                                       backend=s.backend))
    err = float(np.abs(m.probes["station"] @ (tr.q - ref.q)).max())
    return {"n_modes": n_modes, "wall_ms": 1e3 * wall, "rhs_evaluations": tr.nfev, "station_error_m": err}


def bench_modes(overrides: list[str]) -> dict:
    cfg = sepipe.compose(CASE + overrides)

    def run():
        m = build_model(cfg)
        return linear_modes(m, None, cfg.model.n_linear_modes)

    wall, mo = timed(run, repeat=3)
    return {"config": " ".join(overrides), "wall_ms": 1e3 * wall, "first_period_h": float(mo.period[0] / 3600)}


def bench_transit() -> dict:
    """Issue 10's target: a 1 t climber ground to GEO at 200 km/h (the thesis preset, about 7.4 days) at N = 10
    (sine), compiled path (sim.backend=auto), 10-minute samples; error of the station against rtol 1e-12."""
    from sepipe.physics.transit import climbers
    from sepipe.physics.transit import solve as transit_solve
    from sepipe.physics.transit.profile import Transit
    from sepipe.pipeline.parameters import to_params

    p = to_params(sepipe.compose(["constants=thesis"])).with_(m_e=0.0)
    model = build_model(sepipe.compose(["constants=thesis", "model.n_modes=10"]), p)
    trip = Transit(0.0, p.L01, 200 / 3.6, 600.0)
    system = climbers.TransitSystem(model, climbers.rows_for(model, "sine"), [trip], [1000.0])
    z, T = np.zeros(model.n), trip.arrival_s
    n_out = int(T // 600) + 1
    wall, run = timed(lambda: transit_solve.simulate(system, z, z, T, n_out), repeat=3)
    ref = transit_solve.simulate(system, z, z, T, n_out, rtol=1e-12, atol_m=1e-7)
    station = model.probes["station"]
    return {"duration_days": T / DAY, "n_modes": 10, "wall_s": wall, "integrator": run.integrator,
            "rhs_evaluations": run.nfev,
            "station_error_m": float(np.abs(station @ (run.q - ref.q)).max()),
            "station_peak_m": float(np.abs(station @ ref.q).max())}


def bench_planar() -> dict:
    """Issue 12's target: a 10-day planar run with a 2 t ground-to-GEO climb at 200 km/h (case
    planar_convergence) at the N the convergence study finds converged to 0.1 % on the libration (N = 6:
    the peak changes by 0.03 % from 5 to 6 and 0.004 % from 6 to 7, report/STUDIES.md), the whole
    sepipe.simulate (integration, modes, quasi-static states, residual), target <= 30 s; the libration's error
    against N = 12."""
    cfg = sepipe.compose(["case=planar_convergence", "model.n_modes=6"])
    wall, ds = timed(lambda: sepipe.simulate(cfg), repeat=2)
    ref = sepipe.simulate(sepipe.compose(["case=planar_convergence", "model.n_modes=12"]))
    lib, lib_ref = ds["libration_station"].values, ref["libration_station"].values
    return {"duration_days": float(ds["time"].values[-1]) / 24.0, "n_modes": 6, "wall_s": wall,
            "integrator": ds.attrs["integrator"], "rhs_evaluations": int(ds.attrs["rhs_evaluations"]),
            "libration_peak_deg": float(np.abs(lib).max()),
            "libration_error_vs_n12_deg": float(np.abs(lib - lib_ref).max())}


def bench_environment() -> dict:
    """Issue 22's target: a 30-day planar run with out-of-plane motion under the Moon, the Sun and sunlight
    pressure at the tides study's resolution (case tides_month, legendre_log N = 8), the whole sepipe.simulate
    on the compiled path (tidal-line fit included), target <= 20 s; the station's out-of-plane excursion."""
    cfg = sepipe.compose(["constants=earth", "case=tides_month", "environment.solar_pressure=true"])
    wall, ds = timed(lambda: sepipe.simulate(cfg), repeat=2)
    return {"duration_days": float(ds["time"].values[-1]) / 24.0, "n_modes": int(cfg.model.n_modes),
            "wall_s": wall, "integrator": ds.attrs["integrator"], "rhs_evaluations": int(ds.attrs["rhs_evaluations"]),
            "station_out_of_plane_max_km": float(np.abs(ds["station_out_of_plane"].values).max())}


def bench_pipeline() -> dict:
    """Full `snakemake -j2` from clean in a temporary copy of the workflow."""
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for item in ("Snakefile", "conf", "workflow", "rules", "src"):
            src = ROOT / item
            if src.is_dir():
                shutil.copytree(src, tmp / item)
            elif src.exists():
                shutil.copy(src, tmp / item)
        env = dict(os.environ, SEPIPE_CONF_DIR=str(tmp / "conf"))
        plan = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--quiet", "rules"], cwd=tmp, env=env,
                              capture_output=True, text=True)
        totals = [ln.split()[-1] for ln in (plan.stdout + plan.stderr).splitlines() if ln.startswith("total")]
        jobs = int(totals[0]) if totals else 0
        t0 = time.perf_counter()
        res = subprocess.run([sys.executable, "-m", "snakemake", "-j2", "--quiet", "rules"], cwd=tmp, env=env,
                             capture_output=True, text=True)
        wall = time.perf_counter() - t0
        if res.returncode != 0:
            raise RuntimeError(res.stderr[-2000:])
        peak_kib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    # start-up cost of one job: the imports of a rule script in a fresh interpreter
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c",
                    "import sepipe.pipeline.runner, sepipe.pipeline.api, sepipe.analysis.catalog, xarray, scipy"],
                   check=True)
    start = time.perf_counter() - t0
    return {"wall_s": wall, "jobs": jobs, "process_start_s": start,
            "start_share": min(1.0, jobs * start / (2.0 * wall)) if wall > 0 else float("nan"),
            "peak_rss_mib_largest_job": peak_kib / 1024.0}


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--no-pipeline", action="store_true", help="skip the full reproduction")
    args = ap.parse_args(argv)
    record = {
        "date": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%MZ"),
        "load_1min": os.getloadavg()[0],  # other work on the machine when the bench started
        "commit": git_commit()[:12],
        "machine": f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}",
        "simulation_24h": [bench_simulation(n) for n in (5, 10, 20, 40)],
        "transit_ground_to_geo": bench_transit(),
        "planar_10_days": bench_planar(),
        "environment_30_days": bench_environment(),
        "modes": [bench_modes(o) for o in (["model.n_modes=5"], ["model.n_modes=40"],
                                           ["model.method=fem", "model.n_elements=500"],
                                           ["model.method=fem", "model.n_elements=3000"])],
    }
    if not args.no_pipeline:
        record["pipeline"] = bench_pipeline()
    line = json.dumps(record)
    print(line)
    with (ROOT / "bench" / "history.jsonl").open("a") as fh:
        fh.write(json.dumps(record, sort_keys=True) + "\n")
    return record


if __name__ == "__main__":
    main()
