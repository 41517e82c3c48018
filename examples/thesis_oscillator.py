"""The best oscillator of the thesis (Table 9.3): its frequency and amplitude against the tonic drive.

Two measurements: the thesis's protocol (12-s runs, as in the fitness) and long runs (60 s, the last 30 s
measured) that let slow growth near the edges of the range reach the limit cycle.

    python examples/thesis_oscillator.py
"""

import numpy as np

from neubot.brains import oscillators as osc


def curve(net, levels, duration, transient):
    rows = []
    for d in levels:
        o = osc.analyse(net.simulate(d, duration), net.default_dt, transient=transient)
        rows.append((d, o.frequency, o.amplitude, o.phase))
    return np.array(rows)


def main():
    net = osc.thesis_best()
    print("Table 9.3 read with source columns: internal connections =", osc.connection_count(net))
    print("quiet without drive:", not osc.run(net, 0.0).oscillating)
    levels = np.round(np.arange(0.0, 2.001, 0.01), 2)
    for name, duration, transient in (("12-s runs (thesis protocol)", 12.0, osc.TRANSIENT), ("60-s runs", 60.0, 30.0)):
        c = curve(net, levels, duration, transient)
        on = c[c[:, 1] > 0]
        print(
            f"\n{name}: oscillates for drive {on[0, 0]:.2f}-{on[-1, 0]:.2f}, "
            f"{on[:, 1].min():.2f}-{on[:, 1].max():.2f} Hz, peak {on[:, 1].max():.2f} Hz at drive "
            f"{on[np.argmax(on[:, 1]), 0]:.2f}, phase {on[:, 3].min():.3f}-{on[:, 3].max():.3f}"
        )
        for d, f, a, _ in on[::5]:
            print(f"  drive {d:4.2f}: {f:5.2f} Hz, amplitude {a:.3f}")
    print("\nthe ch. 9.2.3 search:", osc.drive_sweep(net))
    print("The text claims 0.8-3.3 Hz over drive 0.2-1.13.")


if __name__ == "__main__":
    main()
