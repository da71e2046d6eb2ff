#pragma once
// Two runs' output folders compared as a restart must leave them: series.csv, reactions.csv,
// their -metadata.json sidecars, fields.xdmf and bodies.xdmf byte for byte, and every dataset and
// attribute of every fields_*.h5 bit for bit (the files' bytes differ: HDF5 records object times).
#include <string>
#include <vector>

namespace tsuchi::test {

// What differs between output folders `a` and `b`, one line each; empty when nothing does.
std::vector<std::string> output_differences(const std::string& a, const std::string& b);

}  // namespace tsuchi::test
