#include "tsuchi/node_set.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tsuchi {

void add_node_set_parameters(Schema& schema) {
  schema.string("face", "grid boundary face whose nodes are selected")
      .one_of({"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"})
      .optional();
  schema.real_list("box_min", "m", "lower corner of a box whose nodes are selected (with box_max)")
      .length(-1)
      .optional();
  schema.real_list("box_max", "m", "upper corner of the box").length(-1).optional();
}

NodeSelection read_node_selection(const ParameterSet& params, int dimension) {
  NodeSelection s;
  const bool face = params.has("face");
  const bool box = params.has("box_min") || params.has("box_max");
  if (face == box)
    throw InputError(params.block_location,
                     "select the nodes with either face (x_min, x_max, y_min, ...) or "
                     "box_min and box_max, not both and not neither");
  if (face) {
    const std::string& f = params.string("face");
    s.face_axis = f[0] - 'x';
    s.face_upper = f.substr(2) == "max";
    if (s.face_axis >= dimension) params.fail("face", "'" + f + "' does not exist in 2-D");
    s.description = "face " + f;
  } else {
    if (!params.has("box_min") || !params.has("box_max"))
      throw InputError(params.block_location, "a box needs both box_min and box_max");
    s.box_min = params.real_list("box_min");
    s.box_max = params.real_list("box_max");
    for (int d = 0; d < dimension; ++d)
      if (s.box_max[d] < s.box_min[d]) params.fail("box_max", "must not be below box_min");
    s.description = "box";
  }
  return s;
}

// The nodes of the face, or within the box (to 1e-9 cells), in ascending order. Only the
// nodes of the face or of the box's index range (one node wider each way, each then tested) are
// visited: a face of a grid of 10^9 cells costs its own nodes, not the grid's.
template <int Dim>
std::vector<NodeId> select_nodes(const GridGeometry<Dim>& grid, const NodeSelection& s) {
  std::array<int, Dim> lo{}, hi{};
  for (int d = 0; d < Dim; ++d) hi[d] = grid.nodes[d] - 1;
  const double tol = 1e-9 * grid.cell_size;
  auto inside = [&](const std::array<int, Dim>& ijk) {
    if (s.face_axis >= 0) return true;  // the range is the face
    for (int d = 0; d < Dim; ++d) {
      const double x = grid.node_coordinate(d, ijk[d]);
      if (!(x >= s.box_min[d] - tol && x <= s.box_max[d] + tol)) return false;
    }
    return true;
  };
  if (s.face_axis >= 0) {
    lo[s.face_axis] = hi[s.face_axis] = s.face_upper ? grid.nodes[s.face_axis] - 1 : 0;
  } else {
    for (int d = 0; d < Dim; ++d) {
      // clamped to just outside the grid first: no overflow for any box
      const double below = grid.origin[d] - grid.cell_size, above = grid.upper(d) + grid.cell_size;
      const double a = std::isnan(s.box_min[d]) ? below : std::clamp(s.box_min[d], below, above);
      const double b = std::isnan(s.box_max[d]) ? above : std::clamp(s.box_max[d], below, above);
      lo[d] = std::max(0, grid.node_at_or_above(d, a, 1e-9) - 1);
      hi[d] = std::min(grid.nodes[d] - 1, grid.node_at_or_below(d, b, 1e-9) + 1);
      if (lo[d] > hi[d]) return {};
    }
  }
  std::vector<NodeId> nodes;
  std::array<int, Dim> ijk = lo;
  while (true) {  // axis 0 fastest: ascending node ids
    if (inside(ijk)) nodes.push_back(grid.flat(ijk));
    int d = 0;
    for (; d < Dim && ++ijk[d] > hi[d]; ++d) ijk[d] = lo[d];
    if (d == Dim) break;
  }
  return nodes;
}

template std::vector<NodeId> select_nodes(const GridGeometry<2>&, const NodeSelection&);
template std::vector<NodeId> select_nodes(const GridGeometry<3>&, const NodeSelection&);

}  // namespace tsuchi
