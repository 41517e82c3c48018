"""Genomes for the GA: the operators live on the genome object (DEAP-style), so the GA works unchanged
for fixed-length real genomes (ch. 9, 10) and the tree genomes of ch. 11."""

from neubot.evolution.genome.base import Genome, genome_from_config
from neubot.evolution.genome.real import RealGenome
from neubot.evolution.genome.robots import CpgRobotGenome, SineRobotGenome
from neubot.evolution.genome.tree import TreeGenome, TreeOperators, TreeRotation

__all__ = [
    "CpgRobotGenome",
    "Genome",
    "RealGenome",
    "SineRobotGenome",
    "TreeGenome",
    "TreeOperators",
    "TreeRotation",
    "genome_from_config",
]
