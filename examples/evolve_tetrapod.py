"""Evolve the CPG of the tetrapod (thesis ch. 10); options as in evolve_predefined.py."""

from evolve_predefined import main

main("tetrapod")
