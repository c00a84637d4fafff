"""Python controllers (SofaPython3's onAnimateBeginEvent / onAnimateEndEvent):
called each step with the step's time, they set fields that the step then
uses; what they raise reaches the caller."""

import numpy as np
import pytest

import flexgraph

PUSHED = """<Node name="root" dt="0.01" gravity="0 0 0">
  <Node name="body">
    <EulerImplicitSolver/> <SparseLDLSolver/>
    <MechanicalObject name="dofs" position="0 0 0"/>
    <UniformMass vertexMass="2"/>
    <ConstantForceField name="push" indices="0" force="0 0 0"/>
  </Node>
</Node>"""


class Ramp(flexgraph.Controller):
    """Sets the push to F(t) = slope * t at each step's start; records the calls."""

    def __init__(self, force, slope, **kwargs):
        super().__init__(**kwargs)
        self.force, self.slope, self.calls = force, slope, []

    def onAnimateBeginEvent(self, event):
        self.calls.append(("begin", event["time"], event["step"]))
        self.force.force = [self.slope * event["time"], 0, 0]

    def onAnimateEndEvent(self, event):
        self.calls.append(("end", event["time"], event["step"]))


def test_a_controller_drives_a_force_and_the_motion_follows_backward_euler():
    root = flexgraph.loads(PUSHED)
    ramp = Ramp(root["body.push"], slope=3.0, name="ramp")
    assert root.body.addObject(ramp).getPathName() == "/root/body/ramp"
    sim = flexgraph.Simulation(root)
    sim.init()
    h, n, m = 0.01, 20, 2.0
    sim.step(n)
    # Backward Euler with the force of step k, F_k = slope * k h, set at its start:
    # v_{k+1} = v_k + h F_k / m, x_{k+1} = x_k + h v_{k+1}.
    v = x = 0.0
    for k in range(n):
        v += h * 3.0 * k * h / m
        x += h * v
    assert sim.root["body.dofs"].position[0, 0] == pytest.approx(x, rel=1e-12)
    assert sim.root["body.dofs"].velocity[0, 0] == pytest.approx(v, rel=1e-12)
    assert ramp.calls[:4] == [("begin", 0.0, 0), ("end", pytest.approx(h), 1), ("begin", pytest.approx(h), 1),
                              ("end", pytest.approx(2 * h), 2)]
    assert len(ramp.calls) == 2 * n


def test_a_controller_reads_states_through_views():
    root = flexgraph.loads(PUSHED.replace('gravity="0 0 0"', 'gravity="0 0 -9.81"'))
    seen = []

    class Watch(flexgraph.Controller):
        def onAnimateEndEvent(self, event):
            seen.append(float(self.dofs.position[0, 2]))

    root.body.addObject(Watch(name="watch", dofs=root["body.dofs"]))
    sim = flexgraph.Simulation(root)
    sim.init()
    sim.step(5)
    h = 0.01
    assert seen == pytest.approx([-9.81 * h * h * k * (k + 1) / 2 for k in range(1, 6)], rel=1e-12)


def test_what_a_controller_raises_reaches_step_and_the_run_can_be_inspected():
    root = flexgraph.loads(PUSHED)

    class Fails(flexgraph.Controller):
        def onAnimateBeginEvent(self, event):
            if event["step"] == 3:
                raise ValueError("policy diverged")

    root.body.addObject(Fails(name="fails"))
    sim = flexgraph.Simulation(root)
    sim.init()
    with pytest.raises(ValueError, match="policy diverged"):
        sim.step(10)
    assert sim.steps == 3


def test_only_controllers_and_tags_are_objects():
    root = flexgraph.loads(PUSHED)
    with pytest.raises(flexgraph.UsageError):
        root.body.addObject(42)
    root.body.addObject(flexgraph.Controller(name="c"))
    with pytest.raises(flexgraph.SceneError):
        root.body.addObject(flexgraph.Controller(name="c"))  # names are unique in a node


def test_a_scene_file_cannot_name_a_python_controller():
    with pytest.raises(flexgraph.SceneError):
        flexgraph.loads('<Node name="root"><PythonController/></Node>')


def test_fields_read_at_init_only_refuse_a_change_during_a_run():
    root = flexgraph.loads(PUSHED)
    sim = flexgraph.Simulation(root)
    sim.init()
    mass = root["body.UniformMass"]
    with pytest.raises(flexgraph.UsageError, match="at init only"):
        mass.vertexMass = 3.0
    assert mass.vertexMass == 2.0
    with pytest.raises(flexgraph.FieldError, match="keeps its 1 points"):
        root["body.dofs"].position = np.zeros((2, 3))
    assert root["body.dofs"].position.shape == (1, 3)
    root["body.push"].force = [1.0, 0, 0]  # a load the force field re-reads
    sim.step(1)
    assert root["body.dofs"].velocity[0, 0] == pytest.approx(0.01 * 1.0 / 2.0, rel=1e-12)
