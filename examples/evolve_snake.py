"""Evolve the CPG of the snake (thesis ch. 10); options as in evolve_predefined.py."""

from evolve_predefined import main

main("snake")
