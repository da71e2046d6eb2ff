// The memory estimate (issue 17): made from the scenario's counts before anything is built, it
// must give the bytes of the arrays the solver then allocates, and the peak memory of a run.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "support.hpp"
#include "tsuchi/error.hpp"
#include "tsuchi/memory.hpp"
#include "tsuchi/scenario.hpp"

namespace {

using namespace tsuchi;

// 2-D linear shapes and an elastic law; a 3-D GIMP model; cpGIMP with the nodal average, two
// velocity fields and a law with state variables; `cell` is the cell size [m].
std::string linear_2d(const std::string& cell) {
  return "tsuchi: 1\n"
         "grid: {origin: [0, 0], extent: [2, 1], cell_size: " +
         cell +
         "}\n"
         "materials:\n"
         "  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, "
         "poisson_ratio: 0.3}\n"
         "bodies:\n"
         "  - {material: soil, box: {min: [0.0, 0.0], max: [2.0, 0.5]}}\n"
         "conditions:\n"
         "  - {type: velocity, face: y_min, velocity_y: 0}\n"
         "  - {type: gravity, acceleration: [0, -9.81]}\n"
         "time: {duration: 1e-4, dt: 5e-5}\n"
         "output: {field_interval: 1}\n";
}

std::string gimp_3d(const std::string& cell) {
  return "tsuchi: 1\n"
         "dimension: 3\n"
         "grid: {origin: [0, 0, 0], extent: [0.6, 0.6, 0.4], cell_size: " +
         cell +
         "}\n"
         "shape_function: {type: gimp}\n"
         "materials:\n"
         "  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, "
         "poisson_ratio: 0.3}\n"
         "bodies:\n"
         "  - {material: soil, sphere: {centre: [0.3, 0.3, 0.2], radius: 0.15}}\n"
         "conditions:\n"
         "  - {type: velocity, face: z_min, velocity_z: 0}\n"
         "time: {duration: 1e-4, dt: 5e-5}\n"
         "output: {field_interval: 1}\n";
}

std::string fields_cpgimp(const std::string& cell) {
  return "tsuchi: 1\n"
         "volumetric_strain: nodal_average\n"
         "grid: {origin: [0, 0], extent: [2, 1], cell_size: " +
         cell +
         "}\n"
         "shape_function: {type: gimp, variant: cpGIMP}\n"
         "materials:\n"
         "  - {name: sand, law: drucker_prager, density: 1800, youngs_modulus: 1.0e7, "
         "poisson_ratio: 0.3, friction_angle: 30}\n"
         "bodies:\n"
         "  - {material: sand, box: {min: [0.0, 0.0], max: [1.0, 0.5]}, velocity_field: left}\n"
         "  - {material: sand, box: {min: [1.0, 0.0], max: [2.0, 0.5]}, velocity_field: right, "
         "velocity: [-0.1, 0]}\n"
         "conditions:\n"
         "  - {type: velocity, face: y_min, velocity_y: 0}\n"
         "time: {duration: 1e-4, dt: 5e-5}\n"
         "output: {field_interval: 1}\n";
}

// After initialize() and a step (the nodal average sizes its arrays in the step), the arrays
// hold exactly the estimated bytes; the estimate's working part also counts the output
// writer's buffer, 3 doubles a particle, which lives only while fields are written.
template <int Dim>
void expect_estimate_matches(const std::string& text) {
  Registry registry;
  auto sim = load_scenario_text(text, "case.yaml", registry);
  auto& solver = test::as<Dim>(*sim).solver;
  const MemoryEstimate estimate = sim->memory;
  EXPECT_EQ(sim->particle_count, solver.particles.count);
  solver.initialize();
  solver.advance(solver.time_step());
  const MemoryEstimate held = solver.allocated_memory();
  EXPECT_EQ(estimate.particles, held.particles);
  EXPECT_EQ(estimate.stencils, held.stencils);
  EXPECT_EQ(estimate.grid, held.grid);
  EXPECT_EQ(estimate.working - 24.0 * static_cast<double>(solver.particles.count), held.working);
  EXPECT_GT(estimate.program, 0.0);
}

TEST(MemoryEstimate, GivesTheBytesOfTheArraysOfBuiltModels) {
  expect_estimate_matches<2>(linear_2d("0.05"));
  expect_estimate_matches<3>(gimp_3d("0.05"));
  expect_estimate_matches<2>(fields_cpgimp("0.05"));
}

// `tsuchi check` counts the particles without making them (a box's per axis, other regions one
// candidate at a time): the count is the built model's, for a sphere too.
TEST(MemoryEstimate, CheckCountsWhatRunBuilds) {
  for (const std::string& text : {linear_2d("0.05"), gimp_3d("0.05"), fields_cpgimp("0.05")}) {
    Registry a, b;
    LoadOptions check;
    check.build = false;
    const auto counted = load_scenario_text(text, "case.yaml", a, check);
    const auto built = load_scenario_text(text, "case.yaml", b);
    EXPECT_EQ(counted->particle_count, built->particle_count);
    EXPECT_EQ(counted->memory.particles, built->memory.particles);
    EXPECT_EQ(counted->estimated_dt, built->estimated_dt);  // the body speed: 0.1 m/s
    EXPECT_TRUE(counted->not_checked.empty()) << counted->not_checked.front();  // built anyway
  }
}

// The peak resident memory of a whole run, measured by the app (getrusage), is within 25 % of
// the estimate on three models of 170-400 MB: the program's libraries and the allocator's
// overhead are what the arrays leave out.
TEST(MemoryEstimate, IsWithinAQuarterOfThePeakMemoryOfARun) {
  if (test::address_sanitizer()) GTEST_SKIP() << "AddressSanitizer's shadow and redzones count";
  const std::string dir = test::temporary_directory("memory_peak");
  const struct {
    const char* name;
    std::string text;
  } models[] = {{"linear_2d", linear_2d("0.0025")},
                {"gimp_3d", gimp_3d("0.008")},
                {"fields_cpgimp", fields_cpgimp("0.004")}};
  for (const auto& m : models) {
    const std::string file = dir + "/" + m.name + ".yaml";
    std::ofstream(file) << m.text;
    const auto r = test::run_app("run " + file + " --out " + dir + "/" + m.name);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto at = r.output.find("peak memory ");
    ASSERT_NE(at, std::string::npos) << r.output;
    double peak = 0.0, estimated = 0.0;
    char peak_unit[3] = {}, estimated_unit[3] = {};
    ASSERT_EQ(
        std::sscanf(r.output.c_str() + at, "peak memory %lf %2[A-Za-z] (estimated %lf %2[A-Za-z]",
                    &peak, peak_unit, &estimated, estimated_unit),
        4)
        << r.output;
    ASSERT_STREQ(peak_unit, "MB") << r.output;
    ASSERT_STREQ(estimated_unit, "MB") << r.output;
    EXPECT_GT(peak, 150.0) << m.name << ": the model is too small to test the estimate";
    EXPECT_NEAR(estimated / peak, 1.0, 0.25) << m.name << ": " << r.output;
  }
}

TEST(MemoryEstimate, SizesAreReadWithTheirUnits) {
  EXPECT_EQ(parse_bytes("8G", "--max-memory"), 8e9);
  EXPECT_EQ(parse_bytes("512MiB", "--max-memory"), 512.0 * 1024 * 1024);
  EXPECT_EQ(parse_bytes("2.5e9", "--max-memory"), 2.5e9);
  for (const char* bad : {"", "8Q", "-1G", "G", "1e400", "0"})
    EXPECT_THROW(parse_bytes(bad, "--max-memory"), InputError) << bad;
  EXPECT_EQ(format_bytes(1234567.0), "1.23 MB");
  EXPECT_EQ(format_bytes(999.0), "999 B");
  EXPECT_EQ(format_bytes(999950.0), "1 MB");  // the unit after rounding (was "1e+03 kB")
  EXPECT_EQ(format_bytes(999.6), "1 kB");
  EXPECT_EQ(parse_bytes("8GB", "--max-memory"), 8e9);  // the units it prints
  EXPECT_EQ(parse_bytes("512mb", "--max-memory"), 512e6);
}

}  // namespace
