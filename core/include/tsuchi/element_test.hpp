#pragma once
// Element tests: one material point of any constitutive-law plugin driven through a
// laboratory stress path (docs/user-guide.md, `tsuchi element-test`), or through a sequence of
// stages, each from where the previous one ended (load, unload, reload, cycles). The law sees
// dt = 1 per increment and no grid (cell_size 0: softening is not regularised). Each of the
// six Voigt components is either strain-controlled or stress-controlled per increment (or, in
// undrained triaxial compression, the lateral strains are solved for constant volume and equal
// lateral stresses); the strains of the stress-controlled components are found by Newton
// iteration with a finite-difference Jacobian of the law.
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tsuchi/law.hpp"
#include "tsuchi/law_check.hpp"
#include "tsuchi/registry.hpp"

namespace tsuchi {

struct ElementControl {
  std::array<bool, kVoigt> stress_controlled{};  // false: strain-controlled
  std::array<double, kVoigt> total_change{};     // over the whole test or stage [Pa] or [1]
  // Undrained triaxial compression (mixed control): total_change[YY] drives the axial strain;
  // the xx and zz strains are solved so that the volume stays what it was at the start (an
  // incompressible pore fluid, no drainage) and sigma_xx - sigma_zz keeps its start value
  // (zero from an axisymmetric start). A plane-strain point: eps_xx = -eps_yy, eps_zz = 0.
  // stress_controlled[XX], [ZZ] are ignored then.
  bool undrained = false;
};

struct ElementRecord;

// One stage of a multi-stage test: `control` gives the stage's control from the record where
// the previous stage ended (the test's start for the first), so that a target (a total
// strain, a stress, p and q) becomes the change over the stage.
struct ElementStage {
  std::string path;  // what the file calls it (triaxial_compression, ..., stress_target)
  int steps = 200;
  bool log_spacing = false;
  std::function<ElementControl(const ElementRecord& start)> control;
};

struct ElementTestSpec {
  std::string name;
  std::string path;  // triaxial_compression, isotropic_compression, oedometer, simple_shear, mixed
  std::array<double, kVoigt> initial_stress{};  // tension positive [Pa]
  ElementControl control;
  int steps = 100;
  bool log_spacing = false;  // increments growing geometrically (for log-strain plots)
  double density = 1000.0;   // handed to the law [kg/m^3]
  // A plane-strain point (the law sees dimension 2): the zz, yz and xz strains stay zero.
  bool plane_strain = false;
  // Run in sequence, each from where the previous ended; empty: one stage of `steps`
  // increments (`log_spacing`) with `control`.
  std::vector<ElementStage> stages;
};

struct ElementRecord {
  std::array<double, kVoigt> strain{};  // total, tensor shear components
  std::array<double, kVoigt> stress{};
  std::vector<double> state;
  int stage = 0;  // 1, 2, ... (0: the start)
};

// Runs one test. Throws RunError if the law fails or the mixed control does not converge.
std::vector<ElementRecord> run_element_test(const ConstitutiveLaw& law,
                                            const ElementTestSpec& spec);

// Where a single point is: its kind, its accumulated strain before the increment (tensor
// shear components; F = I + strain for the laws that read F) and the increment's number.
struct PointHistory {
  int dimension = 3;  // 2: plane strain
  std::array<double, kVoigt> strain{};
  long step = 0;
};

// One constitutive update of a single point (stress and state in place); throws RunError if
// the law reports a failure, throws, or returns a NaN or infinite stress or state. Returns the
// max_wave_modulus the law set.
double update_point(const ConstitutiveLaw& law, std::array<double, kVoigt>& stress,
                    std::vector<double>& state, const std::array<double, kVoigt>& strain_increment,
                    double density = 1000.0, const PointHistory& history = {});

// The state variables of a point starting at `stress`: the law's initial values, then its
// set_initial_state (position zero); throws RunError if the law refuses the start or throws.
std::vector<double> initial_state_of_point(const ConstitutiveLaw& law,
                                           const std::array<double, kVoigt>& stress,
                                           int dimension = 3, double density = 1000.0);

// Principal stresses, ascending (tension positive).
std::array<double, 3> principal_stresses(const std::array<double, kVoigt>& s);

// An element-test file as read (and checked): its material's law, its tests and the output
// folder (`out` where given, else the file's output.directory or results/<file stem>). The
// law's plugin stays loaded while `registry` lives: keep it longer than the law.
struct ElementTestFile {
  std::string material, law_name;
  std::unique_ptr<ConstitutiveLaw> law;
  std::vector<ElementTestSpec> tests;
  std::string directory;
};
ElementTestFile read_element_test_file(const std::string& file, const std::string& out,
                                       Registry& registry);

// Reads an element-test file (YAML, `tsuchi: 1`, a `material` block and a list of `tests`),
// runs every test and writes <out>/<test name>.csv. Returns the files written.
std::vector<std::string> run_element_test_file(const std::string& file, const std::string& out,
                                               Registry& registry);

// Reads a law-check file (an element-test file; `tests` may be left out, and an optional
// `law_check` block sets tsuchi/law_check.hpp's options) and puts its material's law through
// the kit's checks.
struct LawCheckReport {
  std::string material, law;
  std::vector<LawCheckResult> results;
};
LawCheckReport run_law_check_file(const std::string& file, Registry& registry);

// A law from a material block in YAML ("{law: my_law, youngs_modulus: 1.0e7, ...}"), read as a
// scenario reads it: the schema's defaults, ranges and key groups applied, the plugins found
// on TSUCHI_PLUGIN_PATH and beside libtsuchi (for tests of a law: tsuchi/law_test.hpp).
// Throws InputError with the block's line and column.
std::unique_ptr<ConstitutiveLaw> law_from_yaml(const std::string& material, Registry& registry);

}  // namespace tsuchi
