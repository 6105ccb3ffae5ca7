/* ----------------------------------------------------------------------
   sdpd-melt: fix sdpd/melt/nve (see fix_sdpd_melt_nve.h and doc/fix_sdpd_melt_nve.rst)
------------------------------------------------------------------------- */

#include "fix_sdpd_melt_nve.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "pair_sdpd_melt.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace FixConst;

FixSDPDMeltNVE::FixSDPDMeltNVE(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), dtv(0.0), dtf(0.0), dth(0.0), fresh_compute(true)
{
  if (narg != 3)
    error->all(FLERR, "fix {} takes no arguments after the style (got {})", style, narg - 3);
  dynamic_group_allow = 1;
  time_integrate = 1;
}

int FixSDPDMeltNVE::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

void FixSDPDMeltNVE::init()
{
  pair = dynamic_cast<PairSDPDMelt *>(force->pair_match("^sdpd/melt", 0));
  if (!pair) error->all(FLERR, "fix {} needs pair_style sdpd/melt (alone or in hybrid)", style);
  reset_dt();
}

void FixSDPDMeltNVE::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
  dth = 0.5 * update->dt;
}

/* ----------------------------------------------------------------------
   Half kick of v and S with the forces and heat rates of the last pair compute.

   The pair computes heating and noise work with the velocities v_ref it saw; the kicks change
   the kinetic energy by F.(v_old + v_new)/2 dt/2.  The difference for the non-conservative
   force G (dissipative + random) is booked as heat, so that the energy lost by the kicks is
   exactly what the entropy receives:  dQ = -G.(vbar - v_ref) dt/2.  With v_ref = v_old in the
   kick right after a compute and v_ref = v_old - dt/2 F/m in the kick after it, that is
   -dt^2/(8m) G.F and -3 dt^2/(8m) G.F.  Its mean over the noise is the Ito drift
   -1/4 sum_j (1/m_i + 1/m_j) Tr_ij dt of Espanol & Revenga.  The entropy then follows from
   U(S + dS) - U(S) = dQ exactly (PairSDPDMelt::entropy_after_heat).
------------------------------------------------------------------------- */

void FixSDPDMeltNVE::kick(double booking)
{
  double *const *const v = atom->v;
  const double *const *const f = atom->f;
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
  double *const S = pair->entropy();
  const double *const q = pair->heat_rate();
  const double *const *const g = pair->nonconservative_force();
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = pair->particle_mass(i);
    const double dtfm = dtf / m;
    const double gf = g[i][0] * f[i][0] + g[i][1] * f[i][1] + g[i][2] * f[i][2];
    const double Q = dth * q[i] - booking * dtv * dtv / m * gf;
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
    v[i][2] += dtfm * f[i][2];
    const double Snew = pair->entropy_after_heat(i, S[i], Q);
    if (!std::isfinite(Snew))
      error->one(FLERR,
                 "fix {}: atom {} would lose more than its thermal energy in one step (heat {} "
                 "with temperature {} at step {}): the time step is far above the thermal limit",
                 style, atom->tag[i], Q, pair->temperature()[i], update->ntimestep);
    S[i] = Snew;
  }
}

void FixSDPDMeltNVE::initial_integrate(int /*vflag*/)
{
  if (!pair->has_state())
    error->all(FLERR, "fix {}: pair sdpd/melt has not computed a state yet", style);
  kick(fresh_compute ? 1.0 / 8.0 : 3.0 / 8.0);
  fresh_compute = false;
  double *const *const x = atom->x;
  const double *const *const v = atom->v;
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    x[i][0] += dtv * v[i][0];
    x[i][1] += dtv * v[i][1];
    x[i][2] += dtv * v[i][2];
  }
}

void FixSDPDMeltNVE::final_integrate()
{
  kick(1.0 / 8.0);
}

// After the set-up compute the velocities are those the pair saw.
void FixSDPDMeltNVE::setup(int /*vflag*/)
{
  fresh_compute = true;
}
