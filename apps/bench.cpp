// `tsuchi bench`: a 2-D block on a fixed base under gravity (MUSL; linear, uGIMP, cpGIMP or
// bspline shape functions; linear_elastic or drucker_prager), run through the real scenario
// reader and plugins; reports particle-steps per second on each thread count asked for, the
// storage per particle and the time per phase; with linear shapes and elasticity, also the
// minimal reference kernel on the same problem (reference_kernel.cpp).
#include <omp.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app.hpp"
#include "reference_kernel.hpp"
#include "tsuchi/checkpoint.hpp"
#include "tsuchi/error.hpp"
#include "tsuchi/scenario.hpp"

namespace tsuchi::app {

namespace {
// Heap bytes a particle holds: its arrays, its stencil and its place in the binning order.
double arrays_per_particle(const Solver<2>& solver) {
  const MemoryEstimate m = solver.allocated_memory();
  return (m.particles + m.stencils + m.working) / static_cast<double>(solver.particles.count);
}

std::string scenario_text(long particles, const std::string& shape, const std::string& law) {
  // 2 x 2 particles per cell; a block of nx x ny cells with nx = 2 ny.
  const long cells = std::max(1L, particles / 4);
  const long ny = std::max(1L, static_cast<long>(std::lround(std::sqrt(cells / 2.0))));
  const long nx = std::max(1L, cells / ny);
  const double h = 0.01;
  std::ostringstream s;
  s << "tsuchi: 1\ntitle: bench\ndimension: 2\n"
    << "grid: {origin: [0, 0], extent: [" << (nx + 4) * h << ", " << (ny + 4) * h
    << "], cell_size: " << h << "}\n"
    << "shape_function: "
    << (shape == "uGIMP" || shape == "cpGIMP" ? "{type: gimp, variant: " + shape + "}" : shape)
    << "\n"
    << "materials:\n  - {name: block, law: " << law
    << ", density: 2000, youngs_modulus: 1.0e7, poisson_ratio: 0.3"
    << (law == "drucker_prager" ? ", friction_angle: 30, cohesion: 1000, dilatancy_angle: 0" : "")
    << "}\n"
    << "bodies:\n  - {material: block, particles_per_cell: 2, box: {min: [" << 2 * h << ", "
    << 2 * h << "], max: [" << (nx + 2) * h << ", " << (ny + 2) * h << "]}}\n"
    << "conditions:\n  - {type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}\n"
    << "  - {type: velocity, box_min: [0, 0], box_max: [" << (nx + 4) * h << ", " << 2 * h
    << "], velocity_y: 0}\n"
    << "  - {type: gravity, acceleration: [0, -9.81]}\n"
    << "time: {duration: 1.0, courant: 0.5}\n";
  return s.str();
}
}  // namespace

// A restart checkpoint of the bench problem (the solver's part: particles, conditions, caches):
// its size per particle and its write and read times per particle, the best of `repeat`, into
// a temporary folder.
int bench_checkpoint(const std::string& text, int repeat) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("tsuchi-bench-checkpoint-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "checkpoint.h5").string();
  double write = INFINITY, read = INFINITY, bytes = 0.0;
  Index count = 0;
  for (int round = 0; round < repeat; ++round) {
    Registry registry;
    auto sim = load_scenario_text(text, "bench.yaml", registry);
    auto& solver = dynamic_cast<SimulationOf<2>&>(*sim).solver;
    solver.initialize();
    solver.advance(solver.time_step());
    count = solver.particles.count;
    auto start = std::chrono::steady_clock::now();
    {
      CheckpointWriter w(path);
      solver.save_checkpoint(w);
      w.commit();  // flushed to the disk
    }
    write = std::min(
        write, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    bytes = static_cast<double>(fs::file_size(path));
    Registry again;
    auto fresh = load_scenario_text(text, "bench.yaml", again);
    auto& restored = dynamic_cast<SimulationOf<2>&>(*fresh).solver;
    restored.initialize(false);  // a restart: the checkpoint holds the laws' state
    start = std::chrono::steady_clock::now();
    restored.restore_checkpoint(CheckpointReader(path));
    read = std::min(
        read, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  fs::remove_all(dir);
  std::cout << "  checkpoint of " << count << " particles: " << bytes / count << " B/particle ("
            << bytes / 1048576.0 << " MiB), written in " << 1e9 * write / count << " ns/particle ("
            << write << " s, fsync included), read in " << 1e9 * read / count << " ns/particle ("
            << read << " s)\n";
  return 0;
}

// Stress updates per second of each law, in batches of 128 points as the solver calls them,
// from an elastic state (small strain increments inside the yield surface) and a plastic one
// (shear increments on the yield surface).
int bench_laws(const std::vector<int>& threads) {
  Registry registry;
  registry.load_directories(Registry::default_search_path());
  struct Case {
    const char* law;
    const char* state;
    double shear;          // strain increment xy per update
    double initial_shear;  // sigma_xy at the start [Pa] (on the cone for the plastic case)
  };
  const Case cases[] = {{"linear_elastic", "elastic", 1e-7, 0.0},
                        {"drucker_prager", "elastic", 1e-9, 0.0},
                        {"drucker_prager", "plastic", 1e-5, 77e3},
                        {"mohr_coulomb", "elastic", 1e-9, 0.0},
                        {"mohr_coulomb", "plastic", 1e-5, 60e3}};
  const Index n = 131072, repeats = 50;
  std::cout << "tsuchi bench --laws: stress updates per second, " << n << " points x " << repeats
            << " updates, batches of 128\n";
  for (const Case& c : cases) {
    const PluginEntry& e = registry.find(PluginKind::law, c.law, {});
    ParameterSet p;
    p.set("youngs_modulus", 1.0e7, {});
    p.set("poisson_ratio", 0.3, {});
    if (std::string(c.law) != "linear_elastic") {
      p.set("dilatancy_angle", 0.0, {});
      p.set("cohesion", 0.0, {});
      p.set("friction_angle", 33.0, {});
    }
    if (std::string(c.law) == "drucker_prager") {
      for (const char* k : {"softening_start", "softening_end", "band_width"}) p.set(k, 0.0, {});
      p.set("cone", std::string("compression"), {});
    }
    auto law = e.make_law(p);
    const int vars = static_cast<int>(law->state_variables().size());
    for (int t : threads) {
      omp_set_num_threads(t);
      std::vector<double> stress(n * kVoigt, 0.0), d(n * kVoigt, 0.0), w(n * kSpin, 0.0),
          state(n * std::max(vars, 1), 0.0), density(n, 1600.0);
      for (Index i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) stress[i * kVoigt + k] = -100e3;
        stress[i * kVoigt + XY] = c.initial_shear;
        d[i * kVoigt + XY] = c.shear;
        d[i * kVoigt + YY] = -0.1 * c.shear;
      }
      const auto start = std::chrono::steady_clock::now();
      for (Index r = 0; r < repeats; ++r) {
#pragma omp parallel for schedule(static)
        for (Index b = 0; b < n / 128; ++b) {
          MaterialPointBatch batch;
          batch.count = 128;
          batch.stress = &stress[b * 128 * kVoigt];
          batch.strain_increment = &d[b * 128 * kVoigt];
          batch.rotation_increment = &w[b * 128 * kSpin];
          batch.state = &state[b * 128 * vars];
          batch.density = &density[b * 128];
          batch.dt = 1e-4;
          law->update(batch);
        }
      }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      double yielding = 0.0;
      if (vars >= 3)
        for (Index i = 0; i < n; ++i) yielding += state[i * vars + 2] != 0.0;
      std::cout << "  " << c.law << " (" << c.state << ", " << 100.0 * yielding / n
                << " % yielding at the end)  threads " << t << "  "
                << static_cast<double>(n) * repeats / seconds / 1e6 << " M updates/s\n";
    }
  }
  return 0;
}

int bench(const BenchArguments& a) {
  const long particles = a.particles, steps = a.steps, repeat = a.repeat;
  const std::string& shape = a.shape;
  const std::string& law = a.law;
  const bool laws = a.laws, checkpoint = a.checkpoint;
  const std::vector<int>& threads = a.threads;
  if (threads.empty()) throw InputError("bench: --threads needs at least one thread count");
  if (laws) return bench_laws(threads);
  const std::string text = scenario_text(particles, shape, law);
  if (checkpoint) {
    std::cout << "tsuchi bench --checkpoint: 2-D " << law << ", " << shape
              << " shape functions; the best of " << repeat << "\n";
    return bench_checkpoint(text, static_cast<int>(repeat));
  }
  const bool reference = shape == "linear" && law == "linear_elastic";
  std::cout << "tsuchi bench: 2-D " << law << ", " << shape << " shape functions, MUSL, " << repeat
            << " x " << steps << " steps per thread count"
            << (reference ? ", each round followed by the reference kernel's" : "")
            << "; the best round of each is reported\n";
  // Rounds alternate between Tsuchi and the reference, so that both see the machine at the
  // same moments (a shared virtual machine's speed drifts by tens of per cent over minutes).
  std::vector<double> rates, reference_rates;
  std::vector<double> checksums;
  long reference_particles = 0;
  for (int t : threads) {
    omp_set_num_threads(t);
    double best = 0.0, best_reference = 0.0, checksum = 0.0, peak_mib = 0.0;
    std::unique_ptr<Registry> registry;  // declared first: the model goes before its plugins
    std::unique_ptr<Simulation> sim;
    for (long round = 0; round < repeat; ++round) {
      // Each round starts the model afresh, as the reference's rounds do: the same steps.
      sim.reset();
      registry = std::make_unique<Registry>();
      sim = load_scenario_text(text, "bench.yaml", *registry);
      auto& solver = dynamic_cast<SimulationOf<2>&>(*sim).solver;
      solver.initialize();
      solver.advance(solver.time_step());  // warm-up
      const auto start = std::chrono::steady_clock::now();
      for (long k = 0; k < steps; ++k) solver.advance(solver.time_step());
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      best = std::max(best, static_cast<double>(solver.particles.count) * steps / seconds);
      if (round == 0) {  // Tsuchi's own peak, before the reference allocates anything
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        peak_mib = usage.ru_maxrss / 1024.0;
      }
      if (!reference) continue;
      const ReferenceResult r = run_reference_kernel(particles, steps, t);
      best_reference = std::max(best_reference, r.rate);
      checksum = r.checksum;
      reference_particles = r.particles;
    }
    const auto& solver = dynamic_cast<SimulationOf<2>&>(*sim).solver;  // the last round's
    rates.push_back(best);
    reference_rates.push_back(best_reference);
    checksums.push_back(checksum);
    std::cout << "  particles " << solver.particles.count << "  threads " << solver.threads_used()
              << "  " << best / 1e6 << " M particle-steps/s  (speed-up " << best / rates[0]
              << ")  arrays " << arrays_per_particle(solver) << " B/particle  peak RSS " << peak_mib
              << " MiB"
              << (reference && t != threads.front() ? " (the reference's arrays included)" : "")
              << "\n    time per step by phase [ms]:";
    for (int phase = 0; phase < kPhaseCount; ++phase)
      std::cout << "  " << phase_name(phase) << " "
                << 1e3 * solver.phase_seconds()[phase] / (steps + 1);
    std::cout << "\n";
  }
  if (reference) {
    std::cout << "  reference: a minimal hand-written 2-D MUSL kernel (reference_kernel.cpp), same "
                 "problem\n";
    for (std::size_t k = 0; k < threads.size(); ++k)
      std::cout << "  particles " << reference_particles << "  threads " << threads[k] << "  "
                << reference_rates[k] / 1e6 << " M particle-steps/s  (speed-up "
                << reference_rates[k] / reference_rates[0] << ")  Tsuchi / reference "
                << rates[k] / reference_rates[k]
                << (checksums[k] == checksums[0] ? "  (same result as on the first thread count)"
                                                 : "  (RESULT DIFFERS from the first thread count)")
                << "\n";
  }
  return 0;
}

}  // namespace tsuchi::app
