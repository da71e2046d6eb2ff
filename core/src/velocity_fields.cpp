// Phase (several velocity fields): where a constraint held a field apart, or where bodies the
// scenario puts in contact meet, the fields move apart: welded fields together, the others in
// contact (docs/theory.md, "Velocity fields" and "Contact between bodies").
#include "tsuchi/solver.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "solver_internal.hpp"
#include "tsuchi/error.hpp"

namespace tsuchi {

using namespace detail;

namespace {

// Frictionless contact of held field h with the node's other fields: where they approach
// along n, the normal from the held field towards the others (the gradient of their share of
// the node's mass), both take the centre of mass's normal velocity; momentum is kept. dt > 0
// (the grid update): the accelerations change with the velocities.
template <int Dim>
void held_field_contact(Grid<Dim>& grid, Index n, int h, double dt) {
  const int F = grid.fields;
  auto at = [&](int f) { return grid.field_node(f, static_cast<NodeId>(n)); };
  const double m = grid.mass[n];
  const double* v = &grid.velocity[n * Dim];
  const Index kh = at(h);
  const double mh = grid.field_mass[kh];
  if (!(mh > 0.0) || !(m - mh > 1e-12 * m)) return;
  // g_f = sum_p m_p grad N_ip points out of field f's material. n ~ m_others g_h - mh
  // g_others, the direction in which the others' share of the node's mass grows: an edge
  // both share (a wall's) adds nothing to it, as it would to g_h - g_others.
  double normal[Dim] = {}, length = 0.0, approach = 0.0;
  for (int f = 0; f < F; ++f) {
    const double weight = f == h ? m - mh : -mh;
    for (int d = 0; d < Dim; ++d) normal[d] += weight * grid.field_mass_gradient[at(f) * Dim + d];
  }
  for (int d = 0; d < Dim; ++d) length += normal[d] * normal[d];
  if (!(length > 0.0)) return;
  length = std::sqrt(length);
  const double* vh = &grid.field_velocity[kh * Dim];
  for (int d = 0; d < Dim; ++d) {  // (v_h - v_others) . n, v_others = (m v - mh vh) / (m - mh)
    const double others = (m * v[d] - mh * vh[d]) / (m - mh);
    approach += (vh[d] - others) * normal[d] / length;
  }
  if (!(approach > 0.0)) return;  // separating or sliding: free
  for (int f = 0; f < F; ++f) {
    const Index k = at(f);
    if (!(grid.field_mass[k] > 0.0)) continue;
    const double share = f == h ? -(m - mh) / m : mh / m;
    for (int d = 0; d < Dim; ++d) {
      const double dv = share * approach * normal[d] / length;
      grid.field_velocity[k * Dim + d] += dv;
      if (dt > 0.0) grid.field_acceleration[k * Dim + d] += dv / dt;
    }
  }
}

// The fields of `group` (bits) at node n: their mass, momentum, m a and mass gradient summed.
template <int Dim>
struct FieldGroup {
  std::uint32_t fields = 0;
  double mass = 0.0;
  double momentum[Dim] = {}, mass_acceleration[Dim] = {}, mass_gradient[Dim] = {};
  int heaviest = -1;  // the field with the most mass (the lowest of equal ones)

  void add(const Grid<Dim>& grid, Index n, int f) {
    const Index k = grid.field_node(f, static_cast<NodeId>(n));
    const double mf = grid.field_mass[k];
    if (heaviest < 0 || mf > grid.field_mass[grid.field_node(heaviest, static_cast<NodeId>(n))])
      heaviest = f;
    fields |= 1u << f;
    mass += mf;
    for (int d = 0; d < Dim; ++d) {
      momentum[d] += mf * grid.field_velocity[k * Dim + d];
      mass_acceleration[d] += mf * grid.field_acceleration[k * Dim + d];
      mass_gradient[d] += grid.field_mass_gradient[k * Dim + d];
    }
  }
  // Every field of the group moves with the group's centre of mass (welded); dt > 0: and is
  // accelerated with it.
  void weld(Grid<Dim>& grid, Index n, double dt) const {
    for (int f = 0; f < grid.fields; ++f) {
      if (((fields >> f) & 1u) == 0) continue;
      const Index k = grid.field_node(f, static_cast<NodeId>(n));
      for (int d = 0; d < Dim; ++d) {
        grid.field_velocity[k * Dim + d] = momentum[d] / mass;
        if (dt > 0.0) grid.field_acceleration[k * Dim + d] = mass_acceleration[d] / mass;
      }
    }
  }
  void change_velocity(Grid<Dim>& grid, Index n, const double* dv, double dt) {
    for (int d = 0; d < Dim; ++d) {
      momentum[d] += mass * dv[d];
      if (dt > 0.0) mass_acceleration[d] += mass * dv[d] / dt;
    }
    weld(grid, n, dt);
  }
};

// The mass gradient of field f summed over node n and those of its neighbours within `reach`
// nodes along each axis where field `with` has mass too: a body's surface normal along its
// surface with the other body, smoothed over that many cells each way, so that the staircase
// of a surface cut across the grid (particles on a lattice) averages out, and the body's
// other surfaces (its sides, where the other body is not) stay out.
template <int Dim>
void smoothed_gradient(const Grid<Dim>& grid, int f, int with, int reach, Index n, double* g) {
  const auto ijk = grid.geometry.multi(static_cast<NodeId>(n));
  for (int d = 0; d < Dim; ++d) g[d] = 0.0;
  const int side = 2 * reach + 1;
  int neighbours = 1;
  for (int d = 0; d < Dim; ++d) neighbours *= side;
  for (int k = 0; k < neighbours; ++k) {
    std::array<int, Dim> at = ijk;
    bool inside = true;
    for (int d = 0, rest = k; d < Dim; ++d, rest /= side) {
      at[d] += rest % side - reach;
      inside = inside && at[d] >= 0 && at[d] < grid.geometry.nodes[d];
    }
    if (!inside) continue;
    const NodeId node = grid.geometry.flat(at);
    if (!(grid.field_mass[grid.field_node(with, node)] > 0.0)) continue;
    const Index e = grid.field_node(f, node);
    for (int d = 0; d < Dim; ++d) g[d] += grid.field_mass_gradient[e * Dim + d];
  }
}

// The normal from group a towards group b at node n (not unit): the smoothed surface normal
// of the contact's `normal_from` body, out of it (the other body's where that one has no
// gradient there); where neither group holds that body (three bodies at a node), the mass
// gradient of the heavier group.
template <int Dim>
void contact_normal(const Grid<Dim>& grid, const FieldGroup<Dim>& a, const FieldGroup<Dim>& b,
                    const FieldContact<Dim>& contact, Index n, double* normal) {
  const int from = contact.normal_from();
  const int other = from == contact.field_a() ? contact.field_b() : contact.field_a();
  const bool in_a = ((a.fields >> from) & 1u) != 0, in_b = ((b.fields >> from) & 1u) != 0;
  if (in_a || in_b) {
    double length = 0.0;
    smoothed_gradient(grid, from, other, contact.normal_reach(), n, normal);
    for (int d = 0; d < Dim; ++d) length += normal[d] * normal[d];
    const bool own = length > 0.0;
    if (!own)
      smoothed_gradient(grid, other, from, contact.normal_reach(), n,
                        normal);                     // out of the other body
    const double sign = (in_a == own) ? 1.0 : -1.0;  // out of a: towards b
    for (int d = 0; d < Dim; ++d) normal[d] *= sign;
    return;
  }
  for (int d = 0; d < Dim; ++d)
    normal[d] = a.mass >= b.mass ? a.mass_gradient[d] : -b.mass_gradient[d];
}

// The change of the relative velocity v_a - v_b that the contact of groups a and b makes,
// along the unit normal n from a towards b: where they approach (or always, `bonded`: a rigid
// body welded to the material), the normal relative velocity goes to zero and the tangential
// one too (stick) or by at most mu times the normal change (slip). Returns whether they were
// in contact; `slip_left` is the tangential slip after it (|w| - mu u) and `normal_change` u.
template <int Dim>
bool relative_change(const double* relative, const double* normal, double friction, bool bonded,
                     double* change, double& normal_change, double& slip_left) {
  double approach = 0.0;
  for (int d = 0; d < Dim; ++d) approach += relative[d] * normal[d];
  normal_change = slip_left = 0.0;
  if (bonded) {
    for (int d = 0; d < Dim; ++d) change[d] = -relative[d];
    return true;
  }
  if (!(approach > 0.0)) return false;  // separating, or sliding along: free
  double tangential[Dim], slip = 0.0;
  for (int d = 0; d < Dim; ++d) {
    tangential[d] = relative[d] - approach * normal[d];
    slip += tangential[d] * tangential[d];
  }
  slip = std::sqrt(slip);
  normal_change = approach;
  if (slip <= friction * approach) {  // stick: the relative velocity goes
    for (int d = 0; d < Dim; ++d) change[d] = -relative[d];
    return true;
  }
  const double limit = friction * approach / slip;  // slip: the tangential change is mu u
  for (int d = 0; d < Dim; ++d) change[d] = -(approach * normal[d] + limit * tangential[d]);
  slip_left = slip - friction * approach;
  return true;
}

}  // namespace

// The model's contact conditions, and for each pair of fields the contact between them.
template <int Dim>
void Solver<Dim>::gather_contacts() {
  contacts_.clear();
  const int F = grid.fields;
  contact_partners_.assign(F, 0u);
  contact_of_pair_.assign(static_cast<std::size_t>(F) * F, -1);
  for (const ConditionEntry<Dim>& c : conditions) {
    if (c->kind() != ConditionKind::contact) continue;
    auto& contact = static_cast<FieldContact<Dim>&>(*c);
    const int a = contact.field_a(), b = contact.field_b();
    if (a < 0 || b < 0 || a >= F || b >= F || a == b)
      throw InputError("contact '" + c.name + "' is between velocity fields " + std::to_string(a) +
                       " and " + std::to_string(b) + "; the model has " + std::to_string(F) +
                       " and a contact needs two different ones");
    if (contact_of_pair_[a * F + b] >= 0)
      throw InputError("contact '" + c.name + "' repeats a pair of bodies already in contact");
    contact_of_pair_[a * F + b] = contact_of_pair_[b * F + a] = static_cast<int>(contacts_.size());
    contact_partners_[a] |= 1u << b;
    contact_partners_[b] |= 1u << a;
    contacts_.push_back(&contact);
  }
  // A rigid body meets every other field: with the friction of its listed contacts, welded
  // (bonded) to the others.
  rigid_bodies_.clear();
  rigid_of_field_.assign(F, nullptr);
  for (const ConditionEntry<Dim>& c : conditions) {
    if (c->kind() != ConditionKind::rigid_body) continue;
    auto& body = static_cast<RigidBody<Dim>&>(*c);
    const int r = body.field();
    if (F < 2)
      throw InputError("rigid body '" + c.name +
                       "' is the model's only body: it needs material to act on");
    if (r < 0 || r >= F || rigid_of_field_[r])
      throw InputError("rigid body '" + c.name + "' needs a velocity field of its own");
    rigid_of_field_[r] = &body;
    rigid_bodies_.push_back(&body);
    for (int f = 0; f < F; ++f)
      if (f != r) {
        contact_partners_[r] |= 1u << f;
        contact_partners_[f] |= 1u << r;
      }
  }
}

// After P2G: at each node, the fields with mass there that have a contact partner with mass
// there (grid.in_contact), and the list of those nodes in node order.
template <int Dim>
void Solver<Dim>::find_contact_nodes() {
  if (contacts_.empty() && rigid_bodies_.empty()) return;
  PhaseTimer timer(phase_seconds_[kConditionPhase]);
  const Index nodes = grid.node_count();
  const int F = grid.fields;
#pragma omp parallel for schedule(static) if (parallel_)
  for (Index n = 0; n < nodes; ++n) {
    std::uint32_t present = 0, touching = 0;
    for (int f = 0; f < F; ++f)
      if (grid.field_mass[grid.field_node(f, static_cast<NodeId>(n))] > 0.0) present |= 1u << f;
    for (int f = 0; f < F; ++f)
      if (((present >> f) & 1u) != 0 && (contact_partners_[f] & present) != 0) touching |= 1u << f;
    grid.in_contact[n] = touching;
  }
  contact_nodes_.clear();
  for (Index n = 0; n < nodes; ++n)
    if (grid.in_contact[n] != 0) contact_nodes_.push_back(static_cast<NodeId>(n));
  if (!rigid_bodies_.empty()) find_rigid_touches();
}

// The nodes where a rigid body meets material: every node of the stencil of a particle (not of
// a rigid body) whose domain reaches the body's outline, its centre within its largest
// half-width of it (signed distance <= l), where the body's field has mass.
template <int Dim>
void Solver<Dim>::find_rigid_touches() {
  touches_rigid_.assign(grid.node_count(), 0);
  const std::vector<double>& half = particles.current_half_width();
  const int S = stencils.nodes_per_particle;
#pragma omp parallel for schedule(static) if (parallel_)
  for (Index p = 0; p < particles.count; ++p) {
    if (rigid_of_field_[particles.velocity_field[p]]) continue;
    Vec<Dim> x{};
    double l = 0.0;
    for (int d = 0; d < Dim; ++d) {
      x[d] = particles.position[p * Dim + d];
      l = std::max(l, half[p * Dim + d]);
    }
    for (const RigidBody<Dim>* body : rigid_bodies_) {
      if (body->signed_distance(x) > l) continue;
      const Index first = stencils.first_node[p];
      for (int j = 0; j < S; ++j) {
        const Index n = first + stencils.offset[j];
        if (grid.field_mass[grid.field_node(body->field(), static_cast<NodeId>(n))] > 0.0) {
#pragma omp atomic write
          touches_rigid_[n] = 1;
        }
      }
    }
  }
}

// Where a condition held some fields apart, the node's other fields move together with the
// rest of its momentum: v_free = (m v - sum_held m_f v_f) / (m - sum_held m_f), and the same
// for the acceleration (the node's velocity is its centre of mass, every impulse included);
// then each held field meets the others in frictionless contact. Where bodies in contact meet
// (contact_nodes_), resolve_node_contacts. dt > 0 (the grid update): the accelerations change
// with the velocities, and the contacts book their impulses.
template <int Dim>
void Solver<Dim>::resolve_velocity_fields(double dt) {
  const Index nodes = grid.node_count();
  const int F = grid.fields;
#pragma omp parallel for schedule(static) if (parallel_)
  for (Index n = 0; n < nodes; ++n) {
    const std::uint32_t held = grid.held[n];
    if (held == 0 || grid.in_contact[n] != 0) continue;
    const double m = grid.mass[n];
    const double* v = &grid.velocity[n * Dim];
    auto at = [&](int f) { return grid.field_node(f, static_cast<NodeId>(n)); };
    auto is_held = [&](int f) { return ((held >> f) & 1u) != 0; };
    double free_mass = m;
    double p[Dim], q[Dim];  // momentum and m a of the fields not held
    for (int d = 0; d < Dim; ++d) {
      p[d] = m * v[d];
      q[d] = m * grid.acceleration[n * Dim + d];
    }
    for (int f = 0; f < F; ++f) {
      if (!is_held(f)) continue;
      const Index k = at(f);
      free_mass -= grid.field_mass[k];
      for (int d = 0; d < Dim; ++d) {
        p[d] -= grid.field_mass[k] * grid.field_velocity[k * Dim + d];
        q[d] -= grid.field_mass[k] * grid.field_acceleration[k * Dim + d];
      }
    }
    if (free_mass > 1e-12 * m)
      for (int f = 0; f < F; ++f) {
        const Index k = at(f);
        if (is_held(f) || !(grid.field_mass[k] > 0.0)) continue;
        for (int d = 0; d < Dim; ++d) {
          grid.field_velocity[k * Dim + d] = p[d] / free_mass;
          grid.field_acceleration[k * Dim + d] = q[d] / free_mass;
        }
      }
    for (int h = 0; h < F; ++h)
      if (is_held(h)) held_field_contact(grid, n, h, dt);
  }
  if (contacts_.empty() && rigid_bodies_.empty()) return;
  if (dt > 0.0) {
    for (FieldContact<Dim>* c : contacts_) c->begin_step();
    for (RigidBody<Dim>* r : rigid_bodies_) r->begin_step(grid, time, dt);  // loads: V*, omega*
  }
  if (dt > 0.0 && !rigid_bodies_.empty()) {
    settle_rigid_contacts(dt);
  } else {
    impose_rigid_motion(dt, RigidNodes::all);
    for (const NodeId n : contact_nodes_) resolve_node_contacts(n, dt);  // in node order
  }
  if (dt > 0.0) {
    for (FieldContact<Dim>* c : contacts_) c->end_step(dt);
    for (RigidBody<Dim>* r : rigid_bodies_) r->end_step(dt);  // impulses; the motion
  }
}

// The contacts of the grid update with rigid bodies: the material a body stops takes the
// velocity the body has at the step's end, the one the impulses give it. Resolved with the
// body's predicted velocity V* alone, a body resting on material under its weight ends each
// step at V* + J / M = V while the material under it took V* = V + dt g, and the two drift
// apart by dt g per step (docs/theory.md, "Rigid bodies"). So the contacts are resolved again
// from the same nodal velocities, every body's trial velocity moved (RigidBody::retry) and its
// impulses cleared, until every body has settled (RigidBody::settled); at most kRigidPasses
// passes. The impulses stay those of the last pass, booked on both sides, so momentum is kept
// either way.
template <int Dim>
void Solver<Dim>::settle_rigid_contacts(double dt) {
  constexpr int kRigidPasses = 100;
  const int F = grid.fields;
  contact_fields_before_.resize(2 * static_cast<std::size_t>(F) * Dim * contact_nodes_.size());
  auto keep = [&](bool restore) {  // the fields' v and a at the contact nodes
    double* kept = contact_fields_before_.data();
    for (const NodeId n : contact_nodes_)
      for (int f = 0; f < F; ++f) {
        const Index k = grid.field_node(f, n);
        for (int d = 0; d < Dim; ++d, kept += 2) {
          double& v = grid.field_velocity[k * Dim + d];
          double& a = grid.field_acceleration[k * Dim + d];
          if (restore) {
            v = kept[0];
            a = kept[1];
          } else {
            kept[0] = v;
            kept[1] = a;
          }
        }
      }
  };
  keep(false);
  for (int pass = 1;; ++pass) {
    impose_rigid_motion(dt, pass > 1 ? RigidNodes::contact : RigidNodes::all);
    for (const NodeId n : contact_nodes_) resolve_node_contacts(n, dt);  // in node order
    ++rigid_contact_passes_;
    bool settled = true;
    for (const RigidBody<Dim>* r : rigid_bodies_) settled = settled && r->settled();
    if (settled || pass == kRigidPasses) {
      // the other nodes with the final velocity (the contact nodes have it, as the last pass
      // left them)
      if (pass > 1) impose_rigid_motion(dt, RigidNodes::not_contact);
      break;
    }
    for (RigidBody<Dim>* r : rigid_bodies_) r->retry();  // every body, settled or not
    for (FieldContact<Dim>* c : contacts_) c->begin_step();
    keep(true);
  }
}

// Each rigid body's field moves with the body at every node where it has mass,
// v_i = V + omega x (x_i - X) (the node too where the body is alone there). In the grid update
// (dt > 0) its acceleration is the body's change over the step there, (v_i - v_i^k) / dt, so
// that the loads' work on it is taken at the body's mean velocity (book_load_work).
template <int Dim>
void Solver<Dim>::impose_rigid_motion(double dt, RigidNodes which) {
  const bool contact_nodes_only = which == RigidNodes::contact;
  const Index nodes =
      contact_nodes_only ? static_cast<Index>(contact_nodes_.size()) : grid.node_count();
  for (RigidBody<Dim>* body : rigid_bodies_) {
    const int r = body->field();
#pragma omp parallel for schedule(static) if (parallel_)
    for (Index i = 0; i < nodes; ++i) {
      const Index n = contact_nodes_only ? static_cast<Index>(contact_nodes_[i]) : i;
      if (which == RigidNodes::not_contact && grid.in_contact[n] != 0) continue;
      const Index k = grid.field_node(r, static_cast<NodeId>(n));
      if (!(grid.field_mass[k] > 0.0)) continue;
      const Vec<Dim> x = grid.geometry.node_position(static_cast<NodeId>(n));
      const Vec<Dim> v = body->velocity_at(x);
      const bool alone = grid.field_mass[k] >= grid.mass[n];
      Vec<Dim> start{};
      if (dt > 0.0) start = body->start_velocity_at(x);
      for (int d = 0; d < Dim; ++d) {
        grid.field_velocity[k * Dim + d] = v[d];
        if (dt > 0.0) grid.field_acceleration[k * Dim + d] = (v[d] - start[d]) / dt;
        if (!alone) continue;
        grid.velocity[n * Dim + d] = v[d];
        if (dt > 0.0) grid.acceleration[n * Dim + d] = (v[d] - start[d]) / dt;
      }
    }
  }
}

template <int Dim>
void Solver<Dim>::move_rigid_bodies() {
  for (RigidBody<Dim>* body : rigid_bodies_) body->place_particles(particles);
}

// At a node where bodies in contact meet: the fields not held apart form groups, fields
// welded to each other (no contact between them) in one group; each group moves with its
// centre of mass. Each pair of groups (every pair of fields across them is in contact) then
// meets by the contact of their heaviest fields, pair by pair in the order of their fields,
// each on the velocities the previous ones left; then each held field meets the others
// frictionlessly.
template <int Dim>
void Solver<Dim>::resolve_node_contacts(Index n, double dt) {
  const int F = grid.fields;
  const std::uint32_t held = grid.held[n];
  FieldGroup<Dim> group[32];
  int groups = 0;
  for (int f = 0; f < F; ++f) {
    if (((held >> f) & 1u) != 0 ||
        !(grid.field_mass[grid.field_node(f, static_cast<NodeId>(n))] > 0.0))
      continue;
    // f joins every group it is welded to (a field there it is not in contact with); those
    // groups become one
    int joined = -1;
    for (int g = 0; g < groups; ++g) {
      if ((group[g].fields & ~contact_partners_[f]) == 0) continue;  // in contact with all
      if (joined < 0) {
        joined = g;
        continue;
      }
      for (int e = 0; e < F; ++e)
        if (((group[g].fields >> e) & 1u) != 0) group[joined].add(grid, n, e);
      group[g] = group[--groups];
      --g;
    }
    if (joined < 0) joined = groups++;
    group[joined].add(grid, n, f);
  }
  // The merge above may reorder groups; pairs go in the order of each group's lowest field.
  std::sort(group, group + groups, [](const FieldGroup<Dim>& x, const FieldGroup<Dim>& y) {
    return std::countr_zero(x.fields) < std::countr_zero(y.fields);  // their lowest fields
  });
  for (int g = 0; g < groups; ++g) group[g].weld(grid, n, dt);
  for (int i = 0; i < groups; ++i)
    for (int j = i + 1; j < groups; ++j) {
      FieldGroup<Dim>& a = group[i];
      FieldGroup<Dim>& b = group[j];
      const int listed = contact_of_pair_[a.heaviest * F + b.heaviest];
      FieldContact<Dim>* contact = listed >= 0 ? contacts_[listed] : nullptr;
      RigidBody<Dim>* rigid_a = rigid_of_field_[a.heaviest];
      RigidBody<Dim>* rigid_b = rigid_of_field_[b.heaviest];
      const Vec<Dim> x = grid.geometry.node_position(static_cast<NodeId>(n));
      double normal[Dim], length = 0.0;
      if ((rigid_a || rigid_b) && !touches_rigid_[n]) continue;  // not reached yet: free
      if (rigid_a || rigid_b) {
        // the rigid body's exact outline, out of a towards b: of its faces within a cell of
        // the node, the one that faces the other material most (-g of the other group)
        const FieldGroup<Dim>& other = rigid_a ? b : a;
        Vec<Dim> towards{};
        for (int d = 0; d < Dim; ++d) towards[d] = -other.mass_gradient[d];
        const Vec<Dim> out =
            (rigid_a ? rigid_a : rigid_b)->outward_normal(x, towards, grid.geometry.cell_size);
        for (int d = 0; d < Dim; ++d) normal[d] = rigid_a ? out[d] : -out[d];
      } else {
        contact_normal(grid, a, b, *contact, n, normal);
      }
      for (int d = 0; d < Dim; ++d) length += normal[d] * normal[d];
      if (!(length > 0.0)) continue;
      for (int d = 0; d < Dim; ++d) normal[d] /= std::sqrt(length);
      double relative[Dim], change[Dim], normal_change, slip_left;
      for (int d = 0; d < Dim; ++d) relative[d] = a.momentum[d] / a.mass - b.momentum[d] / b.mass;
      const double friction = contact ? contact->friction() : 0.0;
      if (!relative_change<Dim>(relative, normal, friction, !contact, change, normal_change,
                                slip_left))
        continue;
      // a's part of the change m_b / m, b's m_a / m; the impulse on a is m_a m_b / m times the
      // change. A rigid body's mass is infinite there: the material takes the whole change,
      // the body's field keeps the body's velocity, and the body takes the impulse as a whole
      // (end_step).
      const double share = rigid_a ? 0.0 : rigid_b ? 1.0 : b.mass / (a.mass + b.mass);
      const double m_ab = rigid_a ? b.mass : rigid_b ? a.mass : a.mass * share;
      double dv_a[Dim], dv_b[Dim], impulse_a[Dim], impulse_b[Dim];
      for (int d = 0; d < Dim; ++d) {
        dv_a[d] = share * change[d];
        dv_b[d] = -(1.0 - share) * change[d];
        impulse_a[d] = m_ab * change[d];
        impulse_b[d] = -impulse_a[d];
      }
      if (!rigid_a) a.change_velocity(grid, n, dv_a, dt);
      if (!rigid_b) b.change_velocity(grid, n, dv_b, dt);
      if (dt > 0.0) {  // the impulses: on the contact's body a, and on the rigid bodies
        if (contact) {
          const bool a_first = ((a.fields >> contact->field_a()) & 1u) != 0;
          contact->book(a_first ? impulse_a : impulse_b,
                        m_ab * friction * normal_change * slip_left);
        }
        if (rigid_a) rigid_a->book(x, impulse_a, m_ab);
        if (rigid_b) rigid_b->book(x, impulse_b, m_ab);
      }
    }
  for (int h = 0; h < F; ++h)
    if (((held >> h) & 1u) != 0) held_field_contact(grid, n, h, dt);
}

template void Solver<2>::gather_contacts();
template void Solver<3>::gather_contacts();
template void Solver<2>::find_contact_nodes();
template void Solver<3>::find_contact_nodes();
template void Solver<2>::resolve_velocity_fields(double dt);
template void Solver<3>::resolve_velocity_fields(double dt);
template void Solver<2>::resolve_node_contacts(Index n, double dt);
template void Solver<3>::resolve_node_contacts(Index n, double dt);
template void Solver<2>::find_rigid_touches();
template void Solver<3>::find_rigid_touches();
template void Solver<2>::impose_rigid_motion(double dt, RigidNodes which);
template void Solver<3>::impose_rigid_motion(double dt, RigidNodes which);
template void Solver<2>::settle_rigid_contacts(double dt);
template void Solver<3>::settle_rigid_contacts(double dt);
template void Solver<2>::move_rigid_bodies();
template void Solver<3>::move_rigid_bodies();

}  // namespace tsuchi
