// The run loop: step to the end of the scenario, record series and fields, report progress,
// and on failure write what was computed before passing the error on.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <new>

#include "tsuchi/error.hpp"
#include "tsuchi/output.hpp"
#include "tsuchi/scenario.hpp"

namespace tsuchi {

std::string step_limit_text(double duration, double dt, Index max_steps, const std::string& note) {
  char text[400];
  std::snprintf(text, sizeof text,
                "the run would take about %.3g steps (dt = %.3g s over %.6g s), more than the "
                "limit of %lld",
                duration / dt, dt, duration, static_cast<long long>(max_steps));
  return std::string(text) + (note.empty() ? "" : " (" + note + ")") +
         ": check time.dt (or time.courant), grid.cell_size" +
         (note.empty() ? "" : " and that velocity") + ", or give --max-steps N to allow more";
}

template <int Dim>
RunSummary SimulationOf<Dim>::run(const RunOptions& options) {
  return run(options, nullptr);
}

template <int Dim>
RunSummary SimulationOf<Dim>::run(const RunOptions& options,
                                  const std::function<void(const Solver<Dim>&)>& observer) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  double final_flush_seconds = 0.0;  // the last rewrite of the CSV files
  RunSummary summary;
  summary.output_directory =
      options.output_directory.empty() ? output.directory : options.output_directory;
  if (estimated_dt > 0.0 && time.duration / estimated_dt > static_cast<double>(options.max_steps))
    throw InputError(
        step_limit_text(time.duration, estimated_dt, options.max_steps, time_step_note));
  solver.initialize();
  std::unique_ptr<OutputWriter<Dim>> writer;
  if (options.write_output)
    writer =
        std::make_unique<OutputWriter<Dim>>(summary.output_directory, solver, options.overwrite);

  // Events are compared with a tolerance of a millionth of a step so that round-off in the
  // accumulated time never skips or doubles one.
  // The first event time strictly after t (robust to intervals far below t's resolution).
  auto next_event = [](double t, double interval) {
    return interval * (std::floor(t / interval) + 1.0);
  };
  double next_field = output.field_interval;
  double next_series = output.series_interval;
  double last_dt = 0.0;
  if (writer) {
    writer->record_series(solver, 0.0);
    writer->write_fields(solver);
  }
  auto last_report = start;
  bool fields_current = true;
  bool series_current = true;
  std::vector<StageSettings> stages = time.stages;
  const bool staged = !stages.empty();
  if (!staged) stages.push_back(StageSettings{"run", time.duration, 0.0, 0.0});
  double planned_end = time.duration;  // shrinks when a stage ends early
  try {
    for (std::size_t k = 0; k < stages.size(); ++k) {
      const StageSettings& stage = stages[k];
      const double stage_start = solver.time;
      const double stage_end = stage_start + stage.duration;
      if (staged) {
        solver.begin_stage(static_cast<int>(k));
        if (options.progress)
          spdlog::info("stage '{}' begins at t = {:.6g} s (at most {:.6g} s)", stage.name,
                       stage_start, stage.duration);
      }
      bool settled = false;
      while (solver.time < stage_end - 1e-12 * std::max(1.0, std::fabs(stage_end))) {
        double dt = solver.time_step();
        if (solver.time + dt > stage_end) dt = stage_end - solver.time;
        if (solver.time + dt == solver.time)
          throw RunError("the time step " + std::to_string(dt) +
                         " s is too small to advance t = " + std::to_string(solver.time) + " s");
        if (solver.step >= options.max_steps)
          throw RunError(
              "stopped after " + std::to_string(solver.step) +
              " steps, the most allowed (--max-steps), at t = " + std::to_string(solver.time) +
              " s of " + std::to_string(planned_end) + " s with dt = " + std::to_string(dt) +
              " s; the time step fell as the run went (a stiffening law or fast "
              "particles): check the model, or raise --max-steps");
        fields_current = false;  // the state changes from here on, even if the step fails
        series_current = false;
        solver.advance(dt);
        last_dt = dt;
        if (writer) writer->accumulate_reactions(solver, dt);
        if (observer) observer(solver);
        if (stage.energy_ratio > 0.0 && solver.time - stage_start >= stage.min_duration) {
          const GlobalQuantities<Dim> q = global_quantities(solver.particles);
          settled =
              q.internal_energy > 0.0 && q.kinetic_energy < stage.energy_ratio * q.internal_energy;
        }
        const double tol = 1e-6 * dt;
        if (writer &&
            (output.series_interval <= 0.0 || solver.time + tol >= next_series || settled)) {
          writer->record_series(solver, dt);
          series_current = true;
          if (output.series_interval > 0.0)
            next_series = next_event(solver.time + tol, output.series_interval);
        }
        if (writer && output.field_interval > 0.0 && solver.time + tol >= next_field) {
          writer->write_fields(solver);
          fields_current = true;
          next_field = next_event(solver.time + tol, output.field_interval);
        }
        const auto now = Clock::now();
        if (options.progress && std::chrono::duration<double>(now - last_report).count() > 2.0) {
          last_report = now;
          const double elapsed = std::chrono::duration<double>(now - start).count();
          const double eta = elapsed * (planned_end - solver.time) / std::max(solver.time, 1e-300);
          spdlog::info("step {}  t = {:.6g} s of {:.6g} s ({:.1f} %)  dt = {:.3g} s  ETA {:.0f} s",
                       solver.step, solver.time, planned_end, 100.0 * solver.time / planned_end, dt,
                       eta);
        }
        if (settled) break;
      }
      if (settled) {
        planned_end -= stage_end - solver.time;
        if (options.progress)
          spdlog::info(
              "stage '{}' settled at t = {:.6g} s (kinetic energy below {:g} of the "
              "strain energy)",
              stage.name, solver.time, stage.energy_ratio);
      }
    }
  } catch (const std::exception& failure) {
    const bool out_of_memory = dynamic_cast<const std::bad_alloc*>(&failure) != nullptr;
    if (!out_of_memory && !dynamic_cast<const RunError*>(&failure)) throw;
    if (writer) {  // keep what was computed
      try {
        if (!series_current) writer->record_series(solver, last_dt);
        writer->write_fields(solver);
      } catch (const std::exception& e) {
        spdlog::error("writing the last output after the failure also failed: {}", e.what());
      }
    }
    if (out_of_memory)
      throw RunError("out of memory at step " + std::to_string(solver.step) + ", t = " +
                     std::to_string(solver.time) + " s (" + std::to_string(solver.particles.count) +
                     " particles, " + std::to_string(solver.grid.node_count()) +
                     " nodes): free memory or use a coarser grid or fewer particles per cell");
    throw;
  }
  if (writer) {
    if (!series_current) writer->record_series(solver, last_dt);
    if (!fields_current) writer->write_fields(solver);
    const auto flush_start = Clock::now();
    writer->flush_series();
    final_flush_seconds = std::chrono::duration<double>(Clock::now() - flush_start).count();
  }
  summary.steps = solver.step;
  summary.time = solver.time;
  summary.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (writer) summary.output_seconds = writer->seconds_writing() + final_flush_seconds;
  return summary;
}

template class SimulationOf<2>;
template class SimulationOf<3>;

}  // namespace tsuchi
