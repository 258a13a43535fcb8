"""tools/accuracy_vs_time and the readers under it (tools/pylib): the error measures on
constructed cases, the scene edits, and the tool end to end on a small scene (two settings per
knob, no audit: the audit's own tests are tests/scenes').

    python3 test_accuracy_vs_time.py --source SRC --build BUILD --work DIR
"""
import argparse
import csv
import math
import pathlib
import shutil
import subprocess
import sys
import tomllib
import unittest

ARGS = None


def vtk(path, kind, points, lines=None):
    """A VTK XML file with ascii arrays, as filosim's readers accept them."""
    pts = " ".join(f"{c:.17g}" for p in points for c in p)
    body = f'<Points><DataArray type="Float64" Name="Points" format="ascii">{pts}</DataArray></Points>'
    if lines is not None:
        conn, offsets, n = [], [], 0
        for line in lines:
            conn += line
            n += len(line)
            offsets.append(n)
        body += ('<Lines><DataArray type="Int64" Name="connectivity" format="ascii">'
                 f'{" ".join(map(str, conn))}</DataArray>'
                 '<DataArray type="Int64" Name="offsets" format="ascii">'
                 f'{" ".join(map(str, offsets))}</DataArray></Lines>')
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f'<?xml version="1.0"?><VTKFile type="{kind}"><{kind}><Piece>{body}'
                    f'</Piece></{kind}></VTKFile>')


def fake_run(folder, shift):
    """Two frames of one body (4 nodes) and two filopodia (3 nodes each), all moved by shift."""
    for frame in ("000", "001"):
        body = [[i, 2.0 * i, 0.5] for i in range(4)]
        fil = [[0, 0, i] for i in range(3)] + [[1, 1, i] for i in range(3)]
        move = lambda pts: [[a + b for a, b in zip(p, shift)] for p in pts]
        vtk(folder / "meshes" / f"cells_{frame}.vtu", "UnstructuredGrid", move(body))
        vtk(folder / "meshes" / f"filopodia_{frame}.vtp", "PolyData", move(fil),
            lines=[[0, 1, 2], [3, 4, 5]])


class Measures(unittest.TestCase):
    def setUp(self):
        self.root = pathlib.Path(ARGS.work) / "measures"
        shutil.rmtree(self.root, ignore_errors=True)

    def test_identical_runs_have_zero_error(self):
        import filosim_outputs as o
        fake_run(self.root / "a", (0, 0, 0))
        d = o.NodeDistances(self.root / "a", self.root / "a")
        self.assertEqual(d.nodes_rms(), 0.0)
        self.assertEqual(o.rms(d.tips), 0.0)

    def test_a_known_displacement_gives_its_rms(self):
        import filosim_outputs as o
        fake_run(self.root / "a", (0, 0, 0))
        fake_run(self.root / "b", (0.3, 0.4, 0.0))  # |shift| = 0.5
        d = o.NodeDistances(self.root / "a", self.root / "b")
        self.assertAlmostEqual(d.nodes_rms(), 0.5, places=12)
        self.assertEqual(len(d.tips), 4)  # two filopodia, two frames
        self.assertAlmostEqual(o.rms(d.tips), 0.5, places=12)
        # One node moved further in one frame: the RMS follows it exactly.
        vtk(self.root / "b" / "meshes" / "cells_001.vtu", "UnstructuredGrid",
            [[i, 2.0 * i, 0.5] for i in range(3)] + [[3 + 2.0, 6.0, 0.5]])
        d = o.NodeDistances(self.root / "a", self.root / "b")
        bodies_and_fil = [0.5] * 4 + [0.0] * 3 + [2.0] + [0.5] * 12
        expected = math.sqrt(sum(x * x for x in bodies_and_fil) / len(bodies_and_fil))
        self.assertAlmostEqual(d.nodes_rms(), expected, places=12)

    def test_different_node_counts_are_refused(self):
        import filosim_outputs as o
        fake_run(self.root / "a", (0, 0, 0))
        fake_run(self.root / "b", (0, 0, 0))
        vtk(self.root / "b" / "meshes" / "cells_000.vtu", "UnstructuredGrid", [[0, 0, 0]])
        with self.assertRaises(ValueError):
            o.NodeDistances(self.root / "a", self.root / "b")


class ImageMeasures(unittest.TestCase):
    def setUp(self):
        self.root = pathlib.Path(ARGS.work) / "images"
        shutil.rmtree(self.root, ignore_errors=True)

    def write(self, run, folder, name, array):
        import tifffile
        path = self.root / run / folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        tifffile.imwrite(path, array)

    def test_relative_l2_of_identical_and_scaled_frames(self):
        import numpy
        import image_measures as m
        frame = numpy.arange(2 * 3 * 4, dtype=numpy.uint16).reshape(2, 3, 4) + 100
        for t in ("t000.tif", "t001.tif"):
            self.write("a", "01", t, frame)
            self.write("b", "01", t, 2 * frame)
        self.assertEqual(m.relative_l2(self.root / "a", self.root / "a"), 0.0)
        # ||a − 2a|| / ||2a|| = 1/2, over both frames together.
        self.assertAlmostEqual(m.relative_l2(self.root / "a", self.root / "b"), 0.5, places=12)

    def test_seg_of_identical_shifted_and_lost_objects(self):
        import numpy
        import image_measures as m
        reference = numpy.zeros((1, 10, 10), dtype=numpy.uint16)
        reference[0, 2:6, 2:6] = 1  # 16 voxels
        reference[0, 7:9, 7:9] = 2  # 4 voxels
        self.write("ref", "01_GT/SEG", "man_seg000.tif", reference)
        self.assertEqual(m.seg(self.root / "ref", self.root / "ref"), 1.0)
        shifted = numpy.zeros_like(reference)
        shifted[0, 3:7, 2:6] = 5  # cell 1 moved by a row: 12 of its 16 voxels, union 20
        shifted[0, 7, 7] = 6      # cell 2 covered by a quarter only: no match
        self.write("run", "01_GT/SEG", "man_seg000.tif", shifted)
        self.assertAlmostEqual(m.seg(self.root / "run", self.root / "ref"), (12 / 20 + 0) / 2,
                               places=12)

    def test_different_frames_are_refused(self):
        import numpy
        import image_measures as m
        self.write("a", "01", "t000.tif", numpy.ones((1, 2, 2), dtype=numpy.uint16))
        self.write("b", "01", "t001.tif", numpy.ones((1, 2, 2), dtype=numpy.uint16))
        with self.assertRaises(ValueError):
            m.relative_l2(self.root / "a", self.root / "b")


class SceneEdit(unittest.TestCase):
    TEXT = ('format = 1\n[scene]\nname = "x" # a comment\n\n[solver]\ntolerance = 1e-6\n'
            'optics_like = [\n  "a",\n  "b",\n]\nthreads = 2\n[effects]\ntexture = true\n')

    def test_replaces_inserts_and_appends(self):
        from scene_edit import set_key
        out = set_key(self.TEXT, "solver", "tolerance", "1e-3")
        self.assertEqual(tomllib.loads(out)["solver"]["tolerance"], 1e-3)
        self.assertIn("# a comment", out)  # the rest is kept as it was
        out = set_key(out, "solver", "optics_like", "[]")  # a value over several lines
        parsed = tomllib.loads(out)
        self.assertEqual(parsed["solver"]["optics_like"], [])
        self.assertEqual(parsed["solver"]["threads"], 2)
        out = set_key(out, "effects", "optics", "[]")  # inserted into its table
        self.assertEqual(tomllib.loads(out)["effects"], {"optics": [], "texture": True})
        out = set_key(out, "output", "meshes", "true")  # a new table
        self.assertTrue(tomllib.loads(out)["output"]["meshes"])

    def test_inline_tables_of_every_cell(self):
        from scene_edit import set_inline
        text = ('[[cell]]\nbody = { center = [1, 2], roughness = { amplitude = "0.6 um" } }\n'
                '[[cell.filopodium]]\nbody = { mesh_size = "3 um" }\n'
                '[[cell]]\nbody = { radius = "3 um", mesh_size = "1 um" } # kept\n')
        out = set_inline(text, "cell", "body", "mesh_size", '"0.5 um"')
        cells = tomllib.loads(out)["cell"]
        self.assertEqual([c["body"]["mesh_size"] for c in cells], ["0.5 um", "0.5 um"])
        self.assertEqual(cells[0]["body"]["roughness"], {"amplitude": "0.6 um"})
        self.assertEqual(cells[1]["body"]["radius"], "3 um")
        # The filopodium's own table is not a cell's.
        self.assertEqual(cells[0]["filopodium"][0]["body"]["mesh_size"], "3 um")
        self.assertIn("# kept", out)
        with self.assertRaises(ValueError):
            set_inline(text, "cell", "filopodia", "segment_length", '"0.1 um"')

    def test_an_unreadable_result_is_refused(self):
        from scene_edit import set_key
        with self.assertRaises(ValueError):
            set_key(self.TEXT, "solver", "tolerance", "1e-6 um")


def load_tool():
    import importlib.machinery
    import importlib.util
    path = str(pathlib.Path(ARGS.source) / "tools" / "accuracy_vs_time")
    loader = importlib.machinery.SourceFileLoader("accuracy_vs_time", path)
    module = importlib.util.module_from_spec(importlib.util.spec_from_loader(loader.name, loader))
    loader.exec_module(module)
    return module


class FailedSettings(unittest.TestCase):
    def test_a_failed_run_is_reported_and_never_recommended(self):
        tool = load_tool()
        failed = tool.measure(None, tool.RunFailed(1, "filosim: error: step 163: diverged"), None)
        self.assertTrue(failed["status"].startswith("failed (exit 1): filosim: error: step 163"))
        self.assertEqual(failed["error"], math.inf)
        rows = [dict(failed, knob="k", setting="coarse", is_reference=False, is_default=False),
                dict(knob="k", setting="fine", is_reference=False, is_default=True, status="ok",
                     error=1e-4, cost_seconds=2.0, smallest_gap_um=0.005)]
        self.assertEqual(tool.recommendation(rows, "k", 1e-3), "cheapest within 0.001 um: fine")
        rows[1]["smallest_gap_um"] = -0.03  # penetrating beyond the audit's bound
        self.assertIn("no setting", tool.recommendation(rows, "k", 1e-3))


class Repeats(unittest.TestCase):
    def test_the_cost_is_the_median_of_the_repeats(self):
        tool = load_tool()
        runner = tool.Runner(pathlib.Path("build"), pathlib.Path("out"), 1, False, repeats=3)
        seconds = {"a": 5.0, "a.repeat1": 1.0, "a.repeat2": 2.0, "b": 7.0}
        runner.timed["a"] = ["a", "a.repeat1", "a.repeat2"]
        self.assertEqual(runner.cost("a", seconds.get), 2.0)
        self.assertEqual(runner.cost("b", seconds.get), 7.0)  # a run without repeats
        runner.timed["a"].pop()
        self.assertEqual(runner.cost("a", seconds.get), 3.0)  # even count: the middle two


class EndToEnd(unittest.TestCase):
    def test_two_settings_per_knob_on_a_small_scene(self):
        out = pathlib.Path(ARGS.work) / "study"
        shutil.rmtree(out, ignore_errors=True)
        source = pathlib.Path(ARGS.source)
        done = subprocess.run(
            [sys.executable, str(source / "tools" / "accuracy_vs_time"),
             str(source / "scenes" / "examples" / "two_cells_touching.toml"), "-o", str(out),
             "-b", ARGS.build, "--quick", "--no-audit", "--threads", "1",
             "--knobs", "pgs_tolerance,free_motion_tolerance,time_step,compliance,mesh_size,"
             "particle_density"],
            capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(out / "accuracy-vs-time.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(list(rows[0])[:6], ["knob", "setting", "cost_seconds", "error",
                                             "error_unit", "reference_setting"])
        per_knob = {}
        for r in rows:
            per_knob.setdefault(r["knob"], []).append(r)
        self.assertEqual(sorted(per_knob), ["compliance", "free_motion_tolerance", "mesh_size",
                                            "particle_density", "pgs_tolerance", "time_step"])
        self.assertEqual({r["error_unit"] for r in per_knob["mesh_size"]}, {"1 - SEG"})
        self.assertEqual({r["error_unit"] for r in per_knob["particle_density"]}, {"relative L2"})
        for knob, mine in per_knob.items():
            reference = [r for r in mine if r["is_reference"] == "True"]
            self.assertEqual(len(reference), 1, knob)
            self.assertEqual(float(reference[0]["error"]), 0.0)  # the reference against itself
            for r in mine:
                self.assertGreaterEqual(float(r["error"]), 0.0)
                self.assertGreater(float(r["cost_seconds"]), 0.0)
            self.assertTrue((out / f"{knob}.png").stat().st_size > 1000)
        # A coarser time step moves the cells differently; the warped compliance spreads the
        # contact differently: neither can be exactly the reference. A coarser mesh makes other
        # cell masks, fewer particles another texture.
        for knob in ("time_step", "compliance", "mesh_size", "particle_density"):
            self.assertTrue(any(float(r["error"]) > 0 for r in per_knob[knob]), knob)
        report = (out / "accuracy-vs-time.md").read_text()
        for knob in per_knob:
            self.assertIn(f"## {knob}", report)
            self.assertIn(f"({knob}.png)", report)

    def test_bad_arguments_exit_2(self):
        source = pathlib.Path(ARGS.source)
        done = subprocess.run(
            [sys.executable, str(source / "tools" / "accuracy_vs_time"),
             str(source / "scenes" / "examples" / "two_cells_touching.toml"),
             "--knobs", "no_such_knob", "-b", ARGS.build], capture_output=True, text=True)
        self.assertEqual(done.returncode, 2)
        self.assertIn("no_such_knob", done.stderr)


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    parser.add_argument("--build", required=True)
    parser.add_argument("--work", required=True)
    ARGS, rest = parser.parse_known_args()
    sys.path.insert(0, str(pathlib.Path(ARGS.source) / "tools" / "pylib"))
    result = unittest.main(argv=[sys.argv[0]] + rest, exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
