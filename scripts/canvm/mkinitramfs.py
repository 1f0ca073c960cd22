#!/usr/bin/env python3
"""Write a gzip'd newc cpio archive (a Linux initramfs) from a small spec file.

Why Python and not GNU cpio: the archive needs /dev/console as a character
device, and GNU cpio can only archive device nodes that exist on disk
(mknod needs root). Writing newc headers ourselves needs no privileges, lets
every entry be owned by root, and makes the output byte-for-byte reproducible
(mtime 0, sorted order), so a cache keyed by the spec's hash is sound.

Spec format, one entry per line (paths are absolute guest paths, no spaces):
    dir   PATH MODE
    file  PATH MODE SRC          SRC is a host file, copied as is
    slink PATH TARGET
    nod   PATH MODE c|b MAJOR MINOR
Blank lines and lines starting with '#' are ignored. Missing parent
directories are added (0755) because the kernel's unpacker does not create
them and would silently drop the entry. The cache key is computed by
run_in_guest.sh (from the spec, the sources' hashes and this file), so a
cache hit does not even start Python.

Usage: mkinitramfs.py SPEC OUT    write OUT (gzip'd newc cpio)
"""
import gzip
import hashlib
import os
import stat
import sys

S_IFMT = {"dir": stat.S_IFDIR, "file": stat.S_IFREG, "slink": stat.S_IFLNK}


def fail(msg):
    sys.exit(f"mkinitramfs: {msg}")


def parse(spec_path):
    """Return {guest_path: entry-tuple}, with parents added, in sorted order."""
    entries = {}
    with open(spec_path) as f:
        for lineno, line in enumerate(f, 1):
            fields = line.split()
            if not fields or fields[0].startswith("#"):
                continue
            kind, path = fields[0], fields[1] if len(fields) > 1 else ""
            want = {"dir": 3, "file": 4, "slink": 3, "nod": 6}.get(kind)
            if want is None or len(fields) != want or not path.startswith("/"):
                fail(f"{spec_path}:{lineno}: bad entry: {line.rstrip()}")
            path = os.path.normpath(path)
            entry = (kind, *fields[2:])
            old = entries.get(path)
            if old is not None and old != entry:
                # Two sources for one guest path is allowed only if the
                # content is identical (e.g. libc listed by two binaries).
                if not (kind == old[0] == "file" and digest(old[2]) == digest(entry[2])):
                    fail(f"conflicting entries for {path}: {old} vs {entry}")
                continue
            entries[path] = entry
    for path in list(entries):
        parent = os.path.dirname(path)
        while parent != "/":
            entries.setdefault(parent, ("dir", "0755"))
            parent = os.path.dirname(parent)
    entries.pop("/", None)
    return dict(sorted(entries.items()))


_digests = {}


def digest(src):
    if src not in _digests:
        h = hashlib.sha256()
        with open(src, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
        _digests[src] = h.hexdigest()
    return _digests[src]


def newc_header(ino, mode, nlink, size, rmaj, rmin, name):
    fields = [ino, mode, 0, 0, nlink, 0, size, 0, 0, rmaj, rmin, len(name) + 1, 0]
    return b"070701" + b"".join(b"%08X" % v for v in fields)


def pad4(n):
    return b"\0" * (-n % 4)


def write_entry(out, ino, mode, nlink, data, rmaj, rmin, name):
    hdr = newc_header(ino, mode, nlink, len(data), rmaj, rmin, name)
    out.write(hdr + name.encode() + b"\0")
    out.write(pad4(len(hdr) + len(name) + 1))
    out.write(data)
    out.write(pad4(len(data)))


def build(entries, out_path):
    tmp = f"{out_path}.tmp.{os.getpid()}"
    with open(tmp, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0, compresslevel=6) as out:
        for ino, (path, (kind, *rest)) in enumerate(entries.items(), 1):
            name = path.lstrip("/")
            rmaj = rmin = 0
            if kind == "dir":
                mode, data, nlink = stat.S_IFDIR | int(rest[0], 8), b"", 2
            elif kind == "file":
                with open(rest[1], "rb") as f:
                    data = f.read()
                mode, nlink = stat.S_IFREG | int(rest[0], 8), 1
            elif kind == "slink":
                mode, data, nlink = stat.S_IFLNK | 0o777, rest[0].encode(), 1
            else:  # nod
                devtype = {"c": stat.S_IFCHR, "b": stat.S_IFBLK}[rest[1]]
                mode, data, nlink = devtype | int(rest[0], 8), b"", 1
                rmaj, rmin = int(rest[2]), int(rest[3])
            write_entry(out, ino, mode, nlink, data, rmaj, rmin, name)
        write_entry(out, 0, 0, 1, b"", 0, 0, "TRAILER!!!")
    # Rename last: concurrent test runs may build the same key at once, and a
    # reader must never see a half-written archive.
    os.replace(tmp, out_path)


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    build(parse(argv[1]), argv[2])


if __name__ == "__main__":
    main(sys.argv)
