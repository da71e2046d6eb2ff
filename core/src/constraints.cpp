// The constraints' rows applied to the grid at every point of the scheme that needs them
// (docs/theory.md, "Constraints"). Prescribed components first, then contact rows on what is
// left free; several contact rows on one node by repeated projection, the row the node
// approaches fastest first.
#include "tsuchi/constraints.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>

#include "tsuchi/error.hpp"

namespace tsuchi {

namespace {

template <int Dim>
double approach(const typename ConstraintRows<Dim>::Contact& c, const double* v) {
  double u = 0.0;  // normal relative velocity (< 0: approaching)
  for (int d = 0; d < Dim; ++d) u += (v[d] - c.body_velocity[d]) * c.normal[d];
  return u;
}

// The kept fraction of a tangential relative velocity `rel` under the rule of row c, for a
// normal impulse (per unit mass) of `normal_impulse` (Coulomb: the tangential impulse at most
// mu times the normal one).
template <int Dim>
double tangential_scale(const typename ConstraintRows<Dim>::Contact& c, const double* rel,
                        double normal_impulse) {
  if (c.rule == ContactRule::no_slip) return 0.0;
  if (c.rule != ContactRule::coulomb) return 1.0;
  double slip = 0.0;
  for (int d = 0; d < Dim; ++d) slip += rel[d] * rel[d];
  slip = std::sqrt(slip);
  const double limit = c.friction * normal_impulse;
  return slip <= limit ? 0.0 : 1.0 - limit / slip;
}

// q: the normal n without the prescribed components (bits of `fixed`); returns q . q.
template <int Dim>
double free_normal(const double* n, unsigned fixed, double* q) {
  double qq = 0.0;
  for (int d = 0; d < Dim; ++d) {
    q[d] = (fixed >> d & 1u) ? 0.0 : n[d];
    qq += q[d] * q[d];
  }
  return qq;
}

// Where components are prescribed: the normal correction along q, v1 = v - u q / (q . q), so
// that (v1 - V) . n = 0 without touching them, and the tangential relative velocity on the
// free components orthogonal to q (in rel).
template <int Dim>
void split_on_free_components(const double* v, const double* V, const double* q, double qq,
                              double u, unsigned fixed, double* v1, double* rel) {
  double rq = 0.0;
  for (int d = 0; d < Dim; ++d) {
    v1[d] = v[d] - u * q[d] / qq;
    rel[d] = (fixed >> d & 1u) ? 0.0 : v1[d] - V[d];
    rq += rel[d] * q[d];
  }
  for (int d = 0; d < Dim; ++d) rel[d] -= rq / qq * q[d];
}

// What a projection did: its normal impulse per unit mass N (the body pushes with m N n), and
// whether the row stuck (its tangential relative velocity removed: no-slip, or Coulomb within
// mu).
struct Action {
  double normal = 0.0;
  bool stuck = false;
};

// Remove the approach u (< 0) of v to the body of row c and apply its tangential rule, changing
// only the components not prescribed at the node (bits of `fixed`); dv in `change`. The row
// must be able to act (some of its normal free: can_act()).
template <int Dim>
Action project(const typename ConstraintRows<Dim>::Contact& c, unsigned fixed, double* v, double u,
               double* change) {
  const double* V = c.body_velocity.data();
  const double* n = c.normal.data();
  double target[Dim], scale = 1.0;  // the kept fraction of the tangential relative velocity
  Action action;
  if (fixed == 0) {
    double rel[Dim];  // tangential relative velocity
    for (int d = 0; d < Dim; ++d) rel[d] = v[d] - V[d] - u * n[d];
    action.normal = -u;
    scale = tangential_scale<Dim>(c, rel, action.normal);
    for (int d = 0; d < Dim; ++d) target[d] = V[d] + scale * rel[d];
  } else {
    // The body pushes along n with m N; the prescription takes the part along its axes, so
    // the node's free components change by N q, and N = -u / (q . q) removes the approach.
    double q[Dim], v1[Dim], rel[Dim];
    const double qq = free_normal<Dim>(n, fixed, q);
    split_on_free_components<Dim>(v, V, q, qq, u, fixed, v1, rel);
    action.normal = -u / qq;
    scale = tangential_scale<Dim>(c, rel, action.normal);
    for (int d = 0; d < Dim; ++d) target[d] = v1[d] - (1.0 - scale) * rel[d];
  }
  for (int d = 0; d < Dim; ++d) {
    change[d] = target[d] - v[d];
    v[d] = target[d];
  }
  action.stuck = scale == 0.0;
  return action;
}

// A row can act at its node unless its normal lies (within 1e-3 rad) in the components
// prescribed there (a prescription driving into a body: the prescription wins). Nearer, the
// free components would have to change by |u| / |q|, without bound.
constexpr double kFreeNormal = 1e-6;  // q . q, the free part of the unit normal squared
template <int Dim>
bool can_act(const typename ConstraintRows<Dim>::Contact& c, unsigned fixed) {
  if (fixed == 0) return true;
  double q[Dim];
  return free_normal<Dim>(c.normal.data(), fixed, q) > kFreeNormal;
}

// The bit of a projection target in a row's acted and stuck masks: its velocity field, or 32
// for the node's centre of mass.
inline std::uint64_t target_bit(int field) {
  return std::uint64_t{1} << (field < 0 ? 32 : field);
}

// The two-sided hold after the re-map: the normal relative velocity set to zero, and the
// tangential one too where the row stuck in the grid update; on the free components only.
template <int Dim>
void hold(const typename ConstraintRows<Dim>::Contact& c, unsigned fixed, bool stuck,
          const double* v, double* target, double* change) {
  const double* V = c.body_velocity.data();
  const double* n = c.normal.data();
  const double u = approach<Dim>(c, v);
  const double keep = stuck ? 0.0 : 1.0;
  if (fixed == 0) {
    for (int d = 0; d < Dim; ++d) target[d] = V[d] + keep * (v[d] - V[d] - u * n[d]);
  } else {
    double q[Dim], rel[Dim];
    const double qq = free_normal<Dim>(n, fixed, q);
    if (qq > kFreeNormal) {
      split_on_free_components<Dim>(v, V, q, qq, u, fixed, target, rel);
      for (int d = 0; d < Dim; ++d) target[d] -= (1.0 - keep) * rel[d];
    } else {
      for (int d = 0; d < Dim; ++d) target[d] = v[d];
    }
  }
  for (int d = 0; d < Dim; ++d) change[d] = target[d] - v[d];
}

// The velocities a contact row acts on: its field's at the node; for a row on all fields the
// node's centre of mass, or, where a field is held apart there, each field's own.
template <int Dim, class F>
void for_each_target(Grid<Dim>& grid, const typename ConstraintRows<Dim>::Contact& c, F&& f) {
  const Index n = c.node;
  if (c.field >= 0) {
    const Index k = grid.field_node(c.field, c.node);
    f(c.field, &grid.field_velocity[k * Dim], grid.field_mass[k]);
  } else if (grid.apart(n)) {
    for (int field = 0; field < grid.fields; ++field) {
      const Index k = grid.field_node(field, c.node);
      if (grid.field_mass[k] > 0.0) f(field, &grid.field_velocity[k * Dim], grid.field_mass[k]);
    }
  } else {
    f(-1, &grid.velocity[n * Dim], grid.mass[n]);
  }
}

// Set the velocity of `field` (-1: the centre of mass) at node n to v, a change of dv (and
// the acceleration by dv / dt where dt > 0).
template <int Dim>
void change_velocity(Grid<Dim>& grid, NodeId n, int field, const double* v, const double* dv,
                     double dt) {
  if (field >= 0) {
    grid.change_field_velocity(n, field, dv, dt);
    return;
  }
  for (int d = 0; d < Dim; ++d) {
    grid.velocity[static_cast<Index>(n) * Dim + d] = v[d];
    if (dt > 0.0) grid.acceleration[static_cast<Index>(n) * Dim + d] += dv[d] / dt;
  }
}

template <int Dim>
std::string node_text(const GridGeometry<Dim>& g, NodeId n) {
  const Vec<Dim> x = g.node_position(n);
  std::ostringstream s;
  s << "(";
  for (int d = 0; d < Dim; ++d) s << (d ? ", " : "") << x[d];
  s << ") m";
  return s.str();
}

template <int Dim>
std::string contradiction_text(const GridGeometry<Dim>& g,
                               const typename ConstraintRows<Dim>::Fixed& e,
                               const typename ConstraintRows<Dim>::Fixed& f,
                               const std::function<std::string(int)>& name_of) {
  std::ostringstream msg;
  const bool varies = std::isnan(e.value) || std::isnan(f.value);  // emit_fixed's NaN
  auto value = [&](double v) {
    std::ostringstream text;
    if (std::isnan(v))
      text << "a time function";
    else
      text << v << (varies ? " m/s" : "");
    return text.str();
  };
  msg << "the conditions '" << name_of(e.owner) << "' and '" << name_of(f.owner)
      << "' prescribe velocity_"
      << "xyz"[f.axis] << " of the node at " << node_text(g, f.node) << " differently ("
      << value(e.value) << " and " << value(f.value) << (varies ? "" : " m/s")
      << "); make their node sets meet only where they agree (box_min, box_max), or give "
         "the node one of them";
  return msg.str();
}

}  // namespace

template <int Dim>
std::string contradiction(const GridGeometry<Dim>& grid,
                          std::vector<typename ConstraintRows<Dim>::Fixed> rows,
                          const std::function<std::string(int)>& name_of, int& first, int& second) {
  using Fixed = typename ConstraintRows<Dim>::Fixed;
  std::sort(rows.begin(), rows.end(), [](const Fixed& a, const Fixed& b) {
    if (a.node != b.node) return a.node < b.node;
    if (a.axis != b.axis) return a.axis < b.axis;
    return a.owner < b.owner;
  });
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const Fixed& e = rows[k - 1];
    const Fixed& f = rows[k];
    if (e.node == f.node && e.axis == f.axis && e.value != f.value) {
      first = e.owner;
      second = f.owner;
      return contradiction_text(grid, e, f, name_of);
    }
  }
  return "";
}

template std::string contradiction<2>(const GridGeometry<2>&, std::vector<ConstraintRows<2>::Fixed>,
                                      const std::function<std::string(int)>&, int&, int&);
template std::string contradiction<3>(const GridGeometry<3>&, std::vector<ConstraintRows<3>::Fixed>,
                                      const std::function<std::string(int)>&, int&, int&);

template <int Dim>
void ConstraintSolver<Dim>::begin(int owners) {
  rows_.clear();
  fixed_.clear();
  contacts_.clear();
  force_.assign(static_cast<std::size_t>(owners) * Dim, 0.0);
  work_.assign(static_cast<std::size_t>(owners), 0.0);
  impulses_.clear();
}

template <int Dim>
void ConstraintSolver<Dim>::book_work(const Grid<Dim>& grid, double dt) {
  for (const Impulse& j : impulses_) {
    const bool own = j.field >= 0;
    const Index k = own ? grid.field_node(j.field, j.node) : static_cast<Index>(j.node);
    const double* v = own ? &grid.field_velocity[k * Dim] : &grid.velocity[k * Dim];
    const double* a = own ? &grid.field_acceleration[k * Dim] : &grid.acceleration[k * Dim];
    double work = 0.0;  // J . (v^k + v^L) / 2, v^k = v^L - a dt
    for (int d = 0; d < Dim; ++d) work += j.impulse[d] * (v[d] - 0.5 * dt * a[d]);
    work_[static_cast<std::size_t>(j.owner)] += work;
  }
}

template <int Dim>
void ConstraintSolver<Dim>::prepare(Grid<Dim>& grid,
                                    const std::function<std::string(int)>& name_of) {
  // Sort by key, then by the order emitted (each owner's rows in its own order).
  auto sort_rows = [this](auto& emitted, auto& sorted, auto less) {
    order_.resize(emitted.size());
    std::iota(order_.begin(), order_.end(), std::size_t{0});
    std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
      if (less(emitted[a], emitted[b])) return true;
      if (less(emitted[b], emitted[a])) return false;
      return a < b;
    });
    sorted.resize(emitted.size());
    for (std::size_t k = 0; k < order_.size(); ++k) sorted[k] = emitted[order_[k]];
  };
  sort_rows(rows_.fixed(), fixed_, [](const Fixed& a, const Fixed& b) {
    if (a.node != b.node) return a.node < b.node;
    if (a.axis != b.axis) return a.axis < b.axis;
    return a.owner < b.owner;
  });
  // Checked, and the only field of a one-field grid made the node's material, before sorting
  // (so that each node's rows keep one listing order).
  const std::size_t owners = force_.size() / Dim;
  for (Contact& c : rows_.contacts()) {
    if (c.owner < 0 || static_cast<std::size_t>(c.owner) >= owners || c.node < 0 ||
        c.node >= grid.node_count() || c.field < -1 || c.field >= grid.fields)
      throw RunError("constraint '" +
                     (c.owner >= 0 && static_cast<std::size_t>(c.owner) < owners
                          ? name_of(c.owner)
                          : std::to_string(c.owner)) +
                     "' emitted a contact row at node " + std::to_string(c.node) + " on field " +
                     std::to_string(c.field) + ", which the grid does not have (fields: " +
                     std::to_string(grid.fields) + ", or -1 for all); this is a plugin bug");
    if (grid.fields == 1) c.field = -1;  // the only field is the node's material
  }
  for (const Fixed& f : rows_.fixed())
    if (f.owner < 0 || static_cast<std::size_t>(f.owner) >= owners || f.axis < 0 || f.axis >= Dim ||
        f.node < 0 || f.node >= grid.node_count())
      throw RunError("a constraint prescribed axis " + std::to_string(f.axis) + " of node " +
                     std::to_string(f.node) + " (owner " + std::to_string(f.owner) +
                     "), which the grid does not have; this is a plugin bug");
  // per node the fields in order, the rows on all fields (the centre of mass) last
  auto target = [](const Contact& c) { return c.field < 0 ? INT32_MAX : c.field; };
  sort_rows(rows_.contacts(), contacts_, [&](const Contact& a, const Contact& b) {
    if (a.node != b.node) return a.node < b.node;
    if (a.field != b.field) return target(a) < target(b);
    return a.owner < b.owner;
  });
  rows_.clear();
  start_velocity_.assign(fixed_.size(), 0.0);
  fixed_axes_.assign(contacts_.size(), 0u);
  fixed_owner_.assign(contacts_.size() * Dim, -1);
  able_.assign(contacts_.size(), 0);
  acted_.assign(contacts_.size(), 0);
  stuck_.assign(contacts_.size(), 0);

  for (std::size_t k = 0, first = 0; k < fixed_.size(); ++k) {
    const Fixed& f = fixed_[k];
    const bool repeated = k > 0 && fixed_[k - 1].node == f.node && fixed_[k - 1].axis == f.axis;
    if (repeated && fixed_[k - 1].value != f.value)
      throw InputError(contradiction_text(grid.geometry, fixed_[k - 1], f, name_of));
    // the rows that agree act once, as the first; a mirror among them makes it one (a
    // symmetry face meeting a support: the material beside the shared node is mirrored there)
    if (repeated)
      fixed_[first].mirror = fixed_[first].mirror || f.mirror;
    else
      first = k;
    start_velocity_[k] = grid.velocity[static_cast<Index>(f.node) * Dim + f.axis];
  }
  for (std::size_t k = 0, j = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    while (j < fixed_.size() && fixed_[j].node < c.node) ++j;
    for (std::size_t i = j; i < fixed_.size() && fixed_[i].node == c.node; ++i) {
      if (!(fixed_axes_[k] >> fixed_[i].axis & 1u))  // the first listed books the reaction
        fixed_owner_[k * Dim + fixed_[i].axis] = fixed_[i].owner;
      fixed_axes_[k] |= 1u << fixed_[i].axis;
    }
    able_[k] = can_act<Dim>(c, fixed_axes_[k]);
    // A field a row names moves on its own at that node for the whole step (held apart from
    // the node's other fields, whether or not it touches the body).
    if (c.field >= 0) grid.hold_field(c.node, c.field);
  }
}

template <int Dim>
void ConstraintSolver<Dim>::constrain_mapped_velocity(Grid<Dim>& grid) {
  for (const Fixed& f : fixed_) grid.set_velocity(f.node, f.axis, f.value);
  resolve_contacts(grid, 0.0, false);
}

template <int Dim>
void ConstraintSolver<Dim>::constrain_grid_velocity(Grid<Dim>& grid, double dt) {
  for (std::size_t k = 0; k < fixed_.size(); ++k) {
    const Fixed& f = fixed_[k];
    if (k > 0 && fixed_[k - 1].node == f.node && fixed_[k - 1].axis == f.axis) continue;
    const double reaction = grid.prescribe_velocity(
        f.node, f.axis, f.value, f.mirror ? f.value : start_velocity_[k], dt);  // prepare()
    force_[static_cast<std::size_t>(f.owner) * Dim + f.axis] += reaction;
    Impulse& j = impulses_.emplace_back();
    j.node = f.node;
    j.owner = f.owner;
    j.impulse[f.axis] = reaction * dt;
  }
  resolve_contacts(grid, dt, true);
}

// Per node and target (a field, or the centre of mass): let the row the node approaches
// fastest act, then whichever it still approaches fastest (an earlier one again, if a later
// projection or its friction turned the node back towards it), until it approaches none; at
// most four rounds per row. On an exact tie the row of the first listed constraint acts.
template <int Dim>
void ConstraintSolver<Dim>::resolve_contacts(Grid<Dim>& grid, double dt, bool book) {
  for (std::size_t begin = 0; begin < contacts_.size();) {
    std::size_t end = begin;
    while (end < contacts_.size() && contacts_[end].node == contacts_[begin].node &&
           contacts_[end].field == contacts_[begin].field)
      ++end;
    const unsigned fixed = fixed_axes_[begin];
    for_each_target<Dim>(grid, contacts_[begin], [&](int field, const double* velocity, double m) {
      double v[Dim];
      std::copy_n(velocity, Dim, v);
      const std::size_t rounds = 4 * (end - begin);
      for (std::size_t round = 0; round < rounds; ++round) {
        std::size_t best = end;
        double best_u = -1e-14;  // [m/s]: a round-off approach left by a projection is none
        for (std::size_t k = begin; k < end; ++k) {
          if (!able_[k]) continue;
          const double u = approach<Dim>(contacts_[k], v);
          if (u < best_u) {
            best_u = u;
            best = k;
          }
        }
        if (best == end) break;
        const Contact& c = contacts_[best];
        double change[Dim];
        const Action action = project<Dim>(c, fixed, v, best_u, change);
        change_velocity(grid, c.node, field, v, change, book ? dt : 0.0);
        if (!book) continue;
        // The body's impulse is m (dv + N n_prescribed): along n, the part on prescribed axes
        // taken by the prescription, which books its opposite; the forces are the impulses
        // over dt, and the impulses (on this target) go to the energy ledger.
        Impulse own;
        own.node = c.node;
        own.field = field;
        own.owner = c.owner;
        double* f = force(c.owner);
        for (int d = 0; d < Dim; ++d) {
          const bool prescribed = fixed >> d & 1u;
          own.impulse[d] = m * (change[d] + (prescribed ? action.normal * c.normal[d] : 0.0));
          f[d] += own.impulse[d] / dt;
          if (!prescribed) continue;
          Impulse moved;  // every prescribed axis has its first listed owner (prepare)
          moved.node = c.node;
          moved.field = field;
          moved.owner = fixed_owner_[best * Dim + d];
          moved.impulse[d] = -m * action.normal * c.normal[d];
          force(moved.owner)[d] += moved.impulse[d] / dt;
          impulses_.push_back(moved);
        }
        impulses_.push_back(own);
        const std::uint64_t bit = target_bit(field);
        acted_[best] |= bit;
        stuck_[best] = action.stuck ? stuck_[best] | bit : stuck_[best] & ~bit;  // the last action
      }
    });
    begin = end;
  }
}

template <int Dim>
void ConstraintSolver<Dim>::constrain_remapped_velocity(Grid<Dim>& grid) {
  for (const Fixed& f : fixed_) grid.set_velocity(f.node, f.axis, f.value);
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    if (!acted_[k]) continue;
    for_each_target<Dim>(grid, contacts_[k], [&](int field, const double* v, double) {
      const std::uint64_t bit = target_bit(field);
      if (!(acted_[k] & bit)) return;  // the row did not act on this field
      double target[Dim], change[Dim];
      hold<Dim>(contacts_[k], fixed_axes_[k], (stuck_[k] & bit) != 0, v, target, change);
      change_velocity(grid, contacts_[k].node, field, target, change, 0.0);
    });
  }
}

template class ConstraintSolver<2>;
template class ConstraintSolver<3>;

}  // namespace tsuchi
