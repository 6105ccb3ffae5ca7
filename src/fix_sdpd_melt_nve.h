/* -*- c++ -*- ----------------------------------------------------------
   sdpd-melt: fix sdpd/melt/nve, velocity-Verlet for position, velocity and entropy.

   Half kick of v and S with the force and heat rate of the last compute, drift of x, then the
   second half kick after the new compute: dS = (T dS/dt) / T dt / 2 in each half.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sdpd/melt/nve,FixSDPDMeltNVE);
// clang-format on
#else

#ifndef LMP_FIX_SDPD_MELT_NVE_H
#define LMP_FIX_SDPD_MELT_NVE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixSDPDMeltNVE : public Fix {
 public:
  FixSDPDMeltNVE(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;

 protected:
  class PairSDPDMelt *pair;
  double dtv, dtf, dth;
  bool fresh_compute;
  void kick(double booking);
};

}    // namespace LAMMPS_NS

#endif
#endif
