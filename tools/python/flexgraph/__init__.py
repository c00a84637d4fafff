"""flexgraph: SOFA-style scene-graph simulation of deformable objects, from Python.

    import flexgraph
    root = flexgraph.load("scenes/examples/cantilever_beam.xml")
    sim = flexgraph.Simulation(root)
    sim.init()
    sim.step(100)
    print(sim.time, root["beam.dofs"].position[-1])

docs/python.md describes the module.
"""

from ._flexgraph import (  # noqa: F401
    Data,
    Error,
    FieldError,
    Node,
    Object,
    SceneError,
    Simulation,
    SolverError,
    UsageError,
    components,
    load,
    loads,
    plan,
    save_trajectory,
)



class Controller:
    """A Python controller (SofaPython3's Sofa.Core.Controller): subclass it,
    define onAnimateBeginEvent(self, event) and/or onAnimateEndEvent(self,
    event), and add an instance with node.addObject(MyController(name="c")).
    `event` is a dict: type, time (s), dt (s), step (steps completed).
    Keywords other than `name` become attributes of the controller."""

    def __init__(self, name="controller", **attributes):
        self.name = name
        for key, value in attributes.items():
            setattr(self, key, value)

    def onAnimateBeginEvent(self, event):
        pass

    def onAnimateEndEvent(self, event):
        pass


__all__ = [
    "Controller",
    "Data",
    "Error",
    "FieldError",
    "Node",
    "Object",
    "SceneError",
    "Simulation",
    "SolverError",
    "UsageError",
    "components",
    "load",
    "loads",
    "plan",
    "save_trajectory",
]
