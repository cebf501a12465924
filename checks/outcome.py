"""What one checker says about one form."""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["Outcome", "Counterexample"]


@dataclass(frozen=True)
class Counterexample:
    """A concrete case where a form fails: the plants, the point and both values."""

    plants: dict = field(default_factory=dict)
    point: str = ""
    values: dict = field(default_factory=dict)
    detail: str = ""

    def __post_init__(self) -> None:
        if hasattr(self.plants, "materialize"):
            object.__setattr__(self, "plants", self.plants.materialize())

    def as_dict(self) -> dict:
        return {"plants": dict(self.plants), "point": self.point, "values": dict(self.values),
                "detail": self.detail}

    def __str__(self) -> str:
        parts = [f"{k} = {v}" for k, v in self.plants.items()]
        if self.point:
            parts.append(self.point)
        parts += [f"{k} = {v}" for k, v in self.values.items()]
        if self.detail:
            parts.append(self.detail)
        return "; ".join(parts)


@dataclass(frozen=True)
class Outcome:
    """The answer of one checker (``exact``, ``randomized`` or ``numeric``) on one form.

    ``holds`` is the checker's decision; ``examples`` counts the random cases
    evaluated (0 for exact checks); ``counterexample`` is set when a random
    case falsified the form; ``detail`` says how the decision was reached.
    """

    method: str
    holds: bool
    examples: int = 0
    counterexample: Counterexample | None = None
    detail: str = ""
    seconds: float = 0.0
