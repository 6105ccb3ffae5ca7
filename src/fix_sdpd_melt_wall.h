/* -*- c++ -*- ----------------------------------------------------------
   sdpd-melt: fix sdpd/melt/wall, wall particles at a fixed temperature (the warm plate).

   The group's atoms never move (v = 0, forces ignored) and keep the entropy of T_wall, so they
   hold that temperature; the heat the pair gives them is the heat the rest of the system gets
   from the wall, tallied as the fix's energy (the reservoir's, ecouple convention).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sdpd/melt/wall,FixSDPDMeltWall);
// clang-format on
#else

#ifndef LMP_FIX_SDPD_MELT_WALL_H
#define LMP_FIX_SDPD_MELT_WALL_H

#include "fix.h"

namespace LAMMPS_NS {

class FixSDPDMeltWall : public Fix {
 public:
  FixSDPDMeltWall(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  class PairSDPDMelt *pair;
  double T_wall, dth;
  double heat_in;       // cumulative heat into the rest of the system
  double power_last;    // heat rate into the rest of the system at the last compute
  double wall_power();
  void hold();
};

}    // namespace LAMMPS_NS

#endif
#endif
