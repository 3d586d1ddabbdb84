"""The synthesis sweep (scripts/pareto.py) and the II choice of scripts/synth.py, on a generated
tree of small cores with fake syntheses (tests/synth/fake_synth.py): a real synthesis takes
minutes, and what is tested here is the choice of points, the front, the cache and the Dask
path, not Yosys. Run with the build venv's python (Dask distributed): tests/tests.cmake.
"""
import contextlib
import io
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "scripts"))
sys.path.insert(0, HERE)
import fake_synth  # noqa: E402
import pareto  # noqa: E402
import report_pareto  # noqa: E402
import synth  # noqa: E402
import synth_results  # noqa: E402

from rtl_gen.manifest import CoreDesc, Port, Variant  # noqa: E402

# tiny: one kernel at three IIs; mixed: operators (layout "op") beside a kernel at two IIs
# (layout "k"), as a floating-point format has them; twokernels: two layouts of several IIs each
CORES = {"tiny": [("pipe", 1, "t"), ("ii3", 3, "t"), ("fold", 8, "t")],
         "mixed": [("add", 1, "op"), ("mul", 1, "op"), ("kpipe", 1, "k"), ("kii4", 4, "k")],
         "twokernels": [("apipe", 1, "a"), ("afold", 5, "a"), ("bpipe", 1, "b"), ("bfold", 9, "b")]}
OPTS = {"generic": True, "ecp5": True, "freq": 150.0, "seed": 1, "speed": 8, "router": "router1",
        **fake_synth.TOOLS}
ARGV = ["--freq", "150.0", "--seed", "1", "--speed", "8", "--router", "router1"]


def read(path):
    with open(path) as f:
        return f.read()


def desc(core):
    return CoreDesc(kind="cordic", name=core, variants={
        v: Variant(f"kh_{core}_{v}", [f"kh_{core}_{v}.v"], 2 * ii + 3, ii, [Port("s_x", "in", 8)], layout=lay)
        for v, ii, lay in CORES[core]})


class Tree(unittest.TestCase):
    """A fresh build directory with the generated cores of CORES."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.build = self.tmp.name
        fake_synth.make_tree(self.build, CORES)
        self.out = os.path.join(self.build, "pareto")
        # the tool versions a stored result is compared with: the fake ones, no tool is asked
        synth_results._TOOLS.clear()
        synth_results._TOOLS.update(fake_synth.TOOLS)

    def tearDown(self):
        self.tmp.cleanup()

    def sweep(self, names, synthesize=fake_synth.synthesize, connect_to=None, argv=ARGV):
        """pareto.sweep on this tree: (points, errors, stderr, times connect_to was called)."""
        opened = []

        def connect():
            opened.append(1)
            return (connect_to or in_process)()
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            points, errors = pareto.sweep(self.build, "tiny", names, OPTS, argv, connect_to=connect,
                                          synthesize=synthesize, out_dir=self.out)
        return points, errors, err.getvalue(), len(opened)


def in_process():
    from distributed import Client, LocalCluster
    cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None)
    return Client(cluster), cluster


class FrontTest(unittest.TestCase):
    def test_front_is_exactly_the_points_no_other_has_fewer_lut4_and_more_results(self):
        # worked by hand: b and its twin d tie (neither beats the other), c loses to b on both,
        # g loses to a on results at equal area, h to b on area at equal results, e has no
        # place-and-route result
        pts = {"a": (100, 1e6), "b": (200, 5e6), "c": (300, 4e6), "d": (200, 5e6), "e": (150, None),
               "f": (400, 2e7), "g": (100, 0.5e6), "h": (250, 5e6)}
        points = [{"variant": k, "lut4": a, "results_per_s": r} for k, (a, r) in pts.items()]
        on = {points[i]["variant"] for i in pareto.front(points)}
        self.assertEqual(on, {"a", "b", "d", "f"})
        marked = {p["variant"]: p["on_front"] for p in pareto.mark_front(points)}
        self.assertEqual(marked, {"a": True, "b": True, "c": False, "d": True, "e": None, "f": True, "g": False,
                                  "h": False})

    def test_a_point_is_rated_by_fmax_over_ii_per_lut4_and_latency_in_ns(self):
        # 100 MHz at II 4: 25e6 results/s; over 2,000 LUT4 slots 12.5e6 per 1,000; 10 cycles 100 ns
        job = {"core": "tiny", "variant": "ii4", "module": "m", "ii": 4, "fingerprint": "f" * 64}
        res = fake_synth.result(job, 2000, 100.0)
        res["latency_cycles"] = 10
        p = pareto.summary(res, "ii4")
        self.assertEqual((p["results_per_s"], p["results_per_s_per_klut4"], p["latency_ns"]), (25e6, 12.5e6, 100.0))
        self.assertEqual((p["lut4"], p["ff"], p["ge"], p["seed"]), (2000, 1000, 20000.0, 1))

    def test_a_point_that_was_not_placed_has_no_results_per_s_and_is_not_on_the_front(self):
        job = {"core": "tiny", "variant": "pipe", "module": "m", "ii": 1, "fingerprint": "f" * 64}
        res = fake_synth.result(job, 90000, None)
        res["ecp5"]["error"] = "Design utilisation exceeds the device"
        p = pareto.mark_front([pareto.summary(res, "pipe")])[0]
        self.assertIsNone(p["results_per_s"])
        self.assertIsNone(p["on_front"])
        self.assertIn("does not fit", p["fmax_note"])

    def test_local_cluster_has_a_worker_per_20_gib_at_most_one_per_cpu_and_at_least_one(self):
        gib = 2**30
        self.assertEqual(pareto.local_workers(2, 23 * gib), 1)    # this machine: 2 cores, 23 GiB
        self.assertEqual(pareto.local_workers(2, 100 * gib), 2)   # bounded by the cores
        self.assertEqual(pareto.local_workers(64, 256 * gib), 12)  # bounded by the memory
        self.assertEqual(pareto.local_workers(4, 8 * gib), 1)     # less than one synthesis' worth


class SelectTest(Tree):
    def test_ii_takes_the_variant_whose_manifest_has_it(self):
        self.assertEqual(synth.variant_for_ii(desc("tiny"), 3), ("ii3", None))
        self.assertEqual(synth.variant_for_ii(desc("tiny"), 8), ("fold", None))

    def test_ii_shared_by_operators_and_the_kernel_takes_the_kernels_and_says_so(self):
        v, note = synth.variant_for_ii(desc("mixed"), 1)
        self.assertEqual(v, "kpipe")
        self.assertIn("add, mul, kpipe", note)
        self.assertIn("taking kpipe", note)

    def test_ii_no_variant_has_is_an_error_listing_the_iis_there_are(self):
        with self.assertRaises(LookupError) as e:
            synth.variant_for_ii(desc("tiny"), 7)
        self.assertIn("no variant with II 7", str(e.exception))
        self.assertIn("1 (pipe), 3 (ii3), 8 (fold)", str(e.exception))

    def test_synth_py_exits_2_for_an_ii_the_core_lacks_and_names_its_iis(self):
        r = subprocess.run([sys.executable, os.path.join(TOP, "scripts", "synth.py"), "--build", self.build,
                            "--core", "tiny", "--ii", "7"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("'tiny' has no variant with II 7; its IIs: 1 (pipe), 3 (ii3), 8 (fold)", r.stderr)
        r = subprocess.run([sys.executable, os.path.join(TOP, "scripts", "synth.py"), "--build", self.build,
                            "--core", "tiny", "--ii", "3", "--variant", "fold"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("variant 'fold' has II 8, not II 3", r.stderr)

    def test_default_points_are_the_kernels_variants_largest_ii_first(self):
        self.assertEqual(pareto.select(desc("tiny")), ["fold", "ii3", "pipe"])
        self.assertEqual(pareto.select(desc("mixed")), ["kii4", "kpipe"])

    def test_points_by_name_or_ii_are_deduplicated_and_ordered_largest_ii_first(self):
        self.assertEqual(pareto.select(desc("tiny"), ["1", "fold", "8"]), ["fold", "pipe"])

    def test_points_with_an_unknown_ii_or_name_or_an_ambiguous_kernel_are_refused(self):
        for core, pts, why in (("tiny", ["7"], "no variant with II 7"), ("tiny", ["serial"], "no variant 'serial'"),
                               ("twokernels", None, "several kernels")):
            with self.assertRaises(pareto.Refused) as e:
                pareto.select(desc(core), pts)
            self.assertIn(why, str(e.exception))

    def test_pareto_py_exits_2_for_points_the_core_lacks(self):
        r = subprocess.run([sys.executable, os.path.join(TOP, "scripts", "pareto.py"), "--build", self.build,
                            "--core", "tiny", "--points", "3,7"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("no variant with II 7", r.stderr)


class CacheTest(Tree):
    def test_second_sweep_with_unchanged_fingerprints_synthesizes_nothing(self):
        names = ["fold", "ii3", "pipe"]
        first, errors, _, opened = self.sweep(names)
        self.assertEqual((sorted(c.split("@")[0] for c in fake_synth.calls(self.build)), errors, opened),
                         (sorted(names), {}, 1))
        again, errors, err, opened = self.sweep(names)
        self.assertEqual(len(fake_synth.calls(self.build)), 3)  # no new synthesis
        self.assertEqual((errors, opened), ({}, 0))  # and no cluster started
        for v in names:
            self.assertIn(f"pareto tiny: {v} (II", err)
        self.assertEqual(err.count(" cached, fingerprint "), 3)
        strip = lambda pts: [{k: p[k] for k in pareto.COLUMNS} for p in pts]  # noqa: E731
        self.assertEqual(strip(again), strip(first))

    def test_a_changed_source_resynthesizes_that_point_only_and_a_changed_comment_none(self):
        self.sweep(["fold", "ii3", "pipe"])
        v = os.path.join(self.build, "gen", "tiny", "kh_tiny_pipe.v")
        text = read(v)
        with open(v, "w") as f:  # a comment is not the circuit (synth.fingerprint drops comments)
            f.write(text.replace("// one result per", "// a result every"))
        self.sweep(["fold", "ii3", "pipe"])
        self.assertEqual(len(fake_synth.calls(self.build)), 3)
        f = os.path.join(self.build, "gen", "tiny", "kh_tiny_fold.v")
        text = read(f)
        with open(f, "w") as g:  # the circuit changes
            g.write(text.replace("8'd8", "8'd9"))
        _, _, err, _ = self.sweep(["fold", "ii3", "pipe"])
        self.assertEqual([c.split("@")[0] for c in fake_synth.calls(self.build)][3:], ["fold"])
        self.assertEqual(err.count(" cached, fingerprint "), 2)

    def test_a_later_sweep_of_other_points_keeps_the_earlier_points_that_still_stand(self):
        self.sweep(["fold"])
        points, _, _, _ = self.sweep(["pipe"])
        self.assertEqual([p["variant"] for p in points], ["fold", "pipe"])
        doc = json.loads(read(os.path.join(self.out, "tiny.json")))
        self.assertEqual([p["variant"] for p in doc["points"]], ["fold", "pipe"])
        csv = read(os.path.join(self.out, "tiny.csv")).splitlines()
        self.assertEqual(csv[0].split(","), pareto.COLUMNS)
        self.assertEqual(len(csv), 3)


    def test_points_of_another_placer_seed_keep_their_variant_names_and_their_cache(self):
        argv = ARGV + ["--tag", "_s2"]  # what pareto.synth_argv gives synth.py for --seed 2
        self.sweep(["fold"], argv=argv)
        self.assertTrue(os.path.exists(os.path.join(self.build, "synth", "tiny_fold_s2.json")))
        points, _, err, _ = self.sweep(["pipe", "fold"], argv=argv)
        self.assertEqual([p["variant"] for p in points], ["fold", "pipe"])
        self.assertEqual(err.count(" cached, fingerprint "), 1)


class ReportTest(Tree):
    def test_report_shows_a_kept_point_only_while_its_fingerprint_matches_the_tree(self):
        self.sweep(["fold", "ii3", "pipe"])
        f = os.path.join(self.build, "gen", "tiny", "kh_tiny_fold.v")
        text = read(f)
        with open(f, "w") as g:
            g.write(text.replace("8'd8", "8'd9"))
        [(core, stand, stale)] = report_pareto.fronts(self.build, kept=self.out)
        self.assertEqual((core, [p["variant"] for p in stand], [p["variant"] for p in stale]),
                         ("tiny", ["ii3", "pipe"], ["fold"]))
        md = report_pareto.section(self.build, plots=self.build, kept=self.out)
        self.assertIn("| ii3 | 3 |", md)
        self.assertNotIn("| fold |", md)
        self.assertIn("POINTS=fold", md)
        self.assertGreater(os.path.getsize(os.path.join(self.build, "pareto_tiny.png")), 1000)


class DaskTest(Tree):
    @classmethod
    def setUpClass(cls):
        from distributed import LocalCluster
        # worker processes import fake_synth and pareto's task from these folders
        os.environ["PYTHONPATH"] = os.pathsep.join([HERE, os.path.join(TOP, "scripts"), TOP])
        cls.cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                                   dashboard_address=None)

    @classmethod
    def tearDownClass(cls):
        cls.cluster.close()

    def client(self):
        # as --scheduler ADDRESS: sweep closes this client, the cluster stays for the next test
        return pareto.connect(self.cluster.scheduler_address)

    def test_points_run_in_worker_processes_and_their_results_make_the_front(self):
        points, errors, err, _ = self.sweep(["fold", "ii3", "pipe"], connect_to=self.client)
        self.assertEqual(errors, {})
        pids = {c.split("@")[1] for c in fake_synth.calls(self.build)}
        self.assertNotIn(str(os.getpid()), pids)
        for v in ("fold", "ii3", "pipe"):
            self.assertIn(f"pareto tiny: {v} began on tcp://127.0.0.1:", err)
        self.assertIn("3 of 3 points done", err)
        # the fake's numbers: 1000 // II slots at 100 + II MHz, so more area buys more results
        self.assertEqual([(p["variant"], p["lut4"], p["results_per_s"], p["on_front"]) for p in points],
                         [("fold", 125, 13500000, True), ("ii3", 333, 34333333, True), ("pipe", 1000, 101000000, True)])
        doc = json.loads(read(os.path.join(self.out, "tiny.json")))
        self.assertEqual(len(doc["points"]), 3)
        self.assertTrue(os.path.exists(os.path.join(self.build, "synth", "tiny_ii3.json")))

    def test_a_result_with_another_fingerprint_is_refused(self):
        points, errors, _, _ = self.sweep(["fold", "pipe"], synthesize=fake_synth.synthesize_wrong,
                                          connect_to=self.client)
        self.assertEqual(points, [])
        self.assertEqual(sorted(errors), ["fold", "pipe"])
        self.assertIn("another fingerprint", errors["fold"])

    def test_a_failed_point_is_reported_and_the_others_are_written(self):
        points, errors, err, _ = self.sweep(["fold", "ii3", "pipe"], synthesize=fake_synth.synthesize_failing,
                                            connect_to=self.client)
        self.assertEqual(list(errors), ["ii3"])
        self.assertIn("out of memory", errors["ii3"])
        self.assertIn("pareto tiny: ii3 (II 3) failed", err)
        self.assertEqual([p["variant"] for p in points], ["fold", "pipe"])


if __name__ == "__main__":
    unittest.main()


class WrapperTest(unittest.TestCase):
    """synth.py's out-of-context wrapper: the tree reduction gives dout the XOR of every output
    bit (as the one-cycle reduction does), through registers of at most four inputs each."""

    def test_tree_wrapper_is_the_xor_of_every_output_bit_four_inputs_per_register(self):
        import random
        import re
        rnd = random.Random(5)
        for width in (1, 3, 4, 5, 16, 17, 390):
            meta = {"inputs": [("s_a", 3)], "outputs": [("m_y", width)]}
            text = synth.wrapper(meta, "core", "tree")
            self.assertNotIn("^so;", text)
            steps = re.findall(r"(xt\d+)\[(\d+)\] <= \^(\w+)\[(\d+):(\d+)\];", text)
            last = re.search(r"dout <= (\w+)\[0\];", text).group(1)
            for _ in range(20):
                vals = {"so": [rnd.randint(0, 1) for _ in range(width + 2)]}
                for dst, i, src, hi, lo in steps:
                    self.assertLessEqual(int(hi) - int(lo), 3)
                    vals.setdefault(dst, {})[int(i)] = sum(vals[src][b] for b in range(int(lo), int(hi) + 1)) % 2
                self.assertEqual(vals[last][0], sum(vals["so"]) % 2, width)

    def test_xor_wrapper_is_the_default_of_the_function_and_refuses_other_names(self):
        meta = {"inputs": [("s_a", 3)], "outputs": [("m_y", 8)]}
        self.assertIn("dout <= ^so;", synth.wrapper(meta, "core"))
        with self.assertRaises(ValueError):
            synth.wrapper(meta, "core", "ring")
