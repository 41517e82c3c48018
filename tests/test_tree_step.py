"""Settings.solver = "tree" (cpp/neubot/tree_step.hpp): ODE's model of a step solved along the joint tree.

It solves the same equations as dWorldStep, so each test runs both solvers on one episode and asserts
that the tree step took every step it should (Trajectory.tree_steps) and that the two agree to rounding.
"""

import json

import numpy as np
import pytest

import neubot as nb

EXACT = 1e-9  # [m], [rad]: rounding, over thousands of steps
UNBREAKABLE = nb.Settings(joint_force_limit=float("inf"))


def both(robot, settings, duration, **kw):
    a = nb.simulate(robot, settings, duration=duration, **kw)
    b = nb.simulate(robot, settings.replace(solver="tree"), duration=duration, **kw)
    assert a.tree_steps == 0 and a.steps > 0
    return a, b


def assert_close(a, b):
    assert a.status == b.status and a.steps == b.steps
    assert np.abs(a.positions - b.positions).max() < EXACT
    assert np.abs(a.quaternions - b.quaternions).max() < EXACT
    assert np.nanmax(np.abs(a.joint_angles - b.joint_angles), initial=0.0) < EXACT


def test_a_swimming_snake_moves_as_under_the_dense_solve_for_a_whole_episode():
    robot = nb.structures.snake(6).with_controller(nb.SineController())
    a, b = both(robot, UNBREAKABLE, 35.0, sample_every=0.5)
    assert b.tree_steps == b.steps == 4667  # every step solved along the tree
    assert np.linalg.norm(a.com[-1] - a.com[0]) > 0.3  # it swam
    assert_close(a, b)


def test_contacts_on_the_seabed_are_solved_as_odes_dantzig_solver_solves_them():
    # Heavy modules that sink onto the seabed and crawl: 3-4 contact points a module, friction at its
    # bounds and within them.
    robot = nb.structures.snake(5).with_controller(nb.SineController())
    s = UNBREAKABLE.replace(seabed_z=-0.087, module_mass=1.3)
    a, b = both(robot, s, 10.0, sample_every=0.1)
    assert b.tree_steps == b.steps
    assert np.mean(b.contacts[1:]) > 8  # on the seabed nearly all the time
    assert_close(a, b)


def test_two_robots_on_the_seabed_are_two_islands_each_solved_as_ode_solves_it():
    # Each island's contacts make their own LCP, as ODE steps each island apart (a heap of lone modules
    # is many small problems, not one big one).
    a = nb.structures.snake(5).with_controller(nb.SineController())
    b = nb.structures.snake(4).with_controller(nb.SineController(phase_lag=1.0))
    for m in b.modules:
        m.position = (m.position[0], m.position[1] + 0.6, m.position[2])
    s = UNBREAKABLE.replace(seabed_z=-0.087, module_mass=1.3)
    x, y = both(nb.Scene([a, b]), s, 10.0, sample_every=0.1)
    assert y.tree_steps == y.steps
    assert np.mean(y.contacts[1:]) > 15  # both on the seabed
    assert_close(x, y)


def test_joints_break_at_the_same_step_from_the_same_forces():
    robot = nb.structures.snake(6).with_controller(nb.SineController())
    a, b = both(robot, nb.Settings(joint_force_limit=1.5, joint_break_after=1.0), 10.0, sample_every=0.5)
    broken = [(e.t, e.joint) for e in a.events if e.kind == "joint_broken"]
    assert len({t for t, _ in broken}) == 2  # four joints, over two steps
    assert broken == [(e.t, e.joint) for e in b.events if e.kind == "joint_broken"]
    assert b.tree_steps == b.steps
    assert_close(a, b)


@pytest.mark.parametrize("merge_rigid", [True, False])
def test_rigid_joints_hold_as_under_the_dense_solve(merge_rigid):
    # Rigid groups as one body (the default), or ODE fixed joints.
    robot = nb.structures.snake(8, half_rigid=True).with_controller(nb.SineController())
    a, b = both(robot, UNBREAKABLE.replace(merge_rigid=merge_rigid), 10.0, sample_every=0.5)
    assert b.tree_steps == b.steps
    assert_close(a, b)


def test_docking_into_a_line_stays_on_the_tree_and_a_ring_goes_back_to_ode():
    settings = nb.Settings(magnets=True, seabed=False)
    # 8 mm apart: the magnets pull the modules together, and they dock during the run.
    line = nb.Scene.lattice(3, 1, 1, spacing=0.108)  # two docks: a chain
    a, b = both(line, settings, 1.0, sample_every=0.1)
    assert sum(e.kind == "dock" for e in b.events) == 2 and b.tree_steps == b.steps
    assert_close(a, b)
    ring = nb.Scene.lattice(2, 2, 1, spacing=0.108)  # four docks: the last closes a loop, which only ODE's step takes
    a, b = both(ring, settings, 1.0, sample_every=0.1)
    docks = [e.t for e in b.events if e.kind == "dock"]
    assert len(docks) == 4
    assert 0 < b.tree_steps < b.steps
    assert b.tree_steps == round(docks[-1] / settings.dt)  # up to the step that closed the ring
    assert_close(a, b)


def test_the_tree_step_is_deterministic_across_threads():
    robots = [nb.structures.snake(n).with_controller(nb.SineController()) for n in (4, 6, 9)]
    s = UNBREAKABLE.replace(solver="tree")
    one = [nb.simulate(r, s, duration=3.0) for r in robots]
    many = nb.simulate_many(robots, s, duration=3.0, threads=2)
    for x, y in zip(one, many):
        assert x.tree_steps == x.steps and np.array_equal(x.positions, y.positions)


def test_where_odes_dense_lcp_fails_the_tree_step_solves_the_lcp_quickstep_converges_to():
    # A module landing off-centre on another, frictionless: ODE's Dantzig pivoting reports "LCP internal
    # error" (counted in Trajectory.lcp_errors) and its step leaves the LCP's solution, 0.3 mm at once.
    # QuickStep's iterations, which solve the same frictionless LCP another way, agree with the tree
    # step to rounding: the tree is right where the dense solve is not.
    s = UNBREAKABLE.replace(seabed_z=-0.087, module_mass=1.3, module_mu=0.0)
    bottom, top = nb.Robot(), nb.Robot()
    bottom.add_module(position=(0.0, 0.0, 0.0))
    top.add_module(position=(0.03, 0.02, 0.101))
    scene = nb.Scene([bottom, top])
    dense = nb.simulate(scene, s, duration=1.0, sample_every=0.075)
    tree = nb.simulate(scene, s.replace(solver="tree"), duration=1.0, sample_every=0.075)
    quick = nb.simulate(scene, s.replace(dense_contacts=1, quick_iterations=1000), duration=1.0, sample_every=0.075)
    assert dense.lcp_errors > 0 and tree.lcp_errors == quick.lcp_errors == 0
    assert tree.tree_steps == tree.steps and np.mean(tree.contacts[1:]) > 4
    assert tree.positions[4, 1, 2] - tree.positions[4, 0, 2] > 0.07  # at 0.3 s, on the other (it slides off)
    assert np.abs(tree.positions - quick.positions).max() < EXACT
    assert np.abs(dense.positions - quick.positions).max() > 1e-5  # the dense solve: another motion


def test_a_trajectory_file_keeps_its_tree_steps_and_lcp_errors(tmp_path):
    t = nb.simulate(nb.structures.snake(3), nb.Settings(solver="tree"), duration=0.5)
    back = nb.Trajectory.load(t.save(tmp_path / "t.npz"))
    assert back.tree_steps == t.tree_steps == t.steps
    assert back.lcp_errors == t.lcp_errors == 0
    # A file whose counts were damaged is refused by name; one that counted nothing reads None.
    arrays = dict(np.load(tmp_path / "t.npz", allow_pickle=False))
    meta = json.loads(str(arrays["meta"]))
    for key, bad in (("lcp_errors", "x"), ("lcp_errors", -3), ("tree_steps", 1.5), ("steps", True)):
        np.savez(tmp_path / "bad.npz", **{**arrays, "meta": np.array(json.dumps({**meta, key: bad}))})
        with pytest.raises(ValueError, match=rf"bad\.npz: meta '{key}' must be an integer >= 0"):
            nb.Trajectory.load(tmp_path / "bad.npz")
    np.savez(tmp_path / "old.npz", **{**arrays, "meta": np.array(json.dumps({**meta, "lcp_errors": None}))})
    assert nb.Trajectory.load(tmp_path / "old.npz").lcp_errors is None


def test_an_unknown_solver_is_refused_by_name():
    with pytest.raises(ValueError, match="Settings.solver must be ode or tree"):
        nb.simulate(nb.structures.snake(3), nb.Settings(solver="dense"), duration=0.1)


def test_blow_ups_end_as_statuses_under_the_tree_step():
    # What the guards catch under ODE's step they catch under the tree's: no NaN reaches ODE.
    s = nb.Settings(solver="tree")
    lone = nb.Robot()
    lone.add_module(external_force=(1e9, 0, 0))
    assert nb.simulate(lone, s, duration=5.0).status in ("unstable", "nan")
    bad = nb.structures.snake(3).with_controller(nb.SineController(amplitude=float("nan")))
    assert nb.simulate(bad, s, duration=2.0).status == "nan"
    wrenched = nb.structures.snake(6).with_controller(nb.SineController())
    wrenched.modules[0].external_torque = (0.0, 0.0, 1e6)  # far past what the joints can carry
    t = nb.simulate(wrenched, s, duration=5.0)
    assert t.status in ("unstable", "nan") and t.tree_steps > 0 and t.t[-1] < 5.0
