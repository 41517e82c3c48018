"""Issue 21: big docked clusters and heaps in bounded time (QuickStep above Settings.dense_joints or
Settings.dense_contacts), deterministic and close to the dense solve; Ctrl-C acts within a second even at
400 modules."""

import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest
from test_collision_pairs import hook

import neubot as nb

CLUSTER = nb.Settings(magnets=True, seabed=False)


def pushed_lattice(n: int) -> nb.Scene:
    """n^3 modules that dock into one cluster, pushed and turned so that the solvers can disagree."""
    scene = nb.Scene.lattice(n, n, n)
    scene.parts[0].modules[0].external_force = (0.5, 0.2, 0.0)
    scene.parts[-1].modules[0].external_torque = (0.0, 0.0, 0.05)
    return scene


def test_a_big_cluster_steps_with_quickstep_close_to_the_dense_solve_and_deterministic():
    scene = pushed_lattice(3)  # 27 lone modules dock into 54 joints, above dense_joints = 20
    a = nb.simulate(scene, CLUSTER, duration=2.0, sample_every=0.5)
    b = nb.simulate(scene, CLUSTER.replace(dense_joints=10**9), duration=2.0, sample_every=0.5)
    assert a.status == b.status == "ok" and sum(e.kind == "dock" for e in a.events) == 54
    assert not np.array_equal(a.positions, b.positions)  # QuickStep ran
    assert np.abs(a.positions - b.positions).max() < 5e-5  # within 0.05 mm of the exact solve
    assert np.linalg.norm(a.com[-1] - a.com[0]) > 0.03  # while the cluster moved by 3 cm and more
    many = nb.simulate_many([scene] * 3, CLUSTER, duration=2.0, sample_every=0.5, threads=2)
    for t in many:  # ODE's shuffling generator is reset per step and held by one world at a time
        assert np.array_equal(t.positions, a.positions)


def test_robots_of_the_thesis_keep_the_dense_solve():
    robot = nb.structures.snake(15).with_controller(nb.SineController())  # 14 joints, below 20
    assert len(robot.joints) < nb.Settings().dense_joints
    a = nb.simulate(robot, duration=2.0)
    b = nb.simulate(robot, nb.Settings(dense_joints=10**9), duration=2.0)
    assert np.array_equal(a.positions, b.positions)


def test_a_heap_steps_with_quickstep_past_dense_contacts_and_a_folding_robot_does_not():
    """Lone modules have no joints: their contacts choose QuickStep past Settings.dense_contacts."""
    heap = nb.Scene.heap(18)  # two layers: the upper one lands on the lower, past 100 contact points
    dense = nb.simulate(heap, duration=2.0, sample_every=0.5)  # the default: contacts do not choose
    piles = nb.Settings(dense_contacts=100)
    quick = nb.simulate(heap, piles, duration=2.0, sample_every=0.5)
    assert dense.status == quick.status == "ok"
    assert not np.array_equal(quick.positions, dense.positions)  # QuickStep ran
    height = np.abs(quick.positions[-1, :, 2].mean() - dense.positions[-1, :, 2].mean())
    print(f"the heap's mean height {1e3 * height:.2f} mm from the dense solve's")
    assert height < 2e-3
    unbounded = nb.simulate(heap, nb.Settings(dense_contacts=10**9), duration=2.0, sample_every=0.5)
    assert np.array_equal(unbounded.positions, dense.positions)  # counting contacts alone changes nothing
    for t in nb.simulate_many([heap] * 3, piles, duration=2.0, sample_every=0.5, threads=2):
        assert np.array_equal(t.positions, quick.positions)
    # A robot folded on itself (tests/test_collision_pairs.py) stays under the bound, in the dense solve.
    folding = hook()
    settings = nb.Settings(seabed=False, motor="literal")
    a = nb.simulate(folding, settings, duration=6.0, sample_every=0.05)
    b = nb.simulate(folding, settings.replace(dense_contacts=100), duration=6.0, sample_every=0.05)
    assert np.array_equal(a.positions, b.positions) and np.max(np.abs(a.joint_angles[:, 2])) > np.pi / 2


def test_a_lattice_is_a_scene_of_lone_modules_face_to_face():
    scene = nb.Scene.lattice(3, 2, 1)
    assert [p.modules[0].position for p in scene.parts[:4]] == [(0, 0, 0), (0.1, 0, 0), (0.2, 0, 0), (0, 0.1, 0)]
    with pytest.raises(ValueError, match="Scene.lattice: ny must be a whole number >= 1, got 0"):
        nb.Scene.lattice(2, 0, 2)
    with pytest.raises(ValueError, match="Scene.lattice: 1000 x 1000 x 1000 modules, more than 10,000"):
        nb.Scene.lattice(1000, 1000, 1000)  # a billion robots would fill the memory first


def test_a_heap_is_a_scene_of_turned_heavy_modules_in_layers_of_nine():
    heap = nb.Scene.heap(10, seed=3)
    first, last = heap.parts[0].modules[0], heap.parts[9].modules[0]
    assert first.position == (0, 0, -0.82) and np.allclose(last.position, (0, 0, -0.64))  # the tenth: layer two
    assert all(p.modules[0].mass == 1.3 for p in heap.parts)
    again, other = nb.Scene.heap(10, seed=3), nb.Scene.heap(10, seed=4)
    assert [p.modules[0].orientation for p in again.parts] == [p.modules[0].orientation for p in heap.parts]
    assert [p.modules[0].orientation for p in other.parts] != [p.modules[0].orientation for p in heap.parts]
    with pytest.raises(ValueError, match="Scene.heap: n must be a whole number from 1 to 10,000, got 0"):
        nb.Scene.heap(0)
    with pytest.raises(ValueError, match="Scene.heap: seed must be a whole number >= 0, got 'x'"):
        nb.Scene.heap(2, seed="x")


def test_ctrl_c_stops_a_400_module_cluster_within_a_second():
    code = textwrap.dedent("""
        import time
        import neubot as nb
        scene = nb.Scene.lattice(10, 8, 5)
        print("running", flush=True)
        t0 = time.perf_counter()
        try:
            nb.simulate(scene, nb.Settings(magnets=True, seabed=False), duration=3600.0, sample_every=1.0)
        except KeyboardInterrupt:
            print(f"interrupted after {time.perf_counter() - t0:.1f} s", flush=True)
    """)
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "running"
    time.sleep(4.0)  # placed, docked into one cluster, stepping
    assert child.poll() is None
    sent = time.perf_counter()
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=60)
    took = time.perf_counter() - sent
    assert child.returncode == 0, err
    assert out.strip().startswith("interrupted after")  # the episode ran and was stopped, not ended
    assert took < 1.0, f"Ctrl-C took {took:.2f} s"
