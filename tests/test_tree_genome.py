"""The tree genome of ch. 11: operators keep trees valid, decoding puts modules where the genes say, the
oscillator links follow ch. 11.3, stacked trees are caught before simulating."""

import dataclasses
import inspect
import json
import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import neubot as nb
from neubot.evolution.genome import genome_from_config
from neubot.evolution.genome.tree import SLOTS, TreeGenome, TreeOperators, shape
from neubot.model import geometry as geo


def node(children=None, pos=(1, 2, 3, 4, 5), offset=0.0, ranges=1.0, **genes):
    """A hand-made node: children as {slot: node}."""
    slots = [None] * SLOTS
    for slot, child in (children or {}).items():
        slots[slot] = child
    return {"pos": list(pos), "offset": offset, "ranges": [float(ranges)] * 8, **genes, "children": slots}


def tree_nodes(n):
    """Every node of a tree, depth-first."""
    yield n
    for c in n["children"]:
        if c is not None:
            yield from tree_nodes(c)


def depth(n):
    return 1 + max((depth(c) for c in n["children"] if c is not None), default=-1)


OPTIONS = [  # (genome options, operator options)
    (dict(), dict()),
    (dict(controller="rotation"), dict()),
    (dict(controller="mixed", solid_gene=True), dict()),
    (dict(solid_gene=True, zero_new_ranges=True, build="width"), dict()),
    (dict(encode_pmut=True), dict(struct_scope="tree")),
    (dict(), dict(crossover_children=1)),
]


@pytest.mark.slow
@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    which=st.integers(0, len(OPTIONS) - 1),
    max_modules=st.integers(2, 9),
    max_depth=st.integers(1, 6),
)
def test_every_operator_keeps_trees_valid_and_within_limits(seed, which, max_modules, max_depth):
    operators_keep_trees_valid(seed, which, max_modules, max_depth)


@pytest.mark.parametrize("which", range(len(OPTIONS)))
def test_every_operator_keeps_trees_valid_for_each_kind_of_tree(which):
    """The fast loop's share of the test above: one seed per kind of tree."""
    operators_keep_trees_valid(seed=which, which=which, max_modules=7, max_depth=4)


def operators_keep_trees_valid(seed, which, max_modules, max_depth):
    # Structural mutation 20 times the thesis's rate, so that every operator acts often.
    options, operators = OPTIONS[which]
    g = TreeGenome(
        init_modules=min(5, max_modules),
        max_modules=max_modules,
        max_depth=max_depth,
        operators=TreeOperators(p_struct=0.5, **operators),
        **options,
    )
    rng = np.random.default_rng(seed)
    pop = [g.random(rng) for _ in range(6)]
    seen = set()
    for _ in range(30):
        a, b = pop[rng.integers(len(pop))], pop[rng.integers(len(pop))]
        before = json.dumps(a), json.dumps(b)
        ops = []
        kids = [g.mutate(k, rng, ops=ops) for k in g.crossover(a, b, rng, ops=ops)]
        assert (json.dumps(a), json.dumps(b)) == before  # parents untouched
        seen.update(ops)
        for kid in kids:
            g.check(kid)
            assert 1 <= g.n_modules(kid) <= max_modules and depth(kid["tree"]) <= max_depth
            assert g.from_json(g.to_json(kid)) == kid and pickle.loads(pickle.dumps(kid)) == kid
            assert g.digest(json.loads(json.dumps(kid))) == g.digest(kid)
            robot = g.decode(kid)
            robot.validate(allow_overlap=True)
            assert robot.n_modules == g.n_modules(kid)
            pop[rng.integers(len(pop))] = kid
    assert {"destructive", "productive", "gaussian"} <= seen


def test_random_trees_respect_init_modules_and_build_order():
    for build in ("depth", "width"):
        g = TreeGenome(init_modules=8, build=build)
        rng = np.random.default_rng(0)
        trees = [g.random(rng) for _ in range(300)]
        sizes = [g.n_modules(t) for t in trees]
        assert min(sizes) >= 2 and max(sizes) == 8
        if build == "depth":
            deep = np.mean([depth(t["tree"]) for t in trees])
        else:
            wide = np.mean([depth(t["tree"]) for t in trees])
    assert deep > wide + 0.5  # in depth: long limbs; in width: bushy (ch. 11.5)


def test_decoding_puts_each_child_on_its_face_with_its_offset():
    g = TreeGenome()
    tree = node(
        pos=(2, 4, 1, 3, 5),
        children={0: node(offset=0.3, children={1: node(pos=(5, 1, 2, 3, 4), offset=-1.0)}), 2: node(offset=1.2)},
    )
    robot = g.decode({"drive": [1.0, 1.0], "tree": tree})
    # preorder: 1 = head's slot 0 (face 2), 2 = its slot 1 (its face 2), 3 = head's slot 2 (face 1)
    assert [(j.parent, j.parent_face, j.child, j.child_face) for j in robot.joints] == [
        (0, 2, 1, 0),
        (1, 2, 2, 0),
        (0, 1, 3, 0),
    ]
    assert [j.offset for j in robot.joints] == [0.3, -1.0, 1.2]
    for j in robot.joints:
        p, c = robot.modules[j.parent], robot.modules[j.child]
        normal = geo.face_normal_world(p.orientation, j.parent_face)
        assert np.allclose(np.asarray(c.position) - p.position, 0.1 * normal)
        # the child looks back with its face 0
        assert np.allclose(geo.face_normal_world(c.orientation, 0), -normal)
    # the offset turns the child about the joint axis: its face 2 is the unturned one rotated by the offset
    unturned = TreeGenome().decode({"drive": [1.0, 1.0], "tree": node(children={0: node(offset=0.0)})})
    turned = TreeGenome().decode({"drive": [1.0, 1.0], "tree": node(children={0: node(offset=0.7)})})
    a = geo.face_normal_world(unturned.modules[1].orientation, 2)
    b = geo.face_normal_world(turned.modules[1].orientation, 2)
    assert np.isclose(np.arccos(np.clip(a @ b, -1, 1)), 0.7)
    assert np.allclose(np.mean([m.position for m in robot.modules], axis=0), 0.0)  # centred
    assert shape({"tree": tree}) == "H(2(2),1)"


def test_links_follow_the_father_and_join_the_head_children():
    g = TreeGenome()
    # H with children A (slot 0), B (slot 1); A has child C, C has child D.
    tree = node(children={0: node(children={0: node(children={0: node()})}), 1: node()})
    robot = g.decode({"drive": [1.0, 1.0], "tree": tree})
    # modules: 1 A, 2 C, 3 D, 4 B -> oscillators 0 A, 1 C, 2 D, 3 B
    assert sorted(robot.links) == [(0, 1), (0, 3), (1, 2)]
    assert robot.controller.n_oscillators == 4 and robot.actuated_joints == [0, 1, 2, 3]


def test_links_with_solid_modules_search_grandfathers_and_grandchildren():
    """Fig. 11.3: D's father C is solid, so D links to B; around the head A, B and (E being solid) E's
    children F and G are linked together."""
    g = TreeGenome(solid_gene=True)
    D = node(solid=False)
    C = node(solid=True, children={0: D})
    B = node(solid=False, children={0: C})
    F, G = node(solid=False), node(solid=False)
    E = node(solid=True, children={0: F, 1: G})
    A = node(solid=False)
    tree = node(solid=False, children={0: A, 1: B, 2: E})
    robot = g.decode({"drive": [1.0, 1.0], "tree": tree})
    # preorder modules: 1 A, 2 B, 3 C, 4 D, 5 E, 6 F, 7 G; actuated (channels): A0 B1 D2 F3 G4
    assert robot.actuated_joints == [0, 1, 3, 5, 6]
    assert not robot.joints[2].actuated and not robot.joints[4].actuated
    links = {tuple(sorted(l)) for l in robot.links}
    around_head = {(0, 1), (0, 3), (0, 4), (1, 3), (1, 4), (3, 4)}  # A, B, F, G together
    assert links == around_head | {(1, 2)}  # and D to B
    assert robot.controller.n_oscillators == 5


def test_spreading_weights_come_from_the_ranges():
    g = TreeGenome()
    zero = g.decode({"drive": [1.0, 1.0], "tree": node(ranges=0, children={0: node(ranges=0), 1: node(ranges=0)})})
    one = g.decode({"drive": [1.0, 1.0], "tree": node(ranges=1, children={0: node(ranges=1.4), 1: node(ranges=0.6)})})
    assert zero.controller.couplings == ()
    # ranges are rounded: both oscillators project all 8 connections (both synapses of each) onto each other
    assert len(g.classes) == 8
    assert len(one.controller.couplings) == 2 * sum(len(c) for c in g.classes) == 32
    assert one.controller.drive == (1.0, 1.0)


def test_rotation_nodes_have_seven_genes_and_decode_to_a_rotation_controller():
    g = TreeGenome(controller="rotation")
    rng = np.random.default_rng(1)
    genes = g.random(rng)
    root = genes["tree"]
    assert set(root) == {"pos", "offset", "turn", "children"}  # 5 + 1 + 1 genes
    tree = node(children={0: node(turn=1), 1: node(turn=0, children={0: node(turn=-1)})}, turn=0)
    for n in (tree, *[c for c in tree["children"] if c]):
        n.pop("ranges")
    tree["children"][1]["children"][0].pop("ranges")
    robot = g.decode({"drive": [1.0, 1.0], "tree": tree})
    assert [j.actuated for j in robot.joints] == [True, False, True]  # turn 0: rigid
    assert robot.controller == nb.RotationController(directions=(1, -1))
    traj = nb.simulate(robot, duration=4.0, sample_every=1.0)
    assert traj.status == "ok"
    turned = traj.joint_angles[-1, [0, 2]] - traj.joint_angles[-2, [0, 2]]
    assert turned[0] > 2.0 and turned[1] < -2.0  # about one turn (2 pi rad) a second, each its way


def test_the_thesis_reading_of_rotation_torque_and_an_on_off_gene():
    # Issue 17, item 1: Table A.4's rot_vel as a torque, and ch. 11.6's one gene "specifying if the module
    # must be actuated or not" beside the direction gene; each one setting away, the defaults unchanged.
    g = TreeGenome(controller="rotation", rotation=nb.TreeRotation(rot_drive="torque", rot_gene="on_off"))
    assert g.to_config()["rot_drive"] == "torque" and g.to_config()["rot_gene"] == "on_off"
    assert "rot_drive" not in TreeGenome(controller="rotation").to_config()  # earlier stores' setups as they were
    assert genome_from_config(g.to_config()).to_config() == g.to_config()
    rng = np.random.default_rng(4)
    turns = {n["turn"] for _ in range(20) for n in tree_nodes(g.random(rng)["tree"])}
    assert turns == {0, 1}
    for _ in range(50):  # mutation keeps the gene on or off
        genes = g.mutate(g.random(rng), rng)
        assert {n["turn"] for n in tree_nodes(genes["tree"])} <= {0, 1}
    with pytest.raises(ValueError, match=r"node 0: 'turn' must be one of \(0, 1\), got -1"):
        g.decode({"drive": [1.0, 1.0], "tree": {k: v for k, v in node(turn=-1).items() if k != "ranges"}})
    tree = {k: v for k, v in node(turn=0, children={0: node(turn=1)}).items() if k != "ranges"}
    tree["children"][0].pop("ranges")
    robot = g.decode({"drive": [1.0, 1.0], "tree": tree})
    assert robot.controller == nb.RotationController(directions=(1,), drive="torque", torque=0.4)
    spun = nb.simulate(robot, duration=6.0, sample_every=1.0).joint_angles[:, 0]
    assert spun[-1] - spun[-2] > 10.0  # 0.4 N m on a pair spins it far faster than one turn a second
    with pytest.raises(ValueError, match="rot_drive must be one of"):
        TreeGenome.from_config({"rot_drive": "pid"})  # a run file's [genome]: the keys flat
    with pytest.raises(ValueError, match="rot_gene must be one of"):
        nb.TreeRotation(rot_gene="yes")


def test_mixed_robots_oscillate_some_joints_and_rotate_others():
    g = TreeGenome(controller="mixed")
    tree = node(turn=0, children={0: node(turn=0), 1: node(turn=1), 2: node(turn=0)})
    robot = g.decode({"drive": [1.0, 1.0], "tree": tree})
    assert robot.controller.directions == (0, 1, 0) and robot.controller.cpg.n_oscillators == 2
    assert robot.links == [(0, 2)]  # the rotating module has no oscillator to link
    traj = nb.simulate(robot, duration=4.0, sample_every=0.5)
    assert traj.status == "ok" and traj.neural.shape[1] == 2
    assert traj.joint_angles[-1, 1] > 2 * np.pi * 2.5  # rotating
    assert np.all(np.abs(traj.joint_angles[:, [0, 2]]) < np.pi)  # oscillating
    assert nb.Robot.from_json(robot.to_json()) == robot


def test_a_stacked_tree_is_caught_before_simulating():
    g = TreeGenome(init_modules=10)
    rng = np.random.default_rng(4)
    stacked = next(t for t in (g.random(rng) for _ in range(200)) if g.decode(t).overlaps())
    task = g.default_task()
    outcome = task.evaluate(g.decode(stacked), nb.fitness.generic)
    assert outcome.status == "stacked" and outcome.fitness == -np.inf
    assert task.simulate(g.decode(stacked)).steps == 0  # caught by collision detection at placement
    ga = nb.GA(g, fitness=nb.fitness.generic, population=2, children=1, seed=0, progress=False, initial=[stacked])
    ga.initialise()  # the GA's default task is the genome's, which fails the stacked tree
    (first,) = [ind for ind in ga.population if ind.id == 0]
    assert ga.task == task and first.outcome.status == "stacked" and first.fitness == -np.inf


def test_bad_genes_and_options_are_clear_errors():
    g = TreeGenome()
    genes = {"drive": [1.0, 1.0], "tree": node(pos=(1, 1, 2, 3, 4))}
    with pytest.raises(ValueError, match="node 0: 'pos' must be a permutation"):
        g.decode(genes)
    with pytest.raises(ValueError, match=r"node 0.1: 'offset' must be an angle in \[-pi, pi\]"):
        g.decode({"drive": [1.0, 1.0], "tree": node(children={1: node(offset=float("nan"))})})
    with pytest.raises(ValueError, match=r"node 0.0: must be a dict"):
        g.decode({"drive": [1.0, 1.0], "tree": node(children={0: 7})})
    with pytest.raises(ValueError, match=r"'drive' must be two numbers in \[0.2, 1.12\]"):
        g.decode({"drive": [1.0], "tree": node()})
    # Issue 19, item 11: genes outside their documented range are refused naming the gene (a range of
    # 9.2e19 used to overflow when rounded to whole links, silently giving another robot)
    with pytest.raises(ValueError, match=r"node 0.1: needs 8 ranges in \[0, max_range 4\]"):
        g.decode({"drive": [1.0, 1.0], "tree": node(children={1: node(ranges=9.2e19)})})
    with pytest.raises(ValueError, match=r"'drive' must be two numbers in \[0.2, 1.12\]"):
        g.decode({"drive": [1.0, 50.0], "tree": node()})
    with pytest.raises(ValueError, match=r"node 0: 'pos' must be a permutation of 1..5, got \[1, 'a'"):
        g.decode({"drive": [1.0, 1.0], "tree": node(pos=(1, "a", 2, 3, 4))})
    with pytest.raises(ValueError, match=r"max_depth must be an integer in \[0, 200\]"):
        TreeGenome(max_depth=600)  # a tree that deep could not be stored: JSON recurses per level
    with pytest.raises(ValueError, match="more than max_modules"):
        three = {"drive": [1, 1], "tree": node(children={0: node(), 1: node()})}
        TreeGenome(max_modules=2, init_modules=2).decode(three)
    with pytest.raises(ValueError, match="controller must be one of"):
        TreeGenome(controller="jets")
    with pytest.raises(ValueError, match="init_modules .* exceeds max_modules"):
        TreeGenome(init_modules=20)
    with pytest.raises(ValueError, match=r"TreeOperators: p_mutation must be in \[0, 1\], got 1.5"):
        TreeGenome(operators=TreeOperators(p_mutation=1.5))
    with pytest.raises(ValueError, match=r"TreeOperators: p_mutation must be in \[0, 1\], got 1.5"):
        TreeGenome.from_config({"p_mutation": 1.5})  # a run file's [genome]: the operators' keys flat
    for old in ("p_mut", "p_cross"):  # one name per idea since issue 18, as RealGenome's
        with pytest.raises(TypeError, match=f"unknown option '{old}'"):
            TreeGenome.from_config({old: 0.5})
    with pytest.raises(TypeError, match="operators must be a TreeOperators"):
        TreeGenome(operators={"p_struct": 0.1})


def test_the_gene_probabilities_evolve_with_encode_pmut():
    g = TreeGenome(encode_pmut=True)
    rng = np.random.default_rng(2)
    genes = g.random(rng)
    assert genes["p"] == [0.025, 0.6, 0.5]
    later = genes
    for _ in range(50):
        later = g.mutate(later, rng)
    assert later["p"] != genes["p"] and all(0 <= p <= 1 for p in later["p"])
    frozen = dict(genes, p=[0.0, 0.0, 0.0])
    assert g.mutate(frozen, rng) == frozen  # an individual whose probabilities are 0 never changes


def test_feedback_genes_put_light_sensors_on_the_head_and_gains_into_the_cpg():
    genome = nb.TreeGenome(init_modules=6, feedback=True, max_gain=0.5)
    rng = np.random.default_rng(4)
    genes = genome.random(rng)
    assert len(genes["gains"]) == 8 and max(abs(g) for g in genes["gains"]) <= 0.5
    robot = genome.decode(genes)
    faces = [s.face for s in robot.sensors]
    assert faces[0] == 0 and all(s.module == 0 and s.kind == "light" and s.occlusion for s in robot.sensors)
    assert all(robot.neighbour(0, f) is None for f in faces)  # only free faces see
    expected = [genes["gains"][d * 4 + f] for d in (0, 1) for f in faces]
    assert robot.controller.feedback == tuple(expected)
    for _ in range(30):  # mutation keeps the gains within their bounds
        genes = genome.mutate(genes, rng)
        assert genome.check(genes) is genes and max(abs(g) for g in genes["gains"]) <= 0.5
    assert "gains" not in nb.TreeGenome().random(np.random.default_rng(4))  # off: the thesis's genes
    with pytest.raises(ValueError, match="feedback needs controller='cpg'"):
        nb.TreeGenome(controller="rotation", feedback=True)
    with pytest.raises(ValueError, match="'gains' must be 8 numbers"):
        genome.check({**genes, "gains": [2.0] * 8})


def test_a_tree_robot_with_feedback_reads_a_light_and_evolves_among_lights():
    light, behind = [nb.Light((1.0, 0.0, 0.0))], [nb.Light((-1.0, 0.0, 0.0))]
    genome = nb.TreeGenome(init_modules=4, feedback=True)
    task = nb.Task(duration=2.0, settle=0.5, trials=(nb.Trial(tuple(light)), nb.Trial(tuple(behind))))
    ga = nb.GA(genome, task, nb.fitness.reach_light, population=4, children=2, seed=1, progress=False)
    ga.run(1)
    assert ga.generation == 1 and np.isfinite(ga.best.fitness)
    scores = []
    for trial, lights in enumerate((light, behind)):  # each trial's episode among its own light
        whole = ga.simulate(trial=trial)
        assert whole.steps == round(2.5 / task.settings.dt) and whole.lights == tuple(lights)  # settle + duration
        scores.append(nb.fitness.reach_light(task.scored(whole)))
    assert ga.best.fitness == np.mean(scores)  # the fitness is the mean over the trials
    traj = nb.simulate(ga.best.robot, lights=light, duration=1.0)
    assert traj.sensors["light_m0_f0"][-1] > 0  # the head's front faces the light


# Issue 18: the episode conditions left the genome for nb.Task and nb.Trial (old name -> new name).
EPISODE_CONDITIONS = {
    "settings": "settings",
    "duration": "duration",
    "settle": "settle",
    "sample_every": "sample_every",
    "lights": "lights",
    "obstacles": "obstacles",
    "light_trials": "trials",  # nb.Task(trials=(nb.Trial(lights1), nb.Trial(lights2)))
    "trials": "trials",
    "keep_intact": "broken",  # nb.Task(broken="fail" | "pieces")
}


def test_the_tree_genome_has_at_most_15_parameters_and_no_episode_condition():
    parameters = inspect.signature(TreeGenome).parameters
    assert len(parameters) <= 15, list(parameters)
    assert all(p.kind is p.POSITIONAL_OR_KEYWORD for p in parameters.values())  # no **options hiding more
    assert not set(parameters) & set(EPISODE_CONDITIONS)
    for old in EPISODE_CONDITIONS:
        with pytest.raises(TypeError, match=old):
            TreeGenome(**{old: None})
        with pytest.raises(TypeError, match=f"unknown option '{old}'"):
            TreeGenome.from_config({old: None})  # nor can a run file's [genome] give one


def test_each_episode_condition_is_a_field_of_exactly_one_dataclass():
    fields = {cls: {f.name for f in dataclasses.fields(cls)} for cls in (nb.Task, nb.Trial)}
    for old, new in EPISODE_CONDITIONS.items():
        owners = [cls.__name__ for cls, names in fields.items() if new in names]
        assert len(owners) == 1, (old, new, owners)
    assert fields[nb.Trial] == {"lights", "obstacles"}
    assert fields[nb.Task] == {"settings", "duration", "settle", "sample_every", "trials", "broken", "max_seconds"}
    assert not {"light_trials", "keep_intact"} & (fields[nb.Task] | fields[nb.Trial])  # one name each


def test_no_genome_constructor_takes_an_episode_condition():
    snake = nb.structures.snake(3)
    makers = {
        nb.TreeGenome: lambda **kw: nb.TreeGenome(**kw),
        nb.CpgRobotGenome: lambda **kw: nb.CpgRobotGenome(snake, **kw),
        nb.SineRobotGenome: lambda **kw: nb.SineRobotGenome(snake, **kw),
        nb.RealGenome: lambda **kw: nb.RealGenome([0.0], [1.0], **kw),
    }
    for cls, make in makers.items():
        assert not set(inspect.signature(cls).parameters) & set(EPISODE_CONDITIONS), cls.__name__
        make()  # the genome is made without them
        for old in EPISODE_CONDITIONS:
            value = nb.Settings() if old == "settings" else 1.0
            with pytest.raises(TypeError, match=old):  # **operators (robot genomes) refuses them too
                make(**{old: value})


def test_a_torque_driven_joint_turns_alike_alone_in_a_scene_and_under_a_schedule():
    # The scene and schedule controllers hand each joint's torque on from the controller that owns it.
    spinner = nb.structures.snake(2).with_controller(nb.RotationController(directions=(-1,), drive="torque"))
    alone = nb.simulate(spinner, duration=3.0, sample_every=1.0)
    other = nb.structures.snake(2).with_controller(nb.SineController())
    other.modules[0].position = (0.0, 2.0, 0.0)
    other.modules[1].position = (0.0, 2.1, 0.0)
    scene = nb.simulate(nb.Scene([other, spinner]), duration=3.0, sample_every=1.0)
    assert np.allclose(scene.joint_angles[:, 1], alone.joint_angles[:, 0], atol=1e-9)
    assert alone.joint_angles[-1, 0] < -10.0  # it spun the other way, fast
    halted = spinner.with_controller(
        nb.ScheduleController([nb.Command.drive(0.0, 0.0)], base=spinner.controller)
    )  # drive 0 from the start: no torque, the free pair stays put
    assert np.all(nb.simulate(halted, duration=3.0, sample_every=1.0).joint_angles == 0.0)


def test_operators_copy_plain_data_as_deepcopy_and_clip_as_numpy(monkeypatch):
    """The genome's own copy and clip (tree._copied, tree._clipped: half of breeding's time saved) give
    the children, bit for bit, that copy.deepcopy and np.clip gave, and share no list or dict with the
    parents."""
    import copy

    from neubot.evolution.genome import tree

    g = TreeGenome(init_modules=5, feedback=True, encode_pmut=True, operators=TreeOperators(p_struct=0.3))

    def children(seed):
        rng = np.random.default_rng(seed)
        pop = [g.random(rng) for _ in range(6)]
        out = []
        for _ in range(40):
            a, b = pop[rng.integers(len(pop))], pop[rng.integers(len(pop))]
            kids = [g.mutate(k, rng) for k in g.crossover(a, b, rng)]
            out.append(json.dumps(kids))
            pop[rng.integers(len(pop))] = kids[0]
        return out, rng.bit_generator.state

    fast = children(5)
    with monkeypatch.context() as m:
        m.setattr(tree, "_copied", copy.deepcopy)
        m.setattr(tree, "_clipped", lambda x, low, high: float(np.clip(x, low, high)))
        assert children(5) == fast

    genes = g.random(np.random.default_rng(1))
    copied = tree._copied(genes)
    assert copied == genes and json.dumps(copied) == json.dumps(genes)

    def containers(x):
        if isinstance(x, dict):
            return [x, *(c for v in x.values() for c in containers(v))]
        if isinstance(x, list):
            return [x, *(c for v in x for c in containers(v))]
        return []

    assert not {id(c) for c in containers(genes)} & {id(c) for c in containers(copied)}
    assert tree._clipped(-0.5, 0.0, 1.0) == 0.0 and tree._clipped(2.0, 0.0, 1.0) == 1.0
    assert type(tree._clipped(np.float64(0.5), 0.0, 1.0)) is float
