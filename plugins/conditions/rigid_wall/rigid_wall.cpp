// `rigid_wall`: a moving rigid wall (a segment in 2-D, a rectangle in 3-D), a constraint: each
// step it claims the grid nodes near it (docs/theory.md, "Rigid walls") and asks the core for a
// contact row at each, with its normal, its velocity and its tangential rule (frictionless,
// Coulomb friction or no-slip). The core enforces the rows by velocity projection, the
// rigid-body limit of the multi-material contact of Bardenhagen et al. (2000), and resolves the
// walls that share a node together (docs/theory.md, "Constraints").
//
// Reactions: the force the wall applied to the material in the grid update, summed over its
// nodes (force_x, force_y(, force_z)), its normal component (positive: pushing) and tangential
// component(s) [N; N/m in 2-D]; and the wall's displacement [m].
#include <algorithm>
#include <array>
#include <cmath>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

namespace {

using namespace tsuchi;

template <int Dim>
class RigidWall final : public Constraint<Dim> {
 public:
  explicit RigidWall(const ParameterSet& p) {
    const auto& corner = p.real_list("corner");
    const auto& edge = p.real_list("edge");
    const auto& normal = p.real_list("normal");
    for (int d = 0; d < Dim; ++d) {
      corner_[d] = corner[d];
      edge_[0][d] = edge[d];
      normal_[d] = normal[d];
    }
    if (Dim == 3) {
      if (!p.has("edge_2")) p.fail("edge", "a wall in 3-D is a rectangle: give edge_2 as well");
      const auto& e2 = p.real_list("edge_2");
      for (int d = 0; d < Dim; ++d) edge_[1][d] = e2[d];
    } else if (p.has("edge_2")) {
      p.fail("edge_2", "a wall in 2-D is a segment: give only edge");
    }
    const double nn = std::sqrt(dot(normal_, normal_));
    if (!(nn > 0.0)) p.fail("normal", "must not be zero");
    for (int d = 0; d < Dim; ++d) normal_[d] /= nn;
    for (int e = 0; e < Dim - 1; ++e) {
      const double len = std::sqrt(dot(edge_[e], edge_[e]));
      const char* name = e == 0 ? "edge" : "edge_2";
      if (!(len > 0.0)) p.fail(name, "must not be zero");
      if (std::fabs(dot(edge_[e], normal_)) > 1e-9 * len)
        p.fail("normal", std::string("must be perpendicular to ") + name);
      for (int d = 0; d < Dim; ++d) tangent_[e][d] = edge_[e][d] / len;
    }
    if (Dim == 3 && std::fabs(dot(tangent_[0], tangent_[1])) > 1e-9)
      p.fail("edge_2", "must be perpendicular to edge (the wall is a rectangle)");

    const std::string& contact = p.string("contact");
    rule_ = contact == "coulomb"   ? ContactRule::coulomb
            : contact == "no_slip" ? ContactRule::no_slip
                                   : ContactRule::frictionless;
    friction_ = p.real("friction_coefficient");
    ahead_ = p.real("reach_ahead");
    front_only_ = p.string("behind") == "front_material";
    if (p.has("velocity_field")) {
      field_name_ = p.string("velocity_field");
      if (front_only_)
        p.fail("behind",
               "front_material weighs the material of every field; a wall on one velocity field "
               "holds that field's material only already: remove one of the two");
    }
    place_on_contact_ = p.string("place") == "on_contact";
    if (rule_ == ContactRule::coulomb && !(friction_ > 0.0))
      p.fail("friction_coefficient", "give mu > 0 for contact: coulomb");
    if (rule_ != ContactRule::coulomb && friction_ > 0.0)
      p.fail("friction_coefficient", "is used only with contact: coulomb");

    const std::vector<TimeFunction>& velocity = p.time_function_list("velocity");
    std::copy_n(velocity.begin(), Dim, velocity_history_.begin());
  }
  void validate(const GridGeometry<Dim>& grid, const ParticleLayout<Dim>& layout) override {
    field_ = -1;
    if (!field_name_.empty()) {
      const auto& names = layout.velocity_field_names;
      const auto it = std::find(names.begin(), names.end(), field_name_);
      if (it == names.end()) {
        std::string named;
        for (const auto& n : names)
          if (!n.empty()) named += (named.empty() ? "" : ", ") + n;
        throw InputError("velocity_field '" + field_name_ +
                         "': no body names this velocity field (bodies name: " +
                         (named.empty() ? std::string("none") : named) +
                         "); give the bodies it should act on `velocity_field: " + field_name_ +
                         "`, and the others another field");
      }
      // with one field for all bodies (they all name this one) the wall acts on every field
      field_ = layout.field_count() > 1 ? static_cast<int>(it - names.begin()) : -1;
    }
    // The wall must meet the grid (a wall outside it would silently do nothing).
    bool meets = true;
    const Vec<Dim> lo = grid.origin, hi = grid.upper();
    for (int d = 0; d < Dim; ++d) {
      double a = corner_[d], b = corner_[d];
      for (int e = 0; e < Dim - 1; ++e) (edge_[e][d] < 0 ? a : b) += edge_[e][d];
      meets = meets && b >= lo[d] - 1e-9 * grid.cell_size && a <= hi[d] + 1e-9 * grid.cell_size;
    }
    if (!meets)
      throw InputError("the rigid wall at corner " + format(corner_) +
                       " lies outside the grid; check corner and edge against grid.origin "
                       "and grid.extent");
  }
  void initialize(const GridGeometry<Dim>& grid, const Particles<Dim>&) override {
    tag_pending_ = true;
    touched_.clear();
    if (front_only_) front_mass_.assign(grid.node_count(), 0.0);
  }

  void emit(const ConstraintView<Dim>& view, ConstraintRows<Dim>& rows) override {
    if (place_on_contact_ && !placed_) place_on_contact(view.particles, view.reduce);
    prepare(view.context);  // this wall's clock (a wall of a stage runs on the stage's)
    if (front_only_) weigh_front_material(view);
    collect_rows(view, rows);
  }

  void record(const double* force) override {
    Vec<Dim> f{};
    for (int d = 0; d < Dim; ++d) record_[d] = f[d] = force[d];
    record_[Dim] = dot(f, normal_);
    for (int e = 0; e < Dim - 1; ++e) record_[Dim + 1 + e] = dot(f, tangent_[e]);
  }

  void set_active(bool active) override {
    if (active && !active_) {
      placed_ = false;      // placed again each time it starts acting,
      tag_pending_ = true;  // and its material in front is that of this moment
    }
    active_ = active;
    if (!active) std::fill(record_.begin(), record_.begin() + 2 * Dim, 0.0);  // no force now
  }

  std::vector<std::string> reaction_names() const override {
    std::vector<std::string> names = force_component_names<Dim>();
    names.push_back("normal");
    if (Dim == 2) {
      names.push_back("tangential");
    } else {
      names.push_back("tangential_1");
      names.push_back("tangential_2");
    }
    for (int d = 0; d < Dim; ++d) names.push_back(std::string("displacement_") + "xyz"[d]);
    return names;
  }
  std::vector<std::string> reaction_units() const override {
    std::vector<std::string> units(2 * Dim, force_unit<Dim>());  // then the displacement
    units.insert(units.end(), Dim, "m");
    return units;
  }
  const double* reactions() const override { return record_.data(); }

  // Where the wall is now: its corner where it started, placed and moved (the displacement
  // recorded at the end of the last step), and its edges; a segment in 2-D, a rectangle in 3-D.
  void outline(std::vector<double>& points, std::vector<std::int32_t>& cells,
               int& corners) const override {
    Vec<Dim> at{};
    for (int d = 0; d < Dim; ++d) at[d] = corner_[d] + placement_[d] + record_[Dim + Dim + d];
    points.clear();
    auto add = [&](double a, double b) {  // at + a edge + b edge_2
      for (int d = 0; d < 3; ++d) {
        double x = 0.0;
        if (d < Dim) x = at[d] + a * edge_[0][d];
        if constexpr (Dim == 3) x += b * edge_[1][d];
        points.push_back(x);
      }
    };
    add(0, 0);
    add(1, 0);
    if (Dim == 3) {
      add(1, 1);
      add(0, 1);
    }
    corners = Dim == 2 ? 2 : 4;
    cells.resize(static_cast<std::size_t>(corners));
    for (int k = 0; k < corners; ++k) cells[k] = k;
  }
  void renumber_particles(const std::vector<Index>& new_index) override {
    if (front_.empty()) return;
    Index kept = 0;
    for (std::size_t p = 0; p < new_index.size(); ++p)
      if (new_index[p] >= 0) {
        front_[new_index[p]] = front_[p];  // new_index[p] <= p: in place
        kept = std::max(kept, new_index[p] + 1);
      }
    front_.resize(kept);
  }
  std::size_t force_count() const override { return 2 * Dim; }  // then the displacement

  // Restart: where place: on_contact put the wall, and which particles are its own material.
  void save_state(ConditionState& state) const override {
    std::vector<double> placement(placement_.begin(), placement_.end());
    placement.push_back(placed_ ? 1.0 : 0.0);
    state.put("placement", std::move(placement));
    // what reactions.csv shows of it while it does not act (its displacement then)
    state.put("recorded", std::vector<double>(record_.begin(), record_.end()));
    if (!front_only_) return;
    state.put("own_material_pending", {tag_pending_ ? 1.0 : 0.0});
    state.put("own_material", std::vector<double>(front_.begin(), front_.end()));
  }
  void restore_state(const ConditionState& state) override {
    const std::vector<double>* placement = state.get("placement");
    if (!placement || placement->size() != Dim + 1)
      throw InputError("rigid wall: the saved state has no placement of " + std::to_string(Dim) +
                       " components; it was saved by another model");
    for (int d = 0; d < Dim; ++d) placement_[d] = (*placement)[d];
    placed_ = (*placement)[Dim] != 0.0;
    const std::vector<double>* recorded = state.get("recorded");
    if (!recorded || recorded->size() != record_.size())
      throw InputError("rigid wall: the saved state has no recorded values");
    std::copy(recorded->begin(), recorded->end(), record_.begin());
    if (!front_only_) return;
    const std::vector<double>* pending = state.get("own_material_pending");
    const std::vector<double>* own = state.get("own_material");
    if (!pending || pending->size() != 1 || !own)
      throw InputError(
          "rigid wall (behind: front_material): the saved state has no tags of "
          "its own material");
    tag_pending_ = (*pending)[0] != 0.0;
    front_.assign(own->begin(), own->end());
  }

 private:
  static double dot(const Vec<Dim>& a, const Vec<Dim>& b) {
    double s = 0.0;
    for (int d = 0; d < Dim; ++d) s += a[d] * b[d];
    return s;
  }
  static std::string format(const Vec<Dim>& x) {
    std::string s = "(";
    for (int d = 0; d < Dim; ++d) s += (d ? ", " : "") + std::to_string(x[d]);
    return s + ")";
  }

  // Displacement of the wall from t = 0 to t: the integral of its velocity (exact for a
  // constant, a table or a ramp).
  Vec<Dim> displacement(double t) const {
    Vec<Dim> u{};
    for (int d = 0; d < Dim; ++d) u[d] = velocity_history_[d].integral(t);
    return u;
  }

  // place: on_contact. Move the wall along its normal until it touches the material: the
  // nearest particle face (centre minus its half-width along n) within the footprint.
  void place_on_contact(const Particles<Dim>& P, const Reducer& reduce) {
    double nearest = INFINITY;
    for (Index q = 0; q < P.count; ++q) {
      Vec<Dim> r{};
      double reach = 0.0;
      for (int d = 0; d < Dim; ++d) {
        r[d] = P.position[q * Dim + d] - corner_[d];
        reach += std::fabs(normal_[d]) * P.current_half_width()[q * Dim + d];
      }
      bool inside = true;
      for (int e = 0; e < Dim - 1 && inside; ++e) {
        const double t = dot(r, edge_[e]) / dot(edge_[e], edge_[e]);
        inside = t >= 0.0 && t <= 1.0;
      }
      if (inside && field_ >= 0 && P.velocity_field[q] != field_) inside = false;  // not its own
      if (inside) nearest = std::min(nearest, dot(r, normal_) - reach);
    }
    reduce.min(&nearest, 1);
    if (!std::isfinite(nearest))
      throw RunError(
          "rigid wall with place: on_contact: no particle lies within its footprint "
          "(corner " +
          format(corner_) + ")");
    for (int d = 0; d < Dim; ++d) placement_[d] = nearest * normal_[d];
    placed_ = true;
  }

  // Wall position and velocity for this step: at its end (t + dt), moving with its mean
  // velocity over the step.
  void prepare(const StepContext& c) {
    const Vec<Dim> u0 = displacement(c.time), u1 = displacement(c.time + c.dt);
    for (int d = 0; d < Dim; ++d) {
      position_[d] = corner_[d] + placement_[d] + u1[d];
      velocity_[d] = (u1[d] - u0[d]) / c.dt;
      record_[Dim + Dim + d] = u1[d];  // displacement_*, after normal and tangential(s)
    }
  }

  // The nodes with mass that lie within the wall's footprint, behind it by less than the
  // shape functions' reach (every node a particle in front of the wall maps to) or in front
  // of it by less than reach_ahead cells (so that the force never has to pass through a
  // nearly empty cell between the wall and the next node). A contact row at each.
  void collect_rows(const ConstraintView<Dim>& view, ConstraintRows<Dim>& rows) const {
    const GridGeometry<Dim>& g = view.grid.geometry;
    // Reach and lead in cells of the grid's size along the normal there (on a graded grid: the
    // lead in the node's own cells, the reach behind in the widest cell within two of it,
    // where the particles in front that map to it sit); the box of candidate nodes is found
    // with the coarse size, the largest.
    const double coarse_reach = 0.5 * view.stencils.width * g.cell_size;
    std::array<int, Dim> lo{}, hi{};
    for (int d = 0; d < Dim; ++d) {
      double a = position_[d], b = position_[d];
      for (int e = 0; e < Dim - 1; ++e) (edge_[e][d] < 0 ? a : b) += edge_[e][d];
      a -= coarse_reach * std::fabs(normal_[d]);
      b += coarse_reach * std::fabs(normal_[d]);
      lo[d] = g.node_at_or_above(d, a, 1e-9);
      hi[d] = g.node_at_or_below(d, b, 1e-9);
      if (lo[d] > hi[d]) return;
    }
    std::array<int, Dim> ijk = lo;
    while (true) {
      const NodeId n = g.flat(ijk);
      const double mass =
          field_ < 0 ? view.grid.mass[n] : view.grid.field_mass[view.grid.field_node(field_, n)];
      if (mass > 0.0) {
        double own = g.cell_size, near = g.cell_size;
        if (g.graded()) {
          own = near = 0.0;
          for (int d = 0; d < Dim; ++d) {
            if (std::fabs(normal_[d]) < 1e-12) continue;
            for (int c = std::max(0, ijk[d] - 2); c <= std::min(g.cells[d] - 1, ijk[d] + 1); ++c) {
              near = std::max(near, g.cell_width(d, c));
              if (c >= ijk[d] - 1 && c <= ijk[d]) own = std::max(own, g.cell_width(d, c));
            }
          }
        }
        const double reach = 0.5 * view.stencils.width * near;  // h (linear), 1.5 h (3-node)
        const double tol_own = 1e-9 * own, tol_near = 1e-9 * near;
        Vec<Dim> r{};
        for (int d = 0; d < Dim; ++d) r[d] = g.node_coordinate(d, ijk[d]) - position_[d];
        const double distance = dot(r, normal_);  // > 0 on the material's side
        bool inside =
            distance < std::max(ahead_ * own - tol_own, tol_own) && distance > -reach + tol_near;
        // behind: front_material: only a node whose mass is mostly the wall's material
        if (inside && front_only_) inside = front_mass_[n] >= 0.5 * view.grid.mass[n];
        for (int e = 0; e < Dim - 1 && inside; ++e) {
          const double s = dot(r, edge_[e]) / dot(edge_[e], edge_[e]);
          inside = s >= -1e-9 && s <= 1.0 + 1e-9;
        }
        if (inside) rows.contact(n, field_, normal_, velocity_, rule_, friction_);
      }
      int d = 0;
      for (; d < Dim && ++ijk[d] > hi[d]; ++d) ijk[d] = lo[d];  // next node of the box
      if (d == Dim) break;
    }
  }

  // behind: front_material. The wall's material, each step: the particles now in front of it
  // within its footprint, and its own (those in front of it when it started acting, tagged
  // then) whose domain is not wholly behind it. The mass they map to each node (sum of
  // N_ip m_p) is weighed, and a claimed node is held only where that is at least half of its
  // mass. Material of another body behind the wall, or the wall's own that has gone wholly past
  // it (soil of a box half dragged through the gap under a wall that stops short of the shear
  // plane), is then not held from behind, while its own material whose domains straddle it
  // still is (it cannot leak), and anything in front of it is held as before.
  void weigh_front_material(const ConstraintView<Dim>& view) {
    const Particles<Dim>& P = view.particles;
    const double h = view.grid.geometry.cell_size;
    if (!tag_pending_ && static_cast<Index>(front_.size()) != P.count)
      throw RunError("rigid wall (behind: front_material): the number of particles changed (" +
                     std::to_string(front_.size()) + " tagged, " + std::to_string(P.count) +
                     " now) without a renumbering; this is a bug, please report it");
    // in front of the wall and within its footprint (the particle's centre)
    auto in_front = [&](const Vec<Dim>& r) {
      bool inside = dot(r, normal_) >= -1e-9 * h;
      for (int e = 0; e < Dim - 1 && inside; ++e) {
        const double t = dot(r, edge_[e]) / dot(edge_[e], edge_[e]);
        inside = t >= -1e-9 && t <= 1.0 + 1e-9;
      }
      return inside;
    };
    if (tag_pending_) {
      front_.assign(P.count, 0);
      for (Index q = 0; q < P.count; ++q) {
        Vec<Dim> r{};
        for (int d = 0; d < Dim; ++d) r[d] = P.position[q * Dim + d] - position_[d];
        front_[q] = in_front(r);
      }
      tag_pending_ = false;
    }
    for (NodeId n : touched_) front_mass_[n] = 0.0;
    touched_.clear();
    const int S = view.stencils.nodes_per_particle;
    const double reach = 0.5 * view.stencils.width * h;
    const double* half_widths = P.current_half_width().data();
    for (Index q = 0; q < P.count; ++q) {
      Vec<Dim> r{};
      for (int d = 0; d < Dim; ++d) r[d] = P.position[q * Dim + d] - position_[d];
      const double distance = dot(r, normal_);
      if (distance > reach + h) continue;  // reaches no node the wall claims
      double half_width = 0.0;             // of the particle's domain along the normal
      for (int d = 0; d < Dim; ++d) half_width += std::fabs(normal_[d]) * half_widths[q * Dim + d];
      // the wall's material now: in front of it, or its own (tagged) not wholly behind it
      const bool own = in_front(r) || (front_[q] && distance + half_width >= 0.0);
      if (!own) continue;
      for (int j = 0; j < S; ++j) {
        const double w = view.stencils.weight[q * S + j];
        if (!(w > 0.0)) continue;
        const NodeId n = view.stencils.node(q, j);
        if (front_mass_[n] == 0.0) touched_.push_back(n);
        front_mass_[n] += w * P.mass[q];
      }
    }
  }

  Vec<Dim> corner_{}, normal_{};
  std::array<Vec<Dim>, Dim - 1> edge_{}, tangent_{};
  ContactRule rule_ = ContactRule::frictionless;
  double friction_ = 0.0;
  double ahead_ = 0.5;  // nodes in front of the wall closer than this [cells] are claimed
  std::array<TimeFunction, Dim> velocity_history_;  // per axis [m/s]
  // This step:
  Vec<Dim> position_{}, velocity_{};  // of the corner at t + dt; mean velocity over the step
  std::array<double, 3 * Dim>
      record_{};  // force (Dim), normal, tangential (Dim-1), displacement (Dim)
  bool active_ = true;
  bool place_on_contact_ = false, placed_ = false;
  Vec<Dim> placement_{};            // shift of the corner by place: on_contact [m]
  bool front_only_ = false;         // behind: front_material
  std::string field_name_;          // velocity_field (empty: every field, the centre of mass)
  int field_ = -1;                  // its index in the particles' fields
  bool tag_pending_ = true;         // tag the wall's own material at the next claim
  std::vector<char> front_;         // per particle: the wall's own material
  std::vector<double> front_mass_;  // per node: mass of the wall's own material [kg]
  std::vector<NodeId> touched_;     // nodes with front_mass_ set this step
};

Schema schema() {
  Schema s;
  s.real_list("corner", "m",
              "an end of the segment (2-D) or a corner of the rectangle (3-D) at t = 0")
      .length(-1);
  s.real_list("edge", "m", "the segment from corner to its other end (in 3-D: one edge)")
      .length(-1);
  s.real_list("edge_2", "m", "3-D: the rectangle's second edge from corner (perpendicular)")
      .length(-1)
      .optional();
  s.real_list("normal", "1", "direction from the wall towards the material (perpendicular)")
      .length(-1);
  s.string("contact", "tangential rule while in contact")
      .one_of({"frictionless", "coulomb", "no_slip"})
      .fallback(std::string("frictionless"));
  s.real("friction_coefficient", "1", "mu, for contact: coulomb").at_least(0.0).fallback(0.0);
  s.string("place",
           "given: at corner; on_contact: moved along its normal to touch the material "
           "when it starts acting (e.g. a top plate at the consolidated height)")
      .one_of({"given", "on_contact"})
      .fallback(std::string("given"));
  s.real("reach_ahead", "cells",
         "nodes in front of the wall closer than this are held with it (docs/theory.md)")
      .at_least(0.0)
      .at_most(1.0)
      .fallback(0.5);
  s.string("behind",
           "which claimed nodes it holds: every_node with mass, or only those whose mass is at "
           "least half the wall's material (in front of it in its footprint, or there when it "
           "started acting and not wholly behind it since; docs/theory.md)")
      .one_of({"every_node", "front_material"})
      .fallback(std::string("every_node"));
  s.string("velocity_field",
           "act only on the material of the bodies that name this velocity field (the "
           "field is then held apart at the wall's nodes; docs/theory.md); default: on all")
      .optional();
  s.time_function_list("velocity", "m/s",
                       "wall velocity, a time function per axis, e.g. "
                       "[{time: [0, 0.1], value: [0, 0.001]}, 0] (default 0: a fixed wall)")
      .length(-1)
      .fallback(std::vector<TimeFunction>{TimeFunction::constant(0.0)});
  return s;
}

}  // namespace

TSUCHI_PLUGIN("rigid_wall", registry) {
  registry.add_condition<RigidWall>(
      "rigid_wall",
      "Moving rigid wall (segment / rectangle): no penetration, frictionless, Coulomb or no-slip",
      schema());
}
