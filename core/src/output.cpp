#include "tsuchi/output.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>
#include <tuple>
#include <type_traits>

#include "hdf5_file.hpp"
#include "tsuchi/checkpoint.hpp"
#include "tsuchi/error.hpp"
#include "tsuchi/rigid_body.hpp"
#include "tsuchi/schema.hpp"

namespace tsuchi {

namespace fs = std::filesystem;
using detail::create_exclusive;
using detail::H5File;
using detail::rename_into_place;

namespace {

// The files a run writes into its output folder, and their temporary names.
bool is_run_output(std::string name) {
  if (name.ends_with(".tmp")) name.resize(name.size() - 4);
  if (name == "series.csv" || name == "reactions.csv" || name == "series.csv-metadata.json" ||
      name == "reactions.csv-metadata.json" || name == "fields.xdmf" || name == "bodies.xdmf" ||
      name == "grid.xdmf")
    return true;
  return name.size() > 10 && (name.starts_with("fields_") || name.starts_with("checkpoint_")) &&
         name.ends_with(".h5");
}

}  // namespace

std::string column_name(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if ((u & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte: its character has its '_'
    const bool keep =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    out += keep ? c : '_';
  }
  return out;
}

std::string csv_metadata(const std::string& csv_file, const std::string& title,
                         const std::vector<CsvColumn>& columns) {
  std::ostringstream j;
  j << "{\n \"@context\": \"http://www.w3.org/ns/csvw\",\n \"url\": \"" << json_escape(csv_file)
    << "\",\n \"dc:title\": \"" << json_escape(title)
    << "\",\n \"dialect\": {\"header\": true},\n \"tableSchema\": {\n  \"null\": [\"nan\", "
       "\"-nan\"],\n  \"columns\": [";
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const CsvColumn& c = columns[k];
    j << (k ? "," : "") << "\n   {\"name\": \"" << json_escape(c.name) << "\", \"titles\": \""
      << json_escape(c.name) << "\", \"datatype\": \"" << json_escape(c.datatype)
      << "\", \"schema:unitText\": \"" << json_escape(c.unit) << "\", \"dc:description\": \""
      << json_escape(c.description) << "\"}";
  }
  j << "\n  ]\n }\n}\n";
  return j.str();
}

template <int Dim>
std::vector<CsvColumn> reaction_columns(const std::vector<ConditionEntry<Dim>>& conditions,
                                        std::size_t* clash) {
  std::vector<CsvColumn> columns;
  std::map<std::string, std::size_t> owner;  // the condition of each column, by name
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    const ConditionEntry<Dim>& entry = conditions[c];
    const std::vector<std::string> names = entry->reaction_names();
    const std::vector<std::string> units = entry->reaction_units();
    const std::size_t forces = entry->force_count();
    const std::string what =
        std::string("condition '") + entry.name + "' (" + to_string(entry->kind()) + ")";
    if (clash) *clash = c;
    if (units.size() != names.size())
      throw InputError(what + " gives " + std::to_string(names.size()) + " reaction names and " +
                       std::to_string(units.size()) +
                       " units: its plugin must give one unit a name (reaction_units)");
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k].empty() || column_name(names[k]) != names[k])
        throw InputError(what + " reports a value named '" + names[k] +
                         "': its plugin must name its values with ASCII letters, digits and '_'");
      CsvColumn column{column_name(entry.name) + "_" + names[k], units[k],
                       names[k] + " of " + what +
                           (k < forces ? ": the mean over the interval since the previous row"
                                       : ": at the row's time")};
      const auto [at, added] = owner.emplace(column.name, c);
      if (!added)
        throw InputError(what + " and condition '" + conditions[at->second].name +
                         "' both give the reactions.csv column '" + column.name +
                         "' (<condition>_<value>, every character of the name but a letter, "
                         "digit or '_' written as '_'): rename one");
      columns.push_back(std::move(column));
    }
  }
  return columns;
}

// The conditions with a work_<name> column in series.csv (the energy ledger).
static bool books_work(ConditionKind kind) {
  return kind == ConditionKind::load || kind == ConditionKind::constraint ||
         kind == ConditionKind::rigid_body;
}

template <int Dim>
std::vector<CsvColumn> work_columns(const std::vector<ConditionEntry<Dim>>& conditions,
                                    std::size_t* clash) {
  std::vector<CsvColumn> columns;
  std::map<std::string, std::size_t> owner;
  const char* unit = Dim == 2 ? "J/m" : "J";
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    const ConditionEntry<Dim>& entry = conditions[c];
    if (!books_work(entry->kind())) continue;
    CsvColumn column{"work_" + column_name(entry.name), unit,
                     entry->kind() == ConditionKind::rigid_body
                         ? "work done on rigid body '" + entry.name +
                               "' by its drive (held degrees of freedom) and its applied force "
                               "and moment since the start"
                         : "work done on the grid by condition '" + entry.name +
                               "' since the start (its forces, or its rows' reactions)",
                     "double"};
    const auto [at, added] = owner.emplace(column.name, c);
    if (!added) {
      if (clash) *clash = c;
      throw InputError("condition '" + entry.name + "' and condition '" +
                       conditions[at->second].name + "' both give the series.csv column '" +
                       column.name +
                       "' (work_<condition>, every character of the name but a letter, digit "
                       "or '_' written as '_'): rename one");
    }
    columns.push_back(std::move(column));
  }
  return columns;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  const int fd = create_exclusive(tmp, [&] {
    return ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  });
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw RunError("writing " + tmp + " failed: " + why + " (disk full?)");
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0)
    throw RunError("writing " + tmp + " failed: " + std::strerror(errno) + " (disk full?)");
  rename_into_place(tmp, path);
}

void prepare_output_directory(const std::string& directory, bool overwrite) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) throw InputError("cannot create output directory " + directory + ": " + ec.message());
  if (!fs::is_directory(directory, ec))
    throw InputError("the output directory " + directory +
                     " is a file, not a folder; give another --out DIR");
  std::vector<fs::path> found;
  std::size_t fields = 0, temporary = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(directory, ec)) {
    const std::string name = e.path().filename().string();
    if (!is_run_output(name)) continue;
    found.push_back(e.path());
    fields += name.starts_with("fields_");
    temporary += name.ends_with(".tmp");
  }
  if (ec) throw InputError("cannot list the output directory " + directory + ": " + ec.message());
  if (found.empty()) return;
  if (!overwrite)
    throw InputError("the output directory " + directory + " already holds a run's output (" +
                     std::to_string(found.size()) + " files: " + std::to_string(fields) +
                     " fields_*.h5, " + std::to_string(temporary) +
                     " *.tmp of a stopped run); give --overwrite to replace them, or another "
                     "--out DIR");
  for (const fs::path& p : found) {
    fs::remove(p, ec);  // a link is removed itself, never what it points to
    if (ec)
      throw InputError("cannot remove " + p.string() +
                       " from the output directory: " + ec.message());
  }
}

template <int Dim>
GlobalQuantities<Dim> global_quantities(const Particles<Dim>& P) {
  GlobalQuantities<Dim> q;
  for (Index p = 0; p < P.count; ++p) {
    double v2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      const double v = P.velocity[p * Dim + d];
      v2 += v * v;
      q.momentum[d] += P.mass[p] * v;
    }
    q.kinetic_energy += 0.5 * P.mass[p] * v2;
    q.internal_energy += P.internal_energy[p];
    q.mass += P.mass[p];
  }
  return q;
}

namespace {

// `text` for an XML attribute value: &, <, >, " escaped, control characters dropped (a
// scenario's title is free text).
std::string xml_text(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t') continue;
    out += c == '&'   ? std::string("&amp;")
           : c == '<' ? "&lt;"
           : c == '>' ? "&gt;"
           : c == '"' ? "&quot;"
                      : std::string(1, c);
  }
  return out;
}

// What every output file says of itself: units, signs, strain measure, plane strain.
template <int Dim>
std::string conventions() {
  return std::string(
             "SI units; stress tension-positive; strains are tensor components (eps_xy, not "
             "gamma_xy = 2 eps_xy); stress and strain tensors in VTK's symmetric order xx, yy, "
             "zz, xy, yz, xz; deformation_gradient row-major F_ij") +
         (Dim == 2 ? "; 2-D plane strain: mass, volume, energy and forces per metre of "
                     "thickness; the zz components of stress and strain are the out-of-plane "
                     "ones (strain_zz 0), F_zz = 1, the other z components 0"
                   : "");
}

std::string csv_number(double v) {
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

// One CSV line of `row` appended to `text`; its second value, the step, as an integer.
template <int Dim>
std::vector<CsvColumn> series_columns();  // series.csv's fixed columns (below)

// CSV rows written under the columns `saved`, laid out again under `columns` by name (a
// restart whose model has conditions added or removed); a column the rows lack reads `fill`.
std::string relaid_rows(const std::string& text, const std::vector<std::string>& saved,
                        const std::vector<std::string>& columns, const std::string& fill,
                        const std::string& checkpoint, const std::string& what) {
  if (saved == columns) return text;
  std::vector<int> from(columns.size(), -1);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const auto at = std::find(saved.begin(), saved.end(), columns[c]);
    if (at != saved.end()) from[c] = static_cast<int>(at - saved.begin());
  }
  std::istringstream rows(text);
  std::string row, rebuilt;
  while (std::getline(rows, row)) {
    std::vector<std::string> cells;
    std::istringstream items(row);
    for (std::string cell; std::getline(items, cell, ',');) cells.push_back(cell);
    if (cells.size() != saved.size())
      throw InputError("cannot restart from " + checkpoint + ": its " + what + " rows are damaged");
    for (std::size_t c = 0; c < columns.size(); ++c)
      rebuilt += (c ? "," : "") + (from[c] >= 0 ? cells[from[c]] : fill);
    rebuilt += '\n';
  }
  return rebuilt;
}

void append_csv_row(std::string& text, const std::vector<double>& row) {
  for (std::size_t k = 0; k < row.size(); ++k) {
    if (k) text += ',';
    text += k == 1 ? std::to_string(static_cast<long long>(row[k])) : csv_number(row[k]);
  }
  text += '\n';
}
}  // namespace

template <int Dim>
OutputWriter<Dim>::OutputWriter(std::string directory, const Solver<Dim>& solver, bool overwrite,
                                bool continuing)
    : directory_(std::move(directory)) {
  if (continuing) {
    std::error_code ec;
    fs::create_directories(directory_, ec);
    if (ec) throw InputError("cannot create output directory " + directory_ + ": " + ec.message());
  } else {
    prepare_output_directory(directory_, overwrite);
  }
  for (std::size_t m = 0; m < solver.materials.size(); ++m)
    for (const auto& v : solver.materials[m].law->state_variables()) {
      const auto at = std::find(state_names_.begin(), state_names_.end(), v.name);
      if (at == state_names_.end()) {
        state_names_.push_back(v.name);
        state_units_.push_back(v.unit);
      } else if (state_units_[at - state_names_.begin()].empty()) {
        state_units_[at - state_names_.begin()] = v.unit;
      }
    }
  const char* energy_unit = Dim == 2 ? "J/m" : "J";
  ledger_meta_ = work_columns(solver.conditions);
  for (std::size_t c = 0; c < solver.conditions.size(); ++c) {
    if (books_work(solver.conditions[c]->kind())) work_conditions_.push_back(c);
  }
  contact_column_ = solver.particles.field_count() > 1;
  if (contact_column_)
    ledger_meta_.push_back({"contact_work", energy_unit,
                            "work of the impulses the contacts between bodies gave their fields "
                            "since the start (friction and impact)",
                            "double"});
  ledger_meta_.push_back({"strain_energy", energy_unit,
                          "elastic energy stored in the particles, from their laws (nan where a "
                          "law cannot say)",
                          "double"});
  ledger_meta_.push_back({"plastic_dissipation", energy_unit,
                          "internal_energy less the change of strain_energy since the start",
                          "double"});
  ledger_meta_.push_back(
      {"energy_balance_error", energy_unit,
       "total_energy - its start - the work of the conditions and contacts (the transfers' and "
       "the time integration's share: docs/theory.md, Energy ledger)",
       "double"});
  reaction_meta_ = reaction_columns(solver.conditions);
  for (const CsvColumn& c : reaction_meta_) reaction_columns_.push_back(c.name);
  for (std::size_t c = 0; c < solver.conditions.size(); ++c) {
    const auto names = solver.conditions[c]->reaction_names();
    reaction_counts_.push_back({names.size(), solver.conditions[c]->force_count()});
  }
  reaction_impulse_.assign(reaction_columns_.size(), 0.0);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by exceptions
}

template <int Dim>
void OutputWriter<Dim>::save_checkpoint(CheckpointWriter& w) const {
  w.put_text("output/directory", directory_);
  w.put_text("output/series", series_text_);
  w.put_text("output/reactions", reactions_text_);
  w.put_text("output/xdmf_grids", xdmf_grids_);
  w.put_text("output/grid_xdmf", grid_xdmf_);
  w.put_texts("output/rigid_grids", outline_grids_);
  w.put_texts("output/rigid_names", outline_names_);
  w.put_text("output/units", units_);
  std::vector<std::string> files;
  std::vector<double> numbers;  // time, step, count per snapshot
  for (const Snapshot& s : snapshots_) {
    files.push_back(s.file);
    numbers.insert(numbers.end(),
                   {s.time, static_cast<double>(s.step), static_cast<double>(s.count)});
  }
  w.put_texts("output/snapshot_files", files);
  w.put("output/snapshots", numbers);
  std::vector<std::string> series_names;
  for (const CsvColumn& c : series_columns<Dim>()) series_names.push_back(c.name);
  for (const CsvColumn& c : ledger_meta_) series_names.push_back(c.name);
  w.put_texts("output/series_columns", series_names);
  w.put_texts("output/reaction_columns", reaction_columns_);
  w.put("output/reaction_impulse", reaction_impulse_);
  w.put("output/reaction_time", reaction_time_);
}

template <int Dim>
void OutputWriter<Dim>::restore_checkpoint(const CheckpointReader& r,
                                           const std::string& from_directory) {
  series_text_ = r.text("output/series");
  // reactions.csv by column name: a column of a condition the restart added (with a later
  // stage) reads nan in the rows before it, one it removed is left out
  const std::vector<std::string> saved_columns = r.texts("output/reaction_columns");
  const std::vector<double> saved_impulse = r.doubles("output/reaction_impulse");
  if (saved_impulse.size() != saved_columns.size())
    throw InputError("cannot restart from " + r.path() + ": its output state is damaged");
  std::vector<int> saved_column(reaction_columns_.size(), -1);
  for (std::size_t c = 0; c < reaction_columns_.size(); ++c) {
    auto at = std::find(saved_columns.begin(), saved_columns.end(), reaction_columns_[c]);
    if (at != saved_columns.end()) saved_column[c] = static_cast<int>(at - saved_columns.begin());
    reaction_impulse_[c] = saved_column[c] >= 0 ? saved_impulse[saved_column[c]] : 0.0;
  }
  auto with_time = [](std::vector<std::string> names) {
    names.insert(names.begin(), {"time", "step"});
    return names;
  };
  reactions_text_ = relaid_rows(r.text("output/reactions"), with_time(saved_columns),
                                with_time(reaction_columns_), "nan", r.path(), "reactions");
  // series.csv by column name too: the work of a condition the restart added is 0 before it
  std::vector<std::string> series_names;
  for (const CsvColumn& c : series_columns<Dim>()) series_names.push_back(c.name);
  for (const CsvColumn& c : ledger_meta_) series_names.push_back(c.name);
  series_text_ = relaid_rows(series_text_, r.texts("output/series_columns"), series_names, "0",
                             r.path(), "series");
  xdmf_grids_ = r.text("output/xdmf_grids");
  grid_xdmf_ = r.text("output/grid_xdmf");
  outline_grids_ = r.texts("output/rigid_grids");
  outline_names_ = r.texts("output/rigid_names");
  units_ = r.text("output/units");
  const std::vector<std::string> files = r.texts("output/snapshot_files");
  const std::vector<double> numbers = r.doubles("output/snapshots");
  if (numbers.size() != 3 * files.size())
    throw InputError("cannot restart from " + r.path() + ": its output state is damaged");
  snapshots_.clear();
  for (std::size_t k = 0; k < files.size(); ++k)
    snapshots_.push_back({files[k], numbers[3 * k], static_cast<Index>(numbers[3 * k + 1]),
                          static_cast<Index>(numbers[3 * k + 2])});
  reaction_time_ = r.number("output/reaction_time");
  std::error_code ec;
  const bool elsewhere = !fs::equivalent(from_directory, directory_, ec);
  for (const Snapshot& s : snapshots_) {
    if (!elsewhere) break;
    const fs::path from = fs::path(from_directory) / s.file;
    fs::copy_file(from, fs::path(directory_) / s.file, fs::copy_options::overwrite_existing, ec);
    if (ec)
      throw InputError("cannot copy " + from.string() + " into " + directory_ +
                       " (the fields written before the checkpoint): " + ec.message());
  }
  // the fields written after the checkpoint: the run writes them again
  for (std::size_t k = snapshots_.size();; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "fields_%06lld.h5", static_cast<long long>(k));
    const fs::path later = fs::path(directory_) / name;
    if (!fs::exists(later, ec)) break;
    fs::remove(later, ec);
  }
  // the files as they were at the checkpoint: its rows, its snapshots
  if (outline_grids_.size() != outline_names_.size())
    throw InputError("cannot restart from " + r.path() + ": its output state is damaged");
  if (!snapshots_.empty()) write_xdmf();
  flush_series();
}

template <int Dim>
void OutputWriter<Dim>::write_fields(const Solver<Dim>& solver) {
  const auto start = std::chrono::steady_clock::now();
  const Particles<Dim>& P = solver.particles;
  const Index n = P.count;
  char name[64];
  std::snprintf(name, sizeof name, "fields_%06lld.h5", static_cast<long long>(snapshots_.size()));
  const std::string path = (fs::path(directory_) / name).string();
  {
    H5File file(path + ".tmp");
    file.attribute("time", solver.time);
    file.attribute("step", static_cast<double>(solver.step));
    file.attribute("dimension", static_cast<double>(Dim));
    file.attribute("", "scenario", title_);
    file.attribute("", "conventions", conventions<Dim>());
    fields_.clear();
    // One dataset a field, with its unit as the attribute "units"; the XDMF entry lists them.
    auto put = [&](const std::string& dataset, const char* kind, int columns, const auto* data,
                   const std::string& unit) {
      file.write(dataset, data, n, columns);
      file.attribute(dataset, "units", unit);
      fields_.push_back(
          {dataset, kind, columns, std::is_integral_v<std::remove_cvref_t<decltype(*data)>>, unit});
    };
    const bool plane = Dim == 2;  // per metre of thickness
    std::vector<double> buffer(n * 9, 0.0);
    auto padded = [&](const std::vector<double>& v, const char* dataset, const char* unit) {
      for (Index p = 0; p < n; ++p)
        for (int d = 0; d < 3; ++d) buffer[p * 3 + d] = d < Dim ? v[p * Dim + d] : 0.0;
      put(dataset, "Vector", 3, buffer.data(), unit);
    };
    padded(P.position, "position", "m");
    padded(P.reference_position, "reference_position", "m");
    padded(P.velocity, "velocity", "m/s");
    padded(P.current_half_width(), "half_width", "m");
    put("mass", "Scalar", 1, P.mass.data(), plane ? "kg/m" : "kg");
    put("volume", "Scalar", 1, P.volume.data(), plane ? "m^2" : "m^3");
    for (Index p = 0; p < n; ++p) buffer[p] = P.density(p);
    put("density", "Scalar", 1, buffer.data(), "kg/m^3");
    put("internal_energy", "Scalar", 1, P.internal_energy.data(), plane ? "J/m" : "J");
    put("material", "Scalar", 1, P.material.data(), "1");
    if (static_cast<Index>(P.id.size()) == n) put("id", "Scalar", 1, P.id.data(), "1");
    // F as a 3 x 3 tensor (row-major; F_zz = 1 in plane strain)
    for (Index p = 0; p < n; ++p)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          buffer[p * 9 + i * 3 + j] = i < Dim && j < Dim
                                          ? P.deformation_gradient[p * Dim * Dim + i * Dim + j]
                                          : (i == j ? 1.0 : 0.0);
    put("deformation_gradient", "Tensor", 9, buffer.data(), "1");
    // stress and strain as symmetric tensors in VTK's order, XX, YY, ZZ, XY, YZ, XZ: ParaView's
    // XDMF readers pass a Tensor6 on unchanged, and its filters read it so
    constexpr int kTensor6[6] = {XX, YY, ZZ, XY, YZ, XZ};
    for (const auto& [values, dataset, unit] :
         {std::tuple{&P.stress, "stress", "Pa"}, std::tuple{&P.strain, "strain", "1"}}) {
      for (Index p = 0; p < n; ++p)
        for (int k = 0; k < 6; ++k) buffer[p * 6 + k] = (*values)[p * kVoigt + kTensor6[k]];
      put(dataset, "Tensor6", 6, buffer.data(), unit);
    }
    for (Index p = 0; p < n; ++p) {
      const double* s = &P.stress[p * kVoigt];
      buffer[p] = -(s[XX] + s[YY] + s[ZZ]) / 3.0;
    }
    put("pressure", "Scalar", 1, buffer.data(), "Pa");
    for (std::size_t v = 0; v < state_names_.size(); ++v) {
      const std::string& var = state_names_[v];
      std::fill(buffer.begin(), buffer.begin() + n, NAN);  // NaN where the material lacks it
      for (std::size_t m = 0; m < P.materials.size(); ++m) {
        const auto vars = solver.materials[m].law->state_variables();
        for (std::size_t k = 0; k < vars.size(); ++k) {
          if (vars[k].name != var) continue;
          const MaterialRange& r = P.materials[m];
          for (Index q = r.begin; q < r.end; ++q)
            buffer[q] = P.state[r.state_offset + (q - r.begin) * r.state_count + k];
        }
      }
      put("state_" + var, "Scalar", 1, buffer.data(), state_units_[v]);
    }
    // the particles as one vertex cell each (XDMF readers build the cells from this list)
    std::vector<std::int32_t> vertices(n);
    for (Index p = 0; p < n; ++p) vertices[p] = static_cast<std::int32_t>(p);
    file.write("connectivity", vertices.data(), n);
    outlines_.clear();
    for (const ConditionEntry<Dim>& c : solver.conditions) {
      OutlineSnapshot o;
      std::vector<double> points;
      std::vector<std::int32_t> cells;
      c->outline(points, cells, o.corners);
      if (o.corners == 0 || cells.empty()) continue;  // a condition with no shape
      o.name = (c->kind() == ConditionKind::rigid_body ? "rigid body " : "rigid wall ") + c.name;
      o.points = static_cast<Index>(points.size() / 3);
      o.cells = static_cast<Index>(cells.size()) / o.corners;
      // by number (a name may hold '/', HDF5's path separator), zero-padded so that the
      // datasets sort in the order bodies.xdmf lists them
      char number[16];
      std::snprintf(number, sizeof number, "%03zu", outlines_.size());
      o.dataset = std::string("outline_") + number;
      file.write(o.dataset + "_points", points.data(), o.points, 3);
      file.write(o.dataset + "_cells", cells.data(), o.cells, o.corners);
      outlines_.push_back(o);
    }
    if (grid_output_) write_grid(file, solver, name);
    file.close();
  }
  rename_into_place(path + ".tmp", path);
  snapshots_.push_back({name, solver.time, solver.step, n});

  // XDMF index over every snapshot written so far: this one's entry formatted and kept.
  {
    const Snapshot& s = snapshots_.back();
    std::ostringstream x;
    auto item = [&](const std::string& dataset, int columns, const char* type = "Float",
                    int precision = 8) {
      std::ostringstream d;
      d << "<DataItem Dimensions=\"" << s.count
        << (columns > 1 ? " " + std::to_string(columns) : "") << "\" NumberType=\"" << type
        << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << s.file << ":/" << dataset
        << "</DataItem>";
      return d.str();
    };
    x << "   <Grid Name=\"step " << s.step << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << std::setprecision(17) << s.time << "\"/>\n"
      << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << s.count
      << "\" NodesPerElement=\"1\">" << item("connectivity", 1, "Int", 4) << "</Topology>\n"
      << "    <Geometry GeometryType=\"XYZ\">" << item("position", 3) << "</Geometry>\n";
    units_.clear();  // "name: unit; ..." of the particles' arrays
    for (const FieldEntry& f : fields_)
      units_ += (units_.empty() ? "" : "; ") + f.name + ": " + (f.unit.empty() ? "?" : f.unit);
    for (const FieldEntry& f : fields_) {
      if (f.name == "position") continue;
      x << "    <Attribute Name=\"" << f.name << "\" AttributeType=\"" << f.kind
        << "\" Center=\"Node\">"
        << item(f.name, f.columns, f.integer ? "Int" : "Float", f.integer ? 4 : 8)
        << "</Attribute>\n";
    }
    x << "   </Grid>\n";
    xdmf_grids_ += x.str();
    // each outline (a rigid body's, a wall's), a collection of its own
    outline_grids_.resize(outlines_.size());
    outline_names_.resize(outlines_.size());
    for (std::size_t b = 0; b < outlines_.size(); ++b) {
      const OutlineSnapshot& o = outlines_[b];
      outline_names_[b] = o.name;
      const char* topology = Dim == 2         ? (o.corners == 2 ? "Polyline" : "Polygon")
                             : o.corners == 8 ? "Hexahedron"
                                              : "Quadrilateral";
      std::ostringstream g;
      g << "   <Grid Name=\"step " << s.step << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << std::setprecision(17) << s.time << "\"/>\n"
        << "    <Topology TopologyType=\"" << topology << "\" NumberOfElements=\"" << o.cells
        << "\" NodesPerElement=\"" << o.corners << "\"><DataItem Dimensions=\"" << o.cells << " "
        << o.corners << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << s.file << ":/"
        << o.dataset << "_cells</DataItem></Topology>\n"
        << "    <Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"" << o.points
        << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << s.file << ":/"
        << o.dataset << "_points</DataItem></Geometry>\n"
        << "   </Grid>\n";
      outline_grids_[b] += g.str();
    }
  }
  write_xdmf();
  flush_series();
  seconds_writing_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The background grid as a rectilinear grid: node coordinates per axis (grid_x, grid_y(,
// grid_z)) and per node, x fastest as XDMF's RectMesh orders them, the nodal mass (all velocity
// fields together), velocity and force (3 columns, z = 0 in 2-D) as the last step left them.
template <int Dim>
template <class File>
void OutputWriter<Dim>::write_grid(File& file, const Solver<Dim>& solver,
                                   const std::string& h5_name) {
  const Grid<Dim>& grid = solver.grid;
  const GridGeometry<Dim>& g = grid.geometry;
  const Index nodes = g.node_count();
  const bool plane = Dim == 2;
  for (int d = 0; d < Dim; ++d) {
    std::vector<double> x(static_cast<std::size_t>(g.nodes[d]));
    for (int i = 0; i < g.nodes[d]; ++i) x[i] = g.node_coordinate(d, i);
    const std::string dataset = std::string("grid_") + "xyz"[d];
    file.write(dataset, x.data(), g.nodes[d]);
    file.attribute(dataset, "units", std::string("m"));
  }
  const bool filled = static_cast<Index>(grid.mass.size()) == nodes;  // not before a step
  std::vector<double> mass(nodes, 0.0), buffer(nodes * 3, 0.0);
  if (filled) std::copy(grid.mass.begin(), grid.mass.end(), mass.begin());
  file.write("grid_mass", mass.data(), nodes);
  file.attribute("grid_mass", "units", std::string(plane ? "kg/m" : "kg"));
  auto vectors = [&](const std::vector<double>& v, const char* dataset, const char* unit) {
    std::fill(buffer.begin(), buffer.end(), 0.0);
    if (filled && static_cast<Index>(v.size()) == nodes * Dim)
      for (Index i = 0; i < nodes; ++i)
        for (int d = 0; d < Dim; ++d) buffer[i * 3 + d] = v[i * Dim + d];
    file.write(dataset, buffer.data(), nodes, 3);
    file.attribute(dataset, "units", std::string(unit));
  };
  vectors(grid.velocity, "grid_velocity", "m/s");
  vectors(grid.force, "grid_force", plane ? "N/m" : "N");

  std::string shape;  // XDMF's order: slowest first
  for (int d = Dim - 1; d >= 0; --d) shape += std::to_string(g.nodes[d]) + (d ? " " : "");
  std::ostringstream x;
  auto item = [&](const std::string& dims, const char* dataset) {
    return "<DataItem Dimensions=\"" + dims +
           "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + h5_name + ":/" + dataset +
           "</DataItem>";
  };
  x << "   <Grid Name=\"step " << solver.step << "\" GridType=\"Uniform\">\n"
    << "    <Time Value=\"" << std::setprecision(17) << solver.time << "\"/>\n"
    << "    <Topology TopologyType=\"" << Dim << "DRectMesh\" Dimensions=\"" << shape << "\"/>\n"
    << "    <Geometry GeometryType=\"" << (Dim == 2 ? "VXVY" : "VXVYVZ") << "\">";
  for (int d = 0; d < Dim; ++d)
    x << item(std::to_string(g.nodes[d]), (std::string("grid_") + "xyz"[d]).c_str());
  x << "</Geometry>\n"
    << "    <Attribute Name=\"nodal_mass\" AttributeType=\"Scalar\" Center=\"Node\">"
    << item(std::to_string(nodes), "grid_mass") << "</Attribute>\n"
    << "    <Attribute Name=\"nodal_velocity\" AttributeType=\"Vector\" Center=\"Node\">"
    << item(std::to_string(nodes) + " 3", "grid_velocity") << "</Attribute>\n"
    << "    <Attribute Name=\"nodal_force\" AttributeType=\"Vector\" Center=\"Node\">"
    << item(std::to_string(nodes) + " 3", "grid_force") << "</Attribute>\n"
    << "   </Grid>\n";
  grid_xdmf_ += x.str();
}

template <int Dim>
void OutputWriter<Dim>::write_xdmf() const {
  // fields.xdmf: the particles alone (ParaView's default reader merges every grid of a file into
  // one dataset, and meshio reads one collection); bodies.xdmf: each rigid body's and wall's
  // outline.
  auto head_with = [&](const std::string& units) {
    std::string head = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n";
    for (const auto& [name, value] : {std::pair<std::string, std::string>{"scenario", title_},
                                      {"dimension", std::to_string(Dim)},
                                      {"conventions", conventions<Dim>()},
                                      {"units", units}})
      head += "  <Information Name=\"" + name + "\" Value=\"" + xml_text(value) + "\"/>\n";
    return head;
  };
  const std::string head = head_with(units_);
  const std::string tail = " </Domain>\n</Xdmf>\n";
  write_file_atomically(
      (fs::path(directory_) / "fields.xdmf").string(),
      head + "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n" +
          xdmf_grids_ + "  </Grid>\n" + tail);
  if (!grid_xdmf_.empty())
    write_file_atomically(
        (fs::path(directory_) / "grid.xdmf").string(),
        head_with(Dim == 2 ? "nodal_mass: kg/m; nodal_velocity: m/s; nodal_force: N/m"
                           : "nodal_mass: kg; nodal_velocity: m/s; nodal_force: N") +
            "  <Grid Name=\"grid\" GridType=\"Collection\" CollectionType=\"Temporal\">\n" +
            grid_xdmf_ + "  </Grid>\n" + tail);
  if (outline_grids_.empty()) return;
  std::string bodies = head;
  for (std::size_t b = 0; b < outline_grids_.size(); ++b)
    bodies += "  <Grid Name=\"" + xml_text(outline_names_[b]) +
              "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n" + outline_grids_[b] +
              "  </Grid>\n";
  write_file_atomically((fs::path(directory_) / "bodies.xdmf").string(), bodies + tail);
}

template <int Dim>
void OutputWriter<Dim>::record_series(const Solver<Dim>& solver, double dt) {
  const auto start = std::chrono::steady_clock::now();
  const GlobalQuantities<Dim> q = global_quantities(solver.particles);
  std::vector<double> row{
      solver.time,       static_cast<double>(solver.step),     dt,    q.kinetic_energy,
      q.internal_energy, q.kinetic_energy + q.internal_energy, q.mass};
  for (int d = 0; d < Dim; ++d) row.push_back(q.momentum[d]);
  row.push_back(solver.stage());
  double work = 0.0;  // the energy ledger
  for (const std::size_t c : work_conditions_) {
    const std::vector<double>& done = solver.condition_work();  // empty before initialize()
    row.push_back(c < done.size() ? done[c] : 0.0);
    work += row.back();
  }
  if (contact_column_) row.push_back(solver.contact_work());
  work += solver.contact_work();
  const double strain = solver.strain_energy();
  row.push_back(strain);
  row.push_back(q.internal_energy - (strain - solver.start_strain_energy()));
  row.push_back(q.kinetic_energy + q.internal_energy + solver.removed_energy() -
                solver.start_energy() - work);
  append_csv_row(series_text_, row);
  if (!reaction_columns_.empty()) {
    std::vector<double> r{solver.time, static_cast<double>(solver.step)};
    std::size_t column = 0;
    for (std::size_t i = 0; i < solver.conditions.size(); ++i) {
      const double* values = solver.conditions[i]->reactions();
      const auto [count, forces] = reaction_counts_[i];
      for (std::size_t k = 0; k < count; ++k, ++column) {
        const bool mean = k < forces && reaction_time_ > 0.0 && values;
        r.push_back(mean ? reaction_impulse_[column] / reaction_time_ : values ? values[k] : NAN);
      }
    }
    append_csv_row(reactions_text_, r);
    reaction_impulse_.assign(reaction_columns_.size(), 0.0);
    reaction_time_ = 0.0;
  }
  seconds_writing_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

template <int Dim>
void OutputWriter<Dim>::accumulate_reactions(const Solver<Dim>& solver, double dt) {
  if (reaction_columns_.empty()) return;
  std::size_t column = 0;
  for (std::size_t i = 0; i < solver.conditions.size(); ++i) {
    const double* values = solver.conditions[i]->reactions();
    const auto [count, forces] = reaction_counts_[i];
    const bool active = solver.condition_active(i);  // an inactive one applies no force
    for (std::size_t k = 0; k < count; ++k, ++column)
      if (k < forces && values && active) reaction_impulse_[column] += values[k] * dt;
  }
  reaction_time_ += dt;
}

namespace {

// The columns of series.csv (the order of record_series' rows).
template <int Dim>
std::vector<CsvColumn> series_columns() {
  const bool plane = Dim == 2;  // per metre of thickness
  std::vector<CsvColumn> c{
      {"time", "s", "simulated time", "double"},
      {"step", "1", "steps done", "integer"},
      {"dt", "s", "the last step's time step", "double"},
      {"kinetic_energy", plane ? "J/m" : "J", "sum of m v^2 / 2 over the particles", "double"},
      {"internal_energy", plane ? "J/m" : "J", "stress work stored or dissipated in the particles",
       "double"},
      {"total_energy", plane ? "J/m" : "J", "kinetic_energy + internal_energy", "double"},
      {"mass", plane ? "kg/m" : "kg", "mass of the particles", "double"}};
  for (int d = 0; d < Dim; ++d)
    c.push_back({std::string("momentum_") + "xyz"[d], plane ? "kg m/s/m" : "kg m/s",
                 std::string("sum of m v_") + "xyz"[d] + " over the particles", "double"});
  c.push_back(
      {"stage", "1", "index of the stage under way in `stages` (0 without stages)", "integer"});
  return c;
}

// The CSV header line of `columns`.
std::string csv_header(const std::vector<CsvColumn>& columns) {
  std::string line;
  for (const CsvColumn& c : columns) line += (line.empty() ? "" : ",") + c.name;
  return line + "\n";
}

}  // namespace

template <int Dim>
void OutputWriter<Dim>::flush_series() const {
  const fs::path dir(directory_);
  std::vector<CsvColumn> series = series_columns<Dim>();
  series.insert(series.end(), ledger_meta_.begin(), ledger_meta_.end());
  const std::string what = title_.empty() ? std::string() : title_ + ": ";
  write_file_atomically((dir / "series.csv").string(), csv_header(series) + series_text_);
  write_file_atomically((dir / "series.csv-metadata.json").string(),
                        csv_metadata("series.csv", what + "global quantities", series));
  if (reaction_columns_.empty()) return;
  std::vector<CsvColumn> reactions(series.begin(), series.begin() + 2);  // time, step
  reactions.insert(reactions.end(), reaction_meta_.begin(), reaction_meta_.end());
  write_file_atomically((dir / "reactions.csv").string(), csv_header(reactions) + reactions_text_);
  write_file_atomically(
      (dir / "reactions.csv-metadata.json").string(),
      csv_metadata("reactions.csv", what + "the conditions' reactions", reactions));
}

template struct GlobalQuantities<2>;
template struct GlobalQuantities<3>;
template GlobalQuantities<2> global_quantities(const Particles<2>&);
template GlobalQuantities<3> global_quantities(const Particles<3>&);
template class OutputWriter<2>;
template class OutputWriter<3>;
template std::vector<CsvColumn> work_columns(const std::vector<ConditionEntry<2>>&, std::size_t*);
template std::vector<CsvColumn> work_columns(const std::vector<ConditionEntry<3>>&, std::size_t*);
template std::vector<CsvColumn> reaction_columns(const std::vector<ConditionEntry<2>>&,
                                                 std::size_t*);
template std::vector<CsvColumn> reaction_columns(const std::vector<ConditionEntry<3>>&,
                                                 std::size_t*);

}  // namespace tsuchi
