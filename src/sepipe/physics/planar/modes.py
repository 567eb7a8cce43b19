"""Linear modes of the planar ribbon about its equilibrium: the gyroscopic in-plane problem and the
out-of-plane string problem (docs/derivation.md, section 11, eqs. P6-P9).

In-plane, ``M qddot + G qdot + K q = 0`` with ``K = diag(K_xx, K_yy)`` and ``G = 2 Omega [[0, -M], [M, 0]]``;
the state-space pencil (P7) is solved densely (``scipy.linalg.eig``) or, for sparse FEM models, by
shift-invert ``eigs`` at 0 from a fixed start vector. Out-of-plane, ``K_zz Z = omega^2 M Z``. Every mode is
labelled by its kinetic-energy fractions. SI units (rad/s, s, m).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .. import forces
from ..discretization.model import Model, _gram

LABELS = ("pendulum", "lateral", "longitudinal", "out_of_plane_pendulum", "out_of_plane")


@dataclass(frozen=True)
class PlanarModes:
    """Linear modes, longest period first.

    ``omega`` (rad/s), ``period`` (s), ``label`` (one of :data:`LABELS`), ``plane`` ("in" / "out"),
    ``fraction`` (k, 3): kinetic-energy fractions in x (radial), y (along-track), z (out-of-plane);
    ``shapes`` (3, n, k) real coordinate shapes, with x = shapes[0] cos(omega t), y = shapes[1] sin(omega t),
    z = shapes[2] cos(omega t), each mode scaled to unit generalized mass.
    """

    omega: np.ndarray
    period: np.ndarray
    label: np.ndarray
    plane: np.ndarray
    fraction: np.ndarray
    shapes: np.ndarray


def stiffness_blocks(model: Model, qx) -> dict[str, np.ndarray]:
    """K_xx, K_yy, K_zz of (P6) at the equilibrium ``qx`` (N/m), dense or sparse like the model."""
    p = model.params
    r = model.radii(qx)
    lam = 1.0 + p.eps0 + model.D @ qx
    geo = _gram(model.D, model.c_el * (lam - 1.0) / lam)
    yy, zz = forces.lateral_gradients_v(r, 0.0, p.field)  # the body force's lateral gradients on the x axis
    return {"xx": model.stiffness(qx), "yy": geo - _gram(model.J, model.w * yy), "zz": geo - _gram(model.J, model.w * zz)}


def _dense(A):
    return A.toarray() if sp.issparse(A) else np.asarray(A)


def in_plane_modes(model: Model, qx, n_modes: int | None = None, coriolis: bool = True):
    """Eigenpairs of (P7): omega (k,) ascending and complex coordinate shapes (2n, k) = [phi_x; phi_y].

    ``coriolis=False`` drops G (the radial and along-track problems then decouple). Dense models give every
    mode; sparse ones the ``n_modes`` longest (default 10).
    """
    Om = model.params.Omega if coriolis else 0.0
    K = stiffness_blocks(model, qx)
    n = model.n
    if model.sparse:
        M = sp.csc_matrix(model.M)
        Kb = sp.block_diag([K["xx"], K["yy"]], format="csc")
        Mb = sp.block_diag([M, M], format="csc")
        G = sp.bmat([[None, -2.0 * Om * M], [2.0 * Om * M, None]], format="csc") if Om else sp.csc_matrix((2 * n, 2 * n))
        I = sp.identity(2 * n, format="csc")
        A = sp.bmat([[None, I], [-Kb, -G]], format="csc")
        B = sp.block_diag([I, Mb], format="csc")
        k = min(2 * (n_modes or 10), 4 * n - 2)
        # shift-invert about 0: (A - 0 B)^-1 B, fixed start vector for reproducible bytes
        lu = spla.splu(A)
        op = spla.LinearOperator(A.shape, matvec=lambda x: lu.solve(B @ x), dtype=float)
        mu, vec = spla.eigs(op, k=k, which="LM", v0=np.ones(4 * n))
        s = 1.0 / mu
    else:
        M = np.asarray(model.M)
        Kb = sla.block_diag(_dense(K["xx"]), _dense(K["yy"]))
        Mb = sla.block_diag(M, M)
        Z = np.zeros_like(M)
        G = 2.0 * Om * np.block([[Z, -M], [M, Z]])
        I = np.eye(2 * n)
        A = np.block([[np.zeros((2 * n, 2 * n)), I], [-Kb, -G]])
        B = sla.block_diag(I, Mb)
        s, vec = sla.eig(A, B)
    if np.max(np.abs(s.real)) > 1e-6 * np.max(np.abs(s)):
        raise RuntimeError(f"planar modes: eigenvalue with real part {np.max(np.abs(s.real)):.3e} 1/s; "
                           "the in-plane equilibrium is unstable")
    keep = s.imag > 0
    omega, phi = s.imag[keep], vec[:2 * n, keep]
    order = np.argsort(omega)
    omega, phi = omega[order], phi[:, order]
    if n_modes is not None:
        omega, phi = omega[:n_modes], phi[:, :n_modes]
    return omega, phi


def out_of_plane_modes(model: Model, qx, n_modes: int | None = None):
    """omega (k,) ascending and real shapes (n, k) of K_zz Z = omega^2 M Z (the meridional string problem)."""
    K = stiffness_blocks(model, qx)["zz"]
    if model.sparse:
        k = min(n_modes or 10, model.n - 2)
        lam, vec = spla.eigsh(sp.csc_matrix(K), k=k, M=sp.csc_matrix(model.M), sigma=0.0, which="LM",
                              v0=np.ones(model.n))
    else:
        lam, vec = sla.eigh(_dense(K), np.asarray(model.M))
    order = np.argsort(lam)
    lam, vec = lam[order], vec[:, order]
    if n_modes is not None:
        lam, vec = lam[:n_modes], vec[:, :n_modes]
    if np.any(lam <= 0):
        raise RuntimeError(f"planar modes: out-of-plane omega^2 = {lam.min():.3e} s^-2 <= 0, unstable")
    return np.sqrt(lam), vec


def planar_modes(model: Model, qx, n_modes: int = 6) -> PlanarModes:
    """The ``n_modes`` longest in-plane and ``n_modes`` longest out-of-plane modes, merged longest first."""
    n = model.n
    M = model.M
    w_in, phi = in_plane_modes(model, qx, n_modes)
    w_out, zsh = out_of_plane_modes(model, qx, n_modes)
    k_in = w_in.size
    frac_in = np.empty((k_in, 3))
    shapes_in = np.zeros((3, n, k_in))
    for j in range(k_in):
        px, py = phi[:n, j], phi[n:, j]
        ex = float(np.real(np.conj(px) @ (M @ px)))
        ey = float(np.real(np.conj(py) @ (M @ py)))
        # rotate the phase so that the dominant component is real; then x ~ cos and y ~ sin (P8)
        dom = px if ex >= ey else py
        i = int(np.argmax(np.abs(dom)))
        rot = np.conj(dom[i]) / abs(dom[i])
        if ex < ey:
            rot = rot * 1j  # y = Y sin: phi_y = -i Y
        px, py = px * rot, py * rot
        scale = np.sqrt(ex + ey)
        shapes_in[0, :, j] = px.real / scale
        shapes_in[1, :, j] = -py.imag / scale
        frac_in[j] = ex / (ex + ey), ey / (ex + ey), 0.0
    lateral = frac_in[:, 1] > frac_in[:, 0]
    label_in = np.where(lateral, "lateral", "longitudinal").astype(object)
    if lateral.any():
        label_in[int(np.argmax(lateral))] = "pendulum"
    shapes_out = np.zeros((3, n, w_out.size))
    shapes_out[2] = zsh
    label_out = np.array(["out_of_plane"] * w_out.size, dtype=object)
    if w_out.size:
        label_out[0] = "out_of_plane_pendulum"
    frac_out = np.tile([0.0, 0.0, 1.0], (w_out.size, 1))
    omega = np.concatenate([w_in, w_out])
    order = np.argsort(omega, kind="stable")
    return PlanarModes(omega=omega[order], period=2.0 * np.pi / omega[order],
                       label=np.concatenate([label_in, label_out])[order].astype(str),
                       plane=np.array(["in"] * k_in + ["out"] * w_out.size)[order],
                       fraction=np.vstack([frac_in, frac_out])[order],
                       shapes=np.concatenate([shapes_in, shapes_out], axis=2)[:, :, order])


def rigid_pendulum_omega(model: Model, qx) -> float:
    """omega of the rigid-body pendulum about the anchor (P9) at the equilibrium ``qx`` (rad/s)."""
    p = model.params
    r = model.radii(qx)
    d = r - p.R
    w = model.w
    num = np.sum(w * p.R * d * forces.radial_v(r, 0.0, p.field) / r)  # in the plane every force here is central
    den = np.sum(w[model.inertial] * d[model.inertial] ** 2)
    return float(np.sqrt(num / den))


def pendulum_estimates(model: Model, qx) -> dict[str, float]:
    """Pendulum periods (s): the rigid-body estimate (P9), the lowest lateral mode without Coriolis, and with it."""
    w_nc, phi_nc = in_plane_modes(model, qx, 12, coriolis=False)
    n = model.n
    frac_y = np.array([np.linalg.norm(phi_nc[n:, j]) > np.linalg.norm(phi_nc[:n, j]) for j in range(w_nc.size)])
    w_lat = w_nc[frac_y][0]
    modes = planar_modes(model, qx, 6)
    w_full = modes.omega[list(modes.label).index("pendulum")]
    two_pi = 2.0 * np.pi
    return {"rigid": two_pi / rigid_pendulum_omega(model, qx), "lateral_no_coriolis": two_pi / w_lat,
            "pendulum": two_pi / w_full}


__all__ = ["PlanarModes", "stiffness_blocks", "in_plane_modes", "out_of_plane_modes", "planar_modes",
           "rigid_pendulum_omega", "pendulum_estimates"]


def modal_amplitudes(model: Model, qx_eq, q, qdot, n_modes: int = 6):
    """Complex amplitudes c_j of the in-plane modes in the state (q, qdot) about the equilibrium ``qx_eq``.

    The state-space operator of (P7) is skew-adjoint in the energy inner product <z, w> = z^H diag(K, M) w, so
    its eigenvectors phi_j are orthogonal there and c_j = <phi_j, z> / <phi_j, phi_j> with z = (q - q*, qdot);
    the motion of mode j is 2 Re(c_j phi_j e^(i omega_j t)). Returns omega (k,), c (k,) and the coordinate shapes
    phi (2n, k) (x then y), longest period first. In-plane states only (q = [qx; qy]).
    """
    n = model.n
    omega, phi = in_plane_modes(model, qx_eq, n_modes)
    K = stiffness_blocks(model, qx_eq)
    dq = np.asarray(q, dtype=float).copy()
    dq[:n] -= qx_eq
    v = np.asarray(qdot, dtype=float)

    def energy_form(a, b, av, bv):
        kx = K["xx"] @ b[:n]
        ky = K["yy"] @ b[n:]
        return (np.conj(a[:n]) @ kx + np.conj(a[n:]) @ ky
                + np.conj(av[:n]) @ (model.M @ bv[:n]) + np.conj(av[n:]) @ (model.M @ bv[n:]))

    c = np.empty(omega.size, dtype=complex)
    for j in range(omega.size):
        ph, phv = phi[:, j], 1j * omega[j] * phi[:, j]
        c[j] = energy_form(ph, dq, phv, v) / energy_form(ph, ph, phv, phv)
    return omega, c, phi
