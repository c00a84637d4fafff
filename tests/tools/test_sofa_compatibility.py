#!/usr/bin/python3
"""tools/sofa-compatibility.py: message classification, fragments, and the
whole script on scenes written for it (tests/data/sofa-compat/: one that runs,
an unknown component, an unknown attribute, a missing file, an unreadable
file, a bad template, one that fails at run time, one built from an included
fragment; tests/tools/data/sofa-compat-faults/: a crash, a hang and a memory
blow-up). Run by ctest with FLEXGRAPH_BINARY set to the program.
"""

import json
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(SOURCE, "tools", "sofa-compatibility.py")
DATA = os.path.join(SOURCE, "tests", "data", "sofa-compat")
FAULTS = os.path.join(SOURCE, "tests", "tools", "data", "sofa-compat-faults")
sys.path.insert(0, os.path.join(SOURCE, "tools"))

from sofa_compat import families, messages, runner, scenes, tally  # noqa: E402
from sofa_compat.messages import Blocker  # noqa: E402


def flexgraph():
    program = os.environ.get("FLEXGRAPH_BINARY", "")
    if not os.access(program, os.X_OK):
        raise AssertionError("set FLEXGRAPH_BINARY to the flexgraph program (ctest does)")
    return program


def run_script(folder, *arguments, environment=None):
    """(exit code, terminal output, JSON results) of the script on `folder`."""
    with tempfile.TemporaryDirectory() as work:
        results = os.path.join(work, "results.json")
        command = ["/usr/bin/python3", SCRIPT, folder, "--json", results] + list(arguments)
        if "--flexgraph" not in arguments:
            command += ["--flexgraph", flexgraph()]
        done = subprocess.run(command, capture_output=True, text=True, timeout=600, env=environment)
        data = None
        if os.path.exists(results):
            with open(results, encoding="utf-8") as f:
                data = json.load(f)
        return done.returncode, done.stdout + done.stderr, data


def blockers_by_scene(data):
    return {s["scene"]: [(b["category"], b["detail"]) for b in s["blockers"]] for s in data["scenes"]}


class Classification(unittest.TestCase):
    """Error lines as flexgraph prints them, to categories."""

    def classify(self, line):
        errors = messages.error_lines(line)
        self.assertEqual(len(errors), 1, line)
        return messages.classify(errors[0], "/nowhere", lambda text: text)

    def test_each_category_from_its_message(self):
        cases = {
            "a.scn:3: error: /root/n/C: unknown component <CollisionPipeline>; did you mean 'X'?": (
                messages.UNKNOWN_COMPONENT,
                "CollisionPipeline",
            ),
            "a.scn:3: error: /root/M: unknown component <MeshOBJLoader>: a SOFA component flexgraph does not "
            "provide": (messages.UNKNOWN_COMPONENT, "MeshOBJLoader"),
            "a.scn:4: error: /root/mass: unknown attribute 'ghost' of <UniformMass>": (
                messages.UNKNOWN_ATTRIBUTE,
                "UniformMass.ghost",
            ),
            "a.scn:5: error: /root/d: template 'Vec1' is not available for <MechanicalObject>; available: Vec3d": (
                messages.TEMPLATE,
                "MechanicalObject template Vec1",
            ),
            "a.scn:5: error: /root/m: template '' is not available for <RigidMapping>; available: Rigid3d,Vec3d": (
                messages.TEMPLATE,
                "RigidMapping template (empty)",
            ),
            "a.scn:6: error: /root/p: plugin 'SofaMatrix' not found; searched:": (messages.PLUGIN, "SofaMatrix"),
            "a.scn:7: error: /root: cannot open scene file 'Objects/T.xml': no such file": (
                messages.FILE,
                "Objects/T.xml (no such file)",
            ),
            "a.scn:8: error: /root/l: MeshGmshLoader: m.msh: cannot open the mesh file (no such file)": (
                messages.FILE,
                "m.msh (no such file)",
            ),
            "a.scn:8: error: /root/v: OglModel: texturename: t/x.png: cannot open the texture (no such file)": (
                messages.FILE,
                "t/x.png (no such file)",
            ),
            "a.scn:8: error: /root/l: MeshOBJLoader: cannot find 'mesh/x.obj': no such file in /a, /b": (
                messages.FILE,
                "mesh/x.obj (not on the data search path)",
            ),
            "a.scn:9: error: /root/B: unknown component <BoxConstraint>: one of SOFA's XML macros "
            "(examples/Objects/BoxConstraint.xml in SOFA's data folder), not found": (
                messages.FILE,
                "examples/Objects/BoxConstraint.xml (SOFA's XML macro <BoxConstraint/>: not found)",
            ),
            "a.scn:2: error: /root/grid: RegularGridTopology: out of memory building the grid": (
                messages.MEMORY,
                "out of memory building the grid",
            ),
            "a.scn:2: error: /root/s: EulerImplicitSolver: bad value for 'firstOrder' (bool): no": (
                messages.BAD_VALUE,
                "EulerImplicitSolver.firstOrder",
            ),
            "a.scn:2: error: /root/?: a <Node> needs a name": (messages.OTHER, "a <Node> needs a name"),
            "flexgraph: error: --snapshots must name a folder": (messages.OTHER, "--snapshots must name a folder"),
        }
        for line, expected in cases.items():
            self.assertEqual(self.classify(line), Blocker(*expected), line)

    def test_a_reader_error_on_an_existing_file_is_an_unreadable_file(self):
        with tempfile.NamedTemporaryFile(suffix=".msh") as mesh:
            line = f"a.scn:3: error: /root/l: MeshGmshLoader: {mesh.name}:7: unexpected end of file in $Nodes"
            blocker = self.classify(line)
        self.assertEqual(blocker.category, messages.FILE)
        self.assertIn("unreadable: unexpected end of file in $Nodes", blocker.detail)
        with tempfile.NamedTemporaryFile(suffix=".stl") as mesh:
            blocker = self.classify(f"a.scn:3: error: /root/l: MeshSTLLoader: {mesh.name}: byte 84: truncated")
        self.assertEqual(blocker, Blocker(messages.FILE, f"{mesh.name} (unreadable: byte 84: truncated)"))

    def test_notices_warnings_and_continuation_lines_are_not_errors(self):
        output = "a.scn:2: notice: /root/v: <VisualStyle> is display-only\na.scn:3: warning: /root: x\n    /path\n"
        self.assertEqual(messages.error_lines(output), [])


class Families(unittest.TestCase):
    def results(self, *blockers_per_scene):
        return [
            runner.SceneResult(f"s{i}.scn", False, False, "check", tuple(sorted(b)), "")
            for i, b in enumerate(blockers_per_scene)
        ]

    def test_scenes_blocked_only_by_the_next_issues_are_listed_per_issue(self):
        c = messages.UNKNOWN_COMPONENT
        results = self.results(
            [Blocker(c, "CollisionPipeline"), Blocker(c, "TriangleCollisionModel")],  # issue 16 only
            [Blocker(c, "TetrahedronFEMForceField")],  # issue 15 only
            [Blocker(c, "HexahedronFEMForceField"), Blocker(c, "BVHNarrowPhase")],  # both
            [Blocker(c, "TetrahedronFEMForceField"), Blocker(c, "MeshOBJLoader")],  # issue 14 too
            [Blocker(c, "CollisionPipeline"), Blocker(messages.UNKNOWN_ATTRIBUTE, "OglModel.src")],
        )
        groups = [rows for _, rows in tally.next_issue_groups(results)]
        self.assertEqual(groups[0], [("s1.scn", ["TetrahedronFEMForceField"])])
        self.assertEqual(groups[1], [("s0.scn", ["CollisionPipeline", "TriangleCollisionModel"])])
        self.assertEqual(groups[2], [("s2.scn", ["BVHNarrowPhase", "HexahedronFEMForceField"])])
        self.assertEqual(tally.blocked_by_family(results, families.MAPPINGS_AND_LOADERS), [("s3.scn", ["MeshOBJLoader"])])

    def test_ranking_counts_each_scene_once_and_the_scenes_blocked_only_by_it(self):
        c = messages.UNKNOWN_COMPONENT
        results = self.results(
            [Blocker(c, "CollisionPipeline")],
            [Blocker(c, "CollisionPipeline"), Blocker(c, "MeshOBJLoader")],
            [Blocker(c, "MeshOBJLoader")],
            [Blocker(c, "MeshOBJLoader"), Blocker(messages.TEMPLATE, "OglModel template Vec3")],
        )
        rows = tally.ranking(results, c)
        self.assertEqual([(r.name, r.scenes, r.only, r.family) for r in rows],
                         [("MeshOBJLoader", 3, 1, "14"), ("CollisionPipeline", 2, 1, "16")])


class Fragments(unittest.TestCase):
    def test_included_files_and_object_macros_are_not_scenes(self):
        with tempfile.TemporaryDirectory() as root:
            files = {
                "a/scene.scn": '<Node name="r"><include href="../common.xml"/><Torus/></Node>',
                "common.xml": '<Node name="c"/>',
                "Objects/Torus.xml": '<Node name="t"/>',
                "Objects/Unused.xml": '<Node name="u"/>',
                "b/other.xml": '<Node name="o"><include href="Objects/Missing.xml"/></Node>',
                "notes.txt": "not a scene",
            }
            for path, text in files.items():
                os.makedirs(os.path.dirname(os.path.join(root, path)), exist_ok=True)
                with open(os.path.join(root, path), "w") as f:
                    f.write(text)
            found = scenes.scene_files(root)
            expected = ["Objects/Torus.xml", "Objects/Unused.xml", "a/scene.scn", "b/other.xml", "common.xml"]
            self.assertEqual(found, expected)
            left_out = scenes.fragments(root, found)
            self.assertEqual(sorted(left_out), ["Objects/Torus.xml", "common.xml"])
            self.assertIn("included by a/scene.scn", left_out["common.xml"])
            self.assertIn("macro <Torus/>", left_out["Objects/Torus.xml"])


class EndToEnd(unittest.TestCase):
    """The script with the real flexgraph on tests/data/sofa-compat."""

    @classmethod
    def setUpClass(cls):
        cls.code, cls.output, cls.data = run_script(DATA)

    def test_each_scene_is_classified(self):
        self.assertEqual(self.code, 0, self.output)
        by_scene = blockers_by_scene(self.data)
        self.assertEqual(sorted(by_scene), [
            "bad_template.scn", "fails_at_run.scn", "missing_file.scn", "runs.scn", "sub/included_chain.scn",
            "unknown_attribute.scn", "unknown_component.scn", "unreadable_file.scn"])
        self.assertEqual(by_scene["runs.scn"], [])
        self.assertEqual(by_scene["sub/included_chain.scn"], [])
        self.assertEqual(by_scene["unknown_component.scn"], [(messages.UNKNOWN_COMPONENT, "GhostForceField")])
        self.assertEqual(
            by_scene["unknown_attribute.scn"], [(messages.UNKNOWN_ATTRIBUTE, "UniformMass.ghostAttribute")]
        )
        self.assertEqual(by_scene["bad_template.scn"], [(messages.TEMPLATE, "MechanicalObject template Vec7d")])
        [(category, detail)] = by_scene["missing_file.scn"]
        self.assertEqual(category, messages.FILE)
        self.assertIn("no_such_mesh.msh", detail)
        [(category, detail)] = by_scene["unreadable_file.scn"]
        self.assertEqual(category, messages.FILE)
        self.assertIn("meshes/truncated.msh (unreadable: ", detail)
        [(category, detail)] = by_scene["fails_at_run.scn"]
        self.assertEqual(category, messages.OTHER)
        self.assertIn("is inf, not a finite number", detail)
        self.assertEqual(self.data["fragments"], {"sub/parts/chain.xml": "included by sub/included_chain.scn"})

    def test_stages_and_counts(self):
        stages = {s["scene"]: (s["loads"], s["runs"], s["stage"]) for s in self.data["scenes"]}
        self.assertEqual(stages["runs.scn"], (True, True, ""))
        self.assertEqual(stages["fails_at_run.scn"], (True, False, "run"))
        self.assertEqual(stages["unknown_component.scn"], (False, False, "check"))
        for line in ("  scenes                              8", "  load (flexgraph check passes)       3",
                     "  run 20 steps                        2", "  blocked at check                    5",
                     "  load but fail at run                1"):
            self.assertIn(line + "\n", self.output)

    def test_two_runs_print_the_same_text_and_markdown(self):
        with tempfile.TemporaryDirectory() as work:
            first, second = os.path.join(work, "1.md"), os.path.join(work, "2.md")
            code, again, _ = run_script(DATA, "--markdown", first)
            self.assertEqual(code, 0, again)
            run_script(DATA, "--markdown", second)
            self.assertEqual(again, self.output)
            with open(first) as a, open(second) as b:
                text_a, text_b = a.read(), b.read()
        # Only the date line and the command (its temporary paths) may differ.
        varying = ("Measured ", "/usr/bin/python3 ")
        self.assertEqual(
            [line for line in text_a.splitlines() if not line.startswith(varying)],
            [line for line in text_b.splitlines() if not line.startswith(varying)],
        )
        self.assertIn("| unknown component | 1 | 1 |", text_a)
        self.assertIn("| 1 | GhostForceField | 1 | 1 |  |", text_a)


class Faults(unittest.TestCase):
    """A crash, a hang and a memory blow-up are classified, not suffered."""

    def test_crash_hang_and_memory(self):
        environment = dict(os.environ, FLEXGRAPH_REAL=flexgraph())
        fake = os.path.join(FAULTS, "flexgraph-with-faults.sh")
        code, output, data = run_script(FAULTS, "--flexgraph", fake, "--timeout", "10", "--memory-limit", "1",
                                        environment=environment)
        self.assertEqual(code, 0, output)
        by_scene = blockers_by_scene(data)
        self.assertEqual(by_scene["crash_at_check.scn"], [(messages.CRASH, "check: SIGSEGV")])
        self.assertEqual(by_scene["hang_at_run.scn"], [(messages.HANG, "run: no end after 10 s")])
        [(category, detail)] = by_scene["out_of_memory.scn"]
        self.assertEqual(category, messages.MEMORY)
        self.assertIn("out of memory", detail)
        self.assertIn("  crash (signal)                      1\n", output)
        self.assertIn("  hang (timeout)                      1\n", output)


if __name__ == "__main__":
    unittest.main()
