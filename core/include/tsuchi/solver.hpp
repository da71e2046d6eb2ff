#pragma once
// The explicit MPM solver. One step (advance) reads top to bottom like equations 2.2.1-60 to 70
// of the direct box shear report (docs/theory.md); USF, USL and MUSL (the default) are options
// of the same loop.
#include <array>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "tsuchi/condition.hpp"
#include "tsuchi/constraints.hpp"
#include "tsuchi/contact.hpp"
#include "tsuchi/grid.hpp"
#include "tsuchi/law.hpp"
#include "tsuchi/memory.hpp"
#include "tsuchi/particles.hpp"
#include "tsuchi/rigid_body.hpp"
#include "tsuchi/shape.hpp"

namespace tsuchi {

class CheckpointWriter;
class CheckpointReader;

// Wall time spent in each phase of the step since the start [s] (for `tsuchi bench`).
enum Phase : int {
  kShapePhase,
  kBinPhase,
  kP2GPhase,
  kGridPhase,
  kConditionPhase,
  kG2PPhase,
  kStressPhase,
  kPhaseCount
};
const char* phase_name(int phase);

// A material of the model: its name and its constitutive law (particles.materials[m] holds
// its particles' range).
struct Material {
  std::string name;
  std::unique_ptr<ConstitutiveLaw> law;
  bool rigid = false;      // of rigid bodies only: its law is never called (tsuchi/rigid_body.hpp)
  std::string law_name{};  // the law's plugin name, for messages
  double density = 0.0;    // rho0, the reference of the separation rule [kg/m^3] (0: none)
  // "constitutive law 'L' of material 'M'" (or "the constitutive law of material 'M'")
  std::string describe() const;
};

// A condition of the model: its name (reactions.csv), the condition, and the stage it belongs
// to (-1: every stage; a stage's conditions act only while it runs, on a clock that starts with
// it, StepContext::time). `entry->` reaches the condition.
template <int Dim>
struct ConditionEntry {
  std::string name;
  std::unique_ptr<Condition<Dim>> condition;
  int stage = -1;
  bool validated = false;  // Condition::validate was called (by the scenario reader)
  Condition<Dim>* operator->() const { return condition.get(); }
  Condition<Dim>& operator*() const { return *condition; }
};

// The volumetric strain increment the laws see (scenario key volumetric_strain).
enum class VolumetricStrain { particle, nodal_average };

template <int Dim>
class Solver {
 public:
  // --- The model (filled by the scenario reader or by a test) ---
  Particles<Dim> particles;
  Grid<Dim> grid;
  std::unique_ptr<ShapeFunction<Dim>> shape;
  std::vector<Material> materials;  // one per entry of particles.materials
  // Loads, constraints and probes, in scenario order (loads act in this order).
  std::vector<ConditionEntry<Dim>> conditions;
  Scheme scheme = Scheme::musl;
  // The particles' velocity update (docs/theory.md, "Velocity transfer"): flip_fraction is the
  // FLIP share of a blend (1: FLIP, 0: PIC), xpic_order the m of XPIC(m) (1: PIC).
  VelocityTransfer velocity_transfer = VelocityTransfer::flip;
  double flip_fraction = 1.0;
  int xpic_order = 2;
  double courant = 0.5;   // C in dt = C h / max_p(c_p + |v_p|)
  double fixed_dt = 0.0;  // > 0: use this time step instead [s]
  // Models with fewer particles run every phase on one thread (no OpenMP overhead).
  Index min_parallel_particles = 8192;
  // Against volumetric locking: replace the volumetric part of each particle's strain
  // increment, before the constitutive law sees it, by a volume-weighted mean (a B-bar-type
  // projection through the nodes, docs/theory.md).
  VolumetricStrain volumetric_strain = VolumetricStrain::particle;
  // Separated material (docs/theory.md, "Separated material"): a particle whose density has
  // fallen below this fraction of its material's rho0 is disconnected: its stress is set to
  // zero after the law's update and its wave speed does not set the time step. 0: off.
  double separation_density_fraction = 0.0;
  // A particle that leaves the grid stops the run (RunError naming it), or, when this is set,
  // is removed (logged with its material and position).
  bool remove_leaving_particles = false;

  // --- State of the run ---
  double time = 0.0;
  Index step = 0;
  StencilTable<Dim> stencils;

  // Allocate scratch, check the model, initialise the conditions, and (initial_state: not
  // for a restart, whose checkpoint holds the state) let the laws set their state variables
  // from the initial stresses. Call once before stepping.
  void initialize(bool initial_state = true);
  // The laws set each particle's state variables from its current stress, position and
  // density (ConstitutiveLaw::set_initial_state); a start a law refuses throws InputError
  // naming the particle.
  void set_initial_state();
  // What is wrong with the shape function on this grid (too few cells for its stencil, or a
  // graded grid it does not support), as "needs at least ..." / "does not support ..."; ""
  // when it fits. The loader says it at the shape_function's line, initialize() otherwise.
  std::string shape_misfit() const;
  // The time step for the current state (fixed, or the Courant condition).
  double time_step() const;
  // One explicit step of length dt (eqs. 60-70). Throws RunError on NaN or a particle that
  // left the grid.
  void advance(double dt);

  // Start stage `stage` now: its conditions become active, with their clocks at zero, and
  // those of the previous stage stop. Before the first call every condition is active.
  void begin_stage(int stage);
  int stage() const { return stage_; }
  bool condition_active(std::size_t c) const {
    return condition_active_.empty() || condition_active_[c];
  }

  // Restart (tsuchi/checkpoint.hpp): the solver's state, conditions' included, into a
  // checkpoint, and back into the model the same scenario built (after initialize(), which
  // restore_checkpoint calls where it was not): the particles in the checkpoint's order, the
  // time as it was accumulated, the stages' clocks and the time-step cache. InputError where the
  // checkpoint is of another model.
  void save_checkpoint(CheckpointWriter& checkpoint) const;
  void restore_checkpoint(const CheckpointReader& checkpoint);
  // Why no checkpoint can hold this model's whole state (a material whose law keeps state of
  // its own: ConstitutiveLaw::checkpoint_obstacle); "" when one can.
  std::string checkpoint_obstacle() const;

  // The energy ledger (docs/theory.md, "Energy ledger"), summed from the start of the run [J]
  // (J/m in 2-D): per condition, the work its forces did on the grid (a load's f . (v^k + v^L)
  // / 2 dt, a constraint's reactions' impulses J . (v^k + v^L) / 2 at their nodes; 0 for
  // probes, contacts and rigid bodies); contact_work the same for the impulses the contacts
  // between bodies gave their fields (rigid bodies' fields left out); the start's kinetic +
  // internal energy and strain energy, from which the balance is taken.
  const std::vector<double>& condition_work() const { return condition_work_; }
  double contact_work() const { return contact_work_; }
  double start_energy() const { return start_energy_; }
  // The kinetic and internal energy of the particles removed as they left the grid [J].
  double removed_energy() const { return removed_energy_; }
  double start_strain_energy() const { return start_strain_energy_; }
  // The elastic energy stored in the particles, sum_p V_p w(sigma_p) [J] (J/m in 2-D), from
  // the laws (ConstitutiveLaw::stored_energy_density); NaN where a law cannot say.
  double strain_energy() const;
  // The kinetic energy of the grid's velocities after the last step, sum_i m_i v_i^2 / 2 [J]
  // (per unit thickness in 2-D): the re-mapped v^{k+1} in MUSL, v^L in USL and USF; with
  // several velocity fields, each node's centre of mass. In node order (thread-independent).
  double grid_kinetic_energy() const;
  // The passes over the contact nodes the grid updates made so far to settle the rigid bodies'
  // velocities (docs/theory.md, "Rigid bodies"; at least one a step where a body is).
  long long rigid_contact_passes() const { return rigid_contact_passes_; }
  // Particles removed so far because they left the grid.
  Index removed_particles() const { return removed_particles_; }
  // Threads used by the last parallel phase (to check thread-count independence).
  int threads_used() const { return threads_used_; }
  // Heap bytes held by the model's arrays (capacities), as estimate_memory() counts them:
  // particles, stencils, grid, working (binning order, volumetric averaging; program is 0).
  MemoryEstimate allocated_memory() const;
  const std::array<double, kPhaseCount>& phase_seconds() const { return phase_seconds_; }

  // --- One step's phases, in the order advance() calls them (docs/theory.md). Public so that
  // each can be run and tested on its own (tests/test_phases.cpp); call initialize() first.
  void evaluate_shape_functions();  // N_i(X_p), G_ip
  void bin_particles();             // strips for the scatter
  void clear_grid();
  void map_mass_momentum_and_force() { scatter(true, true, true); }  // eqs. 60, 61a
  void map_mass_and_momentum() { scatter(true, true, false); }       // eq. 60 (USF)
  void map_internal_force() { scatter(false, false, true); }         // eq. 61a (USF)
  void compute_nodal_velocity();                                     // v_i = (m v)_i / m_i
  // The conditions, by kind (docs/theory.md, "Conditions: loads, constraints, probes").
  void measure_probes(double dt);                // on the state at the step's start
  void collect_constraints(double dt);           // this step's rows; fields held
  void find_contact_nodes();                     // where bodies in contact meet
  void constrain_mapped_velocity();              // USF's v^k
  void apply_loads(LoadPoint point, double dt);  // eq. 61b, damping
  void update_grid(double dt);                   // eqs. 62-63
  void constrain_grid_velocity(double dt);       // v^L, a; reactions
  void extend_pic_velocity(double dt);           // XPIC(m): the grid velocity the particles get
  void update_particles(double dt);              // eqs. 64-65
  void move_rigid_bodies();                      // their particles where the bodies are
  void remap_velocity();                         // eq. 66
  void constrain_remapped_velocity();            // MUSL: after eq. 66
  void update_stress(double dt);                 // eqs. 67-70

 private:
  void sort_particles_by_cell();             // memory order = space order
  void size_particle_arrays();               // stencils, law chunks and scratch for particles.count
  void remove_particles_outside();           // the leaving_particles: remove option
  ShapeBatch<Dim> shape_batch(Index begin);  // kShapeBlock particles from begin
  // per_particle(p) for every particle, strip by strip (core/src/solver_internal.hpp): the
  // loop of every scatter to the nodes, independent of the thread count.
  template <class PerParticle>
  void for_each_particle_by_strip(PerParticle&& per_particle);
  // Particle-to-grid scatters (eqs. 60, 61a, 66): one loop, these selections of its terms.
  void scatter(bool mass, bool momentum, bool force);
  // XPIC's S+S: u_i <- sum_p m_p N_ip (sum_j N_jp u_j) / m_i on the nodes with mass, and the
  // same per field in u_field (several velocity fields; a particle reads its own where they
  // are apart)
  void project_through_particles(std::vector<double>& u, std::vector<double>& u_field);
  void hold_prescribed_components(double coefficient);     // XPIC's terms
  void map_momentum() { scatter(false, true, false); }     // eq. 66's sums
  StepContext context_of(std::size_t c, double dt) const;  // on condition c's clock
  // Where fields move apart (held, or bodies in contact): welded fields together, contact
  // between the others; dt > 0 (the grid update) changes the accelerations too and books the
  // contacts' impulses.
  void resolve_velocity_fields(double dt);
  void resolve_node_contacts(Index n, double dt);  // at a node where bodies in contact meet
  void gather_contacts();                          // the model's contact conditions, by field pair
  // What particle p reads of a nodal vector at node n: the node's value, or where a field is
  // held apart there, that of p's own field.
  const double* nodal_value(const std::vector<double>& node_values,
                            const std::vector<double>& field_values, Index p, Index n) const {
    if (!grid.apart(n)) return &node_values[n * Dim];
    return &field_values[grid.field_node(particles.velocity_field[p], static_cast<NodeId>(n)) *
                         Dim];
  }
  // The volumetric correction per particle (volumetric_correction_):
  void own_volumetric_strain(double dt);               // tr(L_p) dt
  void average_volumetric_strain_at_nodes(double dt);  // nodal_average
  // The stress update, by law batch:
  struct LawScratch {  // per thread, kLawChunk points each: what the kinematics hand the law
    double *strain_increment, *rotation, *stress_before, *F_old, *F_new, *density;
  };
  LawScratch law_scratch(int thread);
  void batch_kinematics(Index c, double dt, const LawScratch& s);  // L, d_eps, d_W, F, rho
  bool call_law(Index c, double dt, const LawScratch& s);          // eqs. 68-69
  void book_stress_update(Index c, const LawScratch& s);           // strain, V, energy, checks
  // "<law> <what>, in the batch of particles a to b (positions from .. to .. m)"
  std::string batch_context(Index c, const std::string& what) const;
  std::string position_text(Index p) const;  // "(x, y)" of particle p
  void report_law_failures();                // the first, in batch order

  struct Chunk {  // a batch for one constitutive-law call
    int material;
    Index begin, end;
  };
  std::vector<Chunk> chunks_;
  double smallest_cell_ = 0.0;  // the grid's smallest cell [m]: time step, laws' cell size
  int strip_axis_ = 0;
  int strip_width_ = 1;                        // cells per strip
  std::vector<Index> strip_begin_;             // particles of strip s: sorted_[strip_begin_[s] ..)
  using ParticleId = std::int32_t;             // 32 bits: half the memory traffic of Index
  std::vector<ParticleId> sorted_;             // particle indices sorted by strip (stable)
  bool bins_current_ = false;                  // sorted_ is a binning of these particles
  static constexpr Index kBinBlocks = 64;      // particle blocks of the parallel counting sort
  std::vector<Index> bin_counts_;              // kBinBlocks x strips
  std::vector<double> scratch_;                // per-thread work arrays for the stress update
  std::vector<double> volumetric_correction_;  // per particle (averaging only)
  std::vector<double> node_volume_, node_volumetric_;  // per node (nodal_average only)
  // XPIC only: the grid velocity the particles take (Dim per node), the series' terms (two
  // grid vectors) and the particles' interpolated velocities (Dim per particle)
  std::vector<double> xpic_velocity_, xpic_term_, xpic_sum_, xpic_particle_;
  std::vector<double> xpic_field_velocity_, xpic_field_term_, xpic_field_sum_;  // per field
  double wave_speed(Index chunk) const;  // max c_p + |v_p| over a law batch [m/s]
  // The density [kg/m^3] below which material m's particles are separated (0: never).
  double separated_density(int m) const {
    return separation_density_fraction * materials[m].density;
  }
  std::vector<double> chunk_modulus_;  // per chunk: the law's max wave modulus [Pa]
  std::vector<double> chunk_speed_;    // per chunk: wave_speed() after the stress update
  bool chunk_speed_current_ = false;   // chunk_speed_ holds for the particles as they are
  std::vector<Index> chunk_failure_;
  std::vector<std::exception_ptr> chunk_errors_;  // exceptions of law calls, per chunk
  std::vector<std::exception_ptr> shape_errors_;  // exceptions of shape calls, per block
  std::vector<std::string> chunk_message_;
  std::array<double, kPhaseCount> phase_seconds_{};
  Index removed_particles_ = 0;
  Index numbered_particles_ = 0;  // the particles at the start (ids 0 ..)
  int stage_ = 0;
  ConstraintSolver<Dim> constraints_;
  std::vector<FieldContact<Dim>*> contacts_;     // the model's contact conditions
  std::vector<std::uint32_t> contact_partners_;  // per field: bit g = in contact with field g
  std::vector<int> contact_of_pair_;             // fields x fields: index in contacts_, or -1
  std::vector<NodeId> contact_nodes_;            // this step's nodes with in_contact bits
  std::vector<RigidBody<Dim>*> rigid_bodies_;    // the model's rigid bodies
  std::vector<RigidBody<Dim>*> rigid_of_field_;  // per field: its rigid body, or null
  // each rigid body's field moves with it (dt > 0: and its acceleration is the body's over the
  // step, for the ledger)
  enum class RigidNodes { all, contact, not_contact };  // of contact_nodes_, or not
  void impose_rigid_motion(double dt, RigidNodes which);
  void settle_rigid_contacts(double dt);       // until the bodies' velocities settle
  std::vector<double> contact_fields_before_;  // field v and a at the contact nodes
  long long rigid_contact_passes_ = 0;         // passes of settle_rigid_contacts, all steps
  // per node: 1 where a particle whose domain meets a rigid body's outline maps (contact with
  // a rigid body acts only there: no contact before the material reaches it)
  std::vector<std::uint8_t> touches_rigid_;
  void find_rigid_touches();
  SerialReducer reducer_;
  // The energy ledger (condition_work()): per condition the force it added this step (loads,
  // node_count x Dim each, empty for the others) and whether it did.
  std::vector<double> condition_work_;
  double contact_work_ = 0.0, start_energy_ = 0.0, start_strain_energy_ = 0.0;
  double removed_energy_ = 0.0;
  std::vector<std::vector<double>> load_force_;
  std::vector<char> load_applied_;
  std::vector<double> field_velocity_before_;    // the fields' velocities before contact
  double contact_work_of_step(double dt) const;  // the contacts' impulses' work this step
  void book_load_work(double dt);                // the loads' work in the energy ledger
  std::vector<char> condition_active_;           // per condition (empty: all active)
  std::vector<double> condition_started_;        // time its clock started [s]
  int scratch_threads_ = 0;
  int threads_used_ = 1;
  bool parallel_ = true;
  bool initialized_ = false;
};

extern template class Solver<2>;
extern template class Solver<3>;

}  // namespace tsuchi
