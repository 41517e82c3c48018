"""The neural oscillators of Part II: the leaky-integrator network (ch. 9.2), the non-linear oscillator
(ch. 9.1) and synaptic spreading over a robot's links (ch. 10.3)."""
