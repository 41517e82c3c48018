"""Genomes for the GA: the operators live on the genome object (DEAP-style), so the GA works unchanged
for fixed-length real genomes (ch. 9, 10) and the tree genomes of ch. 11."""

from .base import Genome, Outcome
from .real import RealGenome
from .robots import CpgRobotGenome
from .tree import TreeGenome

__all__ = ["CpgRobotGenome", "Genome", "Outcome", "RealGenome", "TreeGenome"]
