#!/usr/bin/env python3
"""Extract the ELF vmlinux from an xz-compressed bzImage, for PVH boot.

Why: qemu can boot an uncompressed ELF kernel through PVH, skipping the
real-mode setup and the in-guest decompression of ~8 MB of xz, which under
TCG emulation is about half of the boot time. Debian's kernels are
CONFIG_KERNEL_XZ=y and CONFIG_PVH=y; the xz stream starts at the bytes
FD 37 7A 58 5A 00 inside the bzImage.

Exits non-zero (and writes nothing) when no xz stream yields an ELF with a
PVH entry note, so the caller can fall back to booting the bzImage.

Usage: extract_vmlinux.py BZIMAGE OUT
"""
import lzma
import os
import struct
import sys

XZ_MAGIC = b"\xfd7zXZ\x00"
XEN_ELFNOTE_PHYS32_ENTRY = 18  # the note qemu looks for to boot via PVH


def has_pvh_note(elf):
    """True if a PT_NOTE segment holds a "Xen" note of type PHYS32_ENTRY."""
    if elf[:4] != b"\x7fELF" or elf[4] != 2:  # 64-bit ELF only
        return False
    phoff, = struct.unpack_from("<Q", elf, 0x20)
    phentsize, phnum = struct.unpack_from("<HH", elf, 0x36)
    for i in range(phnum):
        p_type, _, p_offset, _, _, p_filesz = struct.unpack_from("<IIQQQQ", elf, phoff + i * phentsize)
        if p_type != 4:  # PT_NOTE
            continue
        pos, end = p_offset, p_offset + p_filesz
        while pos + 12 <= end:
            namesz, descsz, ntype = struct.unpack_from("<III", elf, pos)
            name = elf[pos + 12:pos + 12 + namesz].rstrip(b"\0")
            if name == b"Xen" and ntype == XEN_ELFNOTE_PHYS32_ENTRY:
                return True
            pos += 12 + (namesz + 3) // 4 * 4 + (descsz + 3) // 4 * 4
    return False


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    with open(argv[1], "rb") as f:
        image = f.read()
    start = image.find(XZ_MAGIC)
    while start != -1:
        try:
            # The stream is followed by other data; the decompressor stops at
            # the end of the first stream and ignores the rest.
            elf = lzma.LZMADecompressor(format=lzma.FORMAT_XZ).decompress(image[start:])
        except lzma.LZMAError:
            elf = b""
        if has_pvh_note(elf):
            tmp = f"{argv[2]}.tmp.{os.getpid()}"
            with open(tmp, "wb") as f:
                f.write(elf)
            os.replace(tmp, argv[2])
            return
        start = image.find(XZ_MAGIC, start + 1)
    sys.exit(f"extract_vmlinux: no xz-compressed ELF with a PVH note in {argv[1]}")


if __name__ == "__main__":
    main(sys.argv)
