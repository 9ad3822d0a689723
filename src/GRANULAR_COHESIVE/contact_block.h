/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS

   Touching contacts evaluated as a block.  The contact loop of pair
   granular/rognon gathers touching pairs into a structure of arrays, one
   lane per contact, and evaluates the lanes with the law of contact_law.h
   in one loop whose iterations are independent: the compiler turns it into
   SIMD code, the branches of the law into lane-wise selects.  Each lane
   performs the operations contact_forces() performs on its contact, in the
   same order (the package is compiled without floating-point contraction),
   so the results are those of the scalar path bit for bit.
------------------------------------------------------------------------- */

#ifndef LMP_GRANULAR_COHESIVE_CONTACT_BLOCK_H
#define LMP_GRANULAR_COHESIVE_CONTACT_BLOCK_H

#include "contact_law.h"

// iterations of the block loop are independent (each lane has its own
// contact record), which the compiler cannot prove through the law table
#if defined(__clang__)
#define GC_LANES_INDEPENDENT _Pragma("clang loop vectorize(enable) interleave(enable)")
#elif defined(__GNUC__)
#define GC_LANES_INDEPENDENT _Pragma("GCC ivdep")
#else
#define GC_LANES_INDEPENDENT
#endif

namespace LAMMPS_NS {
namespace GranularCohesive {

  // the instruction set the block loop was compiled for (pair_style prints it)
  inline const char *contact_block_isa()
  {
#if defined(__AVX512F__)
    return "AVX-512";
#elif defined(__AVX2__)
    return "AVX2";
#elif defined(__AVX__)
    return "AVX";
#elif defined(__ARM_FEATURE_SVE)
    return "SVE";
#elif defined(__ARM_NEON)
    return "NEON";
#elif defined(__SSE2__)
    return "SSE2";
#else
    return "no SIMD extension";
#endif
  }

  struct ContactBlock {
    // lanes per block: a few SIMD vectors wide, small enough for L1 (9 kB)
    static constexpr int SIZE = 32;

    // input of each lane
    int law[SIZE];          // index into the table of contact laws
    double del[3][SIZE];    // x_i - x_j, |del| > 0
    double rsq[SIZE];       // |del|^2
    double radi[SIZE], radj[SIZE];
    double mi[SIZE], mj[SIZE];           // masses: the reduced mass is a lane's division
    int fixed_i[SIZE], fixed_j[SIZE];    // the grain is in the fix freeze group
    double vr[3][SIZE];                  // v_i - v_j
    double wi[3][SIZE], wj[3][SIZE];
    double history[HISTORY_MAX_SIZE][SIZE];    // contact record, updated in place
    // output of each lane
    double force[3][SIZE];    // on i
    double torque_i[3][SIZE], torque_j[3][SIZE];
    double a[SIZE], delta[SIZE];    // contact radius and overlap
    int rolling_limit[SIZE], twisting_limit[SIZE];
  };

  /* ----------------------------------------------------------------------
     whether every lane of a block with law p may use the one-law kernel:
     the law has exactly the terms SLIDING, ROLLING, TWISTING (twisting of
     Marshall's kind)
  ------------------------------------------------------------------------- */

  template <int SLIDING, int ROLLING, int TWISTING> bool fits_one_law(const ContactParam &p)
  {
    return ((p.tangential != 0) == (SLIDING != 0)) &&
        ((p.rolling != TERM_NONE) == (ROLLING != 0)) &&
        ((p.twisting != TERM_NONE) == (TWISTING != 0)) && (!TWISTING || p.twist_marshall);
  }

  /* ----------------------------------------------------------------------
     lanes 0 .. n-1 of a block: what touching_geometry(), normal_force() and
     contact_forces() give each contact; laws is the table b.law indexes,
     the contact record holds the springs of the terms SLIDING, ROLLING,
     TWISTING (the layout of history_layout()).
     ONE_LAW: every lane has the law laws[0], which fits_one_law(), and the
     springs are updated.  The loop then reads a copy of the law whose
     flags the compiler knows, so the law's branches fold away; this runs
     the block about 1.8 times faster than gathering each lane's law (GCC 12
     vectorises neither selects on loop-invariant flags nor masked loads of
     loop-invariant memory, so the flags must be constants).
  ------------------------------------------------------------------------- */

  template <int COHESION, int SLIDING, int ROLLING, int TWISTING, bool ONE_LAW>
  void evaluate_block(ContactBlock &__restrict b, int n, const ContactParam *__restrict laws,
                      double dt, bool update)
  {
    constexpr HistoryLayout layout = history_layout(SLIDING, ROLLING);
    constexpr int record_size = history_size(SLIDING, ROLLING, TWISTING);
    ContactParam one = laws[0];
    if (ONE_LAW) {
      one.tangential = SLIDING;
      one.rolling = ROLLING ? TERM_FIX : TERM_NONE;    // only whether the term is there counts
      one.twisting = TWISTING ? TERM_FIX : TERM_NONE;
      one.twist_marshall = 1;
    }
    const bool lane_update = ONE_LAW || update;

    GC_LANES_INDEPENDENT
    for (int l = 0; l < n; l++) {
      const ContactParam &p = ONE_LAW ? one : laws[b.law[l]];
      const double del[3] = {b.del[0][l], b.del[1][l], b.del[2][l]};
      const double vr[3] = {b.vr[0][l], b.vr[1][l], b.vr[2][l]};
      const double wi[3] = {b.wi[0][l], b.wi[1][l], b.wi[2][l]};
      const double wj[3] = {b.wj[0][l], b.wj[1][l], b.wj[2][l]};
      Contact c;
      const double meff = reduced_mass(b.mi[l], b.mj[l], b.fixed_i[l], b.fixed_j[l]);
      touching_geometry(del, std::sqrt(b.rsq[l]), b.radi[l], b.radj[l], meff, vr, c);
      normal_force<COHESION>(p, c);

      double record[HISTORY_MAX_SIZE];
      for (int k = 0; k < record_size; k++) record[k] = b.history[k][l];
      ContactForces out;
      contact_forces<SLIDING, ROLLING, TWISTING, COHESION == COHESION_GAP_CONTACT>(
          p, c, b.radi[l], b.radj[l], wi, wj, record, layout, dt, lane_update, out);
      for (int k = 0; k < record_size; k++) b.history[k][l] = record[k];

      for (int d = 0; d < 3; d++) {
        b.force[d][l] = out.force[d];
        b.torque_i[d][l] = out.torque_i[d];
        b.torque_j[d][l] = out.torque_j[d];
      }
      b.a[l] = c.a;
      b.delta[l] = c.delta;
      b.rolling_limit[l] = out.rolling_limit;
      b.twisting_limit[l] = out.twisting_limit;
    }
  }

}    // namespace GranularCohesive
}    // namespace LAMMPS_NS

#endif
