// A probe that compares the bodies' layout the scenario reader gives conditions to check
// themselves against (Condition::validate, before any particle exists) with the particles the
// run then has, in a box: the count, the for_each walk and the bounds must be the particles'.
// tests/test_scenario.cpp loads it from plugin_path. Kept out of the plugin directory.
#include <algorithm>
#include <array>
#include <cmath>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

namespace {
using namespace tsuchi;

// What a layout says about a box: [count, walked, sum x.., sum half.., lo.., hi..]
template <int Dim>
std::vector<double> survey(const ParticleLayout<Dim>& layout, const Vec<Dim>& lo,
                           const Vec<Dim>& hi) {
  std::vector<double> v(2 + 4 * Dim, 0.0);
  v[0] = static_cast<double>(layout.count_in_box(lo, hi));
  layout.for_each_in_box(lo, hi, [&](const Vec<Dim>& x, const Vec<Dim>& half) {
    v[1] += 1.0;
    for (int d = 0; d < Dim; ++d) {
      v[2 + d] += x[d];
      v[2 + Dim + d] += half[d];
    }
  });
  Vec<Dim> all_lo, all_hi;
  layout.bounds(all_lo, all_hi);
  for (int d = 0; d < Dim; ++d) {
    v[2 + 2 * Dim + d] = all_lo[d];
    v[2 + 3 * Dim + d] = all_hi[d];
  }
  return v;
}

template <int Dim>
class LayoutProbe final : public Probe<Dim> {
 public:
  explicit LayoutProbe(const ParameterSet& p) {
    for (int d = 0; d < Dim; ++d) {
      lo_[d] = p.real_list("box_min")[d];
      hi_[d] = p.real_list("box_max")[d];
    }
  }
  void validate(const GridGeometry<Dim>&, const ParticleLayout<Dim>& layout) override {
    from_layout_ = survey<Dim>(layout, lo_, hi_);
  }
  void initialize(const GridGeometry<Dim>&, const Particles<Dim>& particles) override {
    from_particles_ = survey<Dim>(LayoutOfParticles<Dim>(particles), lo_, hi_);
    values_ = from_layout_;
    values_.insert(values_.end(), from_particles_.begin(), from_particles_.end());
  }
  void measure(const ProbeView<Dim>&) override {}
  std::vector<std::string> reaction_names() const override {
    std::vector<std::string> names;
    for (const char* source : {"layout", "particles"}) {
      for (const char* what : {"count", "walked"})
        names.push_back(std::string(source) + "_" + what);
      for (const char* what : {"sum_x", "sum_half", "lo", "hi"})
        for (int d = 0; d < Dim; ++d)
          names.push_back(std::string(source) + "_" + what + "_" + "xyz"[d]);
    }
    return names;
  }
  std::vector<std::string> reaction_units() const override {  // counts, then positions
    std::vector<std::string> units;
    for (int source = 0; source < 2; ++source) {
      units.insert(units.end(), 2, "1");
      units.insert(units.end(), 4 * Dim, "m");
    }
    return units;
  }
  const double* reactions() const override { return values_.data(); }
  std::size_t force_count() const override { return 0; }

 private:
  Vec<Dim> lo_{}, hi_{};
  std::vector<double> from_layout_, from_particles_, values_;
};
}  // namespace

TSUCHI_PLUGIN("layout_probe", registry) {
  Schema s;
  s.real_list("box_min", "m", "lower corner of the surveyed box").length(-1);
  s.real_list("box_max", "m", "upper corner of the surveyed box").length(-1);
  registry.add_condition<LayoutProbe>("layout_probe", "the layout against the particles", s);
}
