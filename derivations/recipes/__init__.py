"""Derivation recipes: how a record's derived form is computed from its model.

* :mod:`.derive` -- the recipes (express, limit, condition, measure, integrate) and the default recipe of
  each form, registered with :func:`~hapticsym.derivations.statements.record.register_default_recipe`;
* :mod:`.triangle` -- the triangle-inequality calculus on magnitudes;
* :mod:`.bounds` -- the bound recipes built on it (triangle, interval, worst case, box vertices).

The elimination they start from (:func:`~hapticsym.derivations.models.elimination.express`) is an
operation on a model and lives with the models.  Importing this package registers the default recipes.
"""

from hapticsym.derivations.recipes import bounds, derive

__all__ = ["bounds", "derive"]
