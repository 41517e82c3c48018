"""The predefined robots of ch. 10, their genomes, and short seeded evolutions."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import neubot as nb
from neubot.brains import spreading
from neubot.evolution.genome.robots import SineRobotGenome
from neubot.model import geometry


@pytest.mark.parametrize("name", sorted(nb.structures.STRUCTURES))
def test_structures_are_valid_with_links_on_their_oscillators(name):
    robot = nb.structures.STRUCTURES[name]()
    robot.validate()
    n_osc = len(robot.actuated_joints)
    assert all(0 <= a < n_osc and 0 <= b < n_osc for a, b in robot.links)
    d = spreading.link_distances(n_osc, robot.links)
    assert d.max() < n_osc  # the link graph is connected
    traj = nb.simulate(robot, duration=2.0)
    assert traj.ok and traj.speed_m_per_min < 1e-6  # held still, nothing moves


def test_structure_facts_from_the_text():
    snake = nb.structures.snake(6)
    assert all(j.actuated for j in snake.joints) and len(snake.joints) == 5
    axes = {
        tuple(np.round(np.abs(geometry.face_normal_world(snake.modules[j.parent].orientation, j.parent_face))))
        for j in snake.joints
    }
    assert len(axes) == 2  # not a straight line: the joints turn about two different axes
    tetra = nb.structures.tetrapod()
    assert len(tetra.actuated_joints) == 6
    body = {0, 1, 2}
    assert all(not j.actuated for j in tetra.joints if j.parent in body and j.child in body)
    arrow = nb.structures.arrow()
    assert len(arrow.actuated_joints) == 12
    assert len(arrow.links) == 11
    spiral = nb.structures.spiral(8)
    assert all(j.offset == pytest.approx(np.pi / 4) for j in spiral.joints)


@pytest.mark.parametrize("name", sorted(nb.structures.STRUCTURES))
def test_genome_length_and_decoding(name):
    robot = nb.structures.STRUCTURES[name]()
    g = nb.CpgRobotGenome(robot, max_range=nb.structures.MAX_RANGE[name])
    n = len(robot.actuated_joints)
    assert len(g) == 2 + 9 * n
    genes = g.random(np.random.default_rng(0))
    assert np.all(genes >= g.lower) and np.all(genes <= g.upper)
    assert g.lower[:2].tolist() == [0.2, 0.2] and g.upper[:2].tolist() == [1.12, 1.12]
    decoded = g.decode(genes)
    assert isinstance(decoded.controller, nb.CpgController)
    assert decoded.controller.n_oscillators == n
    assert decoded.controller.drive == tuple(genes[:2])
    assert g.decode(genes) == decoded
    assert nb.Robot.from_json(decoded.to_json()) == decoded


def test_structure_file_keeps_links(tmp_path):
    arrow = nb.structures.arrow()
    back = nb.Robot.load(arrow.save(tmp_path / "arrow.txt"))
    assert back.links == arrow.links
    assert back.actuated_joints == arrow.actuated_joints


def small_ga(genome, task, seed, executor=None):
    ga = nb.GA(
        genome=genome,
        task=task,
        fitness=nb.fitness.generic,
        population=6,
        children=3,
        seed=seed,
        executor=executor,
        progress=False,
    )
    ga.run(2)
    return ga


def test_evolution_is_seeded_and_thread_independent():
    genome = nb.CpgRobotGenome(nb.structures.snake(4), max_range=3)
    task = nb.Task(duration=5.0)
    serial = small_ga(genome, task, seed=5)
    with ThreadPoolExecutor(2) as pool:
        threaded = small_ga(genome, task, seed=5, executor=pool)
    assert np.array_equal(serial.history.best, threaded.history.best)
    assert np.array_equal(serial.best.genes, threaded.best.genes)
    assert serial.best.fitness > 0
    assert serial.history.best[-1] >= serial.history.best[0]


def test_sine_genome_evolves_the_baseline():
    genome = SineRobotGenome(nb.structures.snake(6))
    task = nb.Task(duration=10.0)
    ga = small_ga(genome, task, seed=2)
    robot = ga.best.phenotype
    assert isinstance(robot.controller, nb.SineController)
    assert ga.task is task
    assert ga.best.fitness == pytest.approx(task.evaluate(ga.best.robot, nb.fitness.generic).fitness)
    assert ga.best.outcome == task.evaluate(ga.best.robot, nb.fitness.generic)
    assert np.array_equal(ga.simulate().com, task.simulate(ga.best.robot).com)  # the best's episode
    default = nb.GA(genome, fitness=nb.fitness.generic, population=2, children=1, seed=2, progress=False)
    assert default.task == genome.default_task() == nb.Task()  # ch. 8: 30 s scored whole


def test_failed_episode_ranks_last_whatever_the_fitness():
    genome = nb.CpgRobotGenome(nb.structures.snake(3))
    robot = genome.decode(genome.random(np.random.default_rng(0)))
    task = nb.Task(settings=nb.Settings(max_angular_speed=1e-6), duration=2.0)  # every module "spins": unstable
    outcome = task.evaluate(robot, lambda traj: 42.0)
    assert outcome.fitness == -np.inf and outcome.status == task.simulate(robot).status == "unstable"


def test_a_robot_that_breaks_apart_ranks_last_unless_allowed():
    genome = nb.CpgRobotGenome(nb.structures.snake(3))
    robot = genome.decode(genome.random(np.random.default_rng(0)))
    weak = nb.Settings(joint_force_limit=1e-3)  # every joint breaks at once, where joints break
    task = nb.Task(settings=weak, duration=3.0, broken="fail")
    assert any(e.kind == "joint_broken" for e in task.simulate(robot).events)
    outcome = task.evaluate(robot, lambda traj: 42.0)
    assert outcome.fitness == -np.inf and outcome.status == "broken"
    assert task.replace(broken="pieces").evaluate(robot, lambda traj: 42.0).fitness == 42.0
    whole = task.replace(broken="unbreakable")  # the default
    assert whole == nb.Task(settings=weak, duration=3.0)
    assert not any(e.kind == "joint_broken" for e in whole.simulate(robot).events)
    outcome = whole.evaluate(robot, lambda traj: 42.0)
    assert (outcome.fitness, outcome.status, outcome.broken) == (42.0, "ok", False)
    with pytest.raises(ValueError, match="Task.broken must be one of"):
        task.replace(broken=False)
