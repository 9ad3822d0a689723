/* -*- c++ -*- ----------------------------------------------------------
   GRANULAR_COHESIVE tests: driving LAMMPS through its C++ API.
   The plugin is auto-loaded from LAMMPS_PLUGIN_PATH (set by ctest).
------------------------------------------------------------------------- */

#ifndef GC_LAMMPS_TEST_UTIL_H
#define GC_LAMMPS_TEST_UTIL_H

#include "atom.h"
#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "library.h"

#include <mpi.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace GcTest {

// a LAMMPS instance that is deleted with the object
class Lammps {
 public:
  explicit Lammps(MPI_Comm comm = MPI_COMM_WORLD)
  {
    LAMMPS_NS::LAMMPS::argv args = {"gc_test", "-log", "none", "-echo", "none", "-screen", "none",
                                    "-nocite"};
    lmp = std::make_unique<LAMMPS_NS::LAMMPS>(args, comm);
  }

  // run one or more lines of input
  void commands(const std::string &text)
  {
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) lmp->input->one(line);
  }

  // the message of the error that the commands raise, or "" if none
  std::string error_of(const std::string &text)
  {
    try {
      commands(text);
    } catch (LAMMPS_NS::LAMMPSException &e) {
      return e.what();
    }
    return "";
  }

  // per-atom property of every atom, ordered by atom ID, on every rank
  std::vector<double> gather(const char *name, int count = 3)
  {
    const auto natoms = static_cast<int>(lmp->atom->natoms);
    std::vector<double> data(natoms * count);
    lammps_gather_atoms(lmp.get(), name, 1, count, data.data());
    return data;
  }

  double thermo(const char *keyword) { return lammps_get_thermo(lmp.get(), keyword); }

  LAMMPS_NS::LAMMPS *operator->() { return lmp.get(); }
  LAMMPS_NS::LAMMPS *get() { return lmp.get(); }

 private:
  std::unique_ptr<LAMMPS_NS::LAMMPS> lmp;
};

// largest |a - b| relative to the largest |a|
inline double max_relative_difference(const std::vector<double> &a, const std::vector<double> &b)
{
  double scale = 0.0, diff = 0.0;
  for (std::size_t k = 0; k < a.size(); k++) {
    scale = std::max(scale, std::fabs(a[k]));
    diff = std::max(diff, std::fabs(a[k] - b[k]));
  }
  return (scale > 0.0) ? diff / scale : diff;
}

inline int comm_rank(MPI_Comm comm = MPI_COMM_WORLD)
{
  int rank;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

inline int comm_size(MPI_Comm comm = MPI_COMM_WORLD)
{
  int size;
  MPI_Comm_size(comm, &size);
  return size;
}

}    // namespace GcTest

#endif
