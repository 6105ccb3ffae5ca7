/* -*- c++ -*- ----------------------------------------------------------
   sdpd-melt: per-particle equations of state (physics.md section 2).

   Each particle has an internal energy U(S, V) with S its entropy measured from the
   reference state (S0 = 0 at T0, V0) and V = 1/d its volume.  T = dU/dS, P = -dU/dV.
   Per-particle constants: V0 = m / rho0, heat capacity C = m cv, bulk modulus K.

   separable (default): U = C T0 (exp(S/C) - 1) - P0 dV + K dV^2 / (2 V0)
                        T = T0 exp(S/C),  P = P0 - K dV / V0
   tait:                thermal part as separable; P = P0 + B((V0/V)^gamma - 1), B = K/gamma
   taylor (the seed's eqs. 15, 19, 20): second-order expansion around (T0, V0, S0 = 0)
                        with G = (dT/dV)_S = -alpha K T0 / C (alpha: thermal expansion, 1/K)
------------------------------------------------------------------------- */

#ifndef SDPD_MELT_EOS_H
#define SDPD_MELT_EOS_H

#include <cmath>

namespace SDPDMelt {

enum EOSKind { EOS_SEPARABLE = 0, EOS_TAIT = 1, EOS_TAYLOR = 2 };

// Material constants of one atom type (deck units).
struct Material {
  double rho0 = 0.0;     // rest mass density
  double c = 0.0;        // (artificial) sound speed; K = rho0 c^2
  double K = 0.0;        // adiabatic bulk modulus
  double cv = 0.0;       // specific heat at constant volume, energy/(mass temperature)
  double eta = 0.0;      // shear viscosity
  double zeta = 0.0;     // bulk viscosity
  double kappa = 0.0;    // thermal conductivity
  double T0 = 0.0;       // reference temperature (S = 0)
  double P0 = 0.0;       // reference (background) pressure
  double alpha = 0.0;    // thermal expansion coefficient (taylor EOS only)
  double gamma = 7.0;    // Tait exponent (tait EOS only)
};

struct ThermoState {
  double T, P;
};

// ---- separable -------------------------------------------------------------------------------
inline double separable_temperature(double S, double C, double T0) { return T0 * std::exp(S / C); }

inline double linear_pressure(double V, double V0, double K, double P0)
{
  return P0 - K * (V - V0) / V0;
}

inline double linear_mech_energy(double V, double V0, double K, double P0)
{
  const double dV = V - V0;
  return -P0 * dV + 0.5 * K * dV * dV / V0;
}

inline double separable_thermal_energy(double S, double C, double T0)
{
  return C * T0 * std::expm1(S / C);
}

// ---- Tait ------------------------------------------------------------------------------------
inline double tait_pressure(double V, double V0, double K, double P0, double gamma)
{
  return P0 + (K / gamma) * (std::pow(V0 / V, gamma) - 1.0);
}

inline double tait_mech_energy(double V, double V0, double K, double P0, double gamma)
{
  const double B = K / gamma;
  return -P0 * (V - V0) + B * V0 * (std::pow(V0 / V, gamma - 1.0) - 1.0) / (gamma - 1.0) +
      B * (V - V0);
}

// ---- Taylor (seed) ---------------------------------------------------------------------------
inline double taylor_dTdV(const Material &mat, double C) { return -mat.alpha * mat.K * mat.T0 / C; }

// The Hessian of U must be positive definite: K T0 / (V0 C) > G^2.
inline bool taylor_is_convex(const Material &mat, double V0, double C)
{
  const double G = taylor_dTdV(mat, C);
  return mat.K * mat.T0 / (V0 * C) > G * G;
}

// ---- dispatch --------------------------------------------------------------------------------
template <int EOS>
inline ThermoState eos_state(double S, double V, double V0, double C, const Material &mat)
{
  ThermoState st;
  if (EOS == EOS_TAYLOR) {
    const double G = taylor_dTdV(mat, C);
    const double dV = V - V0;
    st.T = mat.T0 + G * dV + mat.T0 * S / C;
    st.P = mat.P0 - mat.K * dV / V0 - G * S;
  } else {
    st.T = separable_temperature(S, C, mat.T0);
    st.P = EOS == EOS_TAIT ? tait_pressure(V, V0, mat.K, mat.P0, mat.gamma)
                           : linear_pressure(V, V0, mat.K, mat.P0);
  }
  return st;
}

template <int EOS>
inline double eos_energy(double S, double V, double V0, double C, const Material &mat)
{
  if (EOS == EOS_TAYLOR) {
    const double G = taylor_dTdV(mat, C);
    const double dV = V - V0;
    return -mat.P0 * dV + mat.T0 * S + 0.5 * mat.K * dV * dV / V0 + G * dV * S +
        0.5 * mat.T0 * S * S / C;
  }
  const double mech = EOS == EOS_TAIT ? tait_mech_energy(V, V0, mat.K, mat.P0, mat.gamma)
                                      : linear_mech_energy(V, V0, mat.K, mat.P0);
  return separable_thermal_energy(S, C, mat.T0) + mech;
}

// Entropy that gives temperature T at V = V0 (used to set initial temperatures).
template <int EOS> inline double eos_entropy_for_temperature(double T, double C, const Material &mat)
{
  if (EOS == EOS_TAYLOR) return C * (T - mat.T0) / mat.T0;
  return C * std::log(T / mat.T0);
}

// Entropy after atom receives the heat Q (energy) at fixed volume, chosen so that the internal
// energy rises by exactly Q: U(S + dS, V) - U(S, V) = Q.  Returns NaN when Q would take away
// more than the particle's thermal energy (a time step far beyond the thermal limit).
template <int EOS>
inline double entropy_after_heat(double S, double Q, double V, double V0, double C,
                                 const Material &mat)
{
  if (EOS == EOS_TAYLOR) {
    // T dS + T0 dS^2 / (2C) = Q, with T the temperature at (S, V)
    const double T = eos_state<EOS_TAYLOR>(S, V, V0, C, mat).T;
    const double disc = T * T + 2.0 * mat.T0 * Q / C;
    if (!(disc >= 0.0)) return std::nan("");
    return S + 2.0 * Q / (T + std::sqrt(disc));    // the stable root of the quadratic
  }
  // C T0 (exp((S + dS)/C) - exp(S/C)) = Q
  const double x = Q / (C * separable_temperature(S, C, mat.T0));
  if (!(x > -1.0)) return std::nan("");
  return S + C * std::log1p(x);
}

inline double entropy_after_heat_any(int eos, double S, double Q, double V, double V0, double C,
                                     const Material &mat)
{
  if (eos == EOS_TAYLOR) return entropy_after_heat<EOS_TAYLOR>(S, Q, V, V0, C, mat);
  return entropy_after_heat<EOS_SEPARABLE>(S, Q, V, V0, C, mat);
}

inline ThermoState eos_state_any(int eos, double S, double V, double V0, double C,
                                 const Material &mat)
{
  if (eos == EOS_TAYLOR) return eos_state<EOS_TAYLOR>(S, V, V0, C, mat);
  if (eos == EOS_TAIT) return eos_state<EOS_TAIT>(S, V, V0, C, mat);
  return eos_state<EOS_SEPARABLE>(S, V, V0, C, mat);
}

inline double eos_energy_any(int eos, double S, double V, double V0, double C, const Material &mat)
{
  if (eos == EOS_TAYLOR) return eos_energy<EOS_TAYLOR>(S, V, V0, C, mat);
  if (eos == EOS_TAIT) return eos_energy<EOS_TAIT>(S, V, V0, C, mat);
  return eos_energy<EOS_SEPARABLE>(S, V, V0, C, mat);
}

inline double eos_entropy_for_temperature_any(int eos, double T, double C, const Material &mat)
{
  if (eos == EOS_TAYLOR) return eos_entropy_for_temperature<EOS_TAYLOR>(T, C, mat);
  return eos_entropy_for_temperature<EOS_SEPARABLE>(T, C, mat);
}

}    // namespace SDPDMelt

#endif
