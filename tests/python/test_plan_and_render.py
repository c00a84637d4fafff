"""flexgraph.plan, Simulation.replay and Simulation.render give what the
command line's plan, run --trajectory and run --snapshots give, bit for bit."""

import json
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import flexgraph  # noqa: E402


def test_the_paper_plan_and_its_replay_match_the_command_line(tmp_path, repo, cli):
    plan_scene = str(repo / "scenes/paper/oring_tetra_plan.xml")
    replay_scene = str(repo / "scenes/paper/oring_tetra_replay.xml")
    subprocess.run([cli, "plan", "--quiet", plan_scene, "--output", str(tmp_path / "plan.json")], check=True)

    result = flexgraph.plan(flexgraph.load(plan_scene))
    assert result["converged"] and result["failure"] == ""
    assert result["report"]["iterations"] == json.loads((tmp_path / "plan.report.json").read_text())["iterations"]
    flexgraph.save_trajectory(result["trajectory"], str(tmp_path / "ours.json"))
    assert (tmp_path / "ours.json").read_text() == (tmp_path / "plan.json").read_text()
    hands = {h["hand"]: h for h in result["trajectory"]}
    assert set(hands) == {"handA", "handB"}
    assert hands["handA"]["poses"].shape == (hands["handA"]["times"].shape[0], 7)

    steps = 5
    subprocess.run([cli, "run", "--quiet", replay_scene, "--steps", str(steps), "--trajectory",
                    str(tmp_path / "plan.json"), "--output", str(tmp_path / "replay")], check=True)
    sim = flexgraph.Simulation(flexgraph.load(replay_scene))
    sim.init()
    sim.replay(result["trajectory"])
    sim.step(steps)
    expected = json.loads((tmp_path / "replay/summary.json").read_text())
    assert sim.summary()["states"] == expected["states"]


def test_a_plan_for_another_scene_is_refused(repo):
    sim = flexgraph.Simulation(flexgraph.load(str(repo / "scenes/paper/oring_tetra_replay.xml")))
    sim.init()
    wrong = [{"hand": "nobody", "template": "Rigid3d", "times": np.array([0.0, 1.0]),
              "poses": np.array([[0, 0, 0, 0, 0, 0, 1], [0, 0, 1, 0, 0, 0, 1]], dtype=float)}]
    with pytest.raises(flexgraph.SceneError, match="no hand 'nobody'"):
        sim.replay(wrong)
    with pytest.raises(flexgraph.UsageError):
        sim.replay([{"hand": "handA", "times": np.zeros(2), "poses": np.zeros((2, 6))}])


def test_render_gives_the_snapshot_frame(tmp_path, repo, cli):
    scene = str(repo / "scenes/examples/cloth.xml")
    subprocess.run([cli, "run", "--quiet", scene, "--steps", "10", "--snapshots", str(tmp_path / "frames"), "--every",
                    "10", "--output", str(tmp_path / "out")], check=True)
    frame = matplotlib.image.imread(str(tmp_path / "frames/frame_000010.png"))
    sim = flexgraph.Simulation(flexgraph.load(scene))
    sim.init()
    sim.step(10)
    image = sim.render()
    assert image.dtype == np.uint8 and image.shape == frame.shape[:2] + (3,)
    assert np.array_equal(image, np.round(frame[:, :, :3] * 255).astype(np.uint8))
    assert image.std() > 1  # not a blank frame


def test_render_needs_something_to_draw():
    sim = flexgraph.Simulation(flexgraph.loads('<Node name="root"><Node name="b"><MechanicalObject position="0 0 0"/>'
                                               '</Node></Node>'))
    with pytest.raises(flexgraph.UsageError):
        sim.render()  # before init
    sim.init()
    with pytest.raises(flexgraph.UsageError, match="no visual model"):
        sim.render()
