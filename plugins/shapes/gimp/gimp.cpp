// `gimp`: generalized interpolation material point shape functions (Bardenhagen & Kober
// 2004). Each particle is a box of half-widths l_p; its weight for node i is the average of the
// linear hat N_i over that box, S_ip = (1/V_p) int_box N_i, tensor products in 2-D and 3-D.
// In 1-D, with Phi the antiderivative of the hat N (support |s| < h):
//   S = (Phi(xi + l) - Phi(xi - l)) / (2 l),  dS/dx_p = (N(xi + l) - N(xi - l)) / (2 l),
// xi = x_p - x_i, which for l <= h/2 is the piecewise form of docs/theory.md.
//   variant uGIMP:  l_p fixed at its initial value (half the particle spacing);
//   variant cpGIMP: l_p,i = sum_j |F_ij| l0_j, the half-widths of the deformed domain's
//                   bounding box, so that domains stay contiguous.
// Half-widths are clamped to h/2, which keeps the stencil at 3 nodes per direction (on a graded
// axis to half the width of the particle's cell: docs/theory.md, "Graded grids"). A domain
// reaching past the grid boundary is clipped to the grid (the part outside is ignored), so the
// weights still sum to one there.
#include <algorithm>
#include <cmath>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"

namespace {

using namespace tsuchi;

// Antiderivative of the unit hat max(0, 1 - |s|) (cell-size units), from -inf.
inline double hat_integral(double s) {
  if (s <= -1.0) return 0.0;
  if (s <= 0.0) return 0.5 * (s + 1.0) * (s + 1.0);
  if (s < 1.0) return 1.0 - 0.5 * (1.0 - s) * (1.0 - s);
  return 1.0;
}
inline double hat(double s) {
  return std::max(0.0, 1.0 - std::fabs(s));
}

template <int Dim>
class GimpShape final : public ShapeFunction<Dim> {
 public:
  explicit GimpShape(const ParameterSet& p) : deform_(p.string("variant") == "cpGIMP") {}
  int support_width() const override { return 3; }
  bool updates_half_width() const override { return deform_; }

  Index evaluate(const GridGeometry<Dim>& grid, const ShapeBatch<Dim>& batch) const override {
    constexpr int W = 3;
    StencilTable<Dim>& table = *batch.table;
    const double h = grid.cell_size;
    const double inv_h = 1.0 / h;
    for (Index p = batch.begin; p < batch.end; ++p) {
      int base[Dim];
      double n[Dim][W], dn[Dim][W];
      for (int d = 0; d < Dim; ++d) {
        double l = batch.initial_half_width[p * Dim + d];
        if (deform_) {  // l_d = sum_j |F_dj| l0_j
          l = 0.0;
          for (int j = 0; j < Dim; ++j)
            l += std::fabs(batch.deformation_gradient[p * Dim * Dim + d * Dim + j]) *
                 batch.initial_half_width[p * Dim + j];
        }
        if (!(l >= 0.0)) return p;  // a NaN deformation gradient: report the particle
        if (grid.graded(d)) {
          if (!graded_axis(grid, d, batch.position[p * Dim + d], l, base[d], n[d], dn[d])) return p;
          if (deform_) batch.half_width[p * Dim + d] = l;
          continue;
        }
        l = std::min(l, 0.5 * h);
        if (deform_) batch.half_width[p * Dim + d] = l;
        const double u = (batch.position[p * Dim + d] - grid.origin[d]) * inv_h;  // cell units
        if (!(u >= 0.0 && u < grid.cells[d])) return p;                           // also NaN
        // the domain [u - a, u + a], clipped to the grid [0, cells]
        const double a = l * inv_h;
        const double lo = std::max(u - a, 0.0), hi = std::min(u + a, double(grid.cells[d]));
        const double centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
        int b = static_cast<int>(std::floor(centre + 0.5)) - 1;
        b = std::clamp(b, 0, grid.cells[d] - 2);
        base[d] = b;
        for (int k = 0; k < W; ++k) {
          const double xi = centre - (b + k);
          if (half > 1e-7) {  // below, the difference quotient loses digits: use the point limit
            n[d][k] = (hat_integral(xi + half) - hat_integral(xi - half)) / (2.0 * half);
            dn[d][k] = (hat(xi + half) - hat(xi - half)) / (2.0 * half) * inv_h;
          } else {  // a point: the linear hat
            n[d][k] = hat(xi);
            dn[d][k] =
                (xi >= 0.0 && xi < 1.0 ? -1.0 : (xi < 0.0 && xi >= -1.0 ? 1.0 : 0.0)) * inv_h;
          }
        }
      }
      write_tensor_product_stencil<Dim, W>(grid, base, n, dn, table, p);
    }
    return -1;
  }

  bool supports_graded_grid() const override { return true; }

 private:
  // A graded axis d: the domain [x - l, x + l], l clamped to half the width of the cell that
  // holds x, clipped to the grid and to the three nodes b, b + 1, b + 2 nearest its centre
  // (a no-op inside the grid, where neighbouring cells differ by at most a factor of two), and
  // each node's hat averaged over it cell by cell. Returns false where x is outside the grid.
  static bool graded_axis(const GridGeometry<Dim>& grid, int d, double x, double& l, int& base,
                          double* n, double* dn) {
    const int c = grid.cell_of(d, x);
    if (c < 0) return false;
    const std::vector<double>& X = grid.coordinate[d];
    l = std::min(l, 0.5 * (X[c + 1] - X[c]));
    double lo = std::max(x - l, X.front()), hi = std::min(x + l, X.back());
    const double centre = 0.5 * (lo + hi);
    const int nearest = centre - X[c] < X[c + 1] - centre ? c : c + 1;
    const int b = std::clamp(nearest - 1, 0, grid.cells[d] - 2);
    base = b;
    lo = std::max(lo, X[b]);
    hi = std::min(hi, X[b + 2]);
    const double width = hi - lo;
    // node b + k's hat at y in [X_b, X_b+2]
    auto hat_at = [&](int k, double y) {
      const double left = (y - X[b]) / (X[b + 1] - X[b]),
                   right = (X[b + 2] - y) / (X[b + 2] - X[b + 1]);
      if (k == 0) return y < X[b + 1] ? 1.0 - left : 0.0;
      if (k == 1) return y < X[b + 1] ? left : right;
      return y > X[b + 1] ? 1.0 - right : 0.0;
    };
    for (int k = 0; k < 3; ++k) n[k] = dn[k] = 0.0;
    if (width > 2e-7 * (X[b + 1] - X[b])) {
      for (int j = 0; j < 2; ++j) {  // the stencil's two cells, each a linear pair of hats
        const double x0 = X[b + j], x1 = X[b + j + 1];
        const double a = std::max(lo, x0), e = std::min(hi, x1);
        if (!(e > a)) continue;
        const double mid = 0.5 * (a + e);
        n[j] += (e - a) * (x1 - mid) / (x1 - x0);
        n[j + 1] += (e - a) * (mid - x0) / (x1 - x0);
      }
      for (int k = 0; k < 3; ++k) {
        n[k] /= width;
        dn[k] = (hat_at(k, hi) - hat_at(k, lo)) / width;
      }
    } else {  // a point: the linear hats of the cell that holds it
      const int j = centre < X[b + 1] ? 0 : 1;
      const double inv_w = 1.0 / (X[b + j + 1] - X[b + j]);
      const double t = (centre - X[b + j]) * inv_w;
      n[j] = 1.0 - t;
      n[j + 1] = t;
      dn[j] = -inv_w;
      dn[j + 1] = inv_w;
    }
    return true;
  }

  bool deform_;
};

Schema schema() {
  Schema s;
  s.string("variant", "uGIMP: fixed particle half-widths; cpGIMP: half-widths from F")
      .one_of({"uGIMP", "cpGIMP"})
      .fallback(std::string("uGIMP"));
  return s;
}

}  // namespace

TSUCHI_PLUGIN("gimp", registry) {
  registry.add_shape<GimpShape>(
      "gimp", "GIMP shape functions (uGIMP or cpGIMP): 3 nodes per direction", schema());
}
