/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS: what both plugins (the styles, and
   their /omp variants) use to register their tables of styles
------------------------------------------------------------------------- */

#ifndef LMP_GRANULAR_COHESIVE_PLUGIN_H
#define LMP_GRANULAR_COHESIVE_PLUGIN_H

#include "lammps.h"
#include "lammpsplugin.h"
#include "version.h"

namespace LAMMPS_NS {
namespace GranularCohesive {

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

  template <int N>
  void register_styles(const StyleEntry (&entries)[N], void *lmp, void *handle, void *regfunc)
  {
    auto register_plugin = (lammpsplugin_regfunc) regfunc;
    for (const auto &entry : entries) {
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

}    // namespace GranularCohesive
}    // namespace LAMMPS_NS

#endif
