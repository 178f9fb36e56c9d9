"""Minimal little-endian ELF32 reader/writer for firmware post-processing (stdlib only).

Kept tiny on purpose: the build must not depend on pyelftools, and only section headers and
allocated-section contents are needed (vector-table checksum, size report, image checks).
"""
import struct


class Section:
    def __init__(self, name, sh_type, flags, addr, offset, size):
        self.name, self.type, self.flags = name, sh_type, flags
        self.addr, self.offset, self.size = addr, offset, size

    SHF_WRITE, SHF_ALLOC, SHF_EXECINSTR = 0x1, 0x2, 0x4
    SHT_NOBITS = 8

    @property
    def alloc(self):
        return bool(self.flags & self.SHF_ALLOC)

    @property
    def nobits(self):
        return self.type == self.SHT_NOBITS


class Elf32:
    EM_ARM = 40

    def __init__(self, path):
        self.path = path
        with open(path, "rb") as f:
            self.data = bytearray(f.read())
        d = self.data
        if d[:4] != b"\x7fELF" or d[4] != 1 or d[5] != 1:
            raise ValueError(f"{path}: not a little-endian ELF32 file")
        (self.e_type, self.machine, _, self.entry, _, shoff, self.flags, _, _, _,
         shentsize, shnum, shstrndx) = struct.unpack_from("<HHIIIIIHHHHHH", d, 16)
        raw = [struct.unpack_from("<IIIIIIIIII", d, shoff + i * shentsize) for i in range(shnum)]
        strtab = raw[shstrndx]
        self.sections = []
        for (name, sh_type, flags, addr, offset, size, *_rest) in raw:
            end = d.index(b"\0", strtab[4] + name)
            self.sections.append(Section(d[strtab[4] + name:end].decode(), sh_type, flags,
                                         addr, offset, size))

    def section(self, name):
        for s in self.sections:
            if s.name == name:
                return s
        raise KeyError(f"{self.path}: no section {name}")

    def read_words(self, section, count, first=0):
        return list(struct.unpack_from(f"<{count}I", self.data, section.offset + 4 * first))

    def write_word(self, section, index, value):
        struct.pack_into("<I", self.data, section.offset + 4 * index, value & 0xFFFFFFFF)

    def save(self):
        with open(self.path, "wb") as f:
            f.write(self.data)
