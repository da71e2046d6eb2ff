#include "tsuchi/node_set.hpp"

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

template <int Dim>
std::vector<NodeId> select_nodes(const GridGeometry<Dim>& grid, const NodeSelection& s) {
  std::vector<NodeId> nodes;
  const NodeId n = static_cast<NodeId>(grid.node_count());
  const double tol = 1e-9 * grid.cell_size;
  for (NodeId id = 0; id < n; ++id) {
    const auto ijk = grid.multi(id);
    bool keep = true;
    if (s.face_axis >= 0) {
      keep = ijk[s.face_axis] == (s.face_upper ? grid.nodes[s.face_axis] - 1 : 0);
    } else {
      for (int d = 0; d < Dim; ++d) {
        const double x = grid.node_coordinate(d, ijk[d]);
        keep = keep && x >= s.box_min[d] - tol && x <= s.box_max[d] + tol;
      }
    }
    if (keep) nodes.push_back(id);
  }
  return nodes;
}

template std::vector<NodeId> select_nodes(const GridGeometry<2>&, const NodeSelection&);
template std::vector<NodeId> select_nodes(const GridGeometry<3>&, const NodeSelection&);

}  // namespace tsuchi
