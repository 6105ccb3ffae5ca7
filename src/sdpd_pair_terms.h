/* -*- c++ -*- ----------------------------------------------------------
   sdpd-melt: the SDPD pair terms of Espanol & Revenga (2003), as corrected in physics.md
   section 3.  Every function here is a pure function of one pair's state.

   Notation: Fdd = F_ij / (d_i d_j), x_ij = x_i - x_j, v_ij = v_i - v_j (full vector),
   e_ij = x_ij / r.  Heat rates are "T dS/dt" (energy per time).
------------------------------------------------------------------------- */

#ifndef SDPD_MELT_PAIR_TERMS_H
#define SDPD_MELT_PAIR_TERMS_H

#include <cmath>

namespace SDPDMelt {

// Harmonic mean, used for eta, zeta and kappa of unlike particles (0 if either is 0).
inline double harmonic_mean(double a, double b) { return (a + b > 0.0) ? 2.0 * a * b / (a + b) : 0.0; }

// a_ij / Fdd = (D+2)/D eta - zeta
template <int DIM> inline double friction_a_coeff(double eta, double zeta)
{
  return (DIM + 2.0) / DIM * eta - zeta;
}

// b_ij / Fdd = (D+2) (zeta + (D-2)/D eta)
template <int DIM> inline double friction_b_coeff(double eta, double zeta)
{
  return (DIM + 2.0) * (zeta + (DIM - 2.0) / DIM * eta);
}

// Largest bulk viscosity that keeps a_ij >= 0.
template <int DIM> inline double zeta_limit(double eta) { return (DIM + 2.0) / DIM * eta; }

// theta_ij = T_i T_j / (T_i + T_j)
inline double pair_theta(double Ti, double Tj) { return Ti * Tj / (Ti + Tj); }

// Fluctuation-dissipation amplitudes: A^2 = 8 kB theta a,  B^2 = 4 kB theta (D b - (D-2) a).
inline double noise_A2(double kB, double theta, double a) { return 8.0 * kB * theta * a; }

template <int DIM> inline double noise_B2(double kB, double theta, double a, double b)
{
  return 4.0 * kB * theta * (DIM * b - (DIM - 2.0) * a);
}

// <|dPi_ij|^2> / dt = A^2 (D+2)(D-1)/(2D) + B^2 / D  (the Ito term's trace).
template <int DIM> inline double noise_trace(double A2, double B2)
{
  return A2 * (DIM + 2.0) * (DIM - 1.0) / (2.0 * DIM) + B2 / DIM;
}

// Heat-noise amplitude C^2 = 4 kB kappa T_i T_j Fdd.
inline double heat_noise_C2(double kB, double kappa, double Ti, double Tj, double Fdd)
{
  return 4.0 * kB * kappa * Ti * Tj * Fdd;
}

// Conductive heat rate into i: -2 kappa Fdd (T_i - T_j).
inline double conduction_rate(double kappa, double Fdd, double Ti, double Tj)
{
  return -2.0 * kappa * Fdd * (Ti - Tj);
}

// Viscous heating rate of each of i and j: 1/2 [a v.v + b (e.v)^2].
inline double viscous_heating(double a, double b, double vv, double ev)
{
  return 0.5 * (a * vv + b * ev * ev);
}

// Random force on i, F = dPi_ij / dt, from the symmetric part of the Wiener matrix drawn as
// standard normals: w = {xx, yy, zz, xy, xz, yz} in 3D, {xx, yy, xy} in 2D, where the diagonal
// entries have variance 1 and the off-diagonal ones variance 1/2 (the symmetrised matrix).
// dPi = [A dWbar + (B/D) tr(dW) 1] . e  =  A Wsym . e + (B - A)/D tr(W) e, scaled by sqrt(dt)/dt.
template <int DIM>
inline void random_force(double A, double B, const double *w, const double e[3], double inv_sqrt_dt,
                         double out[3])
{
  if (DIM == 3) {
    const double tr = w[0] + w[1] + w[2];
    const double iso = (B - A) / 3.0 * tr;
    out[0] = (A * (w[0] * e[0] + w[3] * e[1] + w[4] * e[2]) + iso * e[0]) * inv_sqrt_dt;
    out[1] = (A * (w[3] * e[0] + w[1] * e[1] + w[5] * e[2]) + iso * e[1]) * inv_sqrt_dt;
    out[2] = (A * (w[4] * e[0] + w[5] * e[1] + w[2] * e[2]) + iso * e[2]) * inv_sqrt_dt;
  } else {
    const double tr = w[0] + w[1];
    const double iso = (B - A) / 2.0 * tr;
    out[0] = (A * (w[0] * e[0] + w[2] * e[1]) + iso * e[0]) * inv_sqrt_dt;
    out[1] = (A * (w[2] * e[0] + w[1] * e[1]) + iso * e[1]) * inv_sqrt_dt;
    out[2] = 0.0;
  }
}

// Number of standard normals a pair needs: the symmetric Wiener matrix plus one for heat noise.
template <int DIM> constexpr int pair_noise_count() { return DIM == 3 ? 7 : 4; }

// Pair noise as standard normals scaled to the symmetrised matrix (off-diagonals / sqrt 2).
template <int DIM> inline void symmetrise_noise(double *w)
{
  constexpr double s = 0.70710678118654752440;
  if (DIM == 3) {
    w[3] *= s;
    w[4] *= s;
    w[5] *= s;
  } else {
    w[2] *= s;
  }
}

}    // namespace SDPDMelt

#endif
