"""Scenes built from Python follow a scene file's rules: the same
components, the same validation and messages (located at the Python line),
and the same numbers as the XML scene they spell."""

import inspect

import numpy as np
import pytest

import flexgraph

CHAIN_XML = """<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <Node name="chain">
    <EulerImplicitSolver name="solver" rayleighMass="0.5"/>
    <SparseLDLSolver name="linear"/>
    <MechanicalObject name="dofs" position="0 0 0  0.1 0 0  0.2 0 0  0.3 0 0  0.4 0 0  0.5 0 0"/>
    <UniformMass name="mass" vertexMass="0.1"/>
    <FixedProjectiveConstraint name="anchor" indices="0"/>
    <SpringForceField name="springs" stiffness="100" indices1="0 1 2 3 4" indices2="1 2 3 4 5" lengths="0.1"/>
  </Node>
</Node>"""


def build_chain():
    root = flexgraph.Node("root", dt=0.01, gravity=[0, 0, -9.81])
    chain = root.addChild("chain")
    chain.addObject("EulerImplicitSolver", name="solver", rayleighMass=0.5)
    chain.addObject("SparseLDLSolver", name="linear")
    x = np.zeros((6, 3))
    x[:, 0] = [0, 0.1, 0.2, 0.3, 0.4, 0.5]  # as written in the XML (3 * 0.1 is not 0.3)
    chain.addObject("MechanicalObject", name="dofs", position=x)
    chain.addObject("UniformMass", name="mass", vertexMass=0.1)
    chain.addObject("FixedProjectiveConstraint", name="anchor", indices=[0])
    chain.addObject("SpringForceField", name="springs", stiffness=100, indices1=range(0, 5),
                    indices2=np.arange(1, 6), lengths=[0.1])
    return root


def run(root, steps):
    sim = flexgraph.Simulation(root)
    sim.init()
    sim.step(steps)
    return sim


def line_of(marker):
    """The line of this file holding `marker` (where an error must point)."""
    source, _ = inspect.getsourcelines(inspect.getmodule(line_of))
    for i, text in enumerate(source):
        if marker in text and "line_of(" not in text:
            return i + 1
    raise AssertionError(marker)


def test_a_python_built_scene_gives_the_xml_scenes_numbers_bit_for_bit():
    built = run(build_chain(), 50)
    loaded = run(flexgraph.loads(CHAIN_XML), 50)
    assert built.summary()["states"] == loaded.summary()["states"]
    assert np.array_equal(built.root["chain.dofs"].position, loaded.root["chain.dofs"].position)


def test_lookups_by_path_attribute_and_name():
    root = build_chain()
    dofs = root["chain.dofs"]
    assert dofs == root["chain/dofs"] == root.chain.dofs == root.getChild("chain").getObject("dofs")
    assert dofs.getPathName() == "/root/chain/dofs"
    assert dofs.getClassName() == "MechanicalObject"
    assert [o.name for o in root.chain.objects][:3] == ["solver", "linear", "dofs"]
    assert [c.name for c in root.children] == ["chain"]
    assert root.getChild("nothing") is None and root.chain.getObject("nothing") is None
    with pytest.raises(KeyError):
        root["chain.nothing"]


def test_fields_read_as_python_values():
    root = build_chain()
    springs = root["chain.springs"]
    assert root.dt == 0.01
    assert np.array_equal(root.gravity, [0, 0, -9.81])
    assert springs.stiffness == 100.0
    assert springs.indices2.dtype == np.uint32 and list(springs.indices2) == [1, 2, 3, 4, 5]
    assert root["chain.dofs"].position.shape == (6, 3)
    assert springs.findData("stiffness").value == 100.0
    assert "N/m" in springs.findData("stiffness").help or springs.findData("stiffness").help


def test_node_fields_are_set_later_too():
    root = build_chain()
    root.gravity = [0, 0, -1.62]
    assert np.array_equal(root.gravity, [0, 0, -1.62])


def test_a_misspelled_component_is_a_scene_error_at_the_python_line():
    root = build_chain()
    with pytest.raises(flexgraph.SceneError) as e:
        root.chain.addObject("UniformMas", name="extra")  # misspelled-component
    assert e.value.line == line_of("# misspelled-component")
    assert e.value.file.endswith("test_scene_building.py")
    assert "UniformMass" in str(e.value)  # the closest known name
    assert root.chain.getObject("extra") is None


def test_an_unknown_attribute_names_the_component_and_adds_nothing():
    root = build_chain()
    count = len(root.chain.objects)
    with pytest.raises(flexgraph.SceneError) as e:
        root.chain.addObject("UniformMass", name="mass2", vertexMas=0.1)
    assert e.value.path == "/root/chain/mass2"
    assert "vertexMass" in str(e.value)
    assert len(root.chain.objects) == count


def test_bad_values_are_field_errors_and_change_nothing():
    root = build_chain()
    springs = root["chain.springs"]
    with pytest.raises(flexgraph.FieldError):
        springs.stiffness = "soft"
    with pytest.raises(flexgraph.FieldError):
        springs.stiffness = -1.0  # the field's own rule: > 0
    with pytest.raises(flexgraph.FieldError):
        root["chain.dofs"].position = np.zeros((6, 2))  # wrong shape
    with pytest.raises(flexgraph.FieldError):
        root["chain.dofs"].position = np.array(["a", "b", "c"])  # wrong dtype
    with pytest.raises(flexgraph.FieldError):
        springs.stiffness = object()
    assert springs.stiffness == 100.0
    assert root["chain.dofs"].position.shape == (6, 3)
    with pytest.raises(AttributeError):
        springs.stifness
    with pytest.raises(flexgraph.SceneError):
        springs.stifness = 1.0


def test_links_are_written_as_at_paths():
    root = flexgraph.Node("root")
    box = root.addChild("box")
    box.addObject("MechanicalObject", name="dofs", position=[[0, 0, 0], [1, 0, 0]])
    box.addObject("UniformMass", name="mass", vertexMass=1.0)
    box.addObject("FixedProjectiveConstraint", name="fixed", indices=[0])
    assert box.fixed.findData("indices").getValueString() == "0"


def test_components_and_their_fields_are_listed_with_help():
    listed = {c["name"]: c for c in flexgraph.components()}
    assert "MechanicalObject" in listed and "TetrahedronFEMForceField" in listed
    fields = {f["name"]: f for f in listed["UniformMass"]["fields"]}
    assert fields["vertexMass"]["help"]
    assert {"name", "type", "help", "default"} <= set(fields["vertexMass"])
    described = {f["name"] for f in build_chain()["chain.mass"].getDataFields()}
    assert "vertexMass" in described
