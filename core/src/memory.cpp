// Memory: the estimate of a model's arrays from its sizes, and what the process and the
// machine have (Linux: /proc and the cgroup files).
#include "tsuchi/memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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

// The value of `key` in a memory.stat file [bytes]; 0 if absent.
double stat_value(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::string name;
  double value = 0.0;
  while (in >> name >> value)
    if (name == key) return value;
  return 0.0;
}

// The limit of each cgroup from this process's up to the root, less what that cgroup uses
// [bytes], the smallest; NaN if none has a limit. The use leaves out the inactive page cache,
// which the kernel gives back on demand. cgroup v2 (one hierarchy, "0::/path") and v1 (the
// memory controller's line; its mount shows this process's cgroup at its root).
double cgroup_room() {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  double room = NAN;
  while (std::getline(in, line)) {
    const auto first = line.find(':'), second = line.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    const std::string controllers = line.substr(first + 1, second - first - 1);
    const std::string path = line.substr(second + 1);
    auto consider = [&](double limit, double used) {
      if (std::isfinite(limit) && std::isfinite(used) && limit < 1e18)  // 2^63: no limit
        room = std::isfinite(room) ? std::min(room, limit - used) : limit - used;
    };
    if (controllers.empty()) {  // v2: this cgroup and its parents
      for (std::string dir = "/sys/fs/cgroup" + path;;) {
        consider(read_number(dir + "/memory.max"),
                 read_number(dir + "/memory.current") -
                     stat_value(dir + "/memory.stat", "inactive_file"));
        const auto slash = dir.rfind('/');
        if (dir == "/sys/fs/cgroup" || slash == std::string::npos) break;
        dir = dir.substr(0, slash);
      }
    } else if (controllers == "memory") {  // v1: the hierarchy's limit is in memory.stat
      const std::string dir = "/sys/fs/cgroup/memory";
      const double used = read_number(dir + "/memory.usage_in_bytes") -
                          stat_value(dir + "/memory.stat", "total_inactive_file");
      consider(read_number(dir + "/memory.limit_in_bytes"), used);
      consider(stat_value(dir + "/memory.stat", "hierarchical_memory_limit"), used);
    }
  }
  return room;
}

}  // namespace

double energy_ledger_bytes(double nodes, int dimension, int loads, int fields) {
  const double node_vector = kDouble * dimension * nodes;
  return loads * node_vector + (fields > 1 ? fields * node_vector : 0.0);
}

MemoryEstimate estimate_memory(const ModelSize& s, double program) {
  const double n = static_cast<double>(s.particles);
  const double nodes = static_cast<double>(s.nodes);
  const int dim = s.dimension;
  MemoryEstimate m;
  // Particles::resize: position, reference position, velocity, l0 (Dim each); mass, volume,
  // internal energy; stress and strain (6 each); F (Dim x Dim); material and id (int32). Then the
  // current half-widths (cpGIMP), the velocity field (uint8, several fields) and the state.
  double per_particle = kDouble * (4 * dim + 3 + 2 * kVoigt + dim * dim) + 8.0;
  if (s.current_half_width) per_particle += kDouble * dim;
  if (s.velocity_fields > 1) per_particle += 1.0;
  if (s.affine_velocity) per_particle += kDouble * dim * dim;
  m.particles = n * per_particle + kDouble * static_cast<double>(s.state_values);
  // StencilTable: the lowest node (int32), W^Dim weights and W^Dim x Dim gradients.
  double stencil = 1.0;
  for (int d = 0; d < dim; ++d) stencil *= s.support_width;
  m.stencils = n * (4.0 + kDouble * stencil * (1 + dim));
  // Grid: mass, velocity, force, acceleration; with several fields each field's mass, mass
  // gradient, velocity, force and acceleration, and the nodes' held and contact bits.
  m.grid = nodes * kDouble * (1 + 3 * dim);
  if (s.velocity_fields > 1) m.grid += nodes * (s.velocity_fields * kDouble * (1 + 4 * dim) + 8.0);
  // The binning order (int32), the nodal average's per-particle and per-node values, XPIC's
  // vectors, and the
  // largest passing buffer: the HDF5 writer's Dim-padded vectors (3 doubles a particle).
  m.working = n * (4.0 + 3 * kDouble);
  if (s.nodal_average) m.working += n * kDouble + nodes * 2 * kDouble;
  if (s.xpic)  // per particle one vector; per node three, and three per field with several
    m.working +=
        (n + 3 * nodes * (1 + (s.velocity_fields > 1 ? s.velocity_fields : 0))) * kDouble * dim;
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
  auto lower = [&](double room) {
    if (std::isfinite(room))
      available = std::isfinite(available) ? std::min(available, room) : room;
  };
  lower(cgroup_room());
  rlimit address_space{};  // ulimit -v: what is left of this process's address space
  if (getrlimit(RLIMIT_AS, &address_space) == 0 && address_space.rlim_cur != RLIM_INFINITY) {
    std::ifstream statm("/proc/self/statm");
    double pages = 0.0;
    if (statm >> pages)
      lower(static_cast<double>(address_space.rlim_cur) -
            pages * static_cast<double>(sysconf(_SC_PAGESIZE)));
  }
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
  char text[32];
  for (;;) {  // the unit after rounding: 999950 B is "1 MB", not "1e+03 kB"
    std::snprintf(text, sizeof text, u == 0 ? "%.0f" : "%.3g", bytes);
    if (u == 5 || std::fabs(std::atof(text)) < 1000.0) break;
    bytes /= 1000.0;
    ++u;
  }
  return std::string(text) + " " + units[u];
}

double parse_bytes(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = NAN;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string unit = used > 0 ? text.substr(used) : "";
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (unit.size() == 2 && unit[1] == 'B') unit.resize(1);  // GB as G, the units it prints
  const std::pair<const char*, double> units[] = {{"", 1.0},
                                                  {"B", 1.0},
                                                  {"K", 1e3},
                                                  {"M", 1e6},
                                                  {"G", 1e9},
                                                  {"T", 1e12},
                                                  {"KIB", 1024.0},
                                                  {"MIB", 1048576.0},
                                                  {"GIB", 1073741824.0},
                                                  {"TIB", 1099511627776.0}};
  for (const auto& [name, scale] : units)
    if (used > 0 && unit == name && value > 0.0 && std::isfinite(value * scale))
      return value * scale;
  throw InputError(option +
                   " takes a size such as 8G, 512MB or 2.5e9 (bytes; K, M, G, T or kB, "
                   "MB, GB, TB are powers of 1000, KiB, MiB, GiB, TiB of 1024), not '" +
                   text.substr(0, 40) + "'");
}

}  // namespace tsuchi
