// Unit tests of the pure physics functions of sdpd-melt (kernels, EOS, pair terms, random
// numbers).  No LAMMPS needed.
//   sdpd_unit_tests            run all, print "N passed, M failed"
//   sdpd_unit_tests --list     list test names
//   sdpd_unit_tests NAME ...   run the named tests
#include "sdpd_eos.h"
#include "sdpd_kernels.h"
#include "sdpd_pair_terms.h"
#include "sdpd_random.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

using namespace SDPDMelt;

namespace {

struct Test {
  std::string name;
  std::function<bool()> run;
};
std::vector<Test> &registry()
{
  static std::vector<Test> tests;
  return tests;
}
struct Register {
  Register(const char *name, std::function<bool()> fn) { registry().push_back({name, fn}); }
};
#define TEST(name)                            \
  bool test_##name();                         \
  Register reg_##name(#name, test_##name);    \
  bool test_##name()

bool check(bool ok, const char *what, double got, double want, double tol)
{
  if (!ok) std::printf("    FAIL %s: got %.17g, expected %.17g (tolerance %.3g)\n", what, got, want, tol);
  return ok;
}
bool near_rel(const char *what, double got, double want, double rtol)
{
  return check(std::fabs(got - want) <= rtol * std::fabs(want), what, got, want, rtol);
}
bool near_abs(const char *what, double got, double want, double atol)
{
  return check(std::fabs(got - want) <= atol, what, got, want, atol);
}

// Gauss-Legendre (5 points) on many sub-intervals: exact for the kernel polynomials.
double integrate(const std::function<double(double)> &fn, double a, double b, int n = 64)
{
  static const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                               0.9061798459386640};
  static const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};
  double sum = 0.0, h = (b - a) / n;
  for (int k = 0; k < n; k++) {
    const double mid = a + (k + 0.5) * h;
    for (int g = 0; g < 5; g++) sum += wg[g] * 0.5 * h * fn(mid + 0.5 * h * xg[g]);
  }
  return sum;
}

bool kernel_normalisation(int kernel, int dim)
{
  const double h = 0.37;
  const KernelCoeffs k = kernel_coeffs(kernel, dim, h);
  const double integral = integrate(
      [&](double r) {
        const double shell = dim == 3 ? 4.0 * kPi * r * r : 2.0 * kPi * r;
        return shell * kernel_w_any(kernel, r, k);
      },
      0.0, h);
  // The quadrature is exact for polynomials of degree <= 9: round-off only.
  bool ok = near_rel("integral of W", integral, 1.0, 1e-12);
  // F = -W'/r against a central difference (truncation error ~ eps^2 W''' ~ 1e-8 relative).
  for (double q : {0.1, 0.35, 0.6, 0.9}) {
    const double r = q * h, eps = 1e-5 * h;
    const double dW = (kernel_w_any(kernel, r + eps, k) - kernel_w_any(kernel, r - eps, k)) / (2 * eps);
    ok &= near_rel("F = -W'/r", kernel_f_any(kernel, r, k), -dW / r, 1e-7);
  }
  ok &= near_abs("W(h) = 0", kernel_w_any(kernel, h, k), 0.0, 0.0);
  return ok;
}

TEST(kernel_lucy_3d) { return kernel_normalisation(KERNEL_LUCY, 3); }
TEST(kernel_lucy_2d) { return kernel_normalisation(KERNEL_LUCY, 2); }
TEST(kernel_wendland_3d) { return kernel_normalisation(KERNEL_WENDLAND_C2, 3); }
TEST(kernel_wendland_2d) { return kernel_normalisation(KERNEL_WENDLAND_C2, 2); }

Material water()
{
  Material m;
  m.rho0 = 1000.0;
  m.c = 20.0;
  m.K = m.rho0 * m.c * m.c;
  m.cv = 4186.0;
  m.T0 = 293.15;
  m.P0 = 100.0;
  m.alpha = 2.07e-4;
  m.gamma = 7.0;
  return m;
}

// T = dU/dS and P = -dU/dV by central differences, for one EOS at a few states.
bool eos_derivatives(int eos)
{
  const Material m = water();
  const double mass = 1e-6, V0 = mass / m.rho0, C = mass * m.cv;
  bool ok = true;
  for (double sv : {-0.03, 0.0, 0.05}) {        // S / C: about -9 K to +15 K
    for (double vv : {-0.004, 0.0, 0.006}) {    // (V - V0) / V0
      const double S = sv * C, V = V0 * (1.0 + vv);
      const double eS = 1e-4 * C, eV = 1e-5 * V0;
      const ThermoState st = eos_state_any(eos, S, V, V0, C, m);
      const double dUdS =
          (eos_energy_any(eos, S + eS, V, V0, C, m) - eos_energy_any(eos, S - eS, V, V0, C, m)) / (2 * eS);
      const double dUdV =
          (eos_energy_any(eos, S, V + eV, V0, C, m) - eos_energy_any(eos, S, V - eV, V0, C, m)) / (2 * eV);
      // central differences: truncation ~ (eps)^2 relative, round-off ~ 1e-16 U / eps
      ok &= near_rel("T = dU/dS", st.T, dUdS, 1e-7);
      ok &= near_abs("P = -dU/dV", st.P, -dUdV, 1e-7 * (m.K + std::fabs(m.P0)));
    }
  }
  // entropy_for_temperature inverts T(S, V0)
  const double S = eos_entropy_for_temperature_any(eos, 300.0, C, m);
  ok &= near_rel("T(S(300 K))", eos_state_any(eos, S, V0, V0, C, m).T, 300.0, 1e-12);
  return ok;
}

TEST(eos_separable_derivatives) { return eos_derivatives(EOS_SEPARABLE); }
TEST(eos_tait_derivatives) { return eos_derivatives(EOS_TAIT); }
TEST(eos_taylor_derivatives) { return eos_derivatives(EOS_TAYLOR); }

TEST(eos_separable_is_exact_for_constant_cv)
{
  // Heating at constant V from T0 to T1 costs C (T1 - T0) exactly.
  const Material m = water();
  const double mass = 1e-6, V0 = mass / m.rho0, C = mass * m.cv;
  const double S1 = eos_entropy_for_temperature<EOS_SEPARABLE>(m.T0 + 20.0, C, m);
  const double dU = eos_energy<EOS_SEPARABLE>(S1, V0, V0, C, m) - eos_energy<EOS_SEPARABLE>(0.0, V0, V0, C, m);
  return near_rel("U(T0+20) - U(T0)", dU, 20.0 * C, 1e-12);
}

TEST(eos_taylor_convexity)
{
  Material m = water();
  const double mass = 1e-6, V0 = mass / m.rho0, C = mass * m.cv;
  bool ok = check(taylor_is_convex(m, V0, C), "water at 20 C is convex", 0, 1, 0);
  m.alpha = 1.0;    // absurd expansion: (dT/dV)^2 exceeds K T0 / (V0 C)
  ok &= check(!taylor_is_convex(m, V0, C), "alpha = 1/K is not convex", 1, 0, 0);
  return ok;
}

TEST(philox_known_answers)
{
  // Known-answer vectors of Random123 (kat_vectors, philox4x32_10).
  struct Kat {
    uint32_t ctr[4], key[2], out[4];
  } kats[] = {
      {{0, 0, 0, 0}, {0, 0}, {0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}},
      {{0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff},
       {0xffffffff, 0xffffffff},
       {0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}},
      {{0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344},
       {0xa4093822, 0x299f31d0},
       {0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}}};
  bool ok = true;
  for (const Kat &k : kats) {
    const Philox4x32 r = philox4x32_10(k.ctr, k.key);
    for (int n = 0; n < 4; n++) ok &= check(r.v[n] == k.out[n], "philox word", r.v[n], k.out[n], 0);
  }
  return ok;
}

TEST(pair_noise_is_symmetric_and_keyed)
{
  double a[8], b[8], c[8], d[8];
  pair_gaussians(7, 1000, 12, 345, 2, a);
  pair_gaussians(7, 1000, 345, 12, 2, b);
  pair_gaussians(7, 1001, 12, 345, 2, c);
  pair_gaussians(8, 1000, 12, 345, 2, d);
  bool ok = true;
  for (int n = 0; n < 8; n++) {
    ok &= check(a[n] == b[n], "same numbers for (i,j) and (j,i)", a[n], b[n], 0);
    ok &= check(a[n] != c[n], "other numbers at the next step", a[n], c[n], 0);
    ok &= check(a[n] != d[n], "other numbers with another seed", a[n], d[n], 0);
  }
  return ok;
}

TEST(gaussian_moments)
{
  // 4e5 normals: standard errors 1.6e-3 (mean), 2.2e-3 (variance), 3.9e-3 (4th moment / 3).
  const int npairs = 50000;
  double s1 = 0, s2 = 0, s4 = 0, cross = 0;
  long n = 0;
  for (int p = 0; p < npairs; p++) {
    double g[8];
    pair_gaussians(12345, 77, p, p + 1, 2, g);
    for (int k = 0; k < 8; k++) {
      s1 += g[k];
      s2 += g[k] * g[k];
      s4 += g[k] * g[k] * g[k] * g[k];
      n++;
    }
    cross += g[0] * g[5];
  }
  bool ok = near_abs("mean", s1 / n, 0.0, 5 * 1.6e-3);
  ok &= near_abs("variance", s2 / n, 1.0, 5 * 2.2e-3);
  ok &= near_abs("kurtosis / 3", s4 / n / 3.0, 1.0, 5 * 3.9e-3);
  ok &= near_abs("correlation of two entries", cross / npairs, 0.0, 5.0 / std::sqrt(double(npairs)));
  return ok;
}

// The random force's covariance against the fluctuation-dissipation amplitudes.
template <int DIM> bool noise_covariance()
{
  const double kB = 1.380649e-23, Ti = 300.0, Tj = 310.0, eta = 1e-3, zeta = 2e-4, Fdd = 3.0;
  const double a = friction_a_coeff<DIM>(eta, zeta) * Fdd, b = friction_b_coeff<DIM>(eta, zeta) * Fdd;
  const double theta = pair_theta(Ti, Tj);
  const double A2 = noise_A2(kB, theta, a), B2 = noise_B2<DIM>(kB, theta, a, b);
  const double A = std::sqrt(A2), B = std::sqrt(B2);
  const double dt = 1e-3;
  double e[3] = {0.48, -0.6, DIM == 3 ? 0.64 : 0.0};
  const double norm = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  for (double &c : e) c /= norm;
  const int nsample = 200000;
  double total = 0, normal = 0;
  for (int s = 0; s < nsample; s++) {
    double g[8];
    pair_gaussians(99, s, 1, 2, DIM == 3 ? 2 : 1, g);
    symmetrise_noise<DIM>(g);
    double fr[3];
    random_force<DIM>(A, B, g, e, 1.0 / std::sqrt(dt), fr);
    const double fe = fr[0] * e[0] + fr[1] * e[1] + fr[2] * e[2];
    total += (fr[0] * fr[0] + fr[1] * fr[1] + fr[2] * fr[2]) * dt;
    normal += fe * fe * dt;
  }
  total /= nsample;
  normal /= nsample;
  // <|dPi|^2> = Tr dt; normal part: A^2 + 2A(B-A)/D + (B-A)^2/D per dt.
  const double want_total = noise_trace<DIM>(A2, B2);
  const double want_normal = A2 + 2 * A * (B - A) / DIM + (B - A) * (B - A) / DIM;
  // sample variance of a chi-square-like mean: relative standard error <= sqrt(2/n) = 3.2e-3
  bool ok = near_rel("<|F|^2> dt", total, want_total, 5 * 3.2e-3);
  ok &= near_rel("<(F.e)^2> dt", normal, want_normal, 5 * 3.2e-3);
  // antisymmetry: the same Wiener matrix with e -> -e gives -F
  double g[8], f1[3], f2[3];
  pair_gaussians(99, 5, 1, 2, 2, g);
  symmetrise_noise<DIM>(g);
  const double me[3] = {-e[0], -e[1], -e[2]};
  random_force<DIM>(A, B, g, e, 1.0, f1);
  random_force<DIM>(A, B, g, me, 1.0, f2);
  for (int k = 0; k < 3; k++) ok &= near_abs("F(-e) = -F(e)", f1[k] + f2[k], 0.0, 1e-30);
  return ok;
}

TEST(noise_covariance_3d) { return noise_covariance<3>(); }
TEST(noise_covariance_2d) { return noise_covariance<2>(); }

TEST(friction_coefficients)
{
  // 3D: a = 5/3 eta - zeta, b = 5 (zeta + eta/3); 2D: a = 2 eta - zeta, b = 4 zeta.
  const double eta = 2.0, zeta = 0.5;
  bool ok = near_rel("a 3d", friction_a_coeff<3>(eta, zeta), 5.0 / 3.0 * eta - zeta, 1e-15);
  ok &= near_rel("b 3d", friction_b_coeff<3>(eta, zeta), 5.0 * (zeta + eta / 3.0), 1e-15);
  ok &= near_rel("a 2d", friction_a_coeff<2>(eta, zeta), 2.0 * eta - zeta, 1e-15);
  ok &= near_rel("b 2d", friction_b_coeff<2>(eta, zeta), 4.0 * zeta, 1e-15);
  // the seed's B^2 in 3D: 8 kB theta (5/3 eta + 8 zeta) Fdd
  const double a = friction_a_coeff<3>(eta, zeta), b = friction_b_coeff<3>(eta, zeta);
  ok &= near_rel("B^2 3d", noise_B2<3>(1.0, 1.0, a, b), 8.0 * (5.0 / 3.0 * eta + 8.0 * zeta), 1e-14);
  ok &= near_rel("zeta limit 3d", zeta_limit<3>(eta), 5.0 / 3.0 * eta, 1e-15);
  ok &= near_rel("harmonic mean", harmonic_mean(2.1, 0.561), 2 * 2.1 * 0.561 / 2.661, 1e-15);
  return ok;
}

}    // namespace

int main(int argc, char **argv)
{
  if (argc > 1 && std::strcmp(argv[1], "--list") == 0) {
    for (const Test &t : registry()) std::printf("%s\n", t.name.c_str());
    return 0;
  }
  int passed = 0, failed = 0;
  for (const Test &t : registry()) {
    bool selected = argc == 1;
    for (int a = 1; a < argc; a++) selected |= t.name == argv[a];
    if (!selected) continue;
    const bool ok = t.run();
    std::printf("%s %s\n", ok ? "PASS" : "FAIL", t.name.c_str());
    (ok ? passed : failed)++;
  }
  if (passed + failed == 0) {
    std::printf("no test matched\n");
    return 2;
  }
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed ? 1 : 0;
}
