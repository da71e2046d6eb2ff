// Memory: the estimate of a model's arrays from its sizes, and what the process and the
// machine have (Linux: /proc and the cgroup files).
#include "tsuchi/memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <utility>

#include "tsuchi/error.hpp"

namespace tsuchi {

namespace {

constexpr double kDouble = sizeof(double);

// The first number in `path` (a cgroup file: a count of bytes, or "max"); NaN if none.
double read_number(const std::string& path) {
  std::ifstream in(path);
  double value = NAN;
  if (!(in >> value)) return NAN;
  return value;
}

// The limit of the cgroup this process is in, less what the cgroup uses [bytes]; NaN if it has
// none. cgroup v2 (one hierarchy, "0::/path") and v1 (the memory controller's line).
double cgroup_room() {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  double room = NAN;
  while (std::getline(in, line)) {
    const auto first = line.find(':'), second = line.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    const std::string controllers = line.substr(first + 1, second - first - 1);
    const std::string path = line.substr(second + 1);
    double limit = NAN, used = NAN;
    if (controllers.empty()) {  // v2
      limit = read_number("/sys/fs/cgroup" + path + "/memory.max");
      used = read_number("/sys/fs/cgroup" + path + "/memory.current");
    } else if (controllers == "memory") {  // v1: the mount shows this cgroup at its root
      limit = read_number("/sys/fs/cgroup/memory/memory.limit_in_bytes");
      used = read_number("/sys/fs/cgroup/memory/memory.usage_in_bytes");
    }
    if (std::isfinite(limit) && std::isfinite(used) && limit < 1e18)  // 2^63: no limit
      room = std::isfinite(room) ? std::min(room, limit - used) : limit - used;
  }
  return room;
}

}  // namespace

MemoryEstimate estimate_memory(const ModelSize& s, double program) {
  const double n = static_cast<double>(s.particles);
  const double nodes = static_cast<double>(s.nodes);
  const int dim = s.dimension;
  MemoryEstimate m;
  // Particles::resize: position, reference position, velocity, l0 (Dim each); mass, volume,
  // internal energy; stress and strain (6 each); F (Dim x Dim); material (int32). Then the
  // current half-widths (cpGIMP), the velocity field (uint8, several fields) and the state.
  double per_particle = kDouble * (4 * dim + 3 + 2 * kVoigt + dim * dim) + 4.0;
  if (s.current_half_width) per_particle += kDouble * dim;
  if (s.velocity_fields > 1) per_particle += 1.0;
  m.particles = n * per_particle + kDouble * static_cast<double>(s.state_values);
  // StencilTable: the lowest node (int32), W^Dim weights and W^Dim x Dim gradients.
  double stencil = 1.0;
  for (int d = 0; d < dim; ++d) stencil *= s.support_width;
  m.stencils = n * (4.0 + kDouble * stencil * (1 + dim));
  // Grid: mass, velocity, force, acceleration; with several fields each field's mass, mass
  // gradient, velocity, force and acceleration, and the nodes' held bits.
  m.grid = nodes * kDouble * (1 + 3 * dim);
  if (s.velocity_fields > 1) m.grid += nodes * (s.velocity_fields * kDouble * (1 + 4 * dim) + 4.0);
  // The binning order (int32), the nodal average's per-particle and per-node values, and the
  // largest passing buffer: the HDF5 writer's Dim-padded vectors (3 doubles a particle).
  m.working = n * (4.0 + 3 * kDouble);
  if (s.nodal_average) m.working += n * kDouble + nodes * 2 * kDouble;
  m.program = program;
  return m;
}

std::string MemoryEstimate::text() const {
  return format_bytes(total()) + " (particles " + format_bytes(particles) + ", stencils " +
         format_bytes(stencils) + ", grid " + format_bytes(grid) + ", working " +
         format_bytes(working) + ", program " + format_bytes(program) + ")";
}

double available_memory() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kilobytes = NAN, available = NAN;
  std::string unit;
  while (in >> key >> kilobytes >> unit)
    if (key == "MemAvailable:") {
      available = kilobytes * 1024.0;
      break;
    }
  const double room = cgroup_room();
  if (std::isfinite(room)) available = std::isfinite(available) ? std::min(available, room) : room;
  return available;
}

double resident_memory() {
  std::ifstream in("/proc/self/statm");
  double size = 0.0, resident = 0.0;
  if (!(in >> size >> resident)) return 0.0;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

double peak_resident_memory() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return static_cast<double>(usage.ru_maxrss) * 1024.0;  // Linux: kilobytes
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (std::fabs(bytes) >= 1000.0 && u < 5) {
    bytes /= 1000.0;
    ++u;
  }
  char text[32];
  std::snprintf(text, sizeof text, u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
  return text;
}

double parse_bytes(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = NAN;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const std::string unit = used > 0 ? text.substr(used) : "";
  const std::pair<const char*, double> units[] = {{"", 1.0},
                                                  {"B", 1.0},
                                                  {"K", 1e3},
                                                  {"M", 1e6},
                                                  {"G", 1e9},
                                                  {"T", 1e12},
                                                  {"KiB", 1024.0},
                                                  {"MiB", 1048576.0},
                                                  {"GiB", 1073741824.0},
                                                  {"TiB", 1099511627776.0}};
  for (const auto& [name, scale] : units)
    if (used > 0 && unit == name && value > 0.0 && std::isfinite(value * scale))
      return value * scale;
  throw InputError(option +
                   " takes a size such as 8G, 512M or 2.5e9 (bytes; K, M, G, T are "
                   "powers of 1000, KiB, MiB, GiB, TiB of 1024), not '" +
                   text.substr(0, 40) + "'");
}

}  // namespace tsuchi
