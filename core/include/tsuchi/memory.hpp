#pragma once
// The memory a model needs, estimated from its sizes before anything is built (`tsuchi check`
// prints it; `run` refuses a model above the free memory or --max-memory), and what this
// process and this machine have.
#include <string>

#include "tsuchi/types.hpp"

namespace tsuchi {

// What sets a model's memory: counted from the scenario, before any particle exists.
struct ModelSize {
  int dimension = 2;
  Index particles = 0;
  Index state_values = 0;  // the laws' state variables, summed over the particles
  Index nodes = 0;
  int support_width = 2;            // the shape function's nodes per direction
  bool current_half_width = false;  // the shape function updates half-widths (cpGIMP)
  int velocity_fields = 1;
  bool nodal_average = false;    // volumetric_strain: nodal_average
  bool affine_velocity = false;  // velocity_transfer: apic (Dim x Dim per particle)
  bool xpic = false;             // velocity_transfer: xpic (three grid vectors, one per particle)
};

// Bytes, by what holds them.
struct MemoryEstimate {
  double particles = 0.0;  // the particle arrays, state variables included
  double stencils = 0.0;   // shape-function values and gradients, one stencil a particle
  double grid = 0.0;       // nodal arrays (per velocity field where there are several)
  double working = 0.0;    // binning order, volumetric averaging, the output buffer
  double program = 0.0;    // the process before the model: libraries, plugins, the scenario
  double total() const { return particles + stencils + grid + working + program; }
  double model() const { return total() - program; }  // what building the model adds
  // "1.23 GB (particles 0.80 GB, stencils 0.31 GB, grid 52 MB, working 20 MB, program 25 MB)"
  std::string text() const;
};

// Every array the solver allocates for a model of this size, as Particles, StencilTable, Grid
// and Solver size them (a test compares this with the arrays of built models), plus `program`
// bytes already in use. Conditions' own arrays are not counted (node lists, a wall's nodal
// mass): they are small beside these.
// The energy ledger's working arrays (docs/theory.md, "Energy ledger"): a nodal force per
// load; with several velocity fields, their velocities before the contacts act [bytes].
double energy_ledger_bytes(double nodes, int dimension, int loads, int fields);
MemoryEstimate estimate_memory(const ModelSize& size, double program);

// The memory this machine can give a new allocation [bytes]: MemAvailable of /proc/meminfo, or
// less where this process's cgroup limits it (memory.max less memory.current). NaN if unknown.
double available_memory();
double resident_memory();       // this process's resident set now [bytes] (0 if unknown)
double peak_resident_memory();  // the largest it has been [bytes]

// 1234567 -> "1.23 MB" (decimal units).
std::string format_bytes(double bytes);
// "8G", "512M", "2.5e9": a size in bytes (K, M, G, T: powers of 1000; KiB, MiB, GiB, TiB:
// powers of 1024). Throws InputError naming `option` when the text is none of these.
double parse_bytes(const std::string& text, const std::string& option);

}  // namespace tsuchi
