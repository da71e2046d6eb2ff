// `shear_plane`: a probe of a direct shear test (it applies nothing). Each step it reads the
// particles and records, for a horizontal shear plane at plane_y between x_min and x_max (the
// specimen at t = 0, the upper half held and the lower half driven along `drive`):
//   - in three bands a band_cells thick centred on the plane, at the left end, the centre and
//     the right end of the current contact length, each zone_fraction of it wide: the mean
//     shear stress tau = -drive sigma_xy and normal stress sigma_n = -sigma_yy of the
//     particles there (compression positive) [Pa], and the same over the whole contact length;
//   - the relative horizontal displacement of the two halves of the soil, delta = mean u_x of
//     the particles that started below the band minus that of those above it [m] (the
//     contact length is x_max - x_min - |delta|);
//   - the mean vertical displacement of the particles of the top cell (dilatancy) [m];
//   - the ratio of the kinetic energy of the particles' motion relative to the mean velocity
//     of their half (the lower half's steady drive is not inertia) to the strain energy of all
//     particles: a check on inertia effects.
// Stresses are volume-weighted means. The global shear stress from the box's reactions is in
// reactions.csv (the walls' force_x); the study script divides it by the contact length.
// A probe: it only reads the particles; it is named in the scenario's conditions like the
// walls, and its values land in reactions.csv beside theirs, row for row. Its sums are taken
// in particle order on one process (under MPI they would go through view.reduce).
#include <algorithm>
#include <array>
#include <cmath>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

namespace {

using namespace tsuchi;

enum Column : int {
  kTauLeft,
  kSigmaLeft,
  kTauCentre,
  kSigmaCentre,
  kTauRight,
  kSigmaRight,
  kTauPlane,
  kSigmaPlane,
  kDisplacement,
  kTopDisplacement,
  kEnergyRatio,
  kColumns
};

template <int Dim>
class ShearPlane final : public Probe<Dim> {
 public:
  explicit ShearPlane(const ParameterSet& p)
      : plane_y_(p.real("plane_y")),
        x_min_(p.real("x_min")),
        x_max_(p.real("x_max")),
        band_cells_(p.real("band_cells")),
        zone_fraction_(p.real("zone_fraction")),
        drive_(p.string("drive") == "-x" ? -1.0 : 1.0) {
    if (!(x_max_ > x_min_)) p.fail("x_max", "must exceed x_min");
  }

  void validate(const GridGeometry<Dim>& grid, const ParticleLayout<Dim>& layout) override {
    // cells of the grid's size at the plane and at the top (they differ on a graded grid)
    const int plane_cell = grid.cell_of(1, plane_y_);
    if (plane_cell < 0)
      throw InputError("the shear plane at y = " + std::to_string(plane_y_) +
                       " m lies outside the grid");
    h_ = grid.cell_width(1, plane_cell);  // on a node: the finer of the cells either side
    if (plane_cell > 0 && std::fabs(grid.node_coordinate(1, plane_cell) - plane_y_) < 1e-9 * h_)
      h_ = std::min(h_, grid.cell_width(1, plane_cell - 1));
    Vec<Dim> lo, hi;
    layout.bounds(lo, hi);
    top_ = hi[1];
    top_cell_ = grid.cell_width(1, std::max(0, grid.cell_of(1, top_)));
    // soil strictly below plane_y - half band and strictly above plane_y + half band
    Vec<Dim> below_hi = hi, above_lo = lo;
    below_hi[1] = std::nextafter(plane_y_ - half_band(), -INFINITY);
    above_lo[1] = std::nextafter(plane_y_ + half_band(), INFINITY);
    const bool below = below_hi[1] >= lo[1] && layout.count_in_box(lo, below_hi) > 0;
    const bool above = above_lo[1] <= hi[1] && layout.count_in_box(above_lo, hi) > 0;
    if (!below || !above)
      throw InputError("the shear plane at y = " + std::to_string(plane_y_) +
                       " m must have soil above and below it");
  }

  void measure(const ProbeView<Dim>& view) override {
    const Particles<Dim>& P = view.particles;
    // Relative displacement of the halves, and the top's settlement.
    double lower_u = 0, lower_m = 0, upper_u = 0, upper_m = 0, top_v = 0, top_m = 0;
    double strain = 0, half_m[2] = {}, half_p[2][Dim] = {};
    for (Index q = 0; q < P.count; ++q) {
      const double m = P.mass[q], Y = P.reference_position[q * Dim + 1];
      const double ux = P.position[q * Dim] - P.reference_position[q * Dim];
      if (Y < plane_y_ - half_band()) lower_u += m * ux, lower_m += m;
      if (Y > plane_y_ + half_band()) upper_u += m * ux, upper_m += m;
      if (Y > top_ - top_cell_) top_v += m * (P.position[q * Dim + 1] - Y), top_m += m;
      const int half = Y < plane_y_;
      half_m[half] += m;
      for (int d = 0; d < Dim; ++d) half_p[half][d] += m * P.velocity[q * Dim + d];
      strain += P.internal_energy[q];
    }
    double kinetic = 0;  // relative to the mean velocity of the particle's half
    for (Index q = 0; q < P.count; ++q) {
      const int half = P.reference_position[q * Dim + 1] < plane_y_;
      double v2 = 0;
      for (int d = 0; d < Dim; ++d) {
        const double v = P.velocity[q * Dim + d] - half_p[half][d] / std::max(half_m[half], 1e-300);
        v2 += v * v;
      }
      kinetic += 0.5 * P.mass[q] * v2;
    }
    const double delta = lower_u / lower_m - upper_u / upper_m;
    // The contact length: where the two halves still overlap.
    const double shift = drive_ * delta;
    const double c0 = shift > 0 ? x_min_ + shift : x_min_, c1 = shift > 0 ? x_max_ : x_max_ + shift;
    const double zone = zone_fraction_ * (c1 - c0);
    const double zones[3][2] = {{c0, c0 + zone},
                                {0.5 * (c0 + c1) - 0.5 * zone, 0.5 * (c0 + c1) + 0.5 * zone},
                                {c1 - zone, c1}};
    double tau[4] = {}, sigma[4] = {}, volume[4] = {};
    for (Index q = 0; q < P.count; ++q) {
      const double y = P.position[q * Dim + 1];
      if (std::fabs(y - plane_y_) > half_band()) continue;
      const double x = P.position[q * Dim], V = P.volume[q];
      const double* s = &P.stress[q * kVoigt];
      for (int z = 0; z < 4; ++z) {
        const bool in = z < 3 ? x >= zones[z][0] && x <= zones[z][1] : x >= c0 && x <= c1;
        if (!in) continue;
        tau[z] += -drive_ * s[XY] * V;
        sigma[z] += -s[YY] * V;
        volume[z] += V;
      }
    }
    for (int z = 0; z < 4; ++z) {
      values_[2 * z] = volume[z] > 0 ? tau[z] / volume[z] : NAN;
      values_[2 * z + 1] = volume[z] > 0 ? sigma[z] / volume[z] : NAN;
    }
    values_[kDisplacement] = delta;
    values_[kTopDisplacement] = top_m > 0 ? top_v / top_m : NAN;
    values_[kEnergyRatio] = strain > 0 ? kinetic / strain : NAN;
  }

  std::vector<std::string> reaction_names() const override {
    return {"tau_left",     "sigma_n_left",     "tau_centre",  "sigma_n_centre",
            "tau_right",    "sigma_n_right",    "tau_plane",   "sigma_n_plane",
            "displacement", "top_displacement", "energy_ratio"};
  }
  std::vector<std::string> reaction_units() const override {
    std::vector<std::string> units(8, "Pa");  // the band stresses
    for (const char* u : {"m", "m", "1"}) units.push_back(u);
    return units;
  }
  const double* reactions() const override { return values_.data(); }
  std::size_t force_count() const override { return 0; }  // values at the row's time
  // Restart: its last measurement (reactions.csv shows it while the probe does not act).
  void save_state(ConditionState& state) const override {
    state.put("measured", std::vector<double>(values_.begin(), values_.end()));
  }
  void restore_state(const ConditionState& state) override {
    const std::vector<double>* measured = state.get("measured");
    if (!measured || measured->size() != values_.size())
      throw InputError("shear plane: the saved state has no measurement of " +
                       std::to_string(values_.size()) + " values");
    std::copy(measured->begin(), measured->end(), values_.begin());
  }

 private:
  double half_band() const { return 0.5 * band_cells_ * h_; }
  double plane_y_, x_min_, x_max_, band_cells_, zone_fraction_, drive_;
  double h_ = 1.0, top_cell_ = 1.0, top_ = 0.0;  // h_: the cell height at the plane [m]
  std::array<double, kColumns> values_{};
};

Schema schema() {
  Schema s;
  s.real("plane_y", "m", "height of the shear plane");
  s.real("x_min", "m", "left end of the specimen (the held half's left wall)");
  s.real("x_max", "m", "right end of the specimen (the held half's right wall)");
  s.real("band_cells", "cells", "thickness of the bands centred on the plane")
      .above(0.0)
      .fallback(2.0);
  s.real("zone_fraction", "1", "width of the left, centre and right zones, of the contact length")
      .above(0.0)
      .at_most(1.0)
      .fallback(0.2);
  s.string("drive", "direction the lower half is driven in")
      .one_of({"+x", "-x"})
      .fallback(std::string("+x"));
  return s;
}

}  // namespace

TSUCHI_PLUGIN("shear_plane", registry) {
  registry.add_condition<ShearPlane>(
      "shear_plane",
      "Probe of a direct shear test: band stresses at the left, centre and right of the plane, "
      "relative displacement, dilatancy, energy ratio",
      schema());
}
