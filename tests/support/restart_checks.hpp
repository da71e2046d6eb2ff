#pragma once
// A run stopped after given steps and continued from its checkpoints, against the run that
// never stopped (tests/test_restart.cpp, tests/test_restart_slow.cpp).
#include <gtest/gtest.h>
#include <omp.h>

#include <filesystem>
#include <string>
#include <vector>

#include "output_compare.hpp"
#include "support.hpp"
#include "tsuchi/checkpoint.hpp"
#include "tsuchi/error.hpp"

namespace tsuchi::test {

inline std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

inline RunSummary run_piece(const YAML::Node& scenario, const std::string& name,
                            const std::string& dir, Index stop_after, bool restart,
                            int threads = 0) {
  Registry registry;
  auto sim = load(scenario, name, registry);
  if (threads > 0) {  // every phase in parallel, whatever the model's size
    omp_set_num_threads(threads);
    if (sim->dimension() == 2) as<2>(*sim).solver.min_parallel_particles = 1;
  }
  RunOptions options = quiet_run(dir);
  options.stop_after_step = stop_after;
  if (restart) options.restart_directory = dir;
  const RunSummary s = sim->run(options);
  omp_set_num_threads(1);
  return s;
}

// The message of the InputError a restart of `scenario` from `dir` raises, or "(no error)".
inline std::string restart_error(const YAML::Node& scenario, const std::string& name,
                                 const std::string& dir) {
  try {
    run_piece(scenario, name, dir, 0, true);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// The run whole, and stopped after each of the steps `stops` gives for the whole run's count of
// steps and continued: the same output. A stop asked for at `settles`, the step where a stage
// ends on its energy criterion, is taken after the next step (the next stage's first).
template <class Stops>
void expect_seamless_at(const YAML::Node& scenario, const std::string& name, Stops stops_of,
                        const std::string& tag, int threads_first = 0, int threads_after = 0,
                        Index settles = -1) {
  namespace fs = std::filesystem;
  const std::string whole = temporary_directory("restart/" + tag + "/whole");
  const std::string pieces = temporary_directory("restart/" + tag + "/pieces");
  const RunSummary all = run_piece(scenario, name, whole, 0, false);
  const std::vector<Index> stops = stops_of(all.steps);
  for (std::size_t k = 0; k <= stops.size(); ++k) {
    const Index stop = k < stops.size() ? stops[k] : 0;
    const RunSummary s =
        run_piece(scenario, name, pieces, stop, k > 0, k == 0 ? threads_first : threads_after);
    if (stop > 0) {
      ASSERT_TRUE(s.stopped) << "piece " << k << " ran to the end (" << s.steps << " steps)";
      EXPECT_EQ(s.steps, stop == settles ? stop + 1 : stop);
      EXPECT_TRUE(fs::exists(fs::path(pieces) / checkpoint_file_name(s.steps)));
    } else {
      EXPECT_FALSE(s.stopped);
      EXPECT_EQ(s.steps, all.steps);
      EXPECT_EQ(s.time, all.time);  // the time as accumulated
    }
  }
  EXPECT_EQ(joined(output_differences(whole, pieces)), "");
}

// The same at steps known beforehand.
inline void expect_seamless(const YAML::Node& scenario, const std::string& name,
                            const std::vector<Index>& stops, const std::string& tag,
                            int threads_first = 0, int threads_after = 0, Index settles = -1) {
  expect_seamless_at(
      scenario, name, [&](Index) { return stops; }, tag, threads_first, threads_after, settles);
}

}  // namespace tsuchi::test
