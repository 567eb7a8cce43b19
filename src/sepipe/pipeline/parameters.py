"""From a validated config (thesis units) to SI :class:`~sepipe.physics.params.Params`, filling derived values."""
from __future__ import annotations

import math

from omegaconf import DictConfig

from ..physics import design
from ..physics import forces
from ..physics.params import HOUR, KM, TONNE, Params, geo_radius
from .schema import Motion


def _base(cfg: DictConfig) -> dict:
    c = cfg.constants
    R = c.earth_radius_km * KM
    mu = c.mu_km3_s2 * KM**3
    Omega = 2.0 * math.pi / (c.day_h * HOUR)
    R_G = geo_radius(mu, Omega) if c.geo_radius_km is None else c.geo_radius_km * KM
    g = mu / R**2 if c.gravity_m_s2 is None else float(c.gravity_m_s2)
    eps0 = float(c.prestrain)
    L = cfg.ribbon.length_km * KM
    L01 = design.lower_length(R, R_G, eps0) if cfg.ribbon.lower_length_km is None \
        else cfg.ribbon.lower_length_km * KM
    L02 = design.upper_length(L, L01, eps0) if cfg.ribbon.upper_length_km is None \
        else cfg.ribbon.upper_length_km * KM
    return dict(R=R, mu=mu, Omega=Omega, R_G=R_G, g=g, h=c.char_height_km * KM, A_m=c.area_max_mm2 * 1e-6,
                E=c.youngs_modulus_gpa * 1e9, eps0=eps0, L01=L01, L02=L02, L=L)


def geometry_checks(cfg: DictConfig) -> None:
    """Ribbon longer than the GEO altitude, consistent lengths, climber on the ribbon (ValueError)."""
    b = _base(cfg)
    geo_alt_km = (b["R_G"] - b["R"]) / KM
    if cfg.ribbon.length_km <= geo_alt_km:
        raise ValueError(f"ribbon.length_km: must exceed the GEO altitude {geo_alt_km:.1f} km "
                         f"(got {cfg.ribbon.length_km:g})")
    if b["L01"] <= 0:
        if cfg.ribbon.lower_length_km is None:  # derived by eq. 2.15: the GEO radius is below the surface
            raise ValueError(f"constants.geo_radius_km: GEO radius {b['R_G'] / KM:.1f} km must exceed "
                             f"constants.earth_radius_km = {b['R'] / KM:g}")
        raise ValueError(f"ribbon.lower_length_km: must be > 0 (got {b['L01'] / KM:g})")
    if b["L02"] <= 0:
        raise ValueError(f"ribbon.upper_length_km: must be > 0 (got {b['L02'] / KM:g}); "
                         "ribbon.length_km too short for the lower ribbon")
    L_from_parts = (b["L01"] + b["L02"]) * (1.0 + b["eps0"])
    if cfg.ribbon.upper_length_km is not None and abs(L_from_parts / b["L"] - 1.0) > 1e-3:
        raise ValueError(f"ribbon.length_km: {cfg.ribbon.length_km:g} disagrees with (lower + upper)(1 + eps0)"
                         f" = {L_from_parts / KM:.1f} km; set ribbon.upper_length_km=null to derive it")
    L0_km = (b["L01"] + b["L02"]) / KM
    pos = cfg.climber.position_km
    if not (0.0 < pos < L0_km):  # also for a massless climber: a position off the ribbon is a typo
        raise ValueError(f"climber.position_km: must be in (0, {L0_km:.1f}) km, on the unstretched ribbon "
                         f"(got {pos:g})")


def unstretched_length_km(cfg: DictConfig) -> float:
    """Unstretched ribbon length L01 + L02 (km) of a case."""
    b = _base(cfg)
    return (b["L01"] + b["L02"]) / KM


def _tide(cfg: DictConfig):
    """The tides' block of the force field (:mod:`sepipe.pipeline.ephemeris`), or None when both are off and
    there is no sunlight pressure (which needs the Sun's table: then packed with both GMs 0)."""
    env = cfg.get("environment") or {}
    if not (env.get("moon", False) or env.get("sun", False) or env.get("solar_pressure", False)):
        return None
    from . import ephemeris

    return ephemeris.tide_block(env.epoch, float(env.longitude_deg), cfg.sim.duration_h * HOUR,
                                bool(env.moon), bool(env.sun))


def _srp(cfg: DictConfig, R: float):
    """Sunlight pressure's block of the force field (:func:`sepipe.physics.solarpressure.pack`), or None (off);
    the shadow's Earth radius is the case's ``constants.earth_radius_km``."""
    env = cfg.get("environment") or {}
    if not env.get("solar_pressure", False):
        return None
    from ..physics import solarpressure
    from .schema import Face

    return solarpressure.pack(float(env.srp_specular), float(env.srp_diffuse), Face(env.srp_face).value, R)


def to_params(cfg: DictConfig) -> Params:
    """SI parameters of a case; m_c from eq. (2.13) when ``counterweight.mass_t`` is null, times scale.

    ``m_e`` is the thesis' static climber (eq. 3.6, ``climber.motion=static``); climbers in transit are not part of
    the ribbon's parameters (their masses: :func:`sepipe.pipeline.build.climber_masses`), so m_e = 0 for them."""
    b = _base(cfg)
    b.pop("L")
    env = cfg.get("environment") or {}
    static = Motion(cfg.climber.motion) is Motion.static
    p = Params(**b, m_s=cfg.station.mass_t * TONNE, m_c=0.0, m_e=cfg.climber.mass_kg if static else 0.0,
               d_e=cfg.climber.position_km * KM, climber_inertia=bool(cfg.climber.radial_inertia),
               j2=forces.J2_EARTH if env.get("j2", False) else 0.0, j2_radius=forces.J2_RADIUS, tide=_tide(cfg),
               width=float(cfg.ribbon.get("width_m", 1.0)), srp=_srp(cfg, b["R"]))
    m_c = design.counterweight_mass(p) if cfg.counterweight.mass_t is None else cfg.counterweight.mass_t * TONNE
    return p.with_(m_c=m_c * cfg.counterweight.scale)
