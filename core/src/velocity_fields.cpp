// Phase (several velocity fields): where a constraint held a field apart, or where bodies the
// scenario puts in contact meet, the fields move apart: welded fields together, the others in
// contact (docs/theory.md, "Velocity fields" and "Contact between bodies").
#include "tsuchi/solver.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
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

// The change of velocity group a takes in its contact with group b (b takes -m_a/m_b of it),
// along the unit normal n from a towards b: where they approach, the normal relative
// velocity goes to zero and the tangential one too (stick) or by at most mu times the normal
// change (slip). Returns whether they were in contact; `friction_work` is the work of the
// tangential impulse over the slip that remains [J].
template <int Dim>
bool pair_contact(const FieldGroup<Dim>& a, const FieldGroup<Dim>& b, const double* normal,
                  double friction, double* dv_a, double& friction_work) {
  double relative[Dim], approach = 0.0;
  for (int d = 0; d < Dim; ++d) {
    relative[d] = a.momentum[d] / a.mass - b.momentum[d] / b.mass;  // v_a - v_b
    approach += relative[d] * normal[d];
  }
  friction_work = 0.0;
  if (!(approach > 0.0)) return false;  // separating, or sliding along: free
  double tangential[Dim], slip = 0.0;
  for (int d = 0; d < Dim; ++d) {
    tangential[d] = relative[d] - approach * normal[d];
    slip += tangential[d] * tangential[d];
  }
  slip = std::sqrt(slip);
  const double share = b.mass / (a.mass + b.mass);  // a's part of the relative change
  if (slip <= friction * approach) {                // stick: both take the centre of mass's
    for (int d = 0; d < Dim; ++d) dv_a[d] = -share * relative[d];
    return true;
  }
  const double limit = friction * approach / slip;  // slip: the tangential change is mu u
  for (int d = 0; d < Dim; ++d) dv_a[d] = -share * (approach * normal[d] + limit * tangential[d]);
  // the tangential impulse on a, -(m_a m_b / m) mu u t, over the slip left, (|w| - mu u) t
  friction_work = a.mass * share * friction * approach * (slip - friction * approach);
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
}

// After P2G: at each node, the fields with mass there that have a contact partner with mass
// there (grid.in_contact), and the list of those nodes in node order.
template <int Dim>
void Solver<Dim>::find_contact_nodes() {
  if (contacts_.empty()) return;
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
  if (contacts_.empty()) return;
  if (dt > 0.0)
    for (FieldContact<Dim>* c : contacts_) c->begin_step();
  for (const NodeId n : contact_nodes_) resolve_node_contacts(n, dt);  // in node order
  if (dt > 0.0)
    for (FieldContact<Dim>* c : contacts_) c->end_step(dt);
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
  std::sort(group, group + groups,
            [](const FieldGroup<Dim>& x, const FieldGroup<Dim>& y) { return x.fields < y.fields; });
  for (int g = 0; g < groups; ++g) group[g].weld(grid, n, dt);
  for (int i = 0; i < groups; ++i)
    for (int j = i + 1; j < groups; ++j) {
      FieldGroup<Dim>& a = group[i];
      FieldGroup<Dim>& b = group[j];
      FieldContact<Dim>& contact = *contacts_[contact_of_pair_[a.heaviest * F + b.heaviest]];
      double normal[Dim], length = 0.0, dv_a[Dim], dv_b[Dim], friction_work;
      contact_normal(grid, a, b, contact, n, normal);
      for (int d = 0; d < Dim; ++d) length += normal[d] * normal[d];
      if (!(length > 0.0)) continue;
      for (int d = 0; d < Dim; ++d) normal[d] /= std::sqrt(length);
      if (!pair_contact(a, b, normal, contact.friction(), dv_a, friction_work)) continue;
      for (int d = 0; d < Dim; ++d) dv_b[d] = -a.mass / b.mass * dv_a[d];
      a.change_velocity(grid, n, dv_a, dt);
      b.change_velocity(grid, n, dv_b, dt);
      if (dt > 0.0) {  // the impulse on the contact's body a
        const bool a_first = ((a.fields >> contact.field_a()) & 1u) != 0;
        double impulse[Dim];
        for (int d = 0; d < Dim; ++d) impulse[d] = a_first ? a.mass * dv_a[d] : b.mass * dv_b[d];
        contact.book(impulse, friction_work);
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

}  // namespace tsuchi
