/* ----------------------------------------------------------------------
   sdpd-melt: fix sdpd/melt/nve (see fix_sdpd_melt_nve.h and doc/fix_sdpd_melt_nve.rst)
------------------------------------------------------------------------- */

#include "fix_sdpd_melt_nve.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "pair_sdpd_melt.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixSDPDMeltNVE::FixSDPDMeltNVE(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), dtv(0.0), dtf(0.0), dth(0.0)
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

// Half step of v and S with the forces and heat rates of the last pair compute.
void FixSDPDMeltNVE::kick()
{
  double *const *const v = atom->v;
  const double *const *const f = atom->f;
  const double *const rmass = atom->rmass;
  const double *const mass = atom->mass;
  const int *const type = atom->type;
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
  double *const S = pair->entropy();
  const double *const q = pair->heat_rate();
  const double *const T = pair->temperature();
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
    v[i][2] += dtfm * f[i][2];
    S[i] += dth * q[i] / T[i];
  }
}

void FixSDPDMeltNVE::initial_integrate(int /*vflag*/)
{
  if (!pair->has_state())
    error->all(FLERR, "fix {}: pair sdpd/melt has not computed a state yet", style);
  kick();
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
  kick();
}
