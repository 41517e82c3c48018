"""Colours shared by the 3D views and the 2D diagrams, so that a module looks the same everywhere."""

MODULE = "#c9d6e3"  # body of a module
ROOT = "#3a6fb0"  # the root module (the father, 'F' in thesis Fig. 11.10)
FACE0 = "#f08c2e"  # face 0, the face by which a module is docked to its parent
EDGE = "#33414f"
ACTUATED = "#d62728"  # an actuated joint, i.e. an oscillator
RIGID = "#7f7f7f"
LINK = "#9467bd"  # a coupling between two oscillators
PATH = "#1f77b4"  # the centre of mass's trajectory (blue, as in thesis Fig. 10.3)
SEABED = "#d9c89e"
DOCKED = "#2ca02c"  # a joint made by docking during the run
JET = "#17becf"  # water leaving a firing jet
ATTRACT = "#e31a1c"  # a face whose magnets attract
REPEL = "#1f78b4"  # a face whose magnets repel
LIGHT = "#f5b700"  # a light and its path (ch. 12 phototaxis)
OBSTACLE = "#8a8f98"
