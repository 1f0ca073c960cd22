"""maltlog (msgs/python/maltlog.py) on logs the MALT-RT tools write.

Run by ctest (python_maltlog) with PYTHONPATH holding the lcm-gen'd malt_rt
package and msgs/python, MALT_CLI the `malt` program and MALT_REPLAY_DATA
tests/replay/data. Every expected value comes from another writer or another
field than the one checked: the C++ writer's event count, the run ids'
names of their conditions, replay's pairs.csv, a second synth run.
"""

import csv
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest

import malt_rt
import maltlog

MALT = os.environ.get("MALT_CLI", "malt")
DATA = os.environ.get("MALT_REPLAY_DATA", "")
DOCS = os.environ.get("MALT_DOCS", "")
SAMPLES = 12


def synth(out, *args):
    """Runs `malt synth --out OUT ...`; returns how many events it says it wrote."""
    p = subprocess.run([MALT, "synth", "--out", out, "--samples", str(SAMPLES), *args],
                       capture_output=True, text=True, check=True)
    m = re.search(r"wrote (\d+) events", p.stdout)
    assert m, p.stdout
    return int(m.group(1))


class SynthLog(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="maltlog-")
        cls.path = os.path.join(cls.dir, "runs.lcm")
        cls.written = synth(cls.path, "--noise", "0", "--k", "2")
        cls.log = maltlog.load(cls.path)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def test_every_event_the_writer_counted_is_read(self):
        self.assertEqual(sum(1 for _ in maltlog.EventLog(self.path)), self.written)
        self.assertEqual(self.log.issues, [])
        self.assertEqual(self.log.other_events, 0)

    def test_runs_are_complete_and_in_index_order(self):
        self.assertGreater(len(self.log.runs), 1)
        for run in self.log.runs.values():
            self.assertTrue(run.complete, (run.run_id, run.problems))
            self.assertEqual(run.problems, [])
            self.assertEqual([s.index for s in run.samples], list(range(SAMPLES)))
            self.assertTrue(all(b > a for a, b in zip(run.depth, run.depth[1:])), run.run_id)
            self.assertTrue(all(math.isfinite(f) and f > 0 for f in run.force), run.run_id)

    def test_headers_carry_the_condition_their_run_id_names(self):
        # run ids read "synth-<n>-<bed>-<dry|cohesive>-<shape>-<angle>deg-mu<mu_og>"
        pattern = re.compile(r"synth-\d+-([A-D])-(dry|cohesive)-(\w+)-(\d+)deg-mu([0-9.]+)$")
        for run in self.log.runs.values():
            m = pattern.match(run.run_id)
            self.assertIsNotNone(m, run.run_id)
            h = run.header
            self.assertEqual(h.run_id, run.run_id)
            self.assertEqual(h.bed_type, m.group(1))
            self.assertEqual(h.cohesion > 0, m.group(2) == "cohesive", run.run_id)
            self.assertEqual(maltlog.SHAPE_NAMES[h.shape], m.group(3))
            self.assertAlmostEqual(math.degrees(h.tip_half_angle), float(m.group(4)), places=9)
            self.assertAlmostEqual(h.interface_friction, float(m.group(5)), places=12)
            self.assertEqual(h.engine, "synthetic")

    def test_forces_scale_with_k_as_a_second_run_of_the_writer_says(self):
        other = os.path.join(self.dir, "k1.lcm")
        synth(other, "--noise", "0", "--k", "1")
        k1 = maltlog.load(other)
        self.assertEqual(list(k1.runs), list(self.log.runs))
        for run_id, run in self.log.runs.items():
            for a, b in zip(k1.runs[run_id].samples, run.samples):
                self.assertEqual(a.depth, b.depth)
                self.assertAlmostEqual(a.force_z / b.force_z, 2.0, delta=1e-12)

    def test_replay_estimates_match_its_pairs_csv(self):
        run_id = next(iter(self.log.runs))
        out = os.path.join(self.dir, "replay")
        subprocess.run([MALT, "replay", self.path, "--run", run_id, "--out", out],
                       capture_output=True, text=True, check=True)
        estimates = maltlog.load(os.path.join(out, "estimates.lcm"))
        self.assertEqual(estimates.issues, [])
        self.assertEqual(estimates.runs, {})
        with open(os.path.join(out, "pairs.csv"), newline="") as fh:
            pairs = list(csv.DictReader(fh))
        self.assertEqual(len(pairs), SAMPLES)
        answered = {e.utime: e for e in estimates.estimates}
        sample_times = {s.utime for s in self.log.runs[run_id].samples}
        for row in pairs:
            sec, usec = row["time_s"].split(".")
            utime = int(sec) * 1000000 + int(usec)
            self.assertIn(utime, sample_times)
            self.assertIn(utime, answered)
            self.assertAlmostEqual(answered[utime].depth, float(row["depth_m"]), delta=1e-9)


    def test_published_validation_results_match_validation_csv(self):
        out = os.path.join(self.dir, "validation")
        published = os.path.join(self.dir, "validation.lcm")
        subprocess.run([MALT, "validate", "--log", self.path, "--out", out, "--publish", "file://%s?mode=w" % published],
                       capture_output=True, text=True, check=True)
        with open(os.path.join(out, "validation.csv"), newline="") as fh:
            rows = {(r["run_id"], r["variant"]): r for r in csv.DictReader(fh)}
        log = maltlog.load(published)
        self.assertEqual(log.issues, [])
        self.assertEqual(len(log.validations), len(rows))
        self.assertEqual({v.run_id for v in log.validations}, set(self.log.runs))
        for v in log.validations:
            row = rows[(v.run_id, v.model_variant)]
            self.assertAlmostEqual(v.k, float(row["k"]), delta=1e-9 * abs(v.k))
            self.assertAlmostEqual(v.r_squared, float(row["r_squared"]), delta=1e-9)
            self.assertEqual(v.samples_used, int(row["samples"]))
            if v.model_variant == "modified":  # synth made F_DEM = F_model / 2, without noise
                self.assertAlmostEqual(v.k, 2.0, delta=1e-6)


class DamagedLog(unittest.TestCase):
    """Damage loses only the damaged event, and is reported where it is."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="maltlog-damage-")
        cls.path = os.path.join(cls.dir, "runs.lcm")
        cls.written = synth(cls.path)
        with open(cls.path, "rb") as fh:
            cls.data = fh.read()
        cls.offsets = [e.offset for e in maltlog.EventLog(cls.path)]

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def write(self, name, data):
        path = os.path.join(self.dir, name)
        with open(path, "wb") as fh:
            fh.write(data)
        return path

    def test_bad_sync_word_loses_that_event_only(self):
        at = self.offsets[5]
        data = bytearray(self.data)
        data[at] ^= 0xFF
        log = maltlog.EventLog(self.write("bad_sync.lcm", bytes(data)))
        events = list(log)
        self.assertEqual(len(events), self.written - 1)
        self.assertEqual([(i.offset, "sync" in i.what) for i in log.issues], [(at, True)])
        self.assertEqual(events[5].offset, self.offsets[6])

    def test_garbage_between_events_loses_nothing(self):
        at = self.offsets[3]
        log = maltlog.EventLog(self.write("garbage.lcm", self.data[:at] + b"\x00junk\xed\xa1" + self.data[at:]))
        self.assertEqual(len(list(log)), self.written)
        self.assertEqual([i.offset for i in log.issues], [at])

    def test_truncated_tail_is_reported(self):
        log = maltlog.load(self.write("cut.lcm", self.data[:-5]))
        self.assertEqual(len(log.issues), 1)
        self.assertIn("truncated", log.issues[0].what)
        self.assertEqual(log.issues[0].offset, self.offsets[-1])
        last = list(log.runs.values())[-1]
        self.assertFalse(last.complete)
        self.assertIn("no end message (run cut short?)", last.problems)

    def test_cut_message_is_an_issue_not_an_exception(self):
        # A sample whose data is cut to its first 20 bytes, framed correctly.
        sample = next(e for e in maltlog.EventLog(self.path) if e.channel == maltlog.DEM_SAMPLE)
        channel = sample.channel.encode()
        cut = sample.data[:20]
        event = struct.pack(">IqqII", maltlog.SYNC_WORD, 0, 0, len(channel), len(cut)) + channel + cut
        log = maltlog.load(self.write("cut_message.lcm", event + self.data))
        self.assertEqual(len(log.issues), 1)
        self.assertEqual(log.issues[0].offset, 0)
        self.assertIn("penetration_sample_t", log.issues[0].what)
        self.assertTrue(all(r.complete for r in log.runs.values()))


class WrittenHere(unittest.TestCase):
    """A log framed here from the generated classes reads back field for field."""

    def test_round_trip_and_repeated_samples(self):
        header = malt_rt.dem_run_header_t()
        header.run_id = "r1"
        header.bed_type = "C"
        header.num_diameters = 2
        header.diameters = [1.7e-3, 2.3e-3]
        header.num_effects = 1
        header.effects = ["hertz"]
        samples = []
        for i in (0, 1, 1, 3):
            s = malt_rt.penetration_sample_t()
            s.run_id, s.index, s.depth, s.force_z = "r1", i, 1e-3 * i, 0.25 * i
            samples.append(s)
        end = malt_rt.dem_run_end_t()
        end.run_id, end.samples_sent = "r1", 4
        blob = b""
        for n, (channel, msg) in enumerate([(maltlog.DEM_HEADER, header)] + [(maltlog.DEM_SAMPLE, s) for s in samples]
                                           + [(maltlog.DEM_END, end), ("SOMETHING_ELSE", None)]):
            data = msg.encode() if msg is not None else b"not ours"
            blob += struct.pack(">IqqII", maltlog.SYNC_WORD, n, 1000 * n, len(channel), len(data)) + channel.encode() + data
        with tempfile.NamedTemporaryFile(suffix=".lcm", delete=False) as fh:
            fh.write(blob)
        try:
            log = maltlog.load(fh.name)
        finally:
            os.unlink(fh.name)
        run = log.runs["r1"]
        self.assertEqual(list(run.header.diameters), [1.7e-3, 2.3e-3])
        self.assertEqual(list(run.header.effects), ["hertz"])
        self.assertEqual([s.index for s in run.samples], [0, 1, 3])
        self.assertEqual(run.force, [0.0, 0.25, 0.75])
        self.assertEqual(run.problems, ["sample 1 repeated; the first kept", "samples 2 to 2 missing",
                                        "end says 4 samples sent, 3 read"])
        self.assertFalse(run.complete)
        self.assertEqual(log.other_events, 1)


@unittest.skipUnless(DOCS, "MALT_DOCS not set")
class DocsExample(unittest.TestCase):
    def test_the_example_in_docs_python_md_runs_on_a_synth_log(self):
        with open(os.path.join(DOCS, "python.md")) as fh:
            blocks = re.findall(r"```python\n(.*?)```", fh.read(), re.S)
        self.assertEqual(len(blocks), 1)
        with tempfile.TemporaryDirectory() as d:
            synth(os.path.join(d, "runs.lcm"))
            p = subprocess.run([sys.executable, "-c", blocks[0]], cwd=d, capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertNotIn("skipped", p.stdout)
            self.assertGreater(os.path.getsize(os.path.join(d, "forces.png")), 10000)


class CommandLine(unittest.TestCase):
    def run_module(self, *args):
        return subprocess.run([sys.executable, "-m", "maltlog", *args], capture_output=True, text=True)

    @unittest.skipUnless(DATA, "MALT_REPLAY_DATA not set")
    def test_summary_of_a_malt_sim_run(self):
        # Recorded from malt-sim run sim/scenes/small_cone.toml; replay's
        # committed report of it counts 18 DEPTH frames for this run.
        p = self.run_module(os.path.join(DATA, "inputs", "dem_malt_sim_small_cone.lcm"))
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("1 runs", p.stdout)
        self.assertRegex(p.stdout, r"run small-cone-seed1: bed C, cone 30\.0 deg, engine malt-sim; 18 samples.*; complete")

    def test_directory_and_empty_file_are_errors(self):
        with tempfile.TemporaryDirectory() as d:
            p = self.run_module(d)
            self.assertEqual(p.returncode, 1)
            self.assertIn("cannot read", p.stderr)
            with self.assertRaises(OSError):
                maltlog.load(d)
            empty = os.path.join(d, "empty.lcm")
            open(empty, "wb").close()
            p = self.run_module(empty)
            self.assertEqual(p.returncode, 1)
            self.assertIn("holds no LCM event", p.stderr)

    def test_usage(self):
        self.assertEqual(self.run_module().returncode, 2)
        self.assertEqual(self.run_module("--help").returncode, 0)


if __name__ == "__main__":
    unittest.main()
