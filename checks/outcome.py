"""What one checker says about one form."""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["Outcome", "Counterexample"]


@dataclass(frozen=True)
class Counterexample:
    """A concrete case where a form fails: the plants, the point and both values.

    Attributes
    ----------
    plants : dict or object with ``materialize()``
        Primitive -> its transfer function (a lazy object formats them on first use).
    point : str
        Where the form was evaluated (``"s = 0.5 + 2j"``), or ``""``.
    values : dict
        Name -> value of both sides (or of the compared quantities) at that point.
    detail : str
        Anything else the checker reports.
    """

    plants: object = field(default_factory=dict)
    point: str = ""
    values: dict = field(default_factory=dict)
    detail: str = ""

    def plant_strings(self) -> dict:
        """Format the plants as strings, on first use.

        Factoring is slow, and most counterexamples met while shrinking are never shown.

        Returns
        -------
        dict
            Primitive name -> the transfer function as a string (cached).
        """
        got = self.__dict__.get("_plants_str")
        if got is None:
            got = self.plants.materialize() if hasattr(self.plants, "materialize") else dict(self.plants)
            object.__setattr__(self, "_plants_str", got)
        return got

    def __getstate__(self) -> dict:  # pickled between worker processes: send the strings
        state = dict(self.__dict__)
        state["plants"] = self.plant_strings()
        state.pop("_plants_str", None)
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)

    def as_dict(self) -> dict:
        """Return the counterexample as a JSON-serializable dict.

        Returns
        -------
        dict
            ``plants`` (strings), ``point``, ``values`` and ``detail``.
        """
        return {"plants": self.plant_strings(), "point": self.point, "values": dict(self.values),
                "detail": self.detail}

    def __str__(self) -> str:
        parts = [f"{k} = {v}" for k, v in self.plant_strings().items()]
        if self.point:
            parts.append(self.point)
        parts += [f"{k} = {v}" for k, v in self.values.items()]
        if self.detail:
            parts.append(self.detail)
        return "; ".join(parts)


@dataclass(frozen=True)
class Outcome:
    """The answer of one checker (``exact``, ``randomized`` or ``numeric``) on one form.

    Attributes
    ----------
    method : str
        The checker: ``"exact"``, ``"randomized"`` or ``"numeric"``.
    holds : bool
        The checker's decision.
    examples : int
        The random cases evaluated (0 for exact checks).
    counterexample : Counterexample or None
        Set when a random case falsified the form.
    detail : str
        How the decision was reached.
    seconds : float
        Wall time of the check.
    """

    method: str
    holds: bool
    examples: int = 0
    counterexample: Counterexample | None = None
    detail: str = ""
    seconds: float = 0.0
