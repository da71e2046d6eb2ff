#pragma once
// Errors: exceptions with context. The app turns each kind into one line and an exit code:
// InputError -> 2 (bad scenario, plugin or parameter), RunError -> 3 (the run failed).
#include <stdexcept>
#include <string>

// Types thrown across the plugin boundary have default visibility and a key function in
// libtsuchi, so their type information is one and the same in the app and in every plugin.
#define TSUCHI_API __attribute__((visibility("default")))

namespace tsuchi {

// Where in a scenario file something was written (1-based line and column; 0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:column" (or just "file" when unknown)
};

// `text` as a message shows it: whole up to `most` characters, else its start and its length
// (a name or key of megabytes is never echoed whole).
inline std::string excerpt(const std::string& text, std::size_t most = 60) {
  if (text.size() <= most) return text;
  return text.substr(0, most) + "... (" + std::to_string(text.size()) + " characters)";
}

// Bad input: a scenario key, a parameter value, a plugin file or name.
class TSUCHI_API InputError : public std::runtime_error {
 public:
  ~InputError() override;
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
  InputError(const SourceLocation& where, const std::string& what)
      : std::runtime_error(where.str() + ": " + what) {}
};

// A run that started and then failed (NaN stress, particle left the grid, plugin error).
class TSUCHI_API RunError : public std::runtime_error {
 public:
  ~RunError() override;
  explicit RunError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace tsuchi
