"""Read the LCM logs that the MALT-RT tools write, in Python.

    import maltlog
    log = maltlog.load("out/sim/small-cone/run.lcm")
    for run in log.runs.values():
        print(run.run_id, run.header.bed_type, len(run.samples), max(run.force))

A log is run.lcm (malt-sim), runs.lcm (malt synth), estimates.lcm (malt
replay) or a recording of lcm-logger. Messages are decoded with the classes
that lcm-gen --python makes from msgs/lcm/*.lcm (package malt_rt), so the LCM
Python module, which Debian 12 does not package, is not needed. The file
format is LCM's event log: each event is

    sync word 0xEDA1DA01 (u32) | event number (i64) | utime [us] (i64) |
    channel length (u32) | data length (u32) | channel | data

all big-endian, as msgs/lcmlog/event_log.hpp reads and writes it. Damage is
recorded with its byte offset and the reader resynchronises on the next sync
word, so one corrupt event loses only itself. See docs/python.md.

From the shell: python3 -m maltlog LOG.lcm  prints a summary of each run.
"""

import mmap
import struct
import sys
from dataclasses import dataclass, field
from typing import Dict, Iterator, List, Optional

try:
    import malt_rt
except ImportError as exc:  # pragma: no cover - a setup error, said plainly
    raise ImportError(
        "maltlog needs the malt_rt LCM types: install python3-malt-rt, or put "
        "build/ci/msgs/python (made by lcm-gen --python) on PYTHONPATH"
    ) from exc

SYNC_WORD = 0xEDA1DA01
_HEADER = struct.Struct(">IqqII")  # sync, event number, utime, channel and data lengths
MAX_CHANNEL_LENGTH = 256  # as msgs/lcmlog/event_log.hpp
MAX_DATA_LENGTH = 64 << 20

# Channel names: msgs/channels.hpp.
DEM_HEADER = "MALT_DEM_HEADER"
DEM_SAMPLE = "MALT_DEM_SAMPLE"
DEM_END = "MALT_DEM_END"
VALIDATION = "MALT_VALIDATION"
FORCE_ESTIMATE = "MALT_FORCE_ESTIMATE"

SHAPE_NAMES = {0: "cone", 1: "square_pyramid", 2: "triangular_prism"}  # dem_run_header_t.shape
END_STATUS = {0: "complete", 1: "interrupted", 2: "failed"}  # dem_run_end_t.status

# Every malt_rt type by its 8-byte fingerprint, the first bytes of its data
# (a type added to msgs/lcm/ is decoded without a change here).
_TYPES = {
    cls._get_packed_fingerprint(): cls
    for cls in vars(malt_rt).values()
    if isinstance(cls, type) and hasattr(cls, "_get_packed_fingerprint")
}


@dataclass
class Event:
    """One event of the log, undecoded."""

    number: int
    utime: int  # [us]
    channel: str
    data: bytes
    offset: int  # byte offset of its sync word in the file


@dataclass
class Issue:
    """Damage met while reading: where (byte offset) and what."""

    offset: int
    what: str

    def __str__(self):
        return "byte %d: %s" % (self.offset, self.what)


class EventLog:
    """The events of one LCM log file, in file order.

    Iterating yields every intact Event; what was skipped is in .issues.
    Raises OSError when the file cannot be read (a directory included).
    """

    def __init__(self, path):
        self.path = str(path)
        self.issues: List[Issue] = []
        with open(self.path, "rb") as fh:
            try:
                self._data = mmap.mmap(fh.fileno(), 0, access=mmap.ACCESS_READ)
            except (ValueError, OSError):  # empty file, or a FIFO
                self._data = fh.read()

    def __iter__(self) -> Iterator[Event]:
        data = self._data
        pos = 0
        size = len(data)
        sync = struct.pack(">I", SYNC_WORD)
        while pos < size:
            if size - pos < _HEADER.size:
                self.issues.append(
                    Issue(pos, "truncated event header (%d of %d bytes) at end of file" % (size - pos, _HEADER.size))
                )
                return
            word, number, utime, channel_len, data_len = _HEADER.unpack_from(data, pos)
            if word != SYNC_WORD or channel_len == 0 or channel_len > MAX_CHANNEL_LENGTH or data_len > MAX_DATA_LENGTH:
                self.issues.append(
                    Issue(
                        pos,
                        "bad sync word, skipping to the next event"
                        if word != SYNC_WORD
                        else "implausible channel or data length, skipping to the next event",
                    )
                )
                nxt = data.find(sync, pos + 1)
                if nxt < 0:
                    return
                pos = nxt
                continue
            start = pos + _HEADER.size
            end = start + channel_len + data_len
            if end > size:
                channel = bytes(data[start : min(start + channel_len, size)]).decode("utf-8", "replace")
                self.issues.append(Issue(pos, "truncated event (channel '%s') at end of file" % channel[:64]))
                return
            channel = bytes(data[start : start + channel_len]).decode("utf-8", "replace")
            yield Event(number, utime, channel, bytes(data[start + channel_len : end]), pos)
            pos = end


def decode(event: Event):
    """The malt_rt message in an event, or None when it is not one of ours.

    Raises ValueError when the data carries a malt_rt fingerprint but cannot
    be decoded (cut short, or a string that overruns it).
    """
    cls = _TYPES.get(event.data[:8])
    if cls is None:
        return None
    try:
        return cls.decode(event.data)
    except (struct.error, ValueError, IndexError) as exc:
        raise ValueError("%s on %s does not decode: %s" % (cls.__name__, event.channel, exc)) from exc


@dataclass
class Run:
    """One penetration run: its header, its samples in index order, its end."""

    run_id: str
    header: Optional["malt_rt.dem_run_header_t"] = None
    samples: List["malt_rt.penetration_sample_t"] = field(default_factory=list)
    end: Optional["malt_rt.dem_run_end_t"] = None
    problems: List[str] = field(default_factory=list)  # gaps, repeats, a missing header or end

    @property
    def depth(self) -> List[float]:
        """Tip depth of each sample [m]."""
        return [s.depth for s in self.samples]

    @property
    def force(self) -> List[float]:
        """Vertical resistive force F_z of each sample, positive upwards [N]."""
        return [s.force_z for s in self.samples]

    @property
    def time(self) -> List[float]:
        """Simulated time of each sample [s]."""
        return [s.utime * 1e-6 for s in self.samples]

    @property
    def complete(self) -> bool:
        """Header, end with status complete, and every sample it announced."""
        return (
            self.header is not None
            and self.end is not None
            and self.end.status == 0
            and self.end.samples_sent == len(self.samples)
        )


@dataclass
class Log:
    """What one log holds, decoded."""

    path: str
    runs: Dict[str, Run] = field(default_factory=dict)  # by run_id, in order of first appearance
    validations: List["malt_rt.validation_result_t"] = field(default_factory=list)
    estimates: List["malt_rt.force_estimate_t"] = field(default_factory=list)
    other_events: int = 0  # events on other channels or of other types
    issues: List[Issue] = field(default_factory=list)


def load(path) -> Log:
    """Reads a whole log: runs (header, samples, end), validation results and
    force estimates. Damage and inconsistencies are listed, never raised:
    log.issues (the file), run.problems (a run's own messages)."""
    events = EventLog(path)
    log = Log(str(path))

    def run_of(run_id):
        return log.runs.setdefault(run_id, Run(run_id))

    for event in events:
        try:
            msg = decode(event)
        except ValueError as exc:
            log.issues.append(Issue(event.offset, str(exc)))
            continue
        if isinstance(msg, malt_rt.dem_run_header_t):
            run = run_of(msg.run_id)
            if run.header is not None:
                run.problems.append("second header (event %d) ignored" % event.number)
            else:
                run.header = msg
        elif isinstance(msg, malt_rt.penetration_sample_t):
            run_of(msg.run_id).samples.append(msg)
        elif isinstance(msg, malt_rt.dem_run_end_t):
            run = run_of(msg.run_id)
            if run.end is not None:
                run.problems.append("second end message (event %d) ignored" % event.number)
            else:
                run.end = msg
        elif isinstance(msg, malt_rt.validation_result_t):
            log.validations.append(msg)
        elif isinstance(msg, malt_rt.force_estimate_t):
            log.estimates.append(msg)
        else:
            log.other_events += 1
    log.issues[:0] = events.issues  # file damage first, in file order
    log.issues.sort(key=lambda i: i.offset)
    for run in log.runs.values():
        _check_run(run)
    return log


def _check_run(run: Run):
    """Samples into index order, and what is missing or out of place."""
    seen = set()
    kept = []
    for s in run.samples:
        if s.index in seen:
            run.problems.append("sample %d repeated; the first kept" % s.index)
            continue
        seen.add(s.index)
        kept.append(s)
    kept.sort(key=lambda s: s.index)
    expected = 0
    for s in kept:
        if s.index != expected:
            run.problems.append("samples %d to %d missing" % (expected, s.index - 1))
        expected = s.index + 1
    run.samples = kept
    if run.header is None:
        run.problems.append("no header")
    if run.end is None:
        run.problems.append("no end message (run cut short?)")
    elif run.end.samples_sent != len(kept):
        run.problems.append("end says %d samples sent, %d read" % (run.end.samples_sent, len(kept)))


def summary(log: Log) -> str:
    """A few lines per run, as `python3 -m maltlog` prints them."""
    lines = ["%s: %d runs, %d validation results, %d force estimates, %d other events, %d issues"
             % (log.path, len(log.runs), len(log.validations), len(log.estimates), log.other_events, len(log.issues))]
    for run in log.runs.values():
        h = run.header
        what = "no header"
        if h is not None:
            what = "bed %s, %s %.1f deg, engine %s" % (
                h.bed_type, SHAPE_NAMES.get(h.shape, "shape %d" % h.shape),
                h.tip_half_angle * 180.0 / 3.141592653589793, h.engine)
        end = "no end" if run.end is None else END_STATUS.get(run.end.status, "status %d" % run.end.status)
        line = "  run %s: %s; %d samples" % (run.run_id, what, len(run.samples))
        if run.samples:
            line += ", depth %.2f to %.2f mm, max F_z %.4g N" % (min(run.depth) * 1e3, max(run.depth) * 1e3, max(run.force))
        lines.append(line + "; " + end)
        lines.extend("    problem: " + p for p in run.problems)
    for v in log.validations:
        lines.append("  validation %s %s: k %.4f, R2 %.4f over %d samples%s" % (
            v.run_id, v.model_variant, v.k, v.r_squared, v.samples_used, "" if v.status == 0 else " (rejected: %s)" % v.message))
    lines.extend("  issue at " + str(i) for i in log.issues)
    return "\n".join(lines)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1 or argv[0] in ("-h", "--help"):
        print("usage: python3 -m maltlog LOG.lcm   (a summary of each run in an LCM log)",
              file=sys.stdout if argv and argv[0] in ("-h", "--help") else sys.stderr)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    try:
        log = load(argv[0])
    except OSError as exc:
        print("maltlog: cannot read %s: %s" % (argv[0], exc.strerror or exc), file=sys.stderr)
        return 1
    print(summary(log))
    nothing_read = not log.runs and not log.validations and not log.estimates and not log.other_events
    if nothing_read:
        print("maltlog: %s holds no LCM event" % argv[0], file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
