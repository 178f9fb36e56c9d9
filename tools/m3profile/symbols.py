"""The ELF symbol table of an image, for mapping guest addresses to functions.

Read with `arm-none-eabi-nm -C -S -n --defined-only`: demangled names, sizes, in address order.
Only code symbols (T/t/W/w) with a size count; the lowest of aliases at the same address wins
the name (weak handler aliases all share Fault_Handler's code).
"""
import bisect
import subprocess


class SymbolTable:
    def __init__(self, entries):
        # entries: list of (start, size, name), sorted by start
        self._starts = [e[0] for e in entries]
        self._entries = entries
        self.by_start = {}
        for start, size, name in entries:
            self.by_start.setdefault(start, (start, size, name))

    @classmethod
    def from_elf(cls, elf, nm="arm-none-eabi-nm"):
        out = subprocess.run([nm, "-C", "-S", "-n", "--defined-only", elf], check=True,
                             capture_output=True, text=True).stdout
        entries = []
        seen = set()
        for line in out.splitlines():
            parts = line.split(None, 3)
            if len(parts) != 4 or parts[2] not in "TtWw":
                continue
            start = int(parts[0], 16) & ~1
            size = int(parts[1], 16)
            if size == 0 or start in seen:
                continue
            seen.add(start)
            entries.append((start, size, parts[3]))
        entries.sort()
        return cls(entries)

    def function_at(self, address):
        """Name of the function containing `address`, or '?<hex>' outside every symbol."""
        i = bisect.bisect_right(self._starts, address) - 1
        if i >= 0:
            start, size, name = self._entries[i]
            if address < start + size:
                return name
        return "?%x" % address

    def entry_name(self, address):
        """Name of the function that starts exactly at `address`, else None."""
        e = self.by_start.get(address)
        return e[2] if e else None

    def names(self):
        return [e[2] for e in self._entries]
