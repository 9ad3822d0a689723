/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   The simulation time of the current step, whatever timestep changes
   happened since the run began (what ramps and wall motions follow).
------------------------------------------------------------------------- */

#ifndef LMP_GRANULAR_COHESIVE_SIMULATION_TIME_H
#define LMP_GRANULAR_COHESIVE_SIMULATION_TIME_H

#include "update.h"

namespace LAMMPS_NS {
namespace GranularCohesive {

  inline double simulation_time(const Update *update)
  {
    return update->atime + (update->ntimestep - update->atimestep) * update->dt;
  }

}    // namespace GranularCohesive
}    // namespace LAMMPS_NS

#endif
