/* ----------------------------------------------------------------------
   sdpd-melt: fix sdpd/melt/wall (see fix_sdpd_melt_wall.h and doc/fix_sdpd_melt_wall.rst)
------------------------------------------------------------------------- */

#include "fix_sdpd_melt_wall.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "pair_sdpd_melt.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   fix ID group sdpd/melt/wall T_wall
------------------------------------------------------------------------- */

FixSDPDMeltWall::FixSDPDMeltWall(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), T_wall(0.0), dth(0.0), heat_in(0.0), power_last(0.0)
{
  if (narg != 4)
    error->all(FLERR, "fix {}: expected T_wall (temperature) after the style (got {} arguments)",
               style, narg - 3);
  T_wall = utils::numeric(FLERR, arg[3], false, lmp);
  if (!(T_wall > 0.0))
    error->all(FLERR, "fix {}: T_wall = {} is out of range (must be > 0, temperature)", style,
               arg[3]);
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  ecouple_flag = 1;
  restart_global = 1;
}

int FixSDPDMeltWall::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

void FixSDPDMeltWall::init()
{
  pair = dynamic_cast<PairSDPDMelt *>(force->pair_match("^sdpd/melt", 0));
  if (!pair) error->all(FLERR, "fix {} needs pair_style sdpd/melt", style);
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
  int bad = 0;
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & groupbit) && !pair->has_material(atom->type[i])) bad = atom->type[i];
  int bad_any = 0;
  MPI_Allreduce(&bad, &bad_any, 1, MPI_INT, MPI_MAX, world);
  if (bad_any)
    error->all(FLERR, "fix {}: group {} has atoms of type {}, which has no pair sdpd/melt material",
               style, group->names[igroup], bad_any);
  // nothing else may move the wall or change its entropy
  for (auto *fix : modify->get_fix_list()) {
    if (fix == this || !(fix->time_integrate || utils::strmatch(fix->style, "^sdpd/melt/phase")))
      continue;
    int overlap = 0, any = 0;
    for (int i = 0; i < nlocal; i++)
      if ((mask[i] & groupbit) && (mask[i] & fix->groupbit)) overlap = 1;
    MPI_Allreduce(&overlap, &any, 1, MPI_INT, MPI_MAX, world);
    if (any)
      error->all(FLERR, "fix {}: atoms of group {} are also in the group of fix {} ({}); wall "
                 "atoms must not be integrated", style, group->names[igroup], fix->id, fix->style);
  }
  // the wall's entropy: set before the set-up compute so that it sees T_wall
  double *const S = pair->entropy();
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    S[i] = pair->entropy_for_temperature(i, T_wall);
    if (!std::isfinite(S[i]))
      error->one(FLERR, "fix {}: atom {} (type {}) cannot hold T_wall = {}: above the melting "
                 "temperature of a solid type", style, atom->tag[i], atom->type[i], T_wall);
  }
  reset_dt();
}

void FixSDPDMeltWall::reset_dt()
{
  dth = 0.5 * update->dt;
}

void FixSDPDMeltWall::hold()
{
  double *const *const v = atom->v;
  const int *const mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) v[i][0] = v[i][1] = v[i][2] = 0.0;
}

// Heat rate from the wall into the rest of the system: minus what its atoms receive.
double FixSDPDMeltWall::wall_power()
{
  const double *const q = pair->heat_rate();
  const int *const mask = atom->mask;
  double local = 0.0, global = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) local -= q[i];
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, world);
  return global;
}

void FixSDPDMeltWall::setup(int /*vflag*/)
{
  hold();
  power_last = wall_power();
}

void FixSDPDMeltWall::initial_integrate(int /*vflag*/)
{
  hold();
}

// The fluid's entropy gets dt/2 of the heat rates of the last and of the new compute (fix
// sdpd/melt/nve); the wall's tally uses the same trapezoid.
void FixSDPDMeltWall::final_integrate()
{
  hold();
  const double power = wall_power();
  heat_in += dth * (power_last + power);
  power_last = power;
}

double FixSDPDMeltWall::compute_scalar()
{
  return -heat_in;    // energy taken from the system (ecouple): etotal + ecouple is conserved
}

// [1] cumulative heat into the rest of the system, [2] its rate at the last compute
double FixSDPDMeltWall::compute_vector(int n)
{
  return n == 0 ? heat_in : power_last;
}

void FixSDPDMeltWall::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    double list[2] = {heat_in, power_last};
    int size = 2 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 2, fp);
  }
}

void FixSDPDMeltWall::restart(char *buf)
{
  auto list = (double *) buf;
  heat_in = list[0];
  power_last = list[1];
}
