// The explicit MPM step, after equations 2.2.1-60 to 70 of a Japanese research report's section
// on the MPM simulation of direct box shear (Sulsky et al. 1995, MUSL), with USF and USL as
// options of the same loop. See docs/theory.md.
#include "tsuchi/solver.hpp"

#include <omp.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>

#include "solver_internal.hpp"
#include "tsuchi/error.hpp"
#include "tsuchi/output.hpp"

namespace tsuchi {

using namespace detail;

std::string Material::describe() const {
  return law_name.empty() ? "the constitutive law of material '" + name + "'"
                          : "constitutive law '" + law_name + "' of material '" + name + "'";
}

const char* to_string(Scheme scheme) {
  switch (scheme) {
    case Scheme::usf:
      return "usf";
    case Scheme::usl:
      return "usl";
    case Scheme::musl:
      return "musl";
  }
  return "?";
}

const char* to_string(VelocityTransfer transfer) {
  switch (transfer) {
    case VelocityTransfer::flip:
      return "flip";
    case VelocityTransfer::blend:
      return "blend";
    case VelocityTransfer::apic:
      return "apic";
    case VelocityTransfer::xpic:
      return "xpic";
  }
  return "?";
}

const char* phase_name(int phase) {
  static const char* const names[kPhaseCount] = {
      "shape functions", "binning", "P2G", "grid update", "conditions", "G2P", "stress update"};
  return phase >= 0 && phase < kPhaseCount ? names[phase] : "?";
}

const char* to_string(ConditionKind kind) {
  switch (kind) {
    case ConditionKind::load:
      return "load";
    case ConditionKind::constraint:
      return "constraint";
    case ConditionKind::probe:
      return "probe";
    case ConditionKind::contact:
      return "contact";
    case ConditionKind::rigid_body:
      return "rigid_body";
  }
  return "?";
}

template <int Dim>
std::string Solver<Dim>::shape_misfit() const {
  for (int d = 0; d < Dim; ++d)
    if (grid.geometry.cells[d] < shape->support_width() - 1)
      return "needs at least " + std::to_string(shape->support_width() - 1) +
             " cells in each direction; the grid has " + std::to_string(grid.geometry.cells[d]) +
             " in " + std::string(1, "xyz"[d]) + ": refine grid.cell_size or use `linear`";
  if (grid.geometry.graded() && !shape->supports_graded_grid())
    return "does not support a graded grid (grid.refine); use `linear` or `gimp`, or a uniform "
           "grid";
  return "";
}

template <int Dim>
void Solver<Dim>::initialize(bool initial_state) {
  if (!shape) throw InputError("no shape function was set");
  if (materials.size() != particles.materials.size())
    throw InputError("each material needs one constitutive law and a name");
  for (const Material& m : materials)
    if (!m.law) throw InputError("material '" + m.name + "' has no constitutive law");
  for (const ConditionEntry<Dim>& c : conditions)
    if (!c.condition) throw InputError("condition '" + c.name + "' is empty");
  if (particles.count == 0) throw InputError("the model has no particles (bodies are empty)");
  if (particles.count > std::numeric_limits<ParticleId>::max())
    throw InputError("the model has " + std::to_string(particles.count) + " particles; at most " +
                     std::to_string(std::numeric_limits<ParticleId>::max()) + " are supported");
  const std::string misfit = shape_misfit();
  if (!misfit.empty()) throw InputError("this shape function " + misfit);
  const int fields = particles.field_count();
  if (fields > 32)
    throw InputError("the model has " + std::to_string(fields) +
                     " velocity fields; at most 32 are supported");
  if (fields > 1 && static_cast<Index>(particles.velocity_field.size()) != particles.count)
    throw InputError("the particles' velocity fields are not set (one per particle)");
  for (const std::uint8_t f : particles.velocity_field)
    if (f >= fields)
      throw InputError("a particle's velocity field is " + std::to_string(f) + "; the model has " +
                       std::to_string(fields));
  if (!(flip_fraction >= 0.0 && flip_fraction <= 1.0))
    throw InputError("the FLIP fraction of the velocity transfer is " +
                     std::to_string(flip_fraction) + "; it must be in [0, 1]");
  if (!(separation_density_fraction >= 0.0 && separation_density_fraction < 1.0))
    throw InputError("the separation rule's density fraction is " +
                     std::to_string(separation_density_fraction) + "; it must be in [0, 1)");
  if (xpic_order < 1 || xpic_order > 16)
    throw InputError("the XPIC order is " + std::to_string(xpic_order) + "; it must be 1 to 16");
  if (velocity_transfer == VelocityTransfer::apic && shape->support_width() == 2)
    throw InputError(
        "velocity_transfer apic is unstable with linear shape functions: use gimp or bspline "
        "with it, or xpic or blend with linear (docs/validation.md, \"Velocity transfer\")");
  grid.allocate(grid.geometry, fields);
  smallest_cell_ = grid.geometry.smallest_cell_size();
  stencils.allocate(particles.count, shape->support_width(), grid.geometry);
  // Current half-widths only where the shape function changes them (cpGIMP); else l0 serves.
  if (!shape->updates_half_width())
    std::vector<double>().swap(particles.half_width);
  else if (particles.half_width.size() != particles.initial_half_width.size())
    particles.half_width = particles.initial_half_width;
  // Scatter strips: slabs of cells across one axis. A particle belongs to the strip of its
  // stencil's lowest node; with strips of W - 1 cells (at least one), strips of one colour
  // (every second strip) never touch the same node. The strips run across the last axis, the
  // slowest-varying one of the node numbering, unless it gives too few strips to share among
  // the threads; then across the axis with the most cells.
  strip_width_ = std::max(1, stencils.width - 1);
  strip_axis_ = Dim - 1;
  if (grid.geometry.cells[strip_axis_] / strip_width_ < 32)
    for (int d = 0; d < Dim; ++d)
      if (grid.geometry.cells[d] > grid.geometry.cells[strip_axis_]) strip_axis_ = d;
  const int strips = grid.geometry.nodes[strip_axis_] / strip_width_ + 1;
  strip_begin_.assign(strips + 1, 0);
  bin_counts_.assign(static_cast<std::size_t>(kBinBlocks) * strips, 0);
  if (velocity_transfer != VelocityTransfer::apic)
    std::vector<double>().swap(particles.affine_velocity);
  else if (particles.affine_velocity.size() !=
           static_cast<std::size_t>(particles.count) * Dim * Dim)
    particles.affine_velocity.assign(particles.count * Dim * Dim, 0.0);  // C_p = 0 at the start
  sort_particles_by_cell();
  numbered_particles_ = particles.count;
  particles.id.resize(particles.count);  // numbered in this order, once
  for (Index p = 0; p < particles.count; ++p) particles.id[p] = static_cast<std::int32_t>(p);
  size_particle_arrays();
  scratch_threads_ = omp_get_max_threads();
  scratch_.assign(static_cast<std::size_t>(scratch_threads_) * kLawChunk * kScratchPerPoint, 0.0);

  const LayoutOfParticles<Dim> layout(particles);
  for (ConditionEntry<Dim>& c : conditions) {
    if (!c.validated) c->validate(grid.geometry, layout);
    c.validated = true;
    c->initialize(grid.geometry, particles);
  }
  gather_contacts();
  move_rigid_bodies();  // their particles with the bodies' velocities, rotation included
  condition_work_.assign(conditions.size(), 0.0);
  load_force_.assign(conditions.size(), std::vector<double>());
  load_applied_.assign(conditions.size(), 0);
  contact_work_ = 0.0;
  {
    const GlobalQuantities<Dim> q = global_quantities(particles);
    start_energy_ = q.kinetic_energy + q.internal_energy;
  }
  removed_energy_ = 0.0;
  if (initial_state) set_initial_state();  // may refuse the start: not initialised then
  start_strain_energy_ = strain_energy();  // with the state the laws start from
  initialized_ = true;
}

// Arrays sized by the number of particles: at the start and after particles were removed.
template <int Dim>
void Solver<Dim>::size_particle_arrays() {
  stencils.allocate(particles.count, shape->support_width(), grid.geometry);
  shape_errors_.assign((particles.count + kShapeBlock - 1) / kShapeBlock, nullptr);
  sorted_.assign(particles.count, 0);
  bins_current_ = false;
  // Small models run each phase on one thread: the fork and join of a parallel region costs
  // more than it saves below a few thousand particles (results are the same either way).
  parallel_ = particles.count >= min_parallel_particles;
  chunks_.clear();
  for (int m = 0; m < static_cast<int>(particles.materials.size()); ++m) {
    const MaterialRange& range = particles.materials[m];
    for (Index b = range.begin; b < range.end; b += kLawChunk)
      chunks_.push_back({m, b, std::min(b + kLawChunk, range.end)});
  }
  chunk_errors_.assign(chunks_.size(), nullptr);
  chunk_modulus_.resize(chunks_.size());
  for (std::size_t c = 0; c < chunks_.size(); ++c)
    chunk_modulus_[c] = materials[chunks_[c].material].rigid
                            ? 0.0  // a rigid body's speed counts, not its law's
                            : materials[chunks_[c].material].law->initial_wave_modulus();
  chunk_speed_.assign(chunks_.size(), 0.0);
  chunk_speed_current_ = false;
  chunk_failure_.assign(chunks_.size(), -1);
  chunk_message_.assign(chunks_.size(), std::string());
}

// The shape-function batch of the kShapeBlock particles from `begin`.
template <int Dim>
ShapeBatch<Dim> Solver<Dim>::shape_batch(Index begin) {
  ShapeBatch<Dim> batch;
  batch.begin = begin;
  batch.end = std::min(particles.count, begin + kShapeBlock);
  batch.position = particles.position.data();
  batch.deformation_gradient = particles.deformation_gradient.data();
  batch.initial_half_width = particles.initial_half_width.data();
  batch.half_width = particles.half_width.empty() ? nullptr : particles.half_width.data();
  batch.table = &stencils;
  return batch;
}

template <int Dim>
double Solver<Dim>::time_step() const {
  if (!initialized_) throw RunError("Solver::time_step called before initialize()");
  if (fixed_dt > 0.0) return fixed_dt;
  // dt = C h / max_p (c_p + |v_p|), c_p = sqrt(M / rho_p), M the wave modulus K + 4G/3 of the
  // particle's law batch. The stress update leaves each batch's speed where nothing changes
  // the particles after it (MUSL, USL); otherwise it is taken here.
  const Index nchunks = static_cast<Index>(chunks_.size());
  double max_speed = 0.0;
  if (chunk_speed_current_) {
    for (Index c = 0; c < nchunks; ++c) max_speed = std::max(max_speed, chunk_speed_[c]);
  } else {
#pragma omp parallel for reduction(max : max_speed) schedule(static) if (parallel_)
    for (Index c = 0; c < nchunks; ++c) max_speed = std::max(max_speed, wave_speed(c));
  }
  if (!(max_speed > 0.0) || !std::isfinite(max_speed))
    throw RunError("cannot choose a time step: the wave speed is " + std::to_string(max_speed) +
                   " m/s (set time.dt, or check the materials' stiffness and density)");
  return courant * smallest_cell_ / max_speed;
}

// Max over the particles of law batch c of c_p + |v_p| (NaN gives infinity: it stops the run).
template <int Dim>
double Solver<Dim>::wave_speed(Index c) const {
  const Chunk& chunk = chunks_[c];
  const double modulus = chunk_modulus_[c];
  const Index n = chunk.end - chunk.begin;
  const double* v = &particles.velocity[chunk.begin * Dim];
  const double* mass = &particles.mass[chunk.begin];
  const double* volume = &particles.volume[chunk.begin];
  const double separated = separated_density(chunk.material);  // no wave below it
  double speed[kLawChunk];  // first every speed (a loop the compiler vectorises), then the max
  for (Index i = 0; i < n; ++i) {
    double v2 = 0.0;
    for (int d = 0; d < Dim; ++d) v2 += v[i * Dim + d] * v[i * Dim + d];
    const double density = mass[i] / volume[i];
    speed[i] = (density < separated ? 0.0 : std::sqrt(modulus / density)) + std::sqrt(v2);
  }
  double max_speed = 0.0;
  for (Index i = 0; i < n; ++i)
    max_speed = std::max(max_speed, std::isnan(speed[i]) ? INFINITY : speed[i]);
  return max_speed;
}

// One step, k -> k+1.
template <int Dim>
void Solver<Dim>::advance(double dt) {
  if (!initialized_) initialize();
  chunk_speed_current_ = false;  // until this step's stress update has taken them
  evaluate_shape_functions();    // N_i(X_p^k), G_ip, once per step, reused by every pass
  bin_particles();
  clear_grid();
  if (scheme == Scheme::usf)
    map_mass_and_momentum();  // eq. 60
  else
    map_mass_momentum_and_force();  // eqs. 60, 61a
  compute_nodal_velocity();
  measure_probes(dt);       // the state at the start of the step
  find_contact_nodes();     // where bodies in contact meet
  collect_constraints(dt);  // what the constraints want of the grid in this step
  if (scheme == Scheme::usf) {
    constrain_mapped_velocity();  // v^k
    update_stress(dt);            // eqs. 67-70 with v^k (update stress first)
    map_internal_force();         // eq. 61a
  }
  apply_loads(LoadPoint::nodal_force, dt);       // eq. 61b: body forces, tractions
  apply_loads(LoadPoint::unbalanced_force, dt);  // on the whole force (local damping)
  update_grid(dt);                               // eqs. 62-63
  constrain_grid_velocity(dt);                   // v^L and a; the reactions; the ledger
  update_particles(dt);                          // eqs. 64-65
  move_rigid_bodies();                           // their particles where the bodies are
  if (scheme == Scheme::musl) {
    remap_velocity();  // eq. 66
    constrain_remapped_velocity();
  }
  if (scheme != Scheme::usf) update_stress(dt);  // eqs. 67-70 (v^{k+1} in MUSL, v^L in USL)
  time += dt;
  ++step;
}

template <int Dim>
void Solver<Dim>::begin_stage(int stage) {
  if (!initialized_) initialize();
  stage_ = stage;
  condition_active_.resize(conditions.size(), 1);
  condition_started_.resize(conditions.size(), 0.0);
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    const int own = conditions[c].stage;
    const bool active = own < 0 || own == stage;
    if (own == stage) condition_started_[c] = time;
    if (active != static_cast<bool>(condition_active_[c]) || own == stage) {
      condition_active_[c] = active;
      conditions[c]->set_active(active);
    }
  }
}

template <int Dim>
double Solver<Dim>::strain_energy() const {
  double energy = 0.0, density[kLawChunk];
  for (const Chunk& chunk : chunks_) {
    const Material& material = materials[chunk.material];
    if (material.rigid) continue;
    const MaterialRange& range = particles.materials[chunk.material];
    const double* state = particles.state.data() + range.state_offset +
                          (chunk.begin - range.begin) * range.state_count;
    if (!material.law->stored_energy_density(&particles.stress[chunk.begin * kVoigt], state,
                                             chunk.end - chunk.begin, density))
      return NAN;
    for (Index p = chunk.begin; p < chunk.end; ++p)
      energy += particles.volume[p] * density[p - chunk.begin];
  }
  return energy;
}

template <int Dim>
double Solver<Dim>::grid_kinetic_energy() const {
  double energy = 0.0;
  const Index n = grid.node_count();
  for (Index i = 0; i < n; ++i) {
    if (grid.fields > 1 && grid.apart(i)) {  // each field's own motion
      for (int f = 0; f < grid.fields; ++f) {
        const Index k = grid.field_node(f, static_cast<NodeId>(i));
        double v2 = 0.0;
        for (int d = 0; d < Dim; ++d)
          v2 += grid.field_velocity[k * Dim + d] * grid.field_velocity[k * Dim + d];
        energy += 0.5 * grid.field_mass[k] * v2;
      }
      continue;
    }
    double v2 = 0.0;
    for (int d = 0; d < Dim; ++d) v2 += grid.velocity[i * Dim + d] * grid.velocity[i * Dim + d];
    energy += 0.5 * grid.mass[i] * v2;
  }
  return energy;
}

template <int Dim>
MemoryEstimate Solver<Dim>::allocated_memory() const {
  auto bytes = [](const auto& v) {
    return static_cast<double>(sizeof(v[0])) * static_cast<double>(v.capacity());
  };
  MemoryEstimate m;
  m.particles = particles.allocated_bytes();
  m.stencils = bytes(stencils.first_node) + bytes(stencils.weight) + bytes(stencils.gradient);
  m.grid = bytes(grid.mass) + bytes(grid.velocity) + bytes(grid.force) + bytes(grid.acceleration) +
           bytes(grid.field_mass) + bytes(grid.field_mass_gradient) + bytes(grid.field_velocity) +
           bytes(grid.field_force) + bytes(grid.field_acceleration) + bytes(grid.held) +
           bytes(grid.in_contact);
  m.working = bytes(sorted_) + bytes(volumetric_correction_) + bytes(node_volume_) +
              bytes(node_volumetric_) + bytes(xpic_velocity_) + bytes(xpic_term_) +
              bytes(xpic_sum_) + bytes(xpic_particle_) + bytes(xpic_field_velocity_) +
              bytes(xpic_field_term_) + bytes(xpic_field_sum_) + bytes(field_velocity_before_);
  for (const std::vector<double>& f : load_force_) m.working += bytes(f);
  return m;
}

template class Solver<2>;
template class Solver<3>;

}  // namespace tsuchi
