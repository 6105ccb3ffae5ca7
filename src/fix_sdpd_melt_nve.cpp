/* ----------------------------------------------------------------------
   sdpd-melt: fix sdpd/melt/nve (see fix_sdpd_melt_nve.h and doc/fix_sdpd_melt_nve.rst)
------------------------------------------------------------------------- */

#include "fix_sdpd_melt_nve.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_sdpd_melt_phase.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "pair_sdpd_melt.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

FixSDPDMeltNVE::FixSDPDMeltNVE(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), dtv(0.0), dtf(0.0), dth(0.0), fresh_compute(true), nmax_kick(0), kick_state(nullptr)
{
  if (narg != 3)
    error->all(FLERR, "fix {} takes no arguments after the style (got {})", style, narg - 3);
  dynamic_group_allow = 1;
  time_integrate = 1;
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixSDPDMeltNVE::~FixSDPDMeltNVE()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(kick_state);
}

int FixSDPDMeltNVE::setmask()
{
  return INITIAL_INTEGRATE | POST_FORCE | FINAL_INTEGRATE | END_OF_STEP;
}

void FixSDPDMeltNVE::init()
{
  pair = dynamic_cast<PairSDPDMelt *>(force->pair_match("^sdpd/melt", 0));
  if (!pair) error->all(FLERR, "fix {} needs pair_style sdpd/melt (alone or in hybrid)", style);
  // every atom it integrates needs an sdpd/melt material (its entropy equation)
  const int bad_any = pair->type_without_material(groupbit);
  if (bad_any)
    error->all(FLERR,
               "fix {}: group {} has atoms of type {}, which has no pair sdpd/melt material "
               "(integrate those with another fix)",
               style, group->names[igroup], bad_any);
  bodies.clear();
  for (auto *fix : modify->get_fix_by_style("^sdpd/melt/phase"))
    bodies.push_back(dynamic_cast<FixSDPDMeltPhase *>(fix));
  reset_dt();
}

bool FixSDPDMeltNVE::held(int i) const
{
  for (const auto *b : bodies)
    if (b->holds(i)) return true;
  return false;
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
   Atoms held by a body of fix sdpd/melt/phase get only the heat: the body moves them.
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
  const bool any_body = !bodies.empty();
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double Q = dth * q[i];
    if (!(any_body && held(i))) {
      const double m = pair->particle_mass(i);
      const double dtfm = dtf / m;
      const double gf = g[i][0] * f[i][0] + g[i][1] * f[i][1] + g[i][2] * f[i][2];
      Q -= booking * dtv * dtv / m * gf;
      v[i][0] += dtfm * f[i][0];
      v[i][1] += dtfm * f[i][1];
      v[i][2] += dtfm * f[i][2];
    }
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
    error->one(FLERR, "fix {}: pair sdpd/melt has not computed a state yet", style);
  kick(fresh_compute ? 1.0 / 8.0 : 3.0 / 8.0);
  fresh_compute = false;
  double *const *const x = atom->x;
  const double *const *const v = atom->v;
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool any_body = !bodies.empty();
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || (any_body && held(i))) continue;
    x[i][0] += dtv * v[i][0];
    x[i][1] += dtv * v[i][1];
    x[i][2] += dtv * v[i][2];
  }
}

void FixSDPDMeltNVE::final_integrate()
{
  kick(1.0 / 8.0);
}

// The force on each atom as the integrator sees it here (the pair's, and those of the fixes
// before this one), kept for an exact continuation (restore_kick_state).
void FixSDPDMeltNVE::post_force(int /*vflag*/)
{
  const double *const *const f = atom->f;
  const int *const mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      kick_state[i][14] = f[i][0];
      kick_state[i][15] = f[i][1];
      kick_state[i][16] = f[i][2];
    }
}

// Saved after every fix's final_integrate, so that the velocities other fixes set (a rigid body)
// are the ones kept.
void FixSDPDMeltNVE::end_of_step()
{
  save_kick_state();
}

// After the set-up compute the velocities are those the pair saw, unless the state of the last
// step is restored: then the run goes on exactly as if it had not stopped.
void FixSDPDMeltNVE::setup(int /*vflag*/)
{
  fresh_compute = !restore_kick_state();
  check_time_step();
}

// The time step against the stable limits at set-up (physics.md section 5): a warning above a
// limit, naming it and the suggested time step.  (Decks that stop all motion with a tiny sound
// speed run stably above the sound limit, so there is no hard error yet.)
void FixSDPDMeltNVE::check_time_step()
{
  static const char *const names[4] = {"sound", "viscous", "thermal", "force"};
  double limits[5];
  pair->time_step_limits(groupbit, limits);
  const double dt = update->dt;
  if (comm->me != 0) return;
  for (int k = 0; k < 4; k++)
    if (dt > limits[k])
      error->warning(FLERR,
                     "fix {}: timestep {} exceeds the {} limit {:.6g}; suggested timestep <= "
                     "{:.6g} (see compute sdpd/melt/dt)",
                     style, dt, names[k], limits[k], limits[4]);
}

/* ----------------------------------------------------------------------
   Velocity Verlet with velocity-dependent forces: the forces of step n were computed with the
   half-kicked velocities, so a set-up compute with the full-step velocities (a new run, or a
   run from a restart file) would change the trajectory.  The non-conservative forces, heat
   rates, the force as this fix saw it (post_force) and the x, v, S they belong to are kept per
   atom; when x, v and S are unchanged at set-up, the set-up's force is replaced by the kept one
   and the kept heat rate and non-conservative force are used, so that the run goes on bitwise
   as if it had not stopped (pair keyword reproducible makes the sums independent of the order
   of atoms in memory, which a restart changes).
------------------------------------------------------------------------- */

void FixSDPDMeltNVE::save_kick_state()
{
  const double *const *const x = atom->x;
  const double *const *const v = atom->v;
  const double *const *const g = pair->nonconservative_force();
  const double *const q = pair->heat_rate();
  const double *const S = pair->entropy();
  const int *const mask = atom->mask;
  const double step = (double) update->ntimestep;
  for (int i = 0; i < atom->nlocal; i++) {
    double *k = kick_state[i];
    if (!(mask[i] & groupbit)) {
      k[0] = -1.0;
      continue;
    }
    k[0] = step;
    k[1] = S[i];
    k[2] = k[3] = 0.0;
    for (int d = 0; d < 3; d++) {
      k[4 + d] = g[i][d];
      k[8 + d] = x[i][d];
      k[11 + d] = v[i][d];
    }
    k[7] = q[i];
  }
}

bool FixSDPDMeltNVE::restore_kick_state()
{
  const double *const *const x = atom->x;
  const double *const *const v = atom->v;
  const double *const S = pair->entropy();
  const int *const mask = atom->mask;
  const double step = (double) update->ntimestep;
  // positions may have been wrapped into the periodic box since they were saved
  const double tol = 1e-12 * (domain->xprd + domain->yprd + domain->zprd);
  int ok = 1, count = 0;
  for (int i = 0; i < atom->nlocal && ok; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *k = kick_state[i];
    if (k[0] != step) {    // nothing saved for this step (the other slots are not valid)
      ok = 0;
      break;
    }
    double dx[3] = {x[i][0] - k[8], x[i][1] - k[9], x[i][2] - k[10]};
    domain->minimum_image(dx);
    ok = std::fabs(dx[0]) <= tol && std::fabs(dx[1]) <= tol &&
        std::fabs(dx[2]) <= tol && v[i][0] == k[11] && v[i][1] == k[12] && v[i][2] == k[13] &&
        S[i] == k[1];
    count++;
  }
  int all_ok = 0, all_count = 0;
  MPI_Allreduce(&ok, &all_ok, 1, MPI_INT, MPI_MIN, world);
  MPI_Allreduce(&count, &all_count, 1, MPI_INT, MPI_SUM, world);
  if (!all_ok || all_count == 0) return false;

  // the kept force replaces the set-up's force as it stands at this fix (the fixes after this
  // one add theirs in their own set-up, as they did in the step that was kept)
  double *const *const f = atom->f;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *k = kick_state[i];
    for (int d = 0; d < 3; d++) f[i][d] = k[14 + d];
    pair->restore_kick(i, k[7], k + 4);
  }
  if (comm->me == 0)
    utils::logmesg(lmp, "fix {}: continuing with the forces and heat rates of step {}\n", style,
                   update->ntimestep);
  return true;
}

void FixSDPDMeltNVE::grow_arrays(int nmax)
{
  memory->grow(kick_state, nmax, NKICK, "sdpd/melt/nve:kick_state");
  for (int i = nmax_kick; i < nmax; i++)    // no saved step
    for (int k = 0; k < NKICK; k++) kick_state[i][k] = k == 0 ? -1.0 : 0.0;
  nmax_kick = nmax;
}

void FixSDPDMeltNVE::copy_arrays(int i, int j, int /*delflag*/)
{
  memcpy(kick_state[j], kick_state[i], NKICK * sizeof(double));
}

int FixSDPDMeltNVE::pack_exchange(int i, double *buf)
{
  memcpy(buf, kick_state[i], NKICK * sizeof(double));
  return NKICK;
}

int FixSDPDMeltNVE::unpack_exchange(int nlocal, double *buf)
{
  memcpy(kick_state[nlocal], buf, NKICK * sizeof(double));
  return NKICK;
}

int FixSDPDMeltNVE::pack_restart(int i, double *buf)
{
  buf[0] = NKICK + 1;    // other fixes skip over this many values
  memcpy(buf + 1, kick_state[i], NKICK * sizeof(double));
  return NKICK + 1;
}

void FixSDPDMeltNVE::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  memcpy(kick_state[nlocal], &extra[nlocal][m + 1], NKICK * sizeof(double));
}

int FixSDPDMeltNVE::size_restart(int /*nlocal*/)
{
  return NKICK + 1;
}

int FixSDPDMeltNVE::maxsize_restart()
{
  return NKICK + 1;
}

double FixSDPDMeltNVE::memory_usage()
{
  return (double) atom->nmax * NKICK * sizeof(double);
}
