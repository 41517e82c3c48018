"""Trajectory.contacts: the contact points a step, averaged over each sample's steps (what a robot that
presses on itself pays the dense solve for), through simulate, the thinning of module_contacts, and files."""

import numpy as np
from test_collision_pairs import hook, stacked_pair

import neubot as nb


def test_a_snake_in_open_water_touches_nothing():
    traj = nb.simulate(nb.structures.snake(6), nb.Settings(seabed=False), duration=5.0, sample_every=0.5)
    assert traj.ok and traj.contacts.shape == traj.t.shape
    assert np.array_equal(traj.contacts, np.zeros(len(traj.t)))


def test_a_folding_robot_counts_its_points_and_thinning_caps_them():
    settings = nb.Settings(seabed=False, motor="literal")
    every = nb.simulate(hook(), settings, duration=6.0, sample_every=0.5)
    four = nb.simulate(hook(), settings.replace(module_contacts=4), duration=6.0, sample_every=0.5)
    assert every.ok and four.ok
    assert every.contacts[0] == 0.0  # nothing stepped before the first sample
    print("contact points a step, every point:", every.contacts.round(1), "four a pair:", four.contacts.round(1))
    # 5 starts beside 2 and comes to rest against 2 and 1: two pairs, 12 points between them in all, and
    # 4 each once thinned.
    assert np.all(every.contacts[1:] > 0) and every.contacts[-1] == 12
    assert np.all(four.contacts <= 8) and four.contacts[-1] == 8


def test_a_resting_pair_counts_the_same_points_every_step():
    traj = nb.simulate(stacked_pair(), nb.Settings(module_contacts=3), duration=2.0, sample_every=0.5)
    # Once settled: 3 points between the two, and the lower one's 4 on the seabed (not thinned: contacts
    # with the environment keep ODE's points).
    assert traj.ok and np.array_equal(traj.contacts[2:], [7.0, 7.0, 7.0])


def test_contacts_go_through_files_and_old_files_read_nan(tmp_path):
    traj = nb.simulate(hook(), nb.Settings(seabed=False, motor="literal"), duration=6.0, sample_every=0.5)
    path = traj.save(tmp_path / "t.npz")
    assert np.array_equal(nb.Trajectory.load(path).contacts, traj.contacts)
    with np.load(path) as z:
        old = {k: z[k] for k in z.files if k != "contacts"}  # as written before the array existed
    np.savez_compressed(tmp_path / "old.npz", **old)
    loaded = nb.Trajectory.load(tmp_path / "old.npz")
    assert loaded.contacts.shape == traj.t.shape and np.all(np.isnan(loaded.contacts))
    assert np.array_equal(loaded.after(3.0).t, traj.after(3.0).t) and len(loaded.after(3.0).contacts) == 7
