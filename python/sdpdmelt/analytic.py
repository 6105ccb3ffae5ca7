"""Analytic solutions used to validate sdpd-melt (physics.md section 6)."""
from __future__ import annotations

from dataclasses import dataclass
from math import erf, sqrt

import numpy as np


@dataclass(frozen=True)
class Material:
    """Thermal properties: conductivity k (W/m/K), density rho (kg/m^3), heat capacity c (J/kg/K)."""

    k: float
    rho: float
    c: float

    @property
    def effusivity(self) -> float:
        """e = sqrt(k rho c)."""
        return sqrt(self.k * self.rho * self.c)

    @property
    def diffusivity(self) -> float:
        """alpha = k / (rho c)."""
        return self.k / (self.rho * self.c)


def contact_temperature(m1: Material, t1: float, m2: Material, t2: float) -> float:
    """Temperature of the interface of two half-spaces brought into contact at T1 and T2."""
    e1, e2 = m1.effusivity, m2.effusivity
    return (e1 * t1 + e2 * t2) / (e1 + e2)


def contact_profile(x: np.ndarray, t: float, m1: Material, t1: float, m2: Material,
                    t2: float) -> np.ndarray:
    """T(x, t) for half-space 1 at x < 0 and half-space 2 at x > 0, in contact from t = 0."""
    tc = contact_temperature(m1, t1, m2, t2)
    x = np.asarray(x, dtype=float)
    verf = np.vectorize(erf)
    left = tc + (t1 - tc) * verf(-x / (2.0 * np.sqrt(m1.diffusivity * t)))
    right = tc + (t2 - tc) * verf(x / (2.0 * np.sqrt(m2.diffusivity * t)))
    return np.where(x < 0.0, left, right)


def fit_contact_temperature(x: np.ndarray, temp: np.ndarray, t: float, m1: Material, t1: float,
                            m2: Material, t2: float) -> float:
    """Least-squares contact temperature of a measured profile, the erf shapes being fixed.

    The analytic profile is linear in Tc: T = Tc (1 - erf(|x|/2 sqrt(alpha t))) + T_far erf(...).
    """
    x = np.asarray(x, dtype=float)
    verf = np.vectorize(erf)
    alpha = np.where(x < 0.0, m1.diffusivity, m2.diffusivity)
    shape = verf(np.abs(x) / (2.0 * np.sqrt(alpha * t)))
    far = np.where(x < 0.0, t1, t2)
    basis = 1.0 - shape
    return float(np.sum(basis * (np.asarray(temp) - far * shape)) / np.sum(basis * basis))


def periodic_interface_distance(x: np.ndarray, length: float) -> np.ndarray:
    """Signed distance to the nearest interface of a periodic slab [0, L) holding material 1 in
    [0, L/2) and material 2 in [L/2, L): negative on the side of material 1."""
    x = np.mod(np.asarray(x, dtype=float), length)
    d_mid = x - 0.5 * length                      # interface at L/2: material 1 at d < 0
    d_wrap = np.where(x < 0.5 * length, x, x - length)    # interface at 0: material 1 at d > 0
    return np.where(np.abs(d_mid) < np.abs(d_wrap), d_mid, -d_wrap)
