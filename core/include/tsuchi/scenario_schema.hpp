#pragma once
// The scenario's own blocks (grid, bodies, contact, stages, time, output and the top level),
// declared with the same Schema builder as the plugins' parameters: the scenario reader
// validates each block against them (unknown keys, types, ranges, defaults, keys given
// together), docs/scenario-reference.md's tables of them are generated from them
// (`tsuchi schema --markdown`), and so is the JSON Schema for editors (`tsuchi schema
// --json-schema`). Checks between values (an extent that is a whole number of cells, a body
// named by a contact) stay with the reader.
#include <string>

#include "tsuchi/schema.hpp"

namespace tsuchi {

class Registry;

// The top level; its blocks are its entries' `nested` schemas.
const Schema& scenario_schema();

// The blocks by their path in the scenario ("grid", "grid.refine", "bodies", "bodies.box",
// "bodies.rigid.drive", "materials", "conditions", ...): the nested schema of that entry.
// Throws std::out_of_range for a path that is none.
const Schema& scenario_block(const std::string& path);

// docs/scenario-reference.md's table of the block at `path` (schema_to_markdown, with the
// nested blocks named as such).
std::string scenario_block_markdown(const std::string& path);

// The paths of every block, in the order the reference documents them.
std::vector<std::string> scenario_block_paths();

// A JSON Schema (draft-07) of the whole scenario with the plugins `registry` has loaded: a
// law's, a shape function's and a condition's parameters by the name in its block.
std::string scenario_json_schema(const Registry& registry);

}  // namespace tsuchi
