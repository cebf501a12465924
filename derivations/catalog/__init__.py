"""The built-in catalog: one module per chapter of the dissertation (``ch2``, ``ch3``).

Each module registers its records with :func:`hapticsym.derivations.statements.registry.register`
at import; the registry imports them on first use.
"""
