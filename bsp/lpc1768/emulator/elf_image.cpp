#include "bsp/lpc1768/emulator/elf_image.hpp"

#include <elf.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

namespace wimu::lpc1768emu {
namespace {

template <typename T>
T read_at(const std::vector<std::uint8_t>& file, std::size_t offset, const std::string& what) {
  if (offset > file.size() || sizeof(T) > file.size() - offset) throw ElfError("truncated ELF: " + what);
  T value;
  std::memcpy(&value, file.data() + offset, sizeof(T));
  return value;
}

}  // namespace

ElfImage ElfImage::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ElfError(path + ": cannot open");
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto eh = read_at<Elf32_Ehdr>(file, 0, "header");
  if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0 || eh.e_ident[EI_CLASS] != ELFCLASS32 ||
      eh.e_ident[EI_DATA] != ELFDATA2LSB || eh.e_machine != EM_ARM) {
    throw ElfError(path + ": not a 32-bit little-endian ARM ELF");
  }
  ElfImage image;
  image.entry = eh.e_entry;
  for (unsigned i = 0; i < eh.e_phnum; ++i) {
    const auto ph = read_at<Elf32_Phdr>(file, eh.e_phoff + static_cast<std::size_t>(i) * eh.e_phentsize, "program header");
    if (ph.p_type != PT_LOAD || ph.p_filesz == 0) continue;
    if (ph.p_offset > file.size() || ph.p_filesz > file.size() - ph.p_offset) throw ElfError(path + ": segment outside the file");
    ElfSegment seg;
    seg.load_address = ph.p_paddr;
    seg.executable = (ph.p_flags & PF_X) != 0;
    seg.bytes.assign(file.begin() + ph.p_offset, file.begin() + ph.p_offset + ph.p_filesz);
    image.segments.push_back(std::move(seg));
  }
  if (image.segments.empty()) throw ElfError(path + ": no loadable segment");
  for (unsigned i = 0; i < eh.e_shnum; ++i) {
    const auto sh = read_at<Elf32_Shdr>(file, eh.e_shoff + static_cast<std::size_t>(i) * eh.e_shentsize, "section header");
    if (sh.sh_type != SHT_SYMTAB) continue;
    const auto strtab = read_at<Elf32_Shdr>(file, eh.e_shoff + static_cast<std::size_t>(sh.sh_link) * eh.e_shentsize, "string table");
    for (std::size_t off = 0; off + sizeof(Elf32_Sym) <= sh.sh_size; off += sizeof(Elf32_Sym)) {
      const auto sym = read_at<Elf32_Sym>(file, sh.sh_offset + off, "symbol");
      if (ELF32_ST_TYPE(sym.st_info) != STT_FUNC || sym.st_value == 0) continue;
      const std::size_t name_at = strtab.sh_offset + sym.st_name;
      if (name_at >= file.size()) continue;
      const char* name = reinterpret_cast<const char*>(file.data() + name_at);
      image.functions.push_back({std::string(name, strnlen(name, file.size() - name_at)),
                                 sym.st_value & ~1u, sym.st_size});
    }
  }
  std::sort(image.functions.begin(), image.functions.end(),
            [](const ElfSymbol& a, const ElfSymbol& b) { return a.address < b.address; });
  return image;
}

const ElfSymbol* ElfImage::function_at(std::uint32_t address) const {
  auto it = std::upper_bound(functions.begin(), functions.end(), address,
                             [](std::uint32_t a, const ElfSymbol& s) { return a < s.address; });
  while (it != functions.begin()) {
    --it;
    if (address >= it->address && address < it->address + std::max<std::uint32_t>(it->size, 2)) return &*it;
    if (it->address + it->size < address && it->size != 0) break;
  }
  return nullptr;
}

const ElfSymbol* ElfImage::function_named(const std::string& name) const {
  for (const ElfSymbol& s : functions) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::string ElfImage::describe(std::uint32_t address) const {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "0x%08x", address);
  const ElfSymbol* f = function_at(address);
  if (f == nullptr) return buffer;
  char offset[24];
  std::snprintf(offset, sizeof offset, "+0x%x", address - f->address);
  return std::string(buffer) + " (" + f->name + offset + ")";
}

}  // namespace wimu::lpc1768emu
