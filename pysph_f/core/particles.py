"""Particle storage: one contiguous float64 array per field, plus kind, id and body."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import _codes

FLUID = _codes.KIND_FLUID
WALL = _codes.KIND_WALL  # fixed dummy particles
BODY = _codes.KIND_BODY  # dummy particles of a moving or deforming body

KIND_NAMES = {FLUID: "fluid", WALL: "wall", BODY: "body"}

REAL_FIELDS = ("x", "y", "u", "v", "rho", "p", "m", "x_ref", "y_ref", "normal_x", "normal_y")
INT_FIELDS = ("kind", "id", "body")


@dataclass
class ParticleSet:
    """Particles of one simulation.

    The core keeps particles in cell order for locality, so the order of the arrays
    changes during a run; ``id`` travels with each particle. Use :meth:`by_id` for a
    stable order. ``x_ref, y_ref`` are body-frame positions of body particles, and
    ``normal_x, normal_y`` the unit normal of wall and body particles, pointing into
    the fluid (body frame for bodies; zero for fluid). ``body`` numbers the body a
    body particle belongs to (1, 2, ...: the solver's motions, in order; 1 unless
    given) and is 0 for the others.
    """

    x: np.ndarray
    y: np.ndarray
    u: np.ndarray
    v: np.ndarray
    rho: np.ndarray
    p: np.ndarray
    m: np.ndarray
    kind: np.ndarray
    id: np.ndarray = field(default=None)
    x_ref: np.ndarray = field(default=None)
    y_ref: np.ndarray = field(default=None)
    normal_x: np.ndarray = field(default=None)
    normal_y: np.ndarray = field(default=None)
    body: np.ndarray = field(default=None)

    def __post_init__(self):
        n = len(self.x)
        if self.id is None:
            self.id = np.arange(n)
        if self.x_ref is None:
            self.x_ref = np.array(self.x, dtype=float)
        if self.y_ref is None:
            self.y_ref = np.array(self.y, dtype=float)
        if self.normal_x is None:
            self.normal_x = np.zeros(n)
        if self.normal_y is None:
            self.normal_y = np.zeros(n)
        if self.body is None:
            self.body = np.where(np.asarray(self.kind) == BODY, 1, 0)
        for name in REAL_FIELDS:
            setattr(self, name, np.ascontiguousarray(getattr(self, name), dtype=np.float64))
        for name in INT_FIELDS:
            setattr(self, name, np.ascontiguousarray(getattr(self, name), dtype=np.int32))
        for name in REAL_FIELDS + INT_FIELDS:
            if getattr(self, name).shape != (n,):
                raise ValueError(f"particle field {name!r} has shape "
                                 f"{getattr(self, name).shape}, expected ({n},)")
        if len(np.unique(self.id)) != n:
            raise ValueError("particle ids must be unique")

    @classmethod
    def empty(cls) -> "ParticleSet":
        z = np.zeros(0)
        return cls(z, z, z, z, z, z, z, np.zeros(0, dtype=np.int32))

    @classmethod
    def concatenate(cls, parts: list["ParticleSet"]) -> "ParticleSet":
        """Join particle sets; ids are renumbered 0..n-1 in the order given."""
        joined = {name: np.concatenate([getattr(p, name) for p in parts])
                  for name in REAL_FIELDS + ("kind", "body")}
        joined["id"] = np.arange(len(joined["x"]))
        return cls(**joined)

    def __len__(self) -> int:
        return len(self.x)

    @property
    def n_fluid(self) -> int:
        return int(np.count_nonzero(self.kind == FLUID))

    @property
    def n_boundary(self) -> int:
        return len(self) - self.n_fluid

    @property
    def fluid(self) -> np.ndarray:
        """Boolean mask of fluid particles."""
        return self.kind == FLUID

    def fields(self) -> dict[str, np.ndarray]:
        return {name: getattr(self, name) for name in REAL_FIELDS + INT_FIELDS}

    def by_id(self) -> "ParticleSet":
        """A copy sorted by particle id."""
        order = np.argsort(self.id, kind="stable")
        return ParticleSet(**{name: array[order].copy() for name, array in self.fields().items()})

    def copy(self) -> "ParticleSet":
        return ParticleSet(**{name: array.copy() for name, array in self.fields().items()})
