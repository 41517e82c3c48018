"""Speed of the neural core on one core: neuron updates per second (one neuron advanced by one RK4 step)
and the time of one Table 9.2 fitness evaluation. Run: python benchmarks/bench_neural.py"""
import time

import numpy as np

import neubot as nb
from neubot import oscillators as osc


def best_of(fn, repeats=5):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def updates_per_second(net, duration=400.0):
    dt = nb.LeakyNetwork.default_dt
    seconds = best_of(lambda: net.simulate(1.0, duration, every=1000))
    return net.size * round(duration / dt) / seconds


def main():
    rng = np.random.default_rng(0)
    dense = osc.decode(osc.genome().random(rng))  # all 24 internal weights non-zero
    cpg = nb.Cpg(osc.thesis_best(), 12).network   # 96 neurons, the arrow robot of ch. 10
    print(f"RK4 step dt = {nb.LeakyNetwork.default_dt * 1e3:g} ms")
    for name, net in (("thesis_best (8 neurons, 16 synapses)", osc.thesis_best()),
                      (f"random genome (8 neurons, {dense.connection_count} synapses)", dense),
                      (f"12 uncoupled oscillators ({cpg.size} neurons)", cpg)):
        print(f"{name:48s} {updates_per_second(net) / 1e6:7.1f} million neuron updates/s")
    for name, net in (("thesis_best", osc.thesis_best()), ("random genome", dense)):
        seconds = best_of(lambda: osc.fitness(net))
        print(f"Table 9.2 fitness evaluation, {name:14s} {seconds * 1e3:7.1f} ms "
              f"(sweep levels: {len(osc.drive_sweep(net).drive)})")


if __name__ == "__main__":
    main()
