"""Evolve the CPG of the spiral (thesis ch. 10); options as in evolve_predefined.py."""

from evolve_predefined import main

main("spiral")
