// Memory bandwidth and latency of this machine, for the roofline estimate of
// the contact loop (doc/Speed_benchmarks.rst): at working sets from the first
// level cache to main memory, (1) a streaming read of a double array and (2) a
// dependent pointer chase through a random cycle (every load waits for the
// previous one, as a neighbor list walk through unsorted atoms would); and the
// throughput of the divider, which the contact law's divisions and square
// roots share: ns per element of a vectorised division and square root over
// an array in the first level cache, compiled as the plugin is.
//
//   g++ -O3 -march=native -fno-math-errno -fno-trapping-math \
//       -o build/bench/memory_roofline bench/memory_roofline.cpp
//   build/bench/memory_roofline

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <random>
#include <vector>

namespace {

double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// GB/s of summing n doubles, repeated for at least 0.3 s
double read_bandwidth(std::size_t n)
{
  std::vector<double> a(n, 1.0);
  double total = 0.0, elapsed = 0.0;
  std::size_t bytes = 0;
  const double start = now();
  do {
    // independent partial sums: the adds do not limit the loads
    double s[8] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    for (std::size_t i = 0; i + 8 <= n; i += 8)
      for (int k = 0; k < 8; k++) s[k] += a[i + k];
    for (double value : s) total += value;
    bytes += n * sizeof(double);
    elapsed = now() - start;
  } while (elapsed < 0.3);
  if (total < 0.0) std::printf("impossible\n");    // keeps the sums alive
  return bytes / elapsed / 1e9;
}

// ns per load of a chase through one random cycle over n slots
double chase_latency(std::size_t n)
{
  std::vector<std::size_t> next(n);
  for (std::size_t i = 0; i < n; i++) next[i] = i;
  std::mt19937_64 random(12345);
  for (std::size_t i = n - 1; i > 0; i--) {    // Sattolo: a single cycle through all slots
    std::uniform_int_distribution<std::size_t> pick(0, i - 1);
    std::swap(next[i], next[pick(random)]);
  }
  const std::size_t loads = 20000000;
  std::size_t at = 0;
  const double start = now();
  for (std::size_t k = 0; k < loads; k++) at = next[at];
  const double elapsed = now() - start;
  if (at == n) std::printf("impossible\n");
  return elapsed / loads * 1e9;
}

// ns per element of y = a / b (divide) or y = sqrt(a) over 2048 doubles,
// repeated for at least 0.3 s
double divider_throughput(bool divide)
{
  const std::size_t n = 2048;
  std::vector<double> a(n), b(n), y(n);
  for (std::size_t i = 0; i < n; i++) {
    a[i] = 1.0 + 1e-3 * i;
    b[i] = 2.0 + 1e-3 * i;
  }
  std::size_t elements = 0;
  double elapsed = 0.0, total = 0.0;
  const double start = now();
  do {
    if (divide)
      for (std::size_t i = 0; i < n; i++) y[i] = a[i] / b[i];
    else
      for (std::size_t i = 0; i < n; i++) y[i] = std::sqrt(a[i]);
    total += y[n / 2];
    a[n / 2] = y[n / 2];    // the next sweep depends on this one: it cannot be skipped
    elements += n;
    elapsed = now() - start;
  } while (elapsed < 0.3);
  if (total < 0.0) std::printf("impossible\n");
  return elapsed / elements * 1e9;
}

}    // namespace

int main()
{
  std::printf("%12s %16s %14s\n", "working set", "read GB/s", "latency ns");
  for (const std::size_t kib : {16, 256, 1024, 8192, 32768, 262144, 1048576}) {
    const std::size_t bytes = kib * 1024;
    std::printf("%9zu KiB %16.1f %14.2f\n", kib, read_bandwidth(bytes / sizeof(double)),
                chase_latency(bytes / sizeof(std::size_t)));
    std::fflush(stdout);
  }
  std::printf("divider: %.3f ns per division, %.3f ns per square root\n",
              divider_throughput(true), divider_throughput(false));
  return 0;
}
