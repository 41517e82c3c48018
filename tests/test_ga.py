"""The GA of ch. 9.2.2 and the real-valued genome."""

from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

import neubot as nb
from neubot.brains import oscillators as osc
from neubot.evolution.genome import RealGenome
from neubot.evolution.store import RunStore


def sphere(x):  # module-level so that process pools can pickle it
    return -float(np.sum((x - 0.3) ** 2))


def toy_genome():
    return RealGenome(np.full(5, -1.0), np.ones(5), prunable=[True, False, True, False, False])


def test_real_genome_operators_respect_bounds_and_prune():
    g = toy_genome()
    rng = np.random.default_rng(0)
    a, b = g.random(rng), g.random(rng)
    c, d = g.crossover(a, b, rng)
    assert np.all((c == a) | (c == b)) and np.array_equal(np.sort([c, d], axis=0), np.sort([a, b], axis=0))
    kids = np.array([g.mutate(a, rng) for _ in range(2000)])
    assert np.all(kids >= -1) and np.all(kids <= 1)
    zero = (kids == 0).mean(axis=0)
    assert zero[0] > 0.03 and zero[2] > 0.03 and zero[1] == 0  # only prunable genes pruned
    assert 0.3 < (kids[:, 1] != a[1]).mean() < 0.5  # P_M = 0.4 per gene
    with pytest.raises(ValueError):
        g.mutate(np.zeros(4), rng)
    with pytest.raises(ValueError):
        RealGenome([0, 1], [1, 0])


def test_ga_improves_and_keeps_its_history():
    ga = nb.GA(genome=toy_genome(), fitness=sphere, population=30, children=15, seed=3, progress=False)
    best = ga.run(40)
    assert best is ga.best and ga.generation == 40
    assert len(ga.history.best) == 41 and np.all(np.diff(ga.history.best) >= 0)
    assert ga.history.best[-1] > ga.history.best[0] and best.fitness > -0.05
    assert np.all(ga.history.mean <= ga.history.best)
    assert np.array_equal(best.phenotype, best.genes)


def test_same_seed_same_history_whatever_the_executor():
    def run(executor, seed=11):
        ga = nb.GA(
            genome=toy_genome(), fitness=sphere, population=12, children=6, seed=seed, executor=executor, progress=False
        )
        ga.run(5)
        return ga.history, ga.best.genes

    h1, g1 = run(None)
    with ProcessPoolExecutor(2) as pool:
        h2, g2 = run(pool)
    assert np.array_equal(h1.best, h2.best) and np.array_equal(h1.mean, h2.mean) and np.array_equal(g1, g2)
    assert not np.array_equal(run(None, seed=12)[0].mean, h1.mean)


def doubled(genes):  # a decoder: genes -> phenotype
    return {"trajectory": genes * 2}


def test_the_task_owns_the_evaluation_step():
    """The genome decodes; the task (if any) simulates; the fitness scores what the task gives it."""
    seen = []

    def fitness(result):
        seen.append(result)
        return 0.0

    genome = RealGenome([0.0], [1.0], decoder=doubled)
    ga = nb.GA(genome, fitness=fitness, population=4, children=2, seed=0, progress=False)
    assert ga.task is None and genome.default_task() is None  # not a robot: the fitness reads the phenotype
    ga.run(1)
    assert len(seen) == 6 and all(isinstance(s, dict) and 0 <= s["trajectory"][0] <= 2 for s in seen)
    # a robot genome: the fitness reads the scored part (after `settle`) of each trial's episode
    seen.clear()
    light = nb.Light((1.0, 0.0, 0.0))
    # unbreakable: every trial runs (a robot that fails a trial is not evaluated in the next)
    task = nb.Task(duration=1.0, settle=0.5, trials=(nb.Trial(), nb.Trial((light,))), broken="unbreakable")
    ga = nb.GA(
        nb.SineRobotGenome(nb.structures.snake(3)), task, fitness, population=4, children=2, seed=0, progress=False
    )
    assert ga.task is task
    ga.run(1)
    assert len(seen) == 12 and all(isinstance(s, nb.Trajectory) for s in seen)
    assert all(s.t[0] >= 0.5 for s in seen) and [s.lights for s in seen[:2]] == [(), (light,)]
    default = nb.GA(nb.SineRobotGenome(nb.structures.snake(3)), fitness=fitness, progress=False)
    assert default.task == nb.Task()  # ch. 8 and 10: 30 s scored whole
    with pytest.raises(TypeError, match="task must be a neubot.Task"):
        nb.GA(genome, fitness, population=4, children=2)  # positional order: genome, task, fitness


def test_nan_fitness_ranks_last():
    ga = nb.GA(
        genome=toy_genome(),
        fitness=lambda x: np.nan if x[0] > 0 else -1.0,
        population=10,
        children=5,
        seed=0,
        progress=False,
    )
    with pytest.warns(RuntimeWarning, match="rank last"):
        ga.run(3)
    assert ga.best.fitness == -1.0 and ga.nonfinite > 0


def test_small_oscillator_run_improves():
    ga = nb.GA(genome=osc.genome(), fitness=osc.fitness, population=20, children=10, seed=2, progress=False)
    ga.run(15)
    assert np.all(np.diff(ga.history.best) >= 0) and ga.history.best[-1] > ga.history.best[0]
    assert isinstance(ga.best.phenotype, nb.LeakyNetwork)


def test_a_stored_run_resumes_bit_for_bit(tmp_path):
    genome = toy_genome()
    whole = nb.GA(genome=genome, fitness=sphere, population=8, children=4, seed=7, progress=False)
    whole.run(4)
    path = tmp_path / "run.sqlite"
    first = nb.GA(genome=genome, fitness=sphere, population=8, children=4, seed=7, progress=False, store=path)
    first.run(2)
    del first  # as if the process had died here
    resumed = nb.GA.resume(path, progress=False)
    assert resumed.generation == 2 and len(resumed.history.best) == 3
    resumed.run(2)
    assert np.array_equal(resumed.history.best, whole.history.best)
    assert np.array_equal(resumed.history.mean, whole.history.mean)
    assert np.array_equal(resumed.best.genes, whole.best.genes)
    again = nb.GA.resume(path, progress=False)
    assert again.generation == 4
    with pytest.raises(ValueError, match="holds a run already"):
        nb.GA(genome=genome, fitness=sphere, population=8, children=4, store=path)
    with pytest.raises(TypeError, match="the fitness function .* cannot be stored by name"):
        nb.GA(genome=genome, fitness=lambda x: 0.0, population=8, children=4, store=tmp_path / "other.sqlite")
    with pytest.raises(FileNotFoundError, match="no such GA store"):
        nb.GA.resume(tmp_path / "missing.sqlite")


def test_initial_gene_sets_start_the_run(tmp_path):
    """GA(initial=...): incremental evolution starts from given gene sets; the rest is random as before."""
    genome = toy_genome()
    seeds = [np.full(5, 0.3), [0.1, 0.2, 0.3, 0.4, 0.5]]  # a list is taken as the genome reads it back

    def run(initial, store=None, generations=3):
        ga = nb.GA(genome, None, sphere, population=8, children=4, seed=5, progress=False, initial=initial, store=store)
        ga.run(generations)
        return ga

    seeded = run(seeds, store=tmp_path / "seeded.sqlite")
    again = run(seeds)
    assert np.array_equal(seeded.history.best, again.history.best)
    assert np.array_equal(seeded.history.mean, again.history.mean)
    assert np.array_equal(seeded.best.genes, again.best.genes)
    assert seeded.best.fitness == 0.0 and seeded.best.ops == ("initial",) and seeded.best.id == 0
    stored = RunStore(tmp_path / "seeded.sqlite", writer=False).individuals(0)
    assert [r["ops"] for r in stored] == [["initial"]] * 2 + [["random"]] * 6
    assert stored[1]["genes"] == [0.1, 0.2, 0.3, 0.4, 0.5] and stored[0]["fitness"] == 0.0
    # the random members are drawn as without initial gene sets; initial=() is the run as before
    plain = run(())
    assert [r["genes"] for r in stored[2:]] == [list(g) for g in _randoms(genome, 5, 6)]
    unseeded = nb.GA(genome, None, sphere, population=8, children=4, seed=5, progress=False)
    unseeded.run(3)
    assert np.array_equal(plain.history.best, unseeded.history.best)
    # a stored seeded run resumes as it would have gone on
    resumed = nb.GA.resume(tmp_path / "seeded.sqlite", progress=False)
    resumed.run(2)
    longer = run(seeds, generations=5)
    assert np.array_equal(resumed.history.mean, longer.history.mean)
    assert np.array_equal(resumed.best.genes, longer.best.genes)


def _randoms(genome, seed, n):
    rng = np.random.default_rng(seed)
    return [genome.random(rng) for _ in range(n)]


def test_initial_gene_sets_the_genome_refuses():
    genome = toy_genome()
    for bad, match in (
        ([np.zeros(4)], r"initial\[0\].*expected 5 genes"),
        ([np.zeros(5), np.full(5, 2.0)], r"initial\[1\].*outside the genome's bounds"),
        ([np.zeros(5)] * 9, "9 initial gene sets for a population of 8"),
    ):
        with pytest.raises(ValueError, match=match):
            nb.GA(genome, None, sphere, population=8, children=4, initial=bad)
    tree = nb.TreeGenome(init_modules=3)
    with pytest.raises(ValueError, match=r"initial\[0\].*tree genes must be a dict"):
        nb.GA(tree, fitness=sphere, population=4, children=2, initial=[[1.0, 2.0]])


def test_breeding_gives_the_children_and_draws_of_breed_however_many_are_taken():
    """An odd count: the last crossover's second child is mutated and dropped, as breed() always did."""
    from neubot.evolution.ga import Individual, breed, breeding

    g = toy_genome()
    pop = [Individual(g.random(np.random.default_rng(k)), 0.0, g, k, 0, (), ("random",)) for k in range(6)]

    def run(make, n):
        rng = np.random.default_rng(3)
        kids = list(make(g, rng, lambda: (pop[int(rng.integers(6))], pop[int(rng.integers(6))]), n))
        return kids, rng.bit_generator.state

    for n in (1, 5, 6):
        (a, state_a), (b, state_b) = run(breed, n), run(breeding, n)
        assert len(a) == len(b) == n and state_a == state_b
        assert all(np.array_equal(x[0], y[0]) and x[1:] == y[1:] for x, y in zip(a, b))


def test_the_ga_evaluates_children_while_it_breeds_the_others():
    """Each child goes to the executor as soon as its crossover's pair is mutated, not after the whole
    generation is bred (one core used to sit idle for the breeding); the history is the same."""
    from neubot.evolution.ga import SerialExecutor

    g = toy_genome()
    mutated = []
    mutate = g.mutate
    g.mutate = lambda genes, rng, ops=None: mutated.append(1) or mutate(genes, rng, ops=ops)

    class Recording(SerialExecutor):
        def __init__(self):
            self.mutated_at_submit = []

        def submit(self, fn, /, *args, **kwargs):
            self.mutated_at_submit.append(len(mutated))
            return super().submit(fn, *args, **kwargs)

    executor = Recording()
    ga = nb.GA(genome=g, fitness=sphere, population=8, children=6, seed=2, executor=executor, progress=False)
    ga.initialise()
    executor.mutated_at_submit.clear()
    ga.run(1)
    assert executor.mutated_at_submit == [2, 2, 4, 4, 6, 6]  # not [6] * 6
    plain = nb.GA(genome=toy_genome(), fitness=sphere, population=8, children=6, seed=2, progress=False)
    plain.run(1)
    assert np.array_equal(plain.history.best, ga.history.best) and np.array_equal(plain.best.genes, ga.best.genes)


def test_a_child_that_fails_to_breed_cancels_the_evaluations_already_submitted():
    """Breeding that raises mid-generation (here the fourth mutation) cancels what went to the executor
    and leaves the GA as it was, so that run() repeats the generation from the same random state."""
    from concurrent.futures import Future

    g = toy_genome()
    calls = []
    mutate = g.mutate

    def failing(genes, rng, ops=None):
        calls.append(1)
        if len(calls) == 4:
            raise RuntimeError("a genome's bug")
        return mutate(genes, rng, ops=ops)

    class Pending:  # futures that no worker has started yet
        def __init__(self):
            self.futures = []

        def submit(self, fn, /, *args, **kwargs):
            self.futures.append(Future())
            return self.futures[-1]

    ga = nb.GA(genome=g, fitness=sphere, population=8, children=6, seed=2, progress=False)
    ga.initialise()
    state, population = ga.rng.bit_generator.state, list(ga.population)
    g.mutate, ga.executor = failing, Pending()
    with pytest.raises(RuntimeError, match="a genome's bug"):
        ga.run(1)
    assert len(ga.executor.futures) == 2 and all(f.cancelled() for f in ga.executor.futures)
    assert ga.generation == 0 and ga.rng.bit_generator.state == state and ga.population == population
