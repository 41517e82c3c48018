"""Show (issue 2): the water model of ch. 6.3 against its analytic terminal velocities."""

import numpy as np
import pytest
from conftest import terminal_speed

import neubot as nb


def last_velocity(traj):
    return (traj.com[-1] - traj.com[-2]) / (traj.t[-1] - traj.t[-2])


def test_pushed_module_reaches_terminal_velocity(still_water):
    robot = nb.Robot()
    robot.add_module(external_force=(0.5, 0, 0))
    traj = nb.simulate(robot, settings=still_water, duration=15.0, sample_every=0.5)
    v = last_velocity(traj)
    expected = terminal_speed(0.5)
    print(f"terminal velocity {v[0]:.5f} m/s, analytic {expected:.5f} m/s")
    assert v[0] == pytest.approx(expected, rel=1e-3)
    assert abs(v[1]) < 1e-9 and abs(v[2]) < 1e-9


def test_neutral_module_holds_its_depth():
    robot = nb.Robot()
    robot.add_module()
    traj = nb.simulate(robot, duration=20.0)
    assert traj.ok
    assert np.max(np.abs(traj.sensors["depth"] - traj.sensors["depth"][0])) < 1e-9
    assert traj.sensors["depth"][0, 0] == pytest.approx(nb.Settings().surface_z - 0.0)


def test_heavier_module_sinks_at_analytic_speed(still_water):
    robot = nb.Robot()
    robot.add_module(mass=1.2)  # 0.2 kg heavier than the water it displaces
    traj = nb.simulate(robot, settings=still_water, duration=10.0, sample_every=0.5)
    v = last_velocity(traj)
    expected = terminal_speed(0.2 * 9.81)
    print(f"sinking speed {-v[2]:.5f} m/s, analytic {expected:.5f} m/s")
    assert -v[2] == pytest.approx(expected, rel=1e-3)


def rigid_bar(force_each):
    robot = nb.Robot()
    a = robot.add_module(external_force=force_each)
    robot.grow(a, 0, actuated=False, external_force=force_each)
    return robot


def test_bar_pushed_along_its_axis_sees_one_face(still_water):
    traj = nb.simulate(rigid_bar((0.25, 0, 0)), settings=still_water, duration=15.0, sample_every=0.5)
    assert traj.ok and not traj.events
    assert last_velocity(traj)[0] == pytest.approx(terminal_speed(0.5, faces=1), rel=1e-3)


def test_bar_pushed_sideways_sees_two_faces(still_water):
    traj = nb.simulate(rigid_bar((0, 0.25, 0)), settings=still_water, duration=15.0, sample_every=0.5)
    assert traj.ok and not traj.events
    assert last_velocity(traj)[1] == pytest.approx(terminal_speed(0.5, faces=2), rel=1e-3)


def test_spinning_module_slows_down_quadratically(still_water):
    # I dw/dt = -4 k w|w| (four faces parallel to the axis, 1/2 rho A C_T (s/2)^3 each). ODE integrates with
    # the force of the step's start and the position with the new speed, so we follow the same recursion
    # (up to ODE's first-order quaternion update, which turns by h w (1 - (h w)^2 / 12): 1e-4 here).
    robot = nb.Robot()
    robot.add_module(angular_velocity=(0, 0, 5.0))
    s = still_water
    traj = nb.simulate(robot, settings=s, duration=4.0, sample_every=s.dt)
    c = 4 * 0.5 * 1000 * 0.01 * 1.0 * 0.05**3 / (1.0 * 0.01 / 6)
    w, theta, expected = 5.0, 0.0, [0.0]
    for _ in range(len(traj.t) - 1):
        w -= s.dt * c * w * abs(w)
        theta += s.dt * w
        expected.append(theta)
    q = traj.quaternions[:, 0]
    angle = 2 * np.unwrap(np.arctan2(q[:, 3], q[:, 0]))  # rotation about z
    assert np.allclose(angle, expected, rtol=5e-4, atol=1e-9)
    # and the continuous law theta = I/(4k) ln(1 + 4k w0 t / I) within the discretisation error
    assert angle[-1] == pytest.approx(np.log(1 + c * 5.0 * traj.t[-1]) / c, rel=0.03)
