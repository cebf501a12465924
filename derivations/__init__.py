"""hapticsym.derivations: the models as signal equations and the identities derived from them."""
