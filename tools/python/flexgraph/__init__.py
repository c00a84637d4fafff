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
)

__all__ = [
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
]
