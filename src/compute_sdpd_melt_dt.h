/* -*- c++ -*- ----------------------------------------------------------
   sdpd-melt: compute sdpd/melt/dt, the stable time-step limits (sdpd_limits.h) of the group's
   atoms: vector [1] sound, [2] viscous, [3] thermal, [4] force, [5] the smallest, scalar: the
   smallest (time units).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sdpd/melt/dt,ComputeSDPDMeltDt);
// clang-format on
#else

#ifndef LMP_COMPUTE_SDPD_MELT_DT_H
#define LMP_COMPUTE_SDPD_MELT_DT_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeSDPDMeltDt : public Compute {
 public:
  ComputeSDPDMeltDt(class LAMMPS *, int, char **);
  ~ComputeSDPDMeltDt() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

 protected:
  class PairSDPDMelt *pair;
};

}    // namespace LAMMPS_NS

#endif
#endif
