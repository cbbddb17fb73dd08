#!/usr/bin/env python3
"""Self-check of tools/peer/run_all.py's table rewrite: python3 tools/peer/test_bench.py

Needs no OpenCV and builds nothing: the harnesses here are small scripts written to a
temporary directory."""
import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_all  # noqa: E402

DOC = """# Benchmarks

<!-- bench:machine -->
old machine
<!-- /bench:machine -->

## A

Prose before, kept.

<!-- bench:a -->
| old | a |
|---|---|
<!-- /bench:a -->

Prose after, with a figure: 1.23 ms.

## B

<!-- bench:b -->
| old | b |
|---|---|
<!-- /bench:b -->
"""


class Rewrite(unittest.TestCase):
    def test_replaces_only_the_block(self):
        out = run_all.rewrite(DOC, "a", "| new |\n|---|\n")
        self.assertIn("<!-- bench:a -->\n| new |\n|---|\n<!-- /bench:a -->", out)
        self.assertEqual(out.replace("| new |\n|---|\n", "| old | a |\n|---|---|\n"), DOC)

    def test_idempotent(self):
        once = run_all.rewrite(DOC, "b", "x\n\n| t |\n|---|")
        self.assertEqual(run_all.rewrite(once, "b", "x\n\n| t |\n|---|"), once)

    def test_empty_block(self):
        out = run_all.rewrite(DOC, "a", "")
        self.assertIn("<!-- bench:a -->\n<!-- /bench:a -->", out)
        self.assertIn("| new |", run_all.rewrite(out, "a", "| new |\n|---|"))

    def test_missing_duplicate_and_reversed_markers(self):
        with self.assertRaises(run_all.MarkerError):
            run_all.rewrite(DOC, "c", "x")
        with self.assertRaises(run_all.MarkerError):
            run_all.rewrite(DOC + "<!-- bench:a -->\n", "a", "x")
        with self.assertRaises(run_all.MarkerError):
            run_all.rewrite("<!-- /bench:a -->\n<!-- bench:a -->\n", "a", "x")

    def test_marker_must_be_its_own_line(self):
        with self.assertRaises(run_all.MarkerError):
            run_all.find_block("see `<!-- bench:a -->` and <!-- /bench:a -->\n", "a")

    def test_table_of(self):
        self.assertIsNone(run_all.table_of("no table here\n"))
        self.assertIsNone(run_all.table_of('{"json": 1}\n'))
        self.assertEqual(run_all.table_of("\nhead\n\n| a |\n|---:|\n| 1 |\n\n"),
                         "head\n\n| a |\n|---:|\n| 1 |")


class Run(unittest.TestCase):
    """main() over a document with one harness that works and one that fails."""

    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="test-bench-")
        self.doc = os.path.join(self.dir, "BENCHMARKS.md")
        with open(self.doc, "w") as f:
            f.write(DOC)
        good = os.path.join(self.dir, "good.py")
        with open(good, "w") as f:
            f.write("import sys\nprint('header ' + sys.argv[1])\nprint()\n"
                    "print('| op | ratio |')\nprint('|---|---:|')\nprint('| x | 0.50 |')\n")
        bad = os.path.join(self.dir, "bad.py")
        with open(bad, "w") as f:
            f.write("import sys\nprint('| half |')\nsys.exit('broken')\n")
        self.saved = run_all.HARNESSES
        run_all.HARNESSES = [run_all.Harness("a", good, ["{dir}"]),
                             run_all.Harness("b", bad)]

    def tearDown(self):
        run_all.HARNESSES = self.saved
        shutil.rmtree(self.dir)

    def read(self):
        with open(self.doc) as f:
            return f.read()

    def test_failed_harness_keeps_its_table(self):
        rc = run_all.main(["--file", self.doc, "--note", "test note"])
        self.assertEqual(rc, 1)
        text = self.read()
        self.assertIn("| x | 0.50 |", text)
        self.assertNotIn("| old | a |", text)
        self.assertIn(run_all.block(DOC, "b"), text)  # b's old table, untouched
        self.assertIn("Prose before, kept.", text)
        self.assertIn("Prose after, with a figure: 1.23 ms.", text)
        machine = run_all.block(text, "machine")
        self.assertIn("Last full run", machine)
        self.assertIn("sections a; failed, old table kept: b", machine)
        self.assertIn("test note", machine)
        self.assertNotIn("old machine", machine)
        # Outside the blocks, nothing moved.
        for key in ("machine", "a", "b"):
            text = run_all.rewrite(text, key, run_all.block(DOC, key))
        self.assertEqual(text, DOC)

    def test_only_and_dry_run(self):
        self.assertEqual(run_all.main(["--file", self.doc, "--only", "a", "--dry-run"]), 0)
        self.assertEqual(self.read(), DOC)
        self.assertEqual(run_all.main(["--file", self.doc, "--only", "a"]), 0)
        self.assertIn(run_all.block(DOC, "b"), self.read())

    def test_partial_runs_keep_the_full_runs_machine(self):
        run_all.main(["--file", self.doc, "--note", "full"])
        full = run_all.block(self.read(), "machine")
        run_all.main(["--file", self.doc, "--only", "a", "--note", "first"])
        run_all.main(["--file", self.doc, "--only", "a", "--note", "second"])
        machine = run_all.block(self.read(), "machine")
        self.assertTrue(machine.startswith(full.rstrip("\n")))
        self.assertEqual(machine.count(run_all.PARTIAL), 1)
        bullets = [line for line in machine.splitlines() if line.startswith("- ")]
        self.assertEqual(len(bullets), 2)
        self.assertIn("sections a.", bullets[0])
        self.assertIn("(first)", bullets[0])
        self.assertIn("(second)", bullets[1])
        run_all.main(["--file", self.doc, "--note", "full again"])
        self.assertNotIn(run_all.PARTIAL, run_all.block(self.read(), "machine"))

    def test_unknown_key_and_missing_marker_stop_before_running(self):
        with self.assertRaises(SystemExit):
            run_all.main(["--file", self.doc, "--only", "nope"])
        with open(self.doc, "w") as f:
            f.write(DOC.replace("<!-- /bench:b -->\n", ""))
        with self.assertRaises(SystemExit):
            run_all.main(["--file", self.doc])
        self.assertNotIn("| x | 0.50 |", self.read())


if __name__ == "__main__":
    unittest.main()
