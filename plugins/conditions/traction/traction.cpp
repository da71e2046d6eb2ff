// `traction`: a surface traction on a boundary of a body, applied through the particles at that
// surface (eq. 61b's boundary term): the particles inside a box each carry the force t A_p,
// A_p the particle's face area normal to `surface` (in 2-D the face length per unit
// thickness, from the current half-widths: 2 l_p), spread to the nodes with the particle's
// shape functions at its face, f_i += N_i(x_p + l_p n) t A_p. Times an amplitude in time
// (a time function at mid-step: {half_cosine_ramp: T} raises it from zero). Reaction: the total
// force applied [N; N/m in 2-D].
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

namespace {

using namespace tsuchi;

template <int Dim>
class Traction final : public Load<Dim> {
 public:
  explicit Traction(const ParameterSet& p) : amplitude_(p.time_function("amplitude")) {
    const auto& lo = p.real_list("box_min");
    const auto& hi = p.real_list("box_max");
    for (int d = 0; d < Dim; ++d) {
      box_min_[d] = lo[d];
      box_max_[d] = hi[d];
    }
    const auto& t = p.real_list("traction");
    for (int d = 0; d < Dim; ++d) traction_[d] = t[d];
    const std::string& s = p.string("surface");
    normal_axis_ = s[0] - 'x';
    normal_sign_ = s.substr(2) == "max" ? 1.0 : -1.0;
    if (normal_axis_ >= Dim) p.fail("surface", "'" + s + "' does not exist in 2-D");
    for (int d = 0; d < Dim; ++d)
      if (box_max_[d] < box_min_[d]) p.fail("box_max", "must not be below box_min");
  }

  void validate(const GridGeometry<Dim>&, const ParticleLayout<Dim>& layout) override {
    const Index count = layout.count_in_box(box_min_, box_max_);
    if (count == 0)
      throw InputError(
          "the traction condition's box holds no particle: put it around the "
          "particles of the loaded surface");
    if (count > layout.copy_limit()) {
      layout.not_checked("the traction condition's box holds " + std::to_string(count) +
                         " particles, too many to check here that they form one layer");
      return;
    }
    std::vector<Footprint> loaded;
    loaded.reserve(count);
    layout.for_each_in_box(box_min_, box_max_, [&](const Vec<Dim>& x, const Vec<Dim>& half) {
      loaded.push_back({x, half});
    });
    check_one_layer(loaded);
  }

  // The particles validate counted: those whose initial position lies in the box.
  void initialize(const GridGeometry<Dim>&, const Particles<Dim>& particles) override {
    loaded_.clear();
    particle_count_ = particles.count;
    for (Index q = 0; q < particles.count; ++q) {
      bool inside = true;
      for (int d = 0; d < Dim; ++d) {
        const double x = particles.reference_position[q * Dim + d];
        inside = inside && x >= box_min_[d] && x <= box_max_[d];
      }
      if (inside) loaded_.push_back(q);
    }
    if (loaded_.empty()) throw InputError("the traction condition's box holds no particle");
  }

  // A loaded particle: its position and half-widths [m].
  struct Footprint {
    Vec<Dim> x, half;
  };
  // Every loaded particle carries t A_p: two of them one behind the other along the normal
  // (their faces across it overlapping) would load the surface twice. A sweep along the first
  // axis across the normal, in order of position, compares each particle with those whose
  // footprints can reach it.
  void check_one_layer(std::vector<Footprint>& loaded) const {
    const int a = normal_axis_ == 0 ? 1 : 0;  // the sweep's axis
    std::sort(loaded.begin(), loaded.end(),
              [&](const Footprint& p, const Footprint& q) { return p.x[a] < q.x[a]; });
    double widest = 0.0;
    for (const Footprint& q : loaded) widest = std::max(widest, q.half[a]);
    for (std::size_t i = 0; i < loaded.size(); ++i) {
      const Footprint& p = loaded[i];
      for (std::size_t j = i + 1; j < loaded.size(); ++j) {
        const Footprint& q = loaded[j];
        if (q.x[a] - p.x[a] >= p.half[a] + widest) break;
        bool overlap = true;  // footprints overlap by more than a thousandth of a particle
        for (int d = 0; d < Dim && overlap; ++d)
          if (d != normal_axis_)
            overlap = std::fabs(q.x[d] - p.x[d]) < (p.half[d] + q.half[d]) * (1.0 - 1e-3);
        if (!overlap) continue;
        auto at = [](const Footprint& r) {
          std::string s = "(";
          for (int d = 0; d < Dim; ++d) s += (d ? ", " : "") + std::to_string(r.x[d]);
          return s + ")";
        };
        throw InputError("the traction condition's box holds particles one behind the other, at " +
                         at(p) + " and " + at(q) +
                         " m: each loaded particle carries the traction, so the surface would "
                         "be loaded more than once; make the box hold the surface row of "
                         "particles only");
      }
    }
  }

  void add_forces(const LoadView<Dim>& view) override {
    const double t = view.context.time + 0.5 * view.context.dt;
    const double factor = amplitude_.value(t);
    const Particles<Dim>& P = view.particles;
    const StencilTable<Dim>& st = view.stencils;
    const int S = st.nodes_per_particle;
    const double* half_width = P.current_half_width().data();
    reaction_.fill(0.0);
    // The loaded particles were selected at the start; the solver may have reordered the
    // particles before that (sorting by cell), and renumbers them when it removes some.
    for (const Index q : loaded_) {
      double area = 1.0;
      for (int d = 0; d < Dim; ++d)
        if (d != normal_axis_) area *= 2.0 * half_width[q * Dim + d];
      // The traction acts on the particle's face, x_s = x_p + l_p n: its shape functions there,
      // N_i(x_s) ~ N_i(x_p) + l_p n . grad N_i(x_p) (exact for linear functions within a
      // cell; they still sum to one).
      const double offset = normal_sign_ * half_width[q * Dim + normal_axis_];
      for (int j = 0; j < S; ++j) {
        const Index e = q * S + j;
        const Index node = st.node(q, j);
        const double weight = st.weight[e] + offset * st.gradient[e * Dim + normal_axis_];
        for (int d = 0; d < Dim; ++d) {
          const double f = weight * factor * traction_[d] * area;
          view.force[node * Dim + d] += f;
          reaction_[d] += f;
        }
      }
    }
    view.reduce.sum(reaction_.data(), Dim);
  }

  void renumber_particles(const std::vector<Index>& new_index) override {
    std::size_t kept = 0;  // a removed particle no longer carries its share of the load
    for (const Index q : loaded_)
      if (new_index[q] >= 0) loaded_[kept++] = new_index[q];
    loaded_.resize(kept);
    particle_count_ =
        std::count_if(new_index.begin(), new_index.end(), [](Index q) { return q >= 0; });
  }

  // Restart: the loaded particles were chosen at the start, from where they were then.
  void save_state(ConditionState& state) const override {
    state.put("loaded_particles", std::vector<double>(loaded_.begin(), loaded_.end()));
  }
  void restore_state(const ConditionState& state) override {
    const std::vector<double>* loaded = state.get("loaded_particles");
    if (!loaded) throw InputError("traction: the saved state has no loaded particles");
    loaded_.assign(loaded->begin(), loaded->end());
    for (const Index p : loaded_)
      if (p < 0 || p >= particle_count_)
        throw InputError("traction: a saved loaded particle (" + std::to_string(p) +
                         ") is not one of the model's " + std::to_string(particle_count_));
  }

  std::vector<std::string> reaction_names() const override { return force_component_names<Dim>(); }
  const double* reactions() const override { return reaction_.data(); }

 private:
  Vec<Dim> box_min_{}, box_max_{};
  TimeFunction amplitude_;
  std::array<double, Dim> traction_{};
  int normal_axis_ = 1;
  double normal_sign_ = 1.0;  // +1: the surface faces the positive axis (x_max ...)
  std::vector<Index> loaded_;
  Index particle_count_ = 0;  // the model's particles
  std::array<double, Dim> reaction_{};
};

Schema schema() {
  Schema s;
  s.real_list("traction", "Pa", "traction vector on the surface, e.g. [0, -100e3] on a top face")
      .length(-1);
  s.string("surface", "outward normal of the loaded surface (sets the particles' face area)")
      .one_of({"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"});
  s.real_list("box_min", "m", "lower corner of the box holding the surface particles").length(-1);
  s.real_list("box_max", "m", "upper corner of that box").length(-1);
  add_amplitude_parameter(s, "the traction");
  return s;
}

}  // namespace

TSUCHI_PLUGIN("traction", registry) {
  registry.add_condition<Traction>(
      "traction",
      "Surface traction on the particles of a body's boundary, times an amplitude in time",
      schema());
}
