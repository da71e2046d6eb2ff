#include "output_compare.hpp"

#include <hdf5.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tsuchi::test {

namespace fs = std::filesystem;

namespace {

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every dataset and attribute of the file's root group, as raw bytes by name.
std::vector<std::pair<std::string, std::string>> objects_of(const fs::path& file) {
  std::vector<std::pair<std::string, std::string>> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return {{"(unreadable)", ""}};
  auto bytes_of = [](hid_t type, hssize_t n, auto read) {
    std::string data(static_cast<std::size_t>(n) * H5Tget_size(type), '\0');
    if (n > 0) read(data.data());
    return data;
  };
  hsize_t count = 0;
  H5Gget_num_objs(f, &count);
  for (hsize_t k = 0; k < count; ++k) {
    char name[256];
    H5Lget_name_by_idx(f, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
    const hid_t set = H5Dopen2(f, name, H5P_DEFAULT);
    const hid_t type = H5Dget_type(set);
    const hid_t space = H5Dget_space(set);
    out.emplace_back(name, bytes_of(type, H5Sget_simple_extent_npoints(space), [&](char* d) {
                       H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, d);
                     }));
    H5Sclose(space);
    H5Tclose(type);
    H5Dclose(set);
  }
  const hid_t root = H5Gopen2(f, "/", H5P_DEFAULT);  // the file's attributes (time, step)
  const int attributes = H5Aget_num_attrs(root);
  for (int k = 0; k < attributes; ++k) {
    const hid_t a = H5Aopen_idx(root, static_cast<unsigned>(k));
    char name[256];
    H5Aget_name(a, sizeof name, name);
    const hid_t type = H5Aget_type(a);
    if (H5Tis_variable_str(type) > 0) {  // the text, not the pointer HDF5 hands back
      char* text = nullptr;
      const hid_t memory = H5Tcopy(H5T_C_S1);
      H5Tset_size(memory, H5T_VARIABLE);
      H5Tset_cset(memory, H5Tget_cset(type));
      H5Aread(a, memory, &text);
      out.emplace_back(std::string("@") + name, text ? text : "");
      H5free_memory(text);
      H5Tclose(memory);
    } else {
      out.emplace_back(std::string("@") + name,
                       bytes_of(type, 1, [&](char* d) { H5Aread(a, type, d); }));
    }
    H5Tclose(type);
    H5Aclose(a);
  }
  H5Gclose(root);
  H5Fclose(f);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> field_files(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.starts_with("fields_") && n.ends_with(".h5")) names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

std::vector<std::string> output_differences(const std::string& a, const std::string& b) {
  std::vector<std::string> found;
  for (const char* name : {"series.csv", "reactions.csv", "series.csv-metadata.json",
                           "reactions.csv-metadata.json", "fields.xdmf", "bodies.xdmf"}) {
    const bool in_a = fs::exists(fs::path(a) / name), in_b = fs::exists(fs::path(b) / name);
    if (in_a != in_b)
      found.push_back(std::string(name) + " is in only one of the folders");
    else if (in_a && contents(fs::path(a) / name) != contents(fs::path(b) / name))
      found.push_back(std::string(name) + " differs");
  }
  const std::vector<std::string> files = field_files(a);
  if (files != field_files(b))
    found.push_back("the folders hold " + std::to_string(files.size()) + " and " +
                    std::to_string(field_files(b).size()) + " fields_*.h5 files");
  for (const std::string& f : files) {
    if (!fs::exists(fs::path(b) / f)) continue;
    const auto x = objects_of(fs::path(a) / f), y = objects_of(fs::path(b) / f);
    for (const auto& object : x) {  // (clang 14 captures no structured binding)
      const auto other =
          std::find_if(y.begin(), y.end(), [&](const auto& o) { return o.first == object.first; });
      if (other == y.end())
        found.push_back(f + ": " + object.first + " is missing from the second");
      else if (other->second != object.second)
        found.push_back(f + ": " + object.first + " differs");
    }
    if (x.size() != y.size()) found.push_back(f + ": the files hold different datasets");
  }
  return found;
}

}  // namespace tsuchi::test
