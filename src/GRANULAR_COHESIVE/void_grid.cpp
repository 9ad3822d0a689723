/* ----------------------------------------------------------------------
   GRANULAR_COHESIVE package for LAMMPS
------------------------------------------------------------------------- */

#include "void_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

using namespace LAMMPS_NS::GranularCohesive;

namespace {

// image of a subcell's copy relative to a reference copy, in box lengths
using Winding = std::array<int32_t, 3>;

Winding operator+(const Winding &a, const Winding &b)
{
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Winding operator-(const Winding &a, const Winding &b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
bool is_zero(const Winding &w)
{
  return (w[0] == 0) && (w[1] == 0) && (w[2] == 0);
}

// a winding in one int64 for the face exchange: 21 bits per component
constexpr int64_t WINDING_BIAS = int64_t(1) << 20;
constexpr int64_t WINDING_MASK = (int64_t(1) << 21) - 1;
int64_t pack(const Winding &w)
{
  return ((w[0] + WINDING_BIAS) << 42) | ((w[1] + WINDING_BIAS) << 21) | (w[2] + WINDING_BIAS);
}
Winding unpack(int64_t packed)
{
  return {static_cast<int32_t>((packed >> 42) - WINDING_BIAS),
          static_cast<int32_t>(((packed >> 21) & WINDING_MASK) - WINDING_BIAS),
          static_cast<int32_t>((packed & WINDING_MASK) - WINDING_BIAS)};
}

// elements 0 .. n-1 (the subcells of a brick), in a buffer kept by the caller
class DenseNodes {
 public:
  DenseNodes(std::vector<WindingNode> &nodes, int64_t n) : nodes_(nodes)
  {
    nodes_.resize(n);
    for (int64_t a = 0; a < n; a++) nodes_[a] = {a, {0, 0, 0}, false};
  }
  WindingNode &node(int64_t a) { return nodes_[a]; }

 private:
  std::vector<WindingNode> &nodes_;
};

// arbitrary int64 keys (void labels), created when first used
class SparseNodes {
 public:
  WindingNode &node(int64_t a)
  {
    return nodes_.try_emplace(a, WindingNode{a, {0, 0, 0}, false}).first->second;
  }

 private:
  std::unordered_map<int64_t, WindingNode> nodes_;
};

// Union-find whose elements know the image of their copy relative to their
// root's copy.  Joining two elements of one set at different images closes a
// loop around the periodic box: that set percolates.  The smaller key of two
// roots stays root.
template <typename Nodes> class WindingSets : public Nodes {
 public:
  using Nodes::node;
  using Nodes::Nodes;

  // root of `a`; w = winding of `a` relative to the root
  int64_t find(int64_t a, Winding &w)
  {
    w = {0, 0, 0};
    int64_t root = a;
    while (node(root).parent != root) {
      w = w + node(root).up;
      root = node(root).parent;
    }
    Winding rest = w;    // path compression: the path hangs from the root
    while (a != root) {
      WindingNode &n = node(a);
      const int64_t next = n.parent;
      const Winding up = n.up;
      n.parent = root;
      n.up = rest;
      rest = rest - up;
      a = next;
    }
    return root;
  }
  int64_t find(int64_t a)
  {
    Winding w;
    return find(a, w);
  }
  // b's copy lies at image `shift` of a's copy
  void unite(int64_t a, int64_t b, const Winding &shift)
  {
    Winding wa, wb;
    const int64_t ra = find(a, wa), rb = find(b, wb);
    const Winding d = wa + shift - wb;    // rb's copy relative to ra's copy
    if (ra == rb) {
      if (!is_zero(d)) node(ra).percolates = true;
      return;
    }
    const int64_t root = std::min(ra, rb), child = std::max(ra, rb);
    node(child).parent = root;
    node(child).up = (child == rb) ? d : Winding{0, 0, 0} - d;
    node(root).percolates = node(root).percolates || node(child).percolates;
  }
  bool percolates(int64_t a) { return node(find(a)).percolates; }
};

// Grid indices need 64 bits in every LAMMPS_SIZES setting (bigint is 32 bits with
// smallsmall), so they stay int64_t and travel as MPI_LONG_LONG, which the STUBS
// library of serial LAMMPS builds defines too (MPI_INT64_T it does not).
static_assert(sizeof(long long) == sizeof(int64_t), "MPI_LONG_LONG must carry int64_t");
const MPI_Datatype GRID_INDEX_TYPE = MPI_LONG_LONG;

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
  // the STUBS MPI_Allgatherv takes a non-const send buffer
  MPI_Allgatherv(const_cast<int64_t *>(mine.data()), count, GRID_INDEX_TYPE, all.data(),
                 counts.data(), displs.data(), GRID_INDEX_TYPE, comm);
  return all;
}

}    // namespace

/* ---------------------------------------------------------------------- */

void VoidGrid::reset(const int n[3], const int lo[3], const int hi[3], const double boxlo[3],
                     const double prd[3])
{
  int64_t nlocal = 1;
  for (int d = 0; d < 3; d++) {
    n_[d] = n[d];
    lo_[d] = lo[d];
    hi_[d] = hi[d];
    size_[d] = std::max(0, hi[d] - lo[d] + 1);
    boxlo_[d] = boxlo[d];
    h_[d] = prd[d] / n[d];
    hinv_[d] = n[d] / prd[d];
    spans_[d] = (size_[d] == n[d]);
    nlocal *= size_[d];
  }
  filled_.assign(nlocal, 0);
}

/* ---------------------------------------------------------------------- */

void VoidGrid::mark_sphere(const double *x, double r)
{
  // subcells the sphere's bounding box covers: unwrapped along a dimension my
  // brick spans (periodic images fold back), clipped to my brick otherwise
  int first[3], last[3];
  for (int d = 0; d < 3; d++) {
    first[d] = static_cast<int>(std::floor((x[d] - r - boxlo_[d]) * hinv_[d]));
    last[d] = static_cast<int>(std::floor((x[d] + r - boxlo_[d]) * hinv_[d]));
    if (!spans_[d]) {
      first[d] = std::max(first[d], lo_[d]);
      last[d] = std::min(last[d], hi_[d]);
      if (first[d] > last[d]) return;
    }
  }
  // squared distance from the centre to each subcell's slab, per dimension,
  // and the subcell's index in my brick
  for (int d = 0; d < 3; d++) {
    const int span = last[d] - first[d] + 1;
    if (static_cast<int>(gapsq_[d].size()) < span) {
      gapsq_[d].resize(span);
      offset_[d].resize(span);
    }
    for (int i = first[d]; i <= last[d]; i++) {
      const double cell_lo = boxlo_[d] + i * h_[d];
      const double cell_hi = cell_lo + h_[d];
      const double g = std::max(0.0, std::max(cell_lo - x[d], x[d] - cell_hi));
      gapsq_[d][i - first[d]] = g * g;
      int folded = i;    // a sphere reaches at most a few boxes away: no division
      if (spans_[d]) {
        while (folded < 0) folded += n_[d];
        while (folded >= n_[d]) folded -= n_[d];
      }
      offset_[d][i - first[d]] = folded - lo_[d];
    }
  }
  const double rsq = r * r;
  for (int k = 0; k <= last[2] - first[2]; k++) {
    const double gz = gapsq_[2][k];
    if (gz >= rsq) continue;
    for (int j = 0; j <= last[1] - first[1]; j++) {
      const double gyz = gz + gapsq_[1][j];
      if (gyz >= rsq) continue;
      unsigned char *row =
          &filled_[(static_cast<int64_t>(offset_[2][k]) * size_[1] + offset_[1][j]) * size_[0]];
      for (int i = 0; i <= last[0] - first[0]; i++)
        row[offset_[0][i]] |= static_cast<unsigned char>(gyz + gapsq_[0][i] < rsq);    // no branch
    }
  }
}

/* ---------------------------------------------------------------------- */

double VoidGrid::memory_usage() const
{
  double bytes = filled_.capacity() * sizeof(unsigned char) + label_.capacity() * sizeof(int64_t);
  bytes += cell_nodes_.capacity() * sizeof(WindingNode);
  bytes += (root_label_.capacity() + component_size_.capacity()) * sizeof(int64_t);
  bytes += label_winding_.capacity() * sizeof(std::array<int32_t, 3>);
  for (int d = 0; d < 3; d++)
    bytes += gapsq_[d].capacity() * sizeof(double) + offset_[d].capacity() * sizeof(int);
  return bytes;
}

/* ---------------------------------------------------------------------- */

bool VoidGrid::folded_image(const double *x) const
{
  for (int d = 0; d < 3; d++)
    if (spans_[d] && ((x[d] < boxlo_[d]) || (x[d] >= boxlo_[d] + n_[d] * h_[d]))) return true;
  return false;
}

/* ---------------------------------------------------------------------- */

VoidGrid::Summary VoidGrid::label(int connectivity, int64_t threshold)
{
  // neighbor offsets, one of each pair +o / -o (a link is joined once):
  // faces only, or faces, edges and corners
  std::vector<std::array<int, 3>> offsets;
  for (int dk = 0; dk <= 1; dk++)
    for (int dj = -1; dj <= 1; dj++)
      for (int di = -1; di <= 1; di++) {
        if ((dk == 0) && ((dj < 0) || ((dj == 0) && (di <= 0)))) continue;
        const int nonzero = (di != 0) + (dj != 0) + (dk != 0);
        if (connectivity == 6 && nonzero > 1) continue;
        offsets.push_back({di, dj, dk});
      }
  // periodic index of i in [-1, n] and the box image it lies in: tables
  // instead of a modulo per neighbor
  std::vector<int> wrapped[3], image[3];
  for (int d = 0; d < 3; d++) {
    wrapped[d].resize(n_[d] + 2);
    image[d].resize(n_[d] + 2);
    for (int i = -1; i <= n_[d]; i++) {
      wrapped[d][i + 1] = ((i % n_[d]) + n_[d]) % n_[d];
      image[d][i + 1] = (i < 0) ? -1 : (i >= n_[d] ? 1 : 0);
    }
  }
  // the neighbor of subcell (i, j, k) at offset o, wrapped into the grid, and
  // the box image of the neighbor's copy next to the subcell's
  auto neighbor = [&](int i, int j, int k, const std::array<int, 3> &o, int &ni, int &nj,
                      int &nk) -> Winding {
    ni = wrapped[0][i + o[0] + 1];
    nj = wrapped[1][j + o[1] + 1];
    nk = wrapped[2][k + o[2] + 1];
    return {image[0][i + o[0] + 1], image[1][j + o[1] + 1], image[2][k + o[2] + 1]};
  };
  // a subcell can have a neighbor on another rank only on a face of my brick
  // along a dimension that my brick does not span entirely
  auto on_shared_face = [&](int i, int j, int k) {
    const int ijk[3] = {i, j, k};
    for (int d = 0; d < 3; d++)
      if ((size_[d] < n_[d]) && ((ijk[d] == lo_[d]) || (ijk[d] == hi_[d]))) return true;
    return false;
  };

  // 1. components inside my brick
  const int64_t nlocal = static_cast<int64_t>(filled_.size());
  WindingSets<DenseNodes> cells(cell_nodes_, nlocal);
  for (int k = lo_[2]; k <= hi_[2]; k++)
    for (int j = lo_[1]; j <= hi_[1]; j++)
      for (int i = lo_[0]; i <= hi_[0]; i++) {
        const int64_t c = local_index(i, j, k);
        if (filled_[c]) continue;
        for (const auto &o : offsets) {
          int ni, nj, nk;
          const Winding shift = neighbor(i, j, k, o, ni, nj, nk);
          if (!mine(ni, nj, nk)) continue;
          const int64_t nc = local_index(ni, nj, nk);
          if (!filled_[nc]) cells.unite(c, nc, shift);
        }
      }

  // local label of a component: the smallest global index of its subcells;
  // reference copy of a component: the copy of that subcell; its size
  std::vector<int64_t> &root_label = root_label_;
  std::vector<Winding> &label_winding = label_winding_;
  std::vector<int64_t> &component_size = component_size_;
  root_label.assign(nlocal, -1);
  label_winding.resize(nlocal);
  component_size.assign(nlocal, 0);
  label_.assign(nlocal, -1);
  int64_t nvoid_local = 0;
  for (int k = lo_[2]; k <= hi_[2]; k++)
    for (int j = lo_[1]; j <= hi_[1]; j++)
      for (int i = lo_[0]; i <= hi_[0]; i++) {
        const int64_t c = local_index(i, j, k);
        if (filled_[c]) continue;
        nvoid_local++;
        Winding w;
        const int64_t r = cells.find(c, w);
        component_size[r]++;
        const int64_t g = global_index(i, j, k);
        if (root_label[r] < 0 || g < root_label[r]) {
          root_label[r] = g;
          label_winding[r] = w;
        }
      }

  // void subcells on shared faces: (global index, local label, winding
  // relative to the label's copy)
  std::vector<int64_t> boundary;
  for (int k = lo_[2]; k <= hi_[2]; k++)
    for (int j = lo_[1]; j <= hi_[1]; j++)
      for (int i = lo_[0]; i <= hi_[0]; i++) {
        const int64_t c = local_index(i, j, k);
        if (filled_[c] || !on_shared_face(i, j, k)) continue;
        Winding w;
        const int64_t r = cells.find(c, w);
        boundary.push_back(global_index(i, j, k));
        boundary.push_back(root_label[r]);
        boundary.push_back(pack(w - label_winding[r]));
      }

  // 2. merge across brick faces: every rank joins the same gathered links
  const std::vector<int64_t> faces = allgather(comm_, boundary);
  std::unordered_map<int64_t, std::size_t> face_at;
  face_at.reserve(faces.size() / 3);
  for (std::size_t m = 0; m < faces.size(); m += 3) face_at[faces[m]] = m;
  WindingSets<SparseNodes> voids;
  for (std::size_t m = 0; m < faces.size(); m += 3) {
    const int64_t g = faces[m];
    const int i = static_cast<int>(g % n_[0]);
    const int j = static_cast<int>((g / n_[0]) % n_[1]);
    const int k = static_cast<int>(g / (static_cast<int64_t>(n_[0]) * n_[1]));
    for (const auto &o : offsets) {
      int ni, nj, nk;
      const Winding shift = neighbor(i, j, k, o, ni, nj, nk);
      const auto it = face_at.find(global_index(ni, nj, nk));
      if (it == face_at.end()) continue;
      // neighbor label's copy relative to my label's copy
      const Winding d = unpack(faces[m + 2]) + shift - unpack(faces[it->second + 2]);
      voids.unite(faces[m + 1], faces[it->second + 1], d);
    }
  }

  // 3. size of every void and whether it percolates: (label, count,
  // percolates) of my components after the merge, summed over ranks
  struct Part {
    int64_t size = 0;
    bool percolates = false;
  };
  std::unordered_map<int64_t, Part> local_part;
  for (int64_t r = 0; r < nlocal; r++) {
    if (component_size[r] == 0) continue;
    root_label[r] = voids.find(root_label[r]);
    Part &part = local_part[root_label[r]];
    part.size += component_size[r];
    part.percolates = part.percolates || cells.percolates(r);
  }
  for (int64_t c = 0; c < nlocal; c++)
    if (!filled_[c]) label_[c] = root_label[cells.find(c)];

  std::vector<int64_t> parts;
  parts.reserve(3 * local_part.size());
  for (const auto &entry : local_part) {
    parts.push_back(entry.first);
    parts.push_back(entry.second.size);
    parts.push_back(entry.second.percolates);
  }
  const std::vector<int64_t> all_parts = allgather(comm_, parts);
  std::unordered_map<int64_t, Part> void_of;
  for (std::size_t m = 0; m < all_parts.size(); m += 3) {
    Part &v = void_of[all_parts[m]];
    v.size += all_parts[m + 1];
    v.percolates = v.percolates || all_parts[m + 2] || voids.percolates(all_parts[m]);
  }

  Summary s{};
  s.ncells = static_cast<int64_t>(n_[0]) * n_[1] * n_[2];
  MPI_Allreduce(&nvoid_local, &s.nvoid_cells, 1, GRID_INDEX_TYPE, MPI_SUM, comm_);
  s.nvoids = static_cast<int64_t>(void_of.size());
  for (const auto &entry : void_of) {
    const Part &v = entry.second;
    s.largest = std::max(s.largest, v.size);
    if (v.size >= threshold) {
      s.nstructural++;
      s.structural_cells += v.size;
    }
    if (v.percolates) s.npercolating++;
  }
  return s;
}
