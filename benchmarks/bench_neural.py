"""Speed of the neural core on one core: neuron updates per second (one neuron advanced by one RK4 step)
and the time of one Table 9.2 fitness evaluation. Times are CPU times of this process (the simulations run
in its calling thread), so other load on the machine disturbs them less. Run: python benchmarks/bench_neural.py"""

import time

import numpy as np
import record

import neubot as nb
from neubot.brains import oscillators as osc

DT = nb.LeakyNetwork.default_dt


def best_of(fn, repeats=5):
    times = []
    for _ in range(repeats):
        t = time.process_time()
        fn()
        times.append(time.process_time() - t)
    return min(times)


def single(net, duration=400.0):
    """One run: the RK4 stages form one dependency chain, so an 8-neuron network is latency-bound."""
    return net.size * round(duration / DT) / best_of(lambda: net.simulate(1.0, duration, every=1000))


def lockstep(net, lanes=16, duration=100.0):
    """`lanes` runs at different drives side by side, as the drive sweep of the fitness runs them."""
    drives = np.linspace(0.5, 1.5, lanes)
    seconds = best_of(lambda: net.simulate_outputs(drives, duration, every=1000))
    return net.size * lanes * round(duration / DT) / seconds


def coevolved_brain(oscillators: int, seed: int = 0):
    """The flat network of a random tree robot's CPG with this many oscillators, coupled by ch. 11.3's
    links as co-evolution makes them (a 5-module robot's: 4 oscillators, 32 neurons, ~140 couplings)."""
    genome = nb.TreeGenome(init_modules=oscillators + 1, max_modules=15)
    rng = np.random.default_rng(seed)
    for _ in range(10_000):
        c = genome.decode(genome.random(rng)).controller
        if isinstance(c, nb.CpgController) and len(c.offsets) == oscillators:
            return nb.Cpg(osc.thesis_best(), oscillators, [nb.CpgCoupling(*cp) for cp in c.couplings]).network
    raise RuntimeError(f"no random tree with {oscillators} oscillators")


def main():
    rng = np.random.default_rng(0)
    dense = osc.decode(osc.genome().random(rng))  # all 24 internal weights non-zero
    cpg = nb.Cpg(osc.thesis_best(), 12).network  # 96 neurons, the arrow robot of ch. 10
    small, large = coevolved_brain(4), coevolved_brain(14)  # dense product; rows in slices of four
    print(f"{record.versions()}; {record.machine()}")
    print(f"RK4 step dt = {DT * 1e3:g} ms; million neuron updates per second of CPU:")
    rows = [
        ("thesis_best, one run", single(osc.thesis_best())),
        (f"random genome ({dense.connection_count} synapses), one run", single(dense)),
        (f"12 oscillators in one network ({cpg.size} neurons), one run", single(cpg)),
        (f"co-evolved brain, 4 oscillators ({small.connection_count} synapses), one run", single(small)),
        (f"co-evolved brain, 14 oscillators ({large.connection_count} synapses), one run", single(large)),
        ("thesis_best, 16 runs in lockstep", lockstep(osc.thesis_best())),
        ("random genome, 16 runs in lockstep", lockstep(dense)),
    ]
    figures = []
    for name, rate in rows:
        print(f"  {name:60s} {rate / 1e6:7.1f}")
        figures.append((f"neuron updates/s: {name}", rate, "1/s"))
    for name, net in (("thesis_best", osc.thesis_best()), ("random genome", dense)):
        seconds = best_of(lambda net=net: osc.fitness(net))
        print(
            f"Table 9.2 fitness evaluation, {name:14s} {seconds * 1e3:6.1f} ms "
            f"(sweep levels: {len(osc.drive_sweep(net).drive)})"
        )
        figures.append((f"Table 9.2 fitness evaluation: {name}", seconds * 1e3, "ms"))
    record.write("bench_neural", figures)


if __name__ == "__main__":
    main()
