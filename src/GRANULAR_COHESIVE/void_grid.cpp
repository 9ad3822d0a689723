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

constexpr int HALO_TAG = 2741;

// the 27 box images a neighbor brick can touch mine at, in one order on every rank
std::vector<Winding> image_shifts()
{
  std::vector<Winding> shifts;
  for (int z = -1; z <= 1; z++)
    for (int y = -1; y <= 1; y++)
      for (int x = -1; x <= 1; x++) shifts.push_back({x, y, z});
  return shifts;
}

// calls f(i, j, k) for every subcell of the box lo .. hi, x fastest
template <typename F> void for_each_cell(const int lo[3], const int hi[3], F &&f)
{
  for (int k = lo[2]; k <= hi[2]; k++)
    for (int j = lo[1]; j <= hi[1]; j++)
      for (int i = lo[0]; i <= hi[0]; i++) f(i, j, k);
}

// calls f(i, j, k) for the subcells of brick `from`, moved by `shift` boxes,
// that lie in the ghost layer of brick `to` (its brick widened by one subcell)
template <typename F>
void for_each_halo_cell(const Brick &from, const Winding &shift, const Brick &to, const int n[3],
                        F &&f)
{
  int lo[3], hi[3];
  for (int d = 0; d < 3; d++) {
    if ((from.lo[d] > from.hi[d]) || (to.lo[d] > to.hi[d])) return;
    lo[d] = std::max(from.lo[d] + shift[d] * n[d], to.lo[d] - 1);
    hi[d] = std::min(from.hi[d] + shift[d] * n[d], to.hi[d] + 1);
    if (lo[d] > hi[d]) return;
  }
  for_each_cell(lo, hi, f);
}

// one neighbor of the label propagation: my subcells it needs, in message
// order, and where its subcells land in my ghost layer, with their image
struct HaloPeer {
  int rank;
  std::vector<int64_t> send_cells;
  std::vector<int64_t> recv_ghosts;
  std::vector<Winding> recv_shift;
};

// one message each way with every peer: `per_cell` items of `type` for each
// of its send_cells from `out`, for each of its recv_ghosts into `in`, both
// in peer order
template <typename T>
void halo_exchange(MPI_Comm comm, const std::vector<HaloPeer> &peers, int per_cell,
                   MPI_Datatype type, const std::vector<T> &out, std::vector<T> &in)
{
  std::vector<MPI_Request> requests(2 * peers.size());
  std::size_t at_send = 0, at_recv = 0;
  for (std::size_t p = 0; p < peers.size(); p++) {
    const int nrecv = per_cell * static_cast<int>(peers[p].recv_ghosts.size());
    const int nsend = per_cell * static_cast<int>(peers[p].send_cells.size());
    MPI_Irecv(in.data() + at_recv, nrecv, type, peers[p].rank, HALO_TAG, comm, &requests[2 * p]);
    MPI_Isend(out.data() + at_send, nsend, type, peers[p].rank, HALO_TAG, comm,
              &requests[2 * p + 1]);
    at_recv += nrecv;
    at_send += nsend;
  }
  // STUBS has no MPI_STATUSES_IGNORE
  std::vector<MPI_Status> statuses(requests.size());
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), statuses.data());
}

// the voids that span ranks: (label, size, percolates) sent to the rank
// label % nprocs, which adds them up; returns what this rank received
std::vector<int64_t> send_to_label_owners(MPI_Comm comm, const std::vector<int64_t> &parts,
                                          int64_t &bytes_sent, int64_t &bytes_received)
{
  int nprocs;
  MPI_Comm_size(comm, &nprocs);
  std::vector<std::vector<int64_t>> outgoing(nprocs);
  for (std::size_t m = 0; m < parts.size(); m += 3)
    outgoing[parts[m] % nprocs].insert(outgoing[parts[m] % nprocs].end(), &parts[m], &parts[m] + 3);
  std::vector<int> sendcounts(nprocs), recvcounts(nprocs), senddispls(nprocs, 0),
      recvdispls(nprocs, 0);
  std::vector<int64_t> sendbuf;
  for (int p = 0; p < nprocs; p++) {
    senddispls[p] = static_cast<int>(sendbuf.size());
    sendcounts[p] = static_cast<int>(outgoing[p].size());
    sendbuf.insert(sendbuf.end(), outgoing[p].begin(), outgoing[p].end());
  }
  MPI_Alltoall(sendcounts.data(), 1, MPI_INT, recvcounts.data(), 1, MPI_INT, comm);
  for (int p = 1; p < nprocs; p++) recvdispls[p] = recvdispls[p - 1] + recvcounts[p - 1];
  std::vector<int64_t> received(recvdispls[nprocs - 1] + recvcounts[nprocs - 1]);
  MPI_Alltoallv(sendbuf.data(), sendcounts.data(), senddispls.data(), GRID_INDEX_TYPE,
                received.data(), recvcounts.data(), recvdispls.data(), GRID_INDEX_TYPE, comm);
  bytes_sent += sizeof(int) * nprocs + sizeof(int64_t) * sendbuf.size();
  bytes_received += sizeof(int) * nprocs + sizeof(int64_t) * received.size();
  return received;
}

}    // namespace

/* ---------------------------------------------------------------------- */

void VoidGrid::reset(const int n[3], const bool periodic[3], const Brick &mine,
                     const std::vector<Brick> &neighbors, const double boxlo[3],
                     const double prd[3])
{
  int64_t nlocal = 1;
  for (int d = 0; d < 3; d++) {
    n_[d] = n[d];
    lo_[d] = mine.lo[d];
    hi_[d] = mine.hi[d];
    size_[d] = std::max(0, hi_[d] - lo_[d] + 1);
    boxlo_[d] = boxlo[d];
    h_[d] = prd[d] / n[d];
    hinv_[d] = n[d] / prd[d];
    periodic_[d] = periodic[d];
    folds_[d] = periodic[d] && (size_[d] == n[d]);
    nlocal *= size_[d];
  }
  filled_.assign(nlocal, 0);
  nexcluded_ = 0;
  neighbors_ = neighbors;
}

/* ---------------------------------------------------------------------- */

void VoidGrid::exclude_outside(const std::function<bool(const double *)> &inside)
{
  for_each_cell(lo_, hi_, [&](int i, int j, int k) {
    const double centre[3] = {boxlo_[0] + (i + 0.5) * h_[0], boxlo_[1] + (j + 0.5) * h_[1],
                              boxlo_[2] + (k + 0.5) * h_[2]};
    if (inside(centre)) return;
    filled_[local_index(i, j, k)] = EXCLUDED;
    nexcluded_++;
  });
}

/* ---------------------------------------------------------------------- */

void VoidGrid::mark_sphere(const double *x, double r)
{
  // subcells the sphere's bounding box covers: unwrapped along a periodic
  // dimension my brick spans (images fold back), clipped to my brick otherwise
  int first[3], last[3];
  for (int d = 0; d < 3; d++) {
    first[d] = static_cast<int>(std::floor((x[d] - r - boxlo_[d]) * hinv_[d]));
    last[d] = static_cast<int>(std::floor((x[d] + r - boxlo_[d]) * hinv_[d]));
    if (!folds_[d]) {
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
      if (folds_[d]) {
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
        row[offset_[0][i]] |= static_cast<unsigned char>(gyz + gapsq_[0][i] < rsq);    // FILLED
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
  bytes += (ghost_label_.capacity() + ghost_image_.capacity()) * sizeof(int64_t);
  for (int d = 0; d < 3; d++)
    bytes += gapsq_[d].capacity() * sizeof(double) + offset_[d].capacity() * sizeof(int);
  return bytes;
}

/* ---------------------------------------------------------------------- */

bool VoidGrid::folded_image(const double *x) const
{
  for (int d = 0; d < 3; d++)
    if (folds_[d] && ((x[d] < boxlo_[d]) || (x[d] >= boxlo_[d] + n_[d] * h_[d]))) return true;
  return false;
}

/* ---------------------------------------------------------------------- */

VoidGrid::Summary VoidGrid::label(int connectivity, int64_t threshold)
{
  // neighbor offsets: faces only, or faces, edges and corners; `offsets` has
  // one of each pair +o / -o (a link inside my brick is joined once)
  std::vector<std::array<int, 3>> all_offsets, offsets;
  for (int dk = -1; dk <= 1; dk++)
    for (int dj = -1; dj <= 1; dj++)
      for (int di = -1; di <= 1; di++) {
        const int nonzero = (di != 0) + (dj != 0) + (dk != 0);
        if ((nonzero == 0) || (connectivity == 6 && nonzero > 1)) continue;
        all_offsets.push_back({di, dj, dk});
        if ((dk > 0) || ((dk == 0) && ((dj > 0) || ((dj == 0) && (di > 0)))))
          offsets.push_back({di, dj, dk});
      }
  // periodic index of i in [-1, n] and the box image it lies in: tables
  // instead of a modulo per neighbor; along a bounded dimension -1 and n stay
  // outside the grid (no subcell's brick holds them)
  std::vector<int> wrapped[3], image[3];
  for (int d = 0; d < 3; d++) {
    wrapped[d].resize(n_[d] + 2);
    image[d].resize(n_[d] + 2);
    for (int i = -1; i <= n_[d]; i++) {
      const bool outside = (i < 0) || (i >= n_[d]);
      wrapped[d][i + 1] = periodic_[d] ? ((i % n_[d]) + n_[d]) % n_[d] : i;
      image[d][i + 1] = (periodic_[d] && outside) ? ((i < 0) ? -1 : 1) : 0;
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

  // 1. components inside my brick
  const int64_t nlocal = static_cast<int64_t>(filled_.size());
  WindingSets<DenseNodes> cells(cell_nodes_, nlocal);
  for_each_cell(lo_, hi_, [&](int i, int j, int k) {
    const int64_t c = local_index(i, j, k);
    if (filled_[c]) return;
    for (const auto &o : offsets) {
      int ni, nj, nk;
      const Winding shift = neighbor(i, j, k, o, ni, nj, nk);
      if (!mine(ni, nj, nk)) continue;
      const int64_t nc = local_index(ni, nj, nk);
      if (!filled_[nc]) cells.unite(c, nc, shift);
    }
  });

  // label of a component: the smallest global index of its subcells, to
  // begin with its own; root_image: image of the root's copy relative to
  // the label's copy; its size
  std::vector<int64_t> &root_label = root_label_;
  std::vector<Winding> &root_image = label_winding_;
  std::vector<int64_t> &component_size = component_size_;
  root_label.assign(nlocal, -1);
  root_image.resize(nlocal);
  component_size.assign(nlocal, 0);
  label_.assign(nlocal, -1);
  int64_t nvoid_local = 0;
  for_each_cell(lo_, hi_, [&](int i, int j, int k) {
    const int64_t c = local_index(i, j, k);
    if (filled_[c]) return;
    nvoid_local++;
    Winding w;
    const int64_t r = cells.find(c, w);
    component_size[r]++;
    const int64_t g = global_index(i, j, k);
    if (root_label[r] < 0 || g < root_label[r]) {
      root_label[r] = g;
      root_image[r] = Winding{0, 0, 0} - w;
    }
  });

  // 2. label propagation across brick faces, with the neighbors only
  traffic_ = {0, 0, 0};
  const int64_t ghost_size[3] = {size_[0] + 2, size_[1] + 2, size_[2] + 2};
  auto ghost_index = [&](int i, int j, int k) {
    return ((k - lo_[2] + 1) * ghost_size[1] + (j - lo_[1] + 1)) * ghost_size[0] + (i - lo_[0] + 1);
  };
  ghost_label_.assign((nlocal > 0) ? ghost_size[0] * ghost_size[1] * ghost_size[2] : 0, -1);
  ghost_image_.assign(ghost_label_.size(), pack({0, 0, 0}));

  const Brick me{-1, {lo_[0], lo_[1], lo_[2]}, {hi_[0], hi_[1], hi_[2]}};
  std::vector<Winding> shifts = image_shifts();    // the images the grid has
  shifts.erase(std::remove_if(shifts.begin(), shifts.end(),
                              [&](const Winding &w) {
                                for (int d = 0; d < 3; d++)
                                  if ((w[d] != 0) && !periodic_[d]) return true;
                                return false;
                              }),
               shifts.end());
  std::vector<HaloPeer> peers;
  std::size_t nsend = 0, nrecv = 0;
  for (const Brick &other : neighbors_) {
    HaloPeer peer{other.rank, {}, {}, {}};
    for (const Winding &shift : shifts) {
      // mine in its ghost layer, then its in mine
      for_each_halo_cell(me, shift, other, n_, [&](int i, int j, int k) {
        peer.send_cells.push_back(
            local_index(i - shift[0] * n_[0], j - shift[1] * n_[1], k - shift[2] * n_[2]));
      });
      for_each_halo_cell(other, shift, me, n_, [&](int i, int j, int k) {
        peer.recv_ghosts.push_back(ghost_index(i, j, k));
        peer.recv_shift.push_back(shift);
      });
    }
    nsend += peer.send_cells.size();
    nrecv += peer.recv_ghosts.size();
    peers.push_back(std::move(peer));
  }

  // which face subcells are void, a byte each, once: the rounds carry the
  // void ones only (a settled packing has few)
  {
    std::vector<char> mask_out, mask_in(nrecv);
    for (const HaloPeer &peer : peers)
      for (int64_t c : peer.send_cells) mask_out.push_back(!filled_[c]);
    halo_exchange(comm_, peers, 1, MPI_CHAR, mask_out, mask_in);
    traffic_.bytes_sent += mask_out.size();
    traffic_.bytes_received += mask_in.size();
    nsend = nrecv = 0;
    std::size_t at_recv = 0;
    for (HaloPeer &peer : peers) {
      auto filled_cell = [&](int64_t c) {
        return filled_[c] != 0;
      };
      peer.send_cells.erase(
          std::remove_if(peer.send_cells.begin(), peer.send_cells.end(), filled_cell),
          peer.send_cells.end());
      std::size_t kept = 0;
      for (std::size_t m = 0; m < peer.recv_ghosts.size(); m++)
        if (mask_in[at_recv + m]) {
          peer.recv_ghosts[kept] = peer.recv_ghosts[m];
          peer.recv_shift[kept++] = peer.recv_shift[m];
        }
      at_recv += peer.recv_ghosts.size();
      peer.recv_ghosts.resize(kept);
      peer.recv_shift.resize(kept);
      nsend += peer.send_cells.size();
      nrecv += kept;
    }
  }

  // send my void face subcells' (label, image relative to the label's
  // copy), receive the neighbors' into my ghost layer
  std::vector<int64_t> sendbuf(2 * nsend), recvbuf(2 * nrecv);
  auto exchange = [&]() {
    std::size_t at_send = 0;
    for (const HaloPeer &peer : peers)
      for (int64_t c : peer.send_cells) {
        Winding w;
        const int64_t r = cells.find(c, w);
        sendbuf[at_send++] = root_label[r];
        sendbuf[at_send++] = pack(w + root_image[r]);
      }
    halo_exchange(comm_, peers, 2, GRID_INDEX_TYPE, sendbuf, recvbuf);
    std::size_t at_recv = 0;
    for (const HaloPeer &peer : peers)
      for (std::size_t m = 0; m < peer.recv_ghosts.size(); m++, at_recv += 2) {
        ghost_label_[peer.recv_ghosts[m]] = recvbuf[at_recv];
        // the ghost's copy sits at image `shift` of its own: so does its label's
        ghost_image_[peer.recv_ghosts[m]] = pack(unpack(recvbuf[at_recv + 1]) - peer.recv_shift[m]);
      }
    traffic_.rounds++;
    traffic_.bytes_sent += sizeof(int64_t) * sendbuf.size();
    traffic_.bytes_received += sizeof(int64_t) * recvbuf.size();
  };

  // links from my void subcells to void ghost subcells on other ranks
  struct Link {
    int64_t root;
    Winding image;    // the subcell's copy relative to its root's copy
    int64_t ghost;
  };
  std::vector<Link> links;
  std::vector<char> linked(nlocal, 0), percolates(nlocal, 0);
  exchange();
  for_each_cell(lo_, hi_, [&](int i, int j, int k) {
    const bool face = (i == lo_[0]) || (i == hi_[0]) || (j == lo_[1]) || (j == hi_[1]) ||
        (k == lo_[2]) || (k == hi_[2]);
    const int64_t c = local_index(i, j, k);
    if (!face || filled_[c]) return;
    for (const auto &o : all_offsets) {
      int ni, nj, nk;
      neighbor(i, j, k, o, ni, nj, nk);
      if (mine(ni, nj, nk)) continue;    // joined in step 1
      const int64_t ghost = ghost_index(i + o[0], j + o[1], k + o[2]);
      if (ghost_label_[ghost] < 0) continue;
      Winding w;
      const int64_t r = cells.find(c, w);
      links.push_back({r, w, ghost});
      linked[r] = 1;
    }
  });
  // a component takes the smallest label across its links; a link between
  // two copies of one void at different images closes a loop around the box
  for (;;) {
    int changed = 0;
    for (const Link &link : links) {
      const int64_t theirs = ghost_label_[link.ghost];
      const Winding their_image = unpack(ghost_image_[link.ghost]);
      if (theirs < root_label[link.root]) {
        root_label[link.root] = theirs;
        root_image[link.root] = their_image - link.image;
        changed = 1;
      } else if ((theirs == root_label[link.root]) &&
                 !is_zero(link.image + root_image[link.root] - their_image)) {
        percolates[link.root] = 1;
      }
    }
    int any_changed = 0;
    MPI_Allreduce(&changed, &any_changed, 1, MPI_INT, MPI_MAX, comm_);
    if (!any_changed) break;
    exchange();
  }
  for (int64_t c = 0; c < nlocal; c++)
    if (!filled_[c]) label_[c] = root_label[cells.find(c)];

  // 3. the voids: a component without links is a whole void; the parts of
  // the others are added up on the rank of their label
  struct Part {
    int64_t size = 0;
    bool percolates = false;
  };
  std::unordered_map<int64_t, Part> void_of, spanning;
  for (int64_t r = 0; r < nlocal; r++) {
    if (component_size[r] == 0) continue;
    Part &part = linked[r] ? spanning[root_label[r]] : void_of[root_label[r]];
    part.size += component_size[r];
    part.percolates = part.percolates || percolates[r] || cells.percolates(r);
  }
  std::vector<int64_t> parts;
  parts.reserve(3 * spanning.size());
  for (const auto &entry : spanning) {
    parts.push_back(entry.first);
    parts.push_back(entry.second.size);
    parts.push_back(entry.second.percolates);
  }
  const std::vector<int64_t> received =
      send_to_label_owners(comm_, parts, traffic_.bytes_sent, traffic_.bytes_received);
  for (std::size_t m = 0; m < received.size(); m += 3) {
    Part &v = void_of[received[m]];
    v.size += received[m + 1];
    v.percolates = v.percolates || received[m + 2];
  }

  int64_t counts[6] = {nvoid_local, static_cast<int64_t>(void_of.size()), 0, 0, 0, nexcluded_};
  int64_t largest = 0;
  for (const auto &entry : void_of) {
    const Part &v = entry.second;
    largest = std::max(largest, v.size);
    if (v.size >= threshold) {
      counts[2]++;
      counts[3] += v.size;
    }
    if (v.percolates) counts[4]++;
  }
  int64_t totals[6];
  MPI_Allreduce(counts, totals, 6, GRID_INDEX_TYPE, MPI_SUM, comm_);
  Summary s{};
  s.ncells = static_cast<int64_t>(n_[0]) * n_[1] * n_[2] - totals[5];
  s.nvoid_cells = totals[0];
  s.nvoids = totals[1];
  s.nstructural = totals[2];
  s.structural_cells = totals[3];
  s.npercolating = totals[4];
  MPI_Allreduce(&largest, &s.largest, 1, GRID_INDEX_TYPE, MPI_MAX, comm_);
  return s;
}
