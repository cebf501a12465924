"""What one checker says about one form, and the same as plain data (JSON, the verdict cache).

:meth:`Counterexample.to_data` / :meth:`Counterexample.from_data` and :func:`outcome_to_data` /
:func:`outcome_from_data` are lossless round trips through JSON-serializable dicts: the plants are
kept as the strings the report prints (a lazy report is formatted once, on the way out).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from hapticsym.derivations.errors import InvalidValue

__all__ = ["Outcome", "Counterexample", "outcome_to_data", "outcome_from_data"]


@dataclass(frozen=True, eq=False)
class Counterexample:
    """A concrete case where a form fails: the plants, the point and both values.

    Two counterexamples are equal when they print the same: same plant strings, point, values and
    detail (a lazy report equals the dict of strings it formats to).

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

    def to_data(self) -> dict:
        """Return the counterexample as plain data (:meth:`as_dict`; :meth:`from_data` reads it back).

        Returns
        -------
        dict
            JSON-serializable: ``plants`` (strings), ``point``, ``values`` and ``detail``.
        """
        return self.as_dict()

    @classmethod
    def from_data(cls, data: dict) -> Counterexample:
        """Rebuild a counterexample from :meth:`to_data`.

        Parameters
        ----------
        data : dict
            ``plants``, ``point``, ``values`` and ``detail``.

        Returns
        -------
        Counterexample
            Equal to the one written (the plants are the strings).

        Raises
        ------
        InvalidValue
            If ``data`` is not such a dict.
        """
        if not isinstance(data, dict) or not isinstance(data.get("plants"), dict) \
                or not isinstance(data.get("values"), dict):
            raise InvalidValue(f"not the data of a counterexample (plants, point, values, detail): {data!r:.200}")
        return cls(dict(data["plants"]), str(data.get("point", "")), dict(data["values"]), str(data.get("detail", "")))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Counterexample):
            return NotImplemented
        return self.as_dict() == other.as_dict()

    __hash__ = None  # the plants and values are dicts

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


_OUTCOME_KEYS = ("method", "holds", "examples", "detail", "seconds")


def outcome_to_data(o: Outcome) -> dict:
    """Return an outcome as plain data (:func:`outcome_from_data` reads it back).

    Parameters
    ----------
    o : Outcome
        The outcome.

    Returns
    -------
    dict
        JSON-serializable: ``method``, ``holds``, ``examples``, ``detail``, ``seconds`` and
        ``counterexample`` (:meth:`Counterexample.to_data`, or None).
    """
    return {"method": o.method, "holds": o.holds, "examples": o.examples, "detail": o.detail,
            "seconds": o.seconds, "counterexample": o.counterexample.to_data() if o.counterexample else None}


def outcome_from_data(data: dict) -> Outcome:
    """Rebuild an outcome from :func:`outcome_to_data`.

    Parameters
    ----------
    data : dict
        As written by :func:`outcome_to_data`.

    Returns
    -------
    Outcome
        Equal to the outcome written.

    Raises
    ------
    InvalidValue
        If a key is missing or has the wrong type.
    """
    if not isinstance(data, dict) or any(k not in data for k in _OUTCOME_KEYS):
        raise InvalidValue(f"not the data of an outcome (expected the keys {', '.join(_OUTCOME_KEYS)}): "
                           f"{data!r:.200}")
    if not isinstance(data["method"], str) or not isinstance(data["holds"], bool) \
            or not isinstance(data["examples"], int) or not isinstance(data["seconds"], int | float):
        raise InvalidValue(f"an outcome's method, holds, examples or seconds has the wrong type: {data!r:.200}")
    cex = data.get("counterexample")
    return Outcome(data["method"], data["holds"], data["examples"],
                   Counterexample.from_data(cex) if cex is not None else None, str(data["detail"]),
                   float(data["seconds"]))
