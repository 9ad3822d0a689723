/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS: plugin registration.
   One table lists every style of the package; the /omp variants are in
   granularcohesiveompplugin.so (granular_cohesive_omp_plugin.cpp).
------------------------------------------------------------------------- */

#include "granular_cohesive_plugin.h"

#include "compute_structure_factor.h"
#include "compute_voids_subcell.h"
#include "error.h"
#include "fix_friction_rolling.h"
#include "fix_friction_twisting.h"
#include "fix_nph_sphere_ramp.h"
#include "fix_wall_rognon.h"
#include "info.h"
#include "pair_granular_rognon.h"

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::GranularCohesive;

namespace {

const StyleEntry package_styles[] = {
    {"pair", "granular/rognon", "Hertz contacts with Rognon cohesion and sliding friction",
     &create_plain<PairGranularRognon>, nullptr},
    {"fix", "friction/rolling", "Rolling resistance on the contacts of pair granular/rognon",
     nullptr, &create_with_args<FixFrictionRolling>},
    {"fix", "friction/twisting", "Twisting resistance on the contacts of pair granular/rognon",
     nullptr, &create_with_args<FixFrictionTwisting>},
    {"compute", "structure/factor", "Structure factor S(q) of particle centres, with FFTW", nullptr,
     &create_with_args<ComputeStructureFactor>},
    {"compute", "voids/subcell", "Void fraction and distinct voids on a grid of subcells", nullptr,
     &create_with_args<ComputeVoidsSubcell>},
    {"fix", "nph/sphere/ramp", "Nose-Hoover barostat for spheres, pressure ramped then held",
     nullptr, &create_with_args<FixNPHSphereRamp>},
    {"fix", "wall/rognon", "Flat walls with the contact law of pair granular/rognon", nullptr,
     &create_with_args<FixWallRognon>},
};

// in a LAMMPS without the OPENMP package the /omp plugin cannot load: its
// styles are known by name, and asking for one says why it is missing
[[noreturn]] void omp_style_unavailable(void *lmp, const char *kind, const char *name)
{
  static_cast<LAMMPS *>(lmp)->error->all(
      FLERR,
      "{} style {} needs a LAMMPS built with the OPENMP package (cmake -D PKG_OPENMP=on) and "
      "granularcohesiveompplugin.so beside granularcohesiveplugin.so",
      kind, name);
}
void *pair_omp_unavailable(void *lmp)
{
  omp_style_unavailable(lmp, "Pair", "granular/rognon/omp");
}
void *fix_omp_unavailable(void *lmp, int, char **)
{
  omp_style_unavailable(lmp, "Fix", "nph/sphere/ramp/omp");
}
const StyleEntry omp_placeholders[] = {
    {"pair", "granular/rognon/omp", "Placeholder: needs the OPENMP package", &pair_omp_unavailable,
     nullptr},
    {"fix", "nph/sphere/ramp/omp", "Placeholder: needs the OPENMP package", nullptr,
     &fix_omp_unavailable},
};

}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  register_styles(package_styles, lmp, handle, regfunc);
  if (!Info::has_package("OPENMP")) register_styles(omp_placeholders, lmp, handle, regfunc);
}
