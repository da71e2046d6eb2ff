#pragma once
// A shared library read as a file: whether it is one this process could load and whether it
// exports a symbol, without loading it (nothing in it runs). `tsuchi check` inspects the
// libraries a scenario names this way; the plugin loader does it before dlopen, so that a
// file that is no plugin never runs its constructors.
#include <string>

namespace tsuchi {

enum class LibraryProblem {
  none,
  unreadable,   // missing, or no read permission
  not_elf,      // no ELF header (a text file, a saved web page)
  wrong_class,  // an ELF file for another word size or byte order than this build
  not_shared,   // an ELF file that is not a shared object (an object file, a static binary)
  no_symbols,   // no dynamic symbol table to read (stripped of section headers)
  no_symbol,    // the symbol is not among the defined dynamic symbols
};

struct LibraryInspection {
  LibraryProblem problem = LibraryProblem::none;
  std::string text;  // what is wrong, to follow the file's name: "is not a shared library ..."
};

// `symbol`: a dynamic symbol the library must define ("" checks the file only). Reads at most
// the headers and the dynamic symbol and string tables, with every offset bounds-checked.
LibraryInspection inspect_shared_library(const std::string& file, const std::string& symbol);

}  // namespace tsuchi
