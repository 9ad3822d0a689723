/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS
------------------------------------------------------------------------- */

#include "void_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <utility>

using namespace LAMMPS_NS::GranularCohesive;

namespace {

// union-find over arbitrary int64 keys; the root of a set is its smallest key
class LabelSets {
 public:
  int64_t find(int64_t key)
  {
    auto it = parent.find(key);
    if (it == parent.end()) return key;
    int64_t root = it->second;
    if (root == key) return key;
    root = find(root);
    it->second = root;
    return root;
  }
  void unite(int64_t a, int64_t b)
  {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b) std::swap(a, b);
    parent[a] = b;
    parent.emplace(b, b);
  }

 private:
  std::unordered_map<int64_t, int64_t> parent;
};

// every rank's vector of int64, concatenated, on every rank
std::vector<int64_t> allgather(MPI_Comm comm, const std::vector<int64_t> &mine)
{
  int nprocs;
  MPI_Comm_size(comm, &nprocs);
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int p = 1; p < nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<int64_t> all(displs[nprocs - 1] + counts[nprocs - 1]);
  MPI_Allgatherv(mine.data(), count, MPI_INT64_T, all.data(), counts.data(), displs.data(),
                 MPI_INT64_T, comm);
  return all;
}

}    // namespace

/* ---------------------------------------------------------------------- */

VoidGrid::VoidGrid(MPI_Comm comm, const int n[3], const int lo[3], const int hi[3],
                   const double boxlo[3], const double prd[3]) :
    comm_(comm)
{
  int64_t nlocal = 1;
  for (int d = 0; d < 3; d++) {
    n_[d] = n[d];
    lo_[d] = lo[d];
    hi_[d] = hi[d];
    size_[d] = std::max(0, hi[d] - lo[d] + 1);
    boxlo_[d] = boxlo[d];
    h_[d] = prd[d] / n[d];
    nlocal *= size_[d];
  }
  filled_.assign(nlocal, 0);
}

/* ---------------------------------------------------------------------- */

void VoidGrid::mark_sphere(const double *x, double r)
{
  int first[3], last[3];
  for (int d = 0; d < 3; d++) {
    first[d] = std::max(lo_[d], static_cast<int>(std::floor((x[d] - r - boxlo_[d]) / h_[d])));
    last[d] = std::min(hi_[d], static_cast<int>(std::floor((x[d] + r - boxlo_[d]) / h_[d])));
    if (first[d] > last[d]) return;
  }
  const double rsq = r * r;
  for (int k = first[2]; k <= last[2]; k++) {
    // squared distance from the centre to the subcell, dimension by dimension
    auto gap = [&](int d, int i) {
      const double cell_lo = boxlo_[d] + i * h_[d];
      const double cell_hi = cell_lo + h_[d];
      const double g = (x[d] < cell_lo) ? cell_lo - x[d] : (x[d] > cell_hi ? x[d] - cell_hi : 0.0);
      return g * g;
    };
    const double gz = gap(2, k);
    if (gz >= rsq) continue;
    for (int j = first[1]; j <= last[1]; j++) {
      const double gyz = gz + gap(1, j);
      if (gyz >= rsq) continue;
      for (int i = first[0]; i <= last[0]; i++)
        if (gyz + gap(0, i) < rsq) filled_[local_index(i, j, k)] = 1;
    }
  }
}

/* ---------------------------------------------------------------------- */

VoidGrid::Summary VoidGrid::label(int connectivity, int64_t threshold)
{
  // neighbor offsets: faces only, or faces, edges and corners
  std::vector<std::array<int, 3>> offsets;
  for (int dk = -1; dk <= 1; dk++)
    for (int dj = -1; dj <= 1; dj++)
      for (int di = -1; di <= 1; di++) {
        const int nonzero = (di != 0) + (dj != 0) + (dk != 0);
        if (nonzero == 0 || (connectivity == 6 && nonzero > 1)) continue;
        offsets.push_back({di, dj, dk});
      }
  // periodic index of i in [-1, n]: a table instead of a modulo per neighbor
  std::vector<int> wrapped[3];
  for (int d = 0; d < 3; d++) {
    wrapped[d].resize(n_[d] + 2);
    for (int i = -1; i <= n_[d]; i++) wrapped[d][i + 1] = ((i % n_[d]) + n_[d]) % n_[d];
  }
  auto wrap = [&](int i, int d) {
    return wrapped[d][i + 1];
  };
  // a subcell can have a neighbor on another rank only on a face of my brick
  // along a dimension that my brick does not span entirely
  auto on_shared_face = [&](int i, int j, int k) {
    const int ijk[3] = {i, j, k};
    for (int d = 0; d < 3; d++)
      if ((size_[d] < n_[d]) && ((ijk[d] == lo_[d]) || (ijk[d] == hi_[d]))) return true;
    return false;
  };

  // 1. components inside my brick (union-find on local indices)
  const int64_t nlocal = static_cast<int64_t>(filled_.size());
  std::vector<int64_t> parent(nlocal);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int64_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };

  std::vector<int64_t> boundary;    // (global index, local label) of void cells on brick faces
  for (int k = lo_[2]; k <= hi_[2]; k++)
    for (int j = lo_[1]; j <= hi_[1]; j++)
      for (int i = lo_[0]; i <= hi_[0]; i++) {
        const int64_t c = local_index(i, j, k);
        if (filled_[c]) continue;
        for (const auto &o : offsets) {
          const int ni = wrap(i + o[0], 0), nj = wrap(j + o[1], 1), nk = wrap(k + o[2], 2);
          if (!mine(ni, nj, nk)) continue;
          const int64_t nc = local_index(ni, nj, nk);
          if (filled_[nc]) continue;
          const int64_t a = find(c), b = find(nc);
          if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
      }

  // local label of a component: the smallest global index of its subcells
  std::vector<int64_t> root_label(nlocal, -1);
  label_.assign(nlocal, -1);
  int64_t nvoid_local = 0;
  for (int k = lo_[2]; k <= hi_[2]; k++)
    for (int j = lo_[1]; j <= hi_[1]; j++)
      for (int i = lo_[0]; i <= hi_[0]; i++) {
        const int64_t c = local_index(i, j, k);
        if (filled_[c]) continue;
        nvoid_local++;
        const int64_t r = find(c);
        const int64_t g = global_index(i, j, k);
        if (root_label[r] < 0 || g < root_label[r]) root_label[r] = g;
      }

  for (int k = lo_[2]; k <= hi_[2]; k++)
    for (int j = lo_[1]; j <= hi_[1]; j++)
      for (int i = lo_[0]; i <= hi_[0]; i++) {
        const int64_t c = local_index(i, j, k);
        if (filled_[c]) continue;
        label_[c] = root_label[find(c)];
        if (on_shared_face(i, j, k)) {
          boundary.push_back(global_index(i, j, k));
          boundary.push_back(label_[c]);
        }
      }

  // 2. merge across brick faces: every rank joins the same gathered pairs
  const std::vector<int64_t> faces = allgather(comm_, boundary);
  std::unordered_map<int64_t, int64_t> face_label;
  face_label.reserve(faces.size() / 2);
  for (std::size_t m = 0; m < faces.size(); m += 2) face_label[faces[m]] = faces[m + 1];
  LabelSets sets;
  for (std::size_t m = 0; m < faces.size(); m += 2) {
    const int64_t g = faces[m];
    const int i = static_cast<int>(g % n_[0]);
    const int j = static_cast<int>((g / n_[0]) % n_[1]);
    const int k = static_cast<int>(g / (static_cast<int64_t>(n_[0]) * n_[1]));
    for (const auto &o : offsets) {
      auto it =
          face_label.find(global_index(wrap(i + o[0], 0), wrap(j + o[1], 1), wrap(k + o[2], 2)));
      if (it != face_label.end()) sets.unite(faces[m + 1], it->second);
    }
  }
  // the merged label of each local component, then of each subcell
  for (int64_t r = 0; r < nlocal; r++)
    if (root_label[r] >= 0) root_label[r] = sets.find(root_label[r]);
  for (int64_t c = 0; c < nlocal; c++)
    if (!filled_[c]) label_[c] = root_label[find(c)];

  // 3. size of every void: (label, count) of my components, summed over ranks
  std::vector<int64_t> component_size(nlocal, 0);
  for (int64_t c = 0; c < nlocal; c++)
    if (!filled_[c]) component_size[find(c)]++;
  std::unordered_map<int64_t, int64_t> local_size;
  for (int64_t c = 0; c < nlocal; c++)
    if (component_size[c] > 0) local_size[root_label[c]] += component_size[c];
  std::vector<int64_t> pairs;
  pairs.reserve(2 * local_size.size());
  for (const auto &entry : local_size) {
    pairs.push_back(entry.first);
    pairs.push_back(entry.second);
  }
  const std::vector<int64_t> all_pairs = allgather(comm_, pairs);
  std::unordered_map<int64_t, int64_t> size_of;
  for (std::size_t m = 0; m < all_pairs.size(); m += 2) size_of[all_pairs[m]] += all_pairs[m + 1];

  Summary s{};
  s.ncells = static_cast<int64_t>(n_[0]) * n_[1] * n_[2];
  MPI_Allreduce(&nvoid_local, &s.nvoid_cells, 1, MPI_INT64_T, MPI_SUM, comm_);
  s.nvoids = static_cast<int64_t>(size_of.size());
  for (const auto &entry : size_of) {
    s.largest = std::max(s.largest, entry.second);
    if (entry.second >= threshold) {
      s.nstructural++;
      s.structural_cells += entry.second;
    }
  }
  return s;
}
