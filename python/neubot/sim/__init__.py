"""The simulation: a model in, one C++ call per episode, a Trajectory of NumPy arrays out, and the
fitness functions that read it."""
