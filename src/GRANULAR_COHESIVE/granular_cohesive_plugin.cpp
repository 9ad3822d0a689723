/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS: plugin registration.
   One table lists every style of the package.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "compute_structure_factor.h"
#include "compute_voids_subcell.h"
#include "fix_friction_rolling.h"
#include "fix_friction_twisting.h"
#include "fix_nph_sphere_ramp.h"
#include "fix_wall_rognon.h"
#include "pair_granular_rognon.h"

using namespace LAMMPS_NS;

namespace {

// factories with the signatures the plugin loader expects: v1 for pair
// styles, v2 (with arguments) for fix and compute styles
template <class STYLE> void *create_plain(void *lmp)
{
  return new STYLE(static_cast<LAMMPS *>(lmp));
}

template <class STYLE> void *create_with_args(void *lmp, int narg, char **arg)
{
  return new STYLE(static_cast<LAMMPS *>(lmp), narg, arg);
}

struct StyleEntry {
  const char *style;
  const char *name;
  const char *info;
  lammpsplugin_factory1 *plain;
  lammpsplugin_factory2 *with_args;
};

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

}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  for (const auto &entry : package_styles) {
    lammpsplugin_t plugin;
    plugin.version = LAMMPS_VERSION;
    plugin.style = entry.style;
    plugin.name = entry.name;
    plugin.info = entry.info;
    plugin.author = "GRANULAR_COHESIVE developers";
    if (entry.plain)
      plugin.creator.v1 = entry.plain;
    else
      plugin.creator.v2 = entry.with_args;
    plugin.handle = handle;
    (*register_plugin)(&plugin, lmp);
  }
}
