#pragma once
// Restart checkpoints (docs/user-guide.md, "Restart"): everything a run depends on, as named
// arrays and texts in one HDF5 file, written under a temporary name and renamed into place
// once complete, so that a run killed while writing one leaves the previous one in force.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tsuchi/types.hpp"

namespace tsuchi {

namespace detail {
class H5File;
}

// Format of the checkpoint files; a reader refuses another.
inline constexpr int kCheckpointFormat = 1;

// FNV-1a, 64 bits, of `size` bytes from `data`, continuing `hash` (checkpoint checksums, the
// fingerprints of code files).
std::uint64_t fnv1a(const void* data, std::size_t size,
                    std::uint64_t hash = 1469598103934665603ull);

class CheckpointWriter {
 public:
  // Starts `path`.tmp. Nothing is at `path` until commit().
  explicit CheckpointWriter(std::string path);
  ~CheckpointWriter();  // an uncommitted file is removed
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;
  // Names are paths ("solver/time", "particles/position"): groups are made as needed.
  void put(const std::string& name, const double* values, std::size_t count);
  void put(const std::string& name, const std::int32_t* values, std::size_t count);
  void put(const std::string& name, const std::uint8_t* values, std::size_t count);
  template <class T>
  void put(const std::string& name, const std::vector<T>& values) {
    put(name, values.data(), values.size());
  }
  void put(const std::string& name, double value) { put(name, &value, 1); }
  void put_text(const std::string& name, const std::string& text);
  void put_texts(const std::string& name, const std::vector<std::string>& texts);
  // The completion mark, the file flushed to the disk, and the rename into place.
  void commit();
  // Test hook: the process exits (std::_Exit(9), as if killed) after this many more datasets
  // of this file were written; negative: never.
  void exit_after(int datasets) { exit_after_ = datasets; }
  const std::string& path() const { return path_; }

 private:
  void written(const std::string& name, char type, const void* data, std::size_t bytes,
               std::size_t count);
  std::string path_;
  std::unique_ptr<detail::H5File> file_;
  std::string checksums_;  // "name type count hash" per dataset, written before the mark
  int exit_after_ = -1;
};

class CheckpointReader {
 public:
  // Opens a complete checkpoint and checks every dataset against its checksum; InputError
  // naming the file where it is unreadable, cut short (no completion mark), damaged (a
  // checksum differs) or of another format.
  explicit CheckpointReader(std::string path);
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;
  bool has(const std::string& name) const;
  // The values of `name`; InputError naming it where it is missing.
  void get(const std::string& name, std::vector<double>& values) const;
  void get(const std::string& name, std::vector<std::int32_t>& values) const;
  void get(const std::string& name, std::vector<std::uint8_t>& values) const;
  std::vector<double> doubles(const std::string& name) const;
  double number(const std::string& name) const;  // a single value
  std::string text(const std::string& name) const;
  std::vector<std::string> texts(const std::string& name) const;
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void missing(const std::string& name) const;
  std::string path_;
  std::unique_ptr<detail::H5File> file_;
};

// checkpoint_<step, at least 9 digits>.h5
std::string checkpoint_file_name(Index step);
// The checkpoint files in `directory` (complete by name: not *.tmp), the newest (highest
// step) first.
std::vector<std::string> checkpoint_files(const std::string& directory);

// What a checkpoint records of a file of code (a plugin library, a UMAT's library): its name,
// size and a hash of its bytes, so that one rebuilt or replaced is found.
std::string code_fingerprint(const std::string& file);

// The first difference between a checkpoint's resolved scenario (`then`) and this run's
// (`now`) beyond what a restart may change — the output block, time.duration, the duration of
// stage `current_stage` (the one under way) and the stages after it — as "key.path: A in the
// checkpoint, B now"; "" where there is none. InputError where `then` is not YAML (damaged).
std::string scenario_difference(const std::string& then, const std::string& now, int current_stage);

}  // namespace tsuchi
