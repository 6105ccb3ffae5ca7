/* ----------------------------------------------------------------------
   sdpd-melt: compute sdpd/melt/dt (see compute_sdpd_melt_dt.h, doc/compute_sdpd_melt_dt.rst)
------------------------------------------------------------------------- */

#include "compute_sdpd_melt_dt.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "pair_sdpd_melt.h"
#include "update.h"

#include "sdpd_limits.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace SDPDMelt;

ComputeSDPDMeltDt::ComputeSDPDMeltDt(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr)
{
  if (narg != 3)
    error->all(FLERR, "compute {} takes no arguments after the style (got {})", style, narg - 3);
  scalar_flag = vector_flag = 1;
  size_vector = 5;
  extscalar = 0;
  extvector = 0;
  vector = new double[size_vector];
}

ComputeSDPDMeltDt::~ComputeSDPDMeltDt()
{
  delete[] vector;
}

void ComputeSDPDMeltDt::init()
{
  pair = dynamic_cast<PairSDPDMelt *>(force->pair_match("^sdpd/melt", 0));
  if (!pair) error->all(FLERR, "compute {} needs pair_style sdpd/melt", style);
}

double ComputeSDPDMeltDt::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  compute_vector();
  scalar = vector[4];
  return scalar;
}

// Per atom the limits of its own material and kernel; the group's limits are the minima.
// The sound limit uses the largest speed of the group (|v| of any atom can reach any other).
void ComputeSDPDMeltDt::compute_vector()
{
  invoked_vector = update->ntimestep;
  const double *const *const v = atom->v;
  const double *const *const f = atom->f;
  const int *const mask = atom->mask;
  const int *const type = atom->type;
  const int nlocal = atom->nlocal;
  double vmax = 0.0, amax = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !pair->has_material(type[i])) continue;
    vmax = std::fmax(vmax, std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]));
    const double m = pair->particle_mass(i);
    const double fa = std::sqrt(f[i][0] * f[i][0] + f[i][1] * f[i][1] + f[i][2] * f[i][2]);
    amax = std::fmax(amax, fa * force->ftm2v / m);
  }
  double both[2] = {vmax, amax}, all[2];
  MPI_Allreduce(both, all, 2, MPI_DOUBLE, MPI_MAX, world);
  double local[4] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !pair->has_material(type[i])) continue;
    const Material &m = pair->material(type[i]);
    const double h = 0.5 * pair->cutoff(type[i], type[i]);
    local[0] = std::fmin(local[0], sound_limit(h, m.c, all[0]));
    local[1] = std::fmin(local[1], viscous_limit(h, m.eta, m.rho0));
    local[2] = std::fmin(local[2], thermal_limit(h, m.rho0, m.cv, m.kappa));
    local[3] = std::fmin(local[3], force_limit(h, all[1]));
  }
  double global[4];
  MPI_Allreduce(local, global, 4, MPI_DOUBLE, MPI_MIN, world);
  double smallest = HUGE_VAL;
  for (int k = 0; k < 4; k++) {
    vector[k] = global[k];
    smallest = std::fmin(smallest, global[k]);
  }
  vector[4] = smallest;
}
