/* ----------------------------------------------------------------------
   sdpd-melt: compute sdpd/melt/dt (see compute_sdpd_melt_dt.h, doc/compute_sdpd_melt_dt.rst)
------------------------------------------------------------------------- */

#include "compute_sdpd_melt_dt.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "pair_sdpd_melt.h"
#include "update.h"


using namespace LAMMPS_NS;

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

void ComputeSDPDMeltDt::compute_vector()
{
  invoked_vector = update->ntimestep;
  pair->time_step_limits(groupbit, vector);
}
