/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS: registration of the /omp styles
   (OPENMP package).  This plugin builds on granularcohesiveplugin.so, which
   the dynamic loader loads with it.
------------------------------------------------------------------------- */

#include "granular_cohesive_plugin.h"

#include "fix_nph_sphere_ramp_omp.h"
#include "pair_granular_rognon_omp.h"

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::GranularCohesive;

namespace {

const StyleEntry omp_styles[] = {
    {"pair", "granular/rognon/omp", "pair granular/rognon with OpenMP threads",
     &create_plain<PairGranularRognonOMP>, nullptr},
    {"fix", "nph/sphere/ramp/omp", "fix nph/sphere/ramp with OpenMP threads", nullptr,
     &create_with_args<FixNPHSphereRampOMP>},
};

}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  register_styles(omp_styles, lmp, handle, regfunc);
}
