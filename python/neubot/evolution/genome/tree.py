"""The tree genome of thesis ch. 11: the body and the brain of a robot evolved together.

Genes are plain data (JSON-ready dicts and lists), so they pickle, hash and go into the run store:

    {"drive": [BS_l, BS_r],                   High Level Parameters (11.1): the tonic drive ...
     "p": [P_struct, P_mut, P_cross],         ... and, with encode_pmut, the GA's own probabilities
     "tree": node}
    node = {"pos": [5 faces],                 a permutation of 1..5: slot i of `children` docks on face pos[i]
            "offset": angle,                  the angular offset of the joint to the father [rad]
            "ranges": [8 reals],              spreading range of each internal connection (cpg, mixed)
            "turn": -1 | 0 | 1,               rotation: turn backwards / rigid / forwards (0 | 1 with
                                              rot_gene "on_off");
                                              mixed: rotate backwards / oscillate / rotate forwards
            "solid": bool,                    with solid_gene (set 4): the joint to the father is rigid
            "children": [node or None] * 5}

A node is a module; the root is the head, docked to nothing. Every child docks by its face 0 (Fig. 11.2).

Choices where the thesis is silent, each a parameter:
- Children sit in five fixed slots, so removing one subtree leaves its siblings on their faces (GAlib's
  child lists would shift them); a module added by the productive operator takes the first free slot in
  the order of `pos`, which is what makes that permutation matter for growth.
- P_struct applies per node for all four tree operators (Table 11.1 says so for productive, swap node and
  swap subtree, and the destructive operator is GAlib's per-node one); `struct_scope="tree"` applies each
  operator at most once per tree, to a random node, with probability P_struct.
- P_mut applies per numerical gene (GAlib's Gaussian mutator; the text: "the real value mutated with
  probability P_mut"), with standard deviations sigma_offset, sigma_range (on the real value, rounded
  when decoded) and sigma_drive; the children's positions are tested once per node ("we test only once the
  mutation and if it occurs, then we permute two values of the five"). A "turn" or "solid" gene changes
  the network's topology as a tree operator does, so it changes with probability P_struct.
- Offsets wrap to [-pi, pi]; ranges and drives are clipped to their bounds; probabilities to [0, 1].
- Crossover (with probability P_cross, the mother's when encode_pmut) swaps two subtrees below the roots
  (GAlib's one-point tree crossover) and gives both children, or the first one with crossover_children=1;
  a child past max_modules or max_depth is not made: up to `crossover_tries` pairs of points are tried,
  then the parents are copied.
- Random trees (the first generation) have 2 to init_modules modules; each node is given a random number
  of children (0 to 5) and the tree is built in depth (a node's first child gets its subtree before its
  second child is made: long limbs, the thesis's choice) or in width (level by level: bushy robots, the
  comparison ch. 11.5 asks for) until the module count is reached.
"""

from __future__ import annotations

import copy
import hashlib
import inspect
import json
import math
from collections import deque
from dataclasses import asdict, dataclass, fields, replace
from typing import Any

import numpy as np

from neubot import _core
from neubot._types import is_finite_real, is_int, is_real
from neubot.brains.oscillators import network_from_dict, network_to_dict, thesis_best
from neubot.brains.spreading import connection_classes, link_distances, spread
from neubot.evolution.genome.base import Genome, register
from neubot.model.controllers import CpgController, RotationController
from neubot.model.parts import DEFAULT_SIDE, MAX_MODULES
from neubot.model.robot import Robot
from neubot.sim.task import Task

SLOTS = 5  # a child docks on one of the faces 1-5 of its father (face 0 holds the father)
DRIVE_RANGE = (0.2, 1.12)  # BS, as in ch. 10.3
CONTROLLERS = ("cpg", "rotation", "mixed")
TURNS = {"direction": (-1, 0, 1), "on_off": (0, 1)}  # the values of a node's "turn" gene, by rot_gene
# With feedback: an occludable light sensor on each free horizontal face of the head (faces 0-3; face 0,
# the front, is always free), and a gain per drive level (BS_l, BS_r) and face among them (ch. 12).
HEAD_SENSOR_FACES = (0, 1, 2, 3)
# Bounds of the options: JSON nests two levels a node, and Python's JSON reader and writer recurse (their
# limit is about 1,000 levels), so deeper trees could not be stored; ranges are whole links.
MAX_DEPTH = 200


@dataclass(frozen=True)
class TreeOperators:
    """The variation operators' options of the tree genome (Table 11.1; probabilities of Table 11.2).

      p_struct, p_mutation, p_crossover   P_struct, P_mut, P_cross: 0.025, 0.6, 0.5 (the starting values
                                          with encode_pmut)
      struct_scope        "node" (P_struct per node) or "tree" (each tree operator at most once per tree)
      sigma_offset, sigma_range, sigma_drive, sigma_p, sigma_gain   standard deviations of the Gaussian
                          mutation of offsets [rad], ranges, drives, encoded probabilities, feedback gains
      crossover_children  1 or 2 children per crossover; crossover_tries: pairs of points tried
    (see the module's docs for where the thesis is silent)."""

    p_struct: float = 0.025
    p_mutation: float = 0.6
    p_crossover: float = 0.5
    struct_scope: str = "node"
    sigma_offset: float = 0.3
    sigma_range: float = 0.5
    sigma_drive: float = 0.05
    sigma_p: float = 0.02
    sigma_gain: float = 0.1
    crossover_children: int = 2
    crossover_tries: int = 10

    def __post_init__(self):
        for name in ("p_struct", "p_mutation", "p_crossover"):
            p = getattr(self, name)
            if not (is_real(p) and 0.0 <= p <= 1.0):
                raise ValueError(f"TreeOperators: {name} must be in [0, 1], got {p!r}")
        for name in ("sigma_offset", "sigma_range", "sigma_drive", "sigma_p", "sigma_gain"):
            s = getattr(self, name)
            if not (is_finite_real(s) and s >= 0):
                raise ValueError(f"TreeOperators: {name} must be a finite number >= 0, got {s!r}")
        if self.struct_scope not in ("node", "tree"):
            raise ValueError(f"TreeOperators: struct_scope must be 'node' or 'tree', got {self.struct_scope!r}")
        if self.crossover_children not in (1, 2) or isinstance(self.crossover_children, bool):
            raise ValueError(f"TreeOperators: crossover_children must be 1 or 2, got {self.crossover_children!r}")
        if not (is_int(self.crossover_tries) and self.crossover_tries >= 1):
            raise ValueError(f"TreeOperators: crossover_tries must be an integer >= 1, got {self.crossover_tries!r}")


_OPERATOR_KEYS = tuple(f.name for f in fields(TreeOperators))


@dataclass(frozen=True)
class TreeRotation:
    """How the rotating joints of controller "rotation" or "mixed" are driven and encoded (ch. 11.6), in
    the readings the thesis leaves open (docs/physics.md). A run file's [genome] gives these keys flat.
      rot_speed   the speed of rotating joints [rad/s] (rot_drive "speed")
      rot_drive   "speed" (the setpoint turns at rot_speed, the PID follows: the text of 11.6) or
                  "torque" (Table A.4's rot_vel: rot_torque N m on the hinge, no PID):
                  RotationController.drive
      rot_torque  the torque of rotating joints [N m] (rot_drive "torque"; Table A.4: 0.4)
      rot_gene    "direction": a node's "turn" gene is -1, 0 or 1 (backwards, rigid or oscillating,
                  forwards); "on_off": 0 or 1 (11.6: "a single parameter specifying if the module must be
                  actuated or not", every rotating joint turning forwards)
    """

    rot_speed: float = 2.0 * math.pi
    rot_drive: str = "speed"
    rot_torque: float = 0.4
    rot_gene: str = "direction"

    def __post_init__(self):
        if not (is_finite_real(self.rot_speed) and self.rot_speed >= 0):
            raise ValueError(f"TreeGenome: rot_speed must be a finite number >= 0, got {self.rot_speed!r}")
        if self.rot_drive not in _core.ROTATION_DRIVES:
            raise ValueError(
                f"TreeGenome: rot_drive must be one of {tuple(_core.ROTATION_DRIVES)}, got {self.rot_drive!r}"
            )
        hi = _core.RotationSpec.bounds["torque"][2]
        if not (is_finite_real(self.rot_torque) and 0 <= self.rot_torque <= hi):
            raise ValueError(f"TreeGenome: rot_torque must be a number in [0, {hi:g}] N m, got {self.rot_torque!r}")
        if self.rot_gene not in TURNS:
            raise ValueError(f"TreeGenome: rot_gene must be one of {tuple(TURNS)}, got {self.rot_gene!r}")

    def options(self) -> dict:
        """As a genome's config holds them: rot_speed always, the others only away from their defaults (so
        that the configs, and the setups of stores, of runs made before them stay as they were)."""
        out: dict = {"rot_speed": float(self.rot_speed)}
        for f in fields(self)[1:]:
            if getattr(self, f.name) != f.default:
                out[f.name] = getattr(self, f.name)
        return out


_ROTATION_KEYS = tuple(f.name for f in fields(TreeRotation))


@register("tree")
class TreeGenome(Genome):
    """TreeGenome(init_modules=5, max_modules=15, max_depth=15, max_range=4, controller="cpg", ...)

    The genome of thesis ch. 11.1, its operators (TreeOperators: Table 11.1, probabilities of Table 11.2)
    and its decoding into a Robot (ch. 11.3). Options, named after the runs of ch. 11.4:
      init_modules     INM, the most modules a robot of the first generation has
      max_modules      no operator makes a robot with more (15 in the thesis)
      max_depth        nor a tree deeper than this (the root is at depth 0)
      max_range        ranges are evolved in [0, max_range] (ch. 11.4: 0 to 4)
      controller       "cpg" (oscillators, the thesis's type_osc 2), "rotation" (ch. 11.6, type_osc 3:
                       7-gene nodes) or "mixed" (each joint oscillates or rotates, its "turn" gene says
                       which: ch. 12)
      zero_new_ranges  set 3: a module added by mutation starts with all its ranges 0
      solid_gene       set 4: a gene per node makes its joint rigid (no motor, no oscillator)
      build            "depth" or "width": how random trees are grown (see the module docs)
      encode_pmut      the GA's probabilities evolve with each robot (HLP "p"), as in Marbach's Adam
      operators        TreeOperators (probabilities, mutation steps, crossover)
      rotation         TreeRotation: how rotating joints are driven (speed or torque) and encoded
      side             the modules' side [m]
      oscillator       the unit network (Table 9.3 by default)
      feedback         ch. 12's sensory feedback with controller="cpg": light sensors on the head's free
                       horizontal faces feed the drive (CpgController.feedback), their gains in [-max_gain,
                       max_gain] are high-level genes "gains" (2 x 4, one per drive level and face 0-3;
                       those of faces holding a child are carried but unused), mutated with sigma_gain
    How its robots are evaluated is the GA's neubot.Task (by default ch. 11.3's: 5 s of settling, then
    30 s scored).
    """

    def __init__(
        self,
        init_modules: int = 5,
        max_modules: int = 15,
        max_depth: int = 15,
        max_range: int = 4,
        controller: str = "cpg",
        zero_new_ranges: bool = False,
        solid_gene: bool = False,
        build: str = "depth",
        encode_pmut: bool = False,
        operators: TreeOperators | None = None,
        rotation: TreeRotation | None = None,
        side: float = DEFAULT_SIDE,
        oscillator=None,
        feedback: bool = False,
        max_gain: float = 1.0,
    ):
        for name, v, lo, hi in (
            ("max_modules", max_modules, 1, MAX_MODULES),
            ("init_modules", init_modules, 1, MAX_MODULES),
            ("max_depth", max_depth, 0, MAX_DEPTH),
            ("max_range", max_range, 0, MAX_MODULES),
        ):
            if not (is_int(v) and lo <= v <= hi):
                raise ValueError(f"TreeGenome: {name} must be an integer in [{lo}, {hi}], got {v!r}")
        if init_modules > max_modules:
            raise ValueError(f"TreeGenome: init_modules ({init_modules}) exceeds max_modules ({max_modules})")
        if controller not in CONTROLLERS:
            raise ValueError(f"TreeGenome: controller must be one of {CONTROLLERS}, got {controller!r}")
        if build not in ("depth", "width"):
            raise ValueError(f"TreeGenome: build must be 'depth' or 'width', got {build!r}")
        operators = TreeOperators() if operators is None else operators
        if not isinstance(operators, TreeOperators):
            raise TypeError(f"TreeGenome: operators must be a TreeOperators, got {type(operators).__name__}")
        if feedback and controller != "cpg":
            raise ValueError(f"TreeGenome: feedback needs controller='cpg', got {controller!r}")
        if not (is_finite_real(max_gain) and 0 < max_gain <= _core.BOUNDS["max_feedback_gain"]):
            raise ValueError(f"TreeGenome: max_gain must be in (0, {_core.BOUNDS['max_feedback_gain']:g}]")
        rotation = TreeRotation() if rotation is None else rotation
        if not isinstance(rotation, TreeRotation):
            raise TypeError(f"TreeGenome: rotation must be a TreeRotation, got {type(rotation).__name__}")
        self.options = {
            "init_modules": int(init_modules),
            "max_modules": int(max_modules),
            "max_depth": int(max_depth),
            "max_range": int(max_range),
            "controller": controller,
            "zero_new_ranges": bool(zero_new_ranges),
            "solid_gene": bool(solid_gene),
            "build": build,
            "encode_pmut": bool(encode_pmut),
            **rotation.options(),
            "side": float(side),
            "feedback": bool(feedback),
            "max_gain": float(max_gain),
        }
        self.operators = operators
        self.feedback, self.max_gain, self.sigma_gain = bool(feedback), float(max_gain), operators.sigma_gain
        self.init_modules, self.max_modules, self.max_depth = int(init_modules), int(max_modules), int(max_depth)
        self.max_range, self.controller = int(max_range), controller
        self.zero_new_ranges, self.solid_gene, self.build = bool(zero_new_ranges), bool(solid_gene), build
        self.encode_pmut = bool(encode_pmut)
        self.p = (float(operators.p_struct), float(operators.p_mutation), float(operators.p_crossover))
        self.struct_scope = operators.struct_scope
        self.sigma_offset, self.sigma_range = float(operators.sigma_offset), float(operators.sigma_range)
        self.sigma_drive, self.sigma_p = float(operators.sigma_drive), float(operators.sigma_p)
        self.crossover_children, self.crossover_tries = operators.crossover_children, operators.crossover_tries
        self.side, self.rotation, self.turns = float(side), rotation, TURNS[rotation.rot_gene]
        self.network = thesis_best() if oscillator is None else oscillator
        self.template = CpgController.from_network(self.network, 1)
        n = len(self.template.tau)
        self.classes = connection_classes(np.reshape(self.template.weights, (n, n)), 4 if n == 8 else None)

    def default_task(self) -> Task:
        """Ch. 11.3: 5 s of settling, then 30 s scored, sampled every second."""
        return Task(settle=5.0)

    def to_config(self) -> dict:
        """The options, the operators' among them (flat), and the oscillator: a run file's [genome]."""
        return {
            "kind": self.kind,
            **self.options,
            **asdict(self.operators),
            "oscillator": network_to_dict(self.network),
        }

    @classmethod
    def from_config(cls, config: dict) -> TreeGenome:
        """The genome of a to_config() dict, or of a run file's [genome] table (the operators' keys flat
        among the others; every key optional). TypeError names an unknown key."""
        options = dict(config)
        flat = {"operators", "rotation"}  # given by their fields' keys
        unknown = sorted(set(options) - set(inspect.signature(cls).parameters) - {*_OPERATOR_KEYS, *_ROTATION_KEYS})
        if unknown:
            known = sorted({*inspect.signature(cls).parameters, *_OPERATOR_KEYS, *_ROTATION_KEYS} - flat)
            raise TypeError(f"TreeGenome: unknown option {unknown[0]!r}; known: {', '.join(known)}")
        operators = TreeOperators(**{k: options.pop(k) for k in _OPERATOR_KEYS if k in options})
        options["rotation"] = TreeRotation(**{k: options.pop(k) for k in _ROTATION_KEYS if k in options})
        if options.get("oscillator") is not None:
            options["oscillator"] = network_from_dict(options["oscillator"])
        return cls(operators=operators, **options)

    @property
    def oscillates(self) -> bool:
        return self.controller in ("cpg", "mixed")

    # --- genes ---------------------------------------------------------------------------------------
    def _node(self, rng, new: bool = False) -> dict:
        node = {"pos": [int(f) for f in rng.permutation(SLOTS) + 1], "offset": float(rng.uniform(-np.pi, np.pi))}
        if self.oscillates:
            node["ranges"] = (
                [0.0] * len(self.classes)
                if new and self.zero_new_ranges
                else [float(r) for r in rng.uniform(0.0, self.max_range, len(self.classes))]
            )
        if self.controller != "cpg":
            node["turn"] = int(rng.integers(self.turns[0], self.turns[-1] + 1))
        if self.solid_gene:
            node["solid"] = bool(rng.random() < 0.5)
        node["children"] = [None] * SLOTS
        return node

    def random(self, rng: np.random.Generator) -> dict:
        target = int(rng.integers(min(2, self.init_modules), self.init_modules + 1))
        root = self._node(rng)
        # [node, depth, children still to give it]; the head is given at least one child
        todo: deque[list] = deque([[root, 0, int(rng.integers(1, SLOTS + 1))]])
        count = 1
        while todo and count < target:
            entry = todo[-1] if self.build == "depth" else todo[0]
            node, depth, planned = entry
            if planned == 0 or depth >= self.max_depth:
                todo.pop() if self.build == "depth" else todo.popleft()
                continue
            child = self._node(rng)
            node["children"][node["children"].index(None)] = child
            entry[2] -= 1
            count += 1
            # in depth: the new child's subtree is built before its next sibling; in width: after all
            todo.append([child, depth + 1, int(rng.integers(0, SLOTS + 1))])
        genes = {"drive": [float(x) for x in rng.uniform(*DRIVE_RANGE, 2)], "tree": root}
        if self.encode_pmut:
            genes["p"] = list(self.p)
        if self.feedback:
            genes["gains"] = [float(x) for x in rng.uniform(-self.max_gain, self.max_gain, 2 * len(HEAD_SENSOR_FACES))]
        return genes

    def check(self, genes) -> dict:
        """Raise ValueError naming the node ("0" the head, "0.2" its child in slot 2, ...) for genes this
        genome cannot decode; returns them."""
        if not isinstance(genes, dict) or "tree" not in genes or "drive" not in genes:
            raise ValueError("tree genes must be a dict with 'drive' and 'tree'")
        drive = genes["drive"]
        lo, hi = DRIVE_RANGE
        if not (
            isinstance(drive, (list, tuple)) and len(drive) == 2 and all(is_real(x) and lo <= x <= hi for x in drive)
        ):
            raise ValueError(f"'drive' must be two numbers in [{lo}, {hi}] (BS_l, BS_r), got {drive!r}")
        p = genes.get("p", [0.0] * 3)
        if not (isinstance(p, (list, tuple)) and len(p) == 3 and all(is_finite_real(x) and 0 <= x <= 1 for x in p)):
            raise ValueError(f"'p' must be three probabilities (P_struct, P_mut, P_cross), got {genes['p']!r}")
        if self.feedback:
            gains = genes.get("gains")
            n = 2 * len(HEAD_SENSOR_FACES)
            if not (
                isinstance(gains, list)
                and len(gains) == n
                and all(is_finite_real(x) and abs(x) <= self.max_gain for x in gains)
            ):
                raise ValueError(
                    f"'gains' must be {n} numbers in [-{self.max_gain:g}, {self.max_gain:g}], got {gains!r}"
                )
        count = 0
        todo = [("0", genes["tree"], 0)]
        while todo:
            path, node, depth = todo.pop()
            count += 1
            if not isinstance(node, dict) or not {"pos", "offset", "children"} <= set(node):
                raise ValueError(f"node {path}: must be a dict with 'pos', 'offset' and 'children'")
            pos = node["pos"]
            if not (isinstance(pos, list) and all(is_int(x) for x in pos) and sorted(pos) == list(range(1, SLOTS + 1))):
                raise ValueError(f"node {path}: 'pos' must be a permutation of 1..5, got {pos!r}")
            if not (is_real(node["offset"]) and -math.pi <= node["offset"] <= math.pi):
                raise ValueError(f"node {path}: 'offset' must be an angle in [-pi, pi], got {node['offset']!r}")
            if not (isinstance(node["children"], list) and len(node["children"]) == SLOTS):
                raise ValueError(f"node {path}: 'children' must be a list of {SLOTS} slots")
            if depth > self.max_depth:
                raise ValueError(f"node {path}: depth {depth} exceeds max_depth {self.max_depth}")
            if self.oscillates:
                ranges = node.get("ranges", ())
                if not (
                    isinstance(ranges, list)
                    and len(ranges) == len(self.classes)
                    and all(is_real(r) and 0 <= r <= self.max_range for r in ranges)
                ):
                    n = len(self.classes)
                    raise ValueError(
                        f"node {path}: needs {n} ranges in [0, max_range {self.max_range}], got {ranges!r}"
                    )
            if self.solid_gene and not isinstance(node.get("solid"), bool):
                raise ValueError(f"node {path}: 'solid' must be true or false, got {node.get('solid')!r}")
            if self.controller != "cpg" and node.get("turn") not in self.turns:
                raise ValueError(f"node {path}: 'turn' must be one of {self.turns}, got {node.get('turn')!r}")
            todo.extend((f"{path}.{k}", c, depth + 1) for k, c in enumerate(node["children"]) if c is not None)
        if count > self.max_modules:
            raise ValueError(f"the tree has {count} modules, more than max_modules {self.max_modules}")
        return genes

    def to_json(self, genes) -> str:
        return json.dumps(genes, separators=(",", ":"))

    def digest(self, genes) -> str:
        """A hash of the genes (SHA-256 of their JSON): equal genes, equal digest, in any process."""
        return hashlib.sha256(self.to_json(genes).encode()).hexdigest()

    def from_json(self, text: str) -> dict:
        return self.check(super().from_json(text))

    @staticmethod
    def n_modules(genes) -> int:
        return sum(1 for _ in _walk(genes["tree"]))

    def _probabilities(self, genes) -> tuple[float, float, float]:
        return tuple(genes["p"]) if self.encode_pmut and "p" in genes else self.p

    # --- the brain on a body (lifetime learning: neubot.Learning) --------------------------------------
    def _brain_slots(self, genes) -> list[tuple[Any, Any, float, float]]:
        """(holder, key, lower, upper) of each brain gene, holder[key] its value, in the order of brain():
        the drives BS_l and BS_r; the feedback gains (feedback); then, for each module but the head in
        preorder, its joint's offset and, when that joint oscillates, its ranges (unless max_range is 0).
        The head's own offset and ranges are left out: it has no joint and no oscillator, so they do
        nothing; so are the ranges of solid and rotating joints. The rotation speed is a genome option
        (rot_speed), the same for every robot of a run, not a gene: it is not learned."""
        slots: list = [(genes["drive"], k, *DRIVE_RANGE) for k in range(2)]
        if self.feedback:
            slots += [(genes["gains"], k, -self.max_gain, self.max_gain) for k in range(len(genes["gains"]))]
        for path, node, _ in _walk(genes["tree"]):
            if path == "0":
                continue
            slots.append((node, "offset", -math.pi, math.pi))
            if self.max_range > 0 and "ranges" in node and self._motor(node) == "osc":
                slots += [(node["ranges"], k, 0.0, float(self.max_range)) for k in range(len(node["ranges"]))]
        return slots

    def brain(self, genes) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(x, lower, upper): the drives, gains, joint offsets and ranges of this body (see _brain_slots)."""
        slots = self._brain_slots(self.check(genes))
        x = np.array([holder[key] for holder, key, _, _ in slots], dtype=float)
        return x, np.array([s[2] for s in slots]), np.array([s[3] for s in slots])

    def with_brain(self, genes, x) -> dict:
        g = _copied(self.check(genes))
        slots = self._brain_slots(g)
        if len(x) != len(slots):
            raise ValueError(f"this body has {len(slots)} brain genes, got a vector of {len(x)}")
        for (holder, key, _, _), value in zip(slots, x):
            holder[key] = float(value)
        return self.check(g)

    # --- operators (Table 11.1) ---------------------------------------------------------------------
    def mutate(self, genes, rng: np.random.Generator, ops: list | None = None) -> dict:
        g = _copied(genes)
        p_struct, p_mut, _ = self._probabilities(g)
        for name, operator in (
            ("destructive", self._destructive),
            ("productive", self._productive),
            ("swap_node", self._swap_node),
            ("swap_subtree", self._swap_subtree),
        ):
            if operator(g["tree"], rng, p_struct) and ops is not None:
                ops.append(name)
        changed = self._mutate_nodes(g["tree"], rng, p_struct, p_mut)
        changed |= self._mutate_hlp(g, rng, p_mut)
        if changed and ops is not None:
            ops.append("gaussian")
        return g

    def _hits(self, items: list, rng, p: float) -> list:
        """The items an operator acts on: each with probability p, or (struct_scope "tree") at most one."""
        if not items:
            return []
        if self.struct_scope == "tree":
            return [items[int(rng.integers(len(items)))]] if rng.random() < p else []
        return [x for x, hit in zip(items, rng.random(len(items)) < p) if hit]

    def _destructive(self, root, rng, p) -> bool:
        done = False
        for parent, slot in self._hits(_occupied(root), rng, p):
            if parent["children"][slot] is not None and _contains(root, parent):
                parent["children"][slot] = None
                done = True
        return done

    def _productive(self, root, rng, p) -> bool:
        depth = {id(n): d for _, n, d in _walk(root)}
        done = False
        for node in self._hits([n for _, n, _ in _walk(root)], rng, p):
            free = [s for s in range(SLOTS) if node["children"][s] is None]
            if not free or _count(root) >= self.max_modules or depth[id(node)] + 1 > self.max_depth:
                continue
            node["children"][free[0]] = self._node(rng, new=True)
            done = True
        return done

    _CONTENT = ("offset", "ranges", "turn", "solid")  # what swap node exchanges: not children nor their faces

    def _swap_node(self, root, rng, p) -> bool:
        nodes = [n for _, n, _ in _walk(root)]
        if len(nodes) < 2:
            return False
        done = False
        for a in self._hits(nodes, rng, p):
            b = nodes[int(rng.integers(len(nodes)))]
            if b is a:
                continue
            for k in self._CONTENT:
                if k in a:
                    a[k], b[k] = b[k], a[k]
            done = True
        return done

    def _swap_subtree(self, root, rng, p) -> bool:
        done = False
        for pa, sa in self._hits(_occupied(root), rng, p):
            places = _occupied(root)
            pb, sb = places[int(rng.integers(len(places)))]
            a, b = pa["children"][sa], pb["children"][sb]
            if a is None or b is None or a is b or _contains(a, pb) or _contains(b, pa):
                continue  # one subtree holds the other: no swap
            pa["children"][sa], pb["children"][sb] = b, a
            if _depth(root) > self.max_depth:
                pa["children"][sa], pb["children"][sb] = a, b
                continue
            done = True
        return done

    def _mutate_nodes(self, root, rng, p_struct, p_mut) -> bool:
        changed = False
        for _, node, _ in _walk(root):
            if rng.random() < p_mut:
                node["offset"] = _wrap(node["offset"] + rng.normal(0.0, self.sigma_offset))
                changed = True
            if "ranges" in node:
                hit = rng.random(len(node["ranges"])) < p_mut
                steps = rng.normal(0.0, self.sigma_range, len(node["ranges"]))
                if hit.any():
                    node["ranges"] = [
                        _clipped(r + s, 0.0, self.max_range) if h else r for r, s, h in zip(node["ranges"], steps, hit)
                    ]
                    changed = True
            if rng.random() < p_mut:
                i, j = rng.choice(SLOTS, 2, replace=False)
                node["pos"][i], node["pos"][j] = node["pos"][j], node["pos"][i]
                changed = True
            if "turn" in node and rng.random() < p_struct:
                node["turn"] = int(rng.choice([t for t in self.turns if t != node["turn"]]))
                changed = True
            if "solid" in node and rng.random() < p_struct:
                node["solid"] = not node["solid"]
                changed = True
        return changed

    def _mutate_hlp(self, g, rng, p_mut) -> bool:
        changed = False
        for k in range(2):
            if rng.random() < p_mut:
                g["drive"][k] = _clipped(g["drive"][k] + rng.normal(0.0, self.sigma_drive), *DRIVE_RANGE)
                changed = True
        if "p" in g:
            for k in range(3):
                if rng.random() < p_mut:
                    g["p"][k] = _clipped(g["p"][k] + rng.normal(0.0, self.sigma_p), 0.0, 1.0)
                    changed = True
        if "gains" in g:
            for k in range(len(g["gains"])):
                if rng.random() < p_mut:
                    step = g["gains"][k] + rng.normal(0.0, self.sigma_gain)
                    g["gains"][k] = _clipped(step, -self.max_gain, self.max_gain)
                    changed = True
        return changed

    def crossover(self, a, b, rng: np.random.Generator, ops: list | None = None) -> tuple:
        _, _, p_cross = self._probabilities(a)
        a, b = _copied(a), _copied(b)
        if rng.random() < p_cross:
            for _ in range(self.crossover_tries):
                pa = _occupied(a["tree"])
                pb = _occupied(b["tree"])
                if not pa or not pb:
                    break
                na, sa = pa[int(rng.integers(len(pa)))]
                nb, sb = pb[int(rng.integers(len(pb)))]
                na["children"][sa], nb["children"][sb] = nb["children"][sb], na["children"][sa]
                kids = (a, b)[: self.crossover_children]
                if all(self._within_limits(k) for k in kids):
                    if ops is not None:
                        ops.append("crossover")
                    return kids
                na["children"][sa], nb["children"][sb] = nb["children"][sb], na["children"][sa]
        return (a, b)[: self.crossover_children]

    def _within_limits(self, genes) -> bool:
        return _count(genes["tree"]) <= self.max_modules and _depth(genes["tree"]) <= self.max_depth

    # --- decoding (ch. 11.3) ------------------------------------------------------------------------
    def _motor(self, node) -> str:
        """What drives a node's joint to its father: "rigid", "osc", "rot+" or "rot-"."""
        if node.get("solid"):
            return "rigid"
        if self.controller == "cpg":
            return "osc"
        turn = node["turn"]
        if turn == 0:
            return "rigid" if self.controller == "rotation" else "osc"
        return "rot+" if turn > 0 else "rot-"

    def decode(self, genes) -> Robot:
        """The robot the genes describe, with its controller and oscillator links."""
        self.check(genes)
        robot = Robot()
        robot.add_module(side=self.side)
        nodes = [genes["tree"]]  # nodes[m] is module m's node, numbered depth-first (preorder)
        father = [-1]
        motors: list[str | None] = [None]  # the head has no joint

        def grow(m: int) -> None:
            node = nodes[m]
            for slot, child in enumerate(node["children"]):
                if child is None:
                    continue
                motor = self._motor(child)
                c = robot.grow(
                    m, node["pos"][slot], offset=float(child["offset"]), actuated=motor != "rigid", side=self.side
                )
                nodes.append(child)
                father.append(m)
                motors.append(motor)
                grow(c)

        grow(0)
        _centre(robot)
        # Module m > 0 is joined to its father by joint m - 1: the actuated ones in joint order carry the
        # controller's channels, and the oscillating ones among them one oscillator each.
        actuated = [m for m in range(1, len(nodes)) if motors[m] != "rigid"]
        channel = {m: k for k, m in enumerate(actuated)}
        robot.links = _links(father, [motors[m] == "osc" for m in range(len(nodes))], channel)
        robot.controller = self._controller(genes, nodes, motors, actuated, robot.links)
        if self.feedback and isinstance(robot.controller, CpgController):
            faces = [f for f in HEAD_SENSOR_FACES if robot.neighbour(0, f) is None]
            for f in faces:
                robot.add_sensor(0, f, "light", occlusion=True)
            n = len(HEAD_SENSOR_FACES)
            gains = [genes["gains"][d * n + f] for d in range(2) for f in faces]  # (drive level, sensor)
            robot.controller = replace(robot.controller, feedback=tuple(gains))
        return robot

    def _controller(self, genes, nodes, motors, actuated, links):
        oscillating = [m for m in actuated if motors[m] == "osc"]
        cpg = None
        if oscillating:
            osc = {m: k for k, m in enumerate(oscillating)}
            by_channel = {k: m for k, m in enumerate(actuated)}
            osc_links = [(osc[by_channel[a]], osc[by_channel[b]]) for a, b in links]
            ranges = np.rint([nodes[m]["ranges"] for m in oscillating]).astype(int)
            couplings = spread(self.classes, link_distances(len(oscillating), osc_links), ranges)
            cpg = replace(
                self.template,
                drive=tuple(float(x) for x in genes["drive"]),
                offsets=(0.0,) * len(oscillating),
                couplings=tuple(couplings),
            )
        if self.controller == "cpg" or not actuated:
            return cpg
        directions = [0 if motors[m] == "osc" else (1 if motors[m] == "rot+" else -1) for m in actuated]
        r = self.rotation
        return RotationController(
            directions=tuple(directions), speed=r.rot_speed, cpg=cpg, drive=r.rot_drive, torque=r.rot_torque
        )


def _links(father: list[int], oscillates: list[bool], channel: dict[int, int]) -> list[tuple[int, int]]:
    """The oscillator links of ch. 11.3, as pairs of controller channels (actuated-joint indices):
    1. each oscillator to its father's, or to the nearest ancestor's that has one;
    2. the head has none: the oscillators nearest it (its children's, or for a child without one the
       nearest in that child's subtree, recursively) are all linked together."""
    n = len(father)
    children: list[list[int]] = [[] for _ in range(n)]
    for m in range(1, n):
        children[father[m]].append(m)
    links = []
    for m in range(1, n):
        if not oscillates[m]:
            continue
        up = father[m]
        while up > 0 and not oscillates[up]:
            up = father[up]
        if up > 0:
            links.append((channel[up], channel[m]))
    around_head, todo = [], list(children[0])
    while todo:
        m = todo.pop(0)
        if oscillates[m]:
            around_head.append(m)
        else:
            todo[:0] = children[m]
    links += [(channel[a], channel[b]) for i, a in enumerate(around_head) for b in around_head[i + 1 :]]
    return links


def _centre(robot: Robot) -> None:
    """Move the robot so that the mean of its module centres is at the origin (away from the seabed)."""
    mean = np.mean([m.position for m in robot.modules], axis=0)
    for m in robot.modules:
        m.position = tuple(float(x) for x in np.asarray(m.position) - mean)


# --- tree helpers: nodes are dicts, their children five slots ------------------------------------------
def _walk(root):
    """(path, node, depth) for every node, depth-first, slots in order; path names the node ("0.2.1")."""
    stack = [("0", root, 0)]
    while stack:
        path, node, depth = stack.pop()
        yield path, node, depth
        for slot in range(len(node["children"]) - 1, -1, -1):
            child = node["children"][slot]
            if child is not None:
                stack.append((f"{path}.{slot}", child, depth + 1))


def _occupied(root):
    """(node, slot) for every slot that holds a child, depth-first: the places subtrees hang from."""
    return [(n, s) for _, n, _ in _walk(root) for s in range(SLOTS) if n["children"][s] is not None]


def _count(root) -> int:
    return sum(1 for _ in _walk(root))


def _depth(root) -> int:
    return max(d for _, _, d in _walk(root))


def _contains(tree, node) -> bool:
    return any(n is node for _, n, _ in _walk(tree))


def _wrap(angle: float) -> float:
    return float(math.remainder(angle, 2.0 * math.pi))


def _clipped(x: float, low: float, high: float) -> float:
    """x within [low, high], as float(np.clip(x, low, high)) gives it, without numpy's call on a scalar."""
    return float(low if x < low else high if x > high else x)


def _copied(genes):
    """A copy of plain-data genes: every dict and list anew, the numbers, strings and None shared (they
    are immutable). copy.deepcopy gives the same at three times the cost (it records every object it
    copies), half of a generation's breeding; anything else is left to it."""
    if isinstance(genes, dict):
        return {k: v if type(v) in _SHARED else _copied(v) for k, v in genes.items()}
    if isinstance(genes, list):  # a node's eight ranges: shared without a call each
        return [v if type(v) in _SHARED else _copied(v) for v in genes]
    if isinstance(genes, (bool, int, float, str)):
        return genes
    return copy.deepcopy(genes)


_SHARED = frozenset((type(None), bool, int, float, str))  # what _copied returns as it is


def shape(genes) -> str:
    """The body in one line: "H" the head, each child as the face of its father it docks on, "*" when its
    joint is solid, "+"/"-" when it rotates, its own children in brackets: H(1,3(2*)) is a head with
    modules on faces 1 and 3, the second carrying a rigid module on its face 2."""

    def text(node) -> str:
        kids = [f"{node['pos'][s]}{_mark(c)}{text(c)}" for s, c in enumerate(node["children"]) if c is not None]
        return f"({','.join(kids)})" if kids else ""

    return "H" + text(genes["tree"])


def _mark(node) -> str:
    return ("*" if node.get("solid") else "") + {1: "+", -1: "-"}.get(node.get("turn", 0), "")
