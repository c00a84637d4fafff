"""Stepping from Python: the same numbers as the command line, state
vectors as numpy views, analytic references, threads, and misuse raising
rather than crashing."""

import json
import subprocess
import threading

import numpy as np
import pytest

import flexgraph

FALLING = """<Node name="root" dt="{dt}" gravity="0 0 -9.81">
  <Node name="body">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
    <UniformMass vertexMass="0.5"/>
  </Node>
</Node>"""


def started(xml):
    sim = flexgraph.Simulation(flexgraph.loads(xml))
    sim.init()
    return sim


def test_free_fall_matches_backward_eulers_closed_form():
    # Backward Euler under constant g: v_n = n h g, x_n = h^2 g n (n + 1) / 2.
    h, n = 0.01, 40
    sim = started(FALLING.format(dt=h))
    z = sim.root["body.dofs"].position  # a view: it follows the steps
    sim.step(n)
    expected = -9.81 * h * h * n * (n + 1) / 2
    assert sim.time == pytest.approx(n * h, abs=1e-15)
    assert z[:, 2] == pytest.approx([expected, expected], rel=1e-12)
    assert sim.root["body.dofs"].velocity[0, 2] == pytest.approx(-9.81 * h * n, rel=1e-12)


def test_state_views_are_read_only_and_assignment_writes_the_state():
    sim = started(FALLING.format(dt=0.01).replace("0 0 -9.81", "0 0 0"))
    dofs = sim.root["body.dofs"]
    view = dofs.position
    with pytest.raises(ValueError):
        view[0, 0] = 5.0
    dofs.velocity = [[1.0, 0, 0], [0, 2.0, 0]]  # no gravity: uniform motion
    sim.step(10)
    assert view[0] == pytest.approx([0.1, 0, 0], abs=1e-12)
    assert view[1] == pytest.approx([1.0, 0.2, 0], abs=1e-12)
    dofs.position = np.zeros((2, 3))  # same length: the old view shows the new values
    assert np.array_equal(view, np.zeros((2, 3)))


def test_summary_equals_the_command_lines_summary_json(tmp_path, repo, cli):
    scene = repo / "scenes/examples/hanging_chain.xml"
    subprocess.run([cli, "run", "--quiet", str(scene), "--steps", "30", "--output", str(tmp_path)], check=True)
    from_cli = json.loads((tmp_path / "summary.json").read_text())
    sim = flexgraph.Simulation(flexgraph.load(str(scene)))
    sim.init()
    sim.step(30)
    ours = sim.summary()
    assert ours["states"] == from_cli["states"]
    assert ours["newtonIterations"] == from_cli["newtonIterations"]
    assert ours["steps"] == 30


def test_threads_step_independent_simulations_in_parallel_and_agree(repo):
    scene = str(repo / "scenes/examples/hanging_chain.xml")

    def run(out, i):
        sim = flexgraph.Simulation(flexgraph.load(scene))
        sim.init()
        sim.step(200)
        out[i] = sim.summary()["states"]

    sequential = [None]
    run(sequential, 0)
    parallel = [None, None]
    threads = [threading.Thread(target=run, args=(parallel, i)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert parallel[0] == sequential[0] and parallel[1] == sequential[0]


def test_misuse_raises():
    root = flexgraph.loads(FALLING.format(dt=0.01))
    sim = flexgraph.Simulation(root)
    with pytest.raises(flexgraph.UsageError):
        sim.step()  # before init
    with pytest.raises(flexgraph.UsageError):
        flexgraph.Simulation(root)  # a second simulation of one graph
    with pytest.raises(flexgraph.UsageError):
        flexgraph.Simulation(root.body)  # not the root
    sim.init()
    with pytest.raises(flexgraph.UsageError):
        sim.init()
    with pytest.raises(flexgraph.UsageError):
        root.body.addObject("UniformMass", vertexMass=1.0)  # the graph is compiled


def test_handles_keep_their_scene_alive():
    def dofs_only():
        sim = started(FALLING.format(dt=0.01))
        sim.step(3)
        return sim.root["body.dofs"], sim.root["body.dofs"].position

    dofs, view = dofs_only()  # the simulation's Python object is gone
    assert view.shape == (2, 3) and np.array_equal(dofs.position, view)


def test_a_scene_that_does_not_initialise_is_a_scene_error():
    root = flexgraph.loads("""<Node name="root"><Node name="b"><EulerImplicitSolver/><SparseLDLSolver/>
      <MechanicalObject position="0 0 0"/><UniformMass vertexMass="-1"/></Node></Node>""", name="bad.xml")
    with pytest.raises(flexgraph.SceneError) as e:
        flexgraph.Simulation(root).init()
    assert e.value.file == "bad.xml" and e.value.line == 2


def test_a_diverging_step_is_a_solver_error(repo):
    # One Newton iteration, tight thresholds, no load stepping: the step fails.
    sim = flexgraph.Simulation(flexgraph.load(str(repo / "tests/data/bad/newton_fails.xml")))
    sim.init()
    with pytest.raises(flexgraph.SolverError) as e:
        sim.step(5)
    assert e.value.path == "/root/chain/solver" and e.value.line == 11
    assert "not converged in 1 iterations" in str(e.value)
    assert isinstance(e.value, flexgraph.SceneError)
