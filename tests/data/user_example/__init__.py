"""A user's own package, as it would sit in their repository: a new coupler design and its identities.

``coupler`` declares the model and the records with :mod:`hapticsym.derivations.statements.authoring`;
``hapticsym check --module user_example.coupler`` and ``pytest --hapticsym-module
user_example.coupler`` check them (see the README, "Your own identities").
"""
