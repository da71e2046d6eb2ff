// ELF shared libraries read as files (tsuchi/shared_library.hpp): the file header, the section
// headers, the dynamic symbol table and its string table. Every offset and size is checked
// against the file before it is read: the file may be anything.
#include "tsuchi/shared_library.hpp"

#include <elf.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace tsuchi {

namespace {

// A read-only view of the file by ranges; false for a range beyond its end.
class FileRanges {
 public:
  explicit FileRanges(const std::string& file) : in_(file, std::ios::binary) {
    if (in_) {
      in_.seekg(0, std::ios::end);
      size_ = static_cast<unsigned long long>(in_.tellg());
    }
  }
  bool open() const { return static_cast<bool>(in_); }
  // Whether [offset, offset + bytes) lies in the file (checked before anything is sized by it).
  bool holds(unsigned long long offset, unsigned long long bytes) const {
    return offset <= size_ && bytes <= size_ - offset;
  }
  bool read(unsigned long long offset, unsigned long long bytes, void* to) {
    if (!holds(offset, bytes)) return false;
    in_.seekg(static_cast<std::streamoff>(offset));
    in_.read(static_cast<char*>(to), static_cast<std::streamsize>(bytes));
    return static_cast<bool>(in_);
  }

 private:
  std::ifstream in_;
  unsigned long long size_ = 0;
};

constexpr unsigned long long kMaxTable = 256ull << 20;  // a symbol or string table [bytes]
#if defined(__x86_64__)
constexpr unsigned kMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr unsigned kMachine = EM_AARCH64;
#else
#error "add this processor's ELF machine number"
#endif

}  // namespace

LibraryInspection inspect_shared_library(const std::string& file, const std::string& symbol) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return {LibraryProblem::unreadable, "does not exist"};
  if (std::filesystem::is_directory(file, ec))
    return {LibraryProblem::unreadable, "is a directory, not a library"};
  FileRanges f(file);
  if (!f.open()) return {LibraryProblem::unreadable, "cannot be read (no permission?)"};
  Elf64_Ehdr header{};
  unsigned char ident[EI_NIDENT] = {};
  if (!f.read(0, EI_NIDENT, ident) || std::memcmp(ident, ELFMAG, SELFMAG) != 0)
    return {LibraryProblem::not_elf, "is not a shared library (no ELF header)"};
  const unsigned char own_data =
      __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? ELFDATA2LSB : ELFDATA2MSB;
  if (ident[EI_CLASS] != ELFCLASS64 || ident[EI_DATA] != own_data)
    return {LibraryProblem::wrong_class,
            std::string("is a library for another machine (") +
                (ident[EI_CLASS] == ELFCLASS32 ? "32-bit" : "not 64-bit") + " or another byte " +
                "order); this Tsuchi is a 64-bit build"};
  if (!f.read(0, sizeof header, &header))
    return {LibraryProblem::not_elf, "is not a shared library (its ELF header is cut short)"};
  if (header.e_type != ET_DYN)
    return {LibraryProblem::not_shared,
            "is an ELF file but not a shared library (an object file or a program?)"};
  if (header.e_machine != kMachine)
    return {LibraryProblem::wrong_class, "is a library for another processor (ELF machine " +
                                             std::to_string(header.e_machine) +
                                             ", this build's is " + std::to_string(kMachine) + ")"};
  if (symbol.empty()) return {};
  const LibraryInspection no_table{LibraryProblem::no_symbols,
                                   "has no dynamic symbol table that can be read as a file"};
  if (header.e_shentsize != sizeof(Elf64_Shdr) || header.e_shnum == 0 ||
      !f.holds(header.e_shoff, header.e_shnum * sizeof(Elf64_Shdr)))
    return no_table;
  std::vector<Elf64_Shdr> sections(header.e_shnum);
  if (!f.read(header.e_shoff, sections.size() * sizeof(Elf64_Shdr), sections.data()))
    return no_table;
  for (const Elf64_Shdr& table : sections) {
    if (table.sh_type != SHT_DYNSYM) continue;
    if (table.sh_link >= sections.size() || table.sh_size > kMaxTable ||
        table.sh_entsize != sizeof(Elf64_Sym))
      return no_table;
    const Elf64_Shdr& strings = sections[table.sh_link];
    if (strings.sh_type != SHT_STRTAB || strings.sh_size > kMaxTable ||
        !f.holds(table.sh_offset, table.sh_size) || !f.holds(strings.sh_offset, strings.sh_size))
      return no_table;
    std::vector<Elf64_Sym> symbols(table.sh_size / sizeof(Elf64_Sym));
    std::vector<char> names(strings.sh_size + 1, '\0');  // one past the end: a terminator
    if (!f.read(table.sh_offset, symbols.size() * sizeof(Elf64_Sym), symbols.data()) ||
        !f.read(strings.sh_offset, strings.sh_size, names.data()))
      return no_table;
    for (const Elf64_Sym& s : symbols) {
      const int binding = ELF64_ST_BIND(s.st_info);
      if (s.st_shndx == SHN_UNDEF || (binding != STB_GLOBAL && binding != STB_WEAK)) continue;
      if (s.st_name < strings.sh_size && symbol == &names[s.st_name]) return {};
    }
    return {LibraryProblem::no_symbol, "does not export the symbol '" + symbol + "'"};
  }
  return no_table;
}

}  // namespace tsuchi
