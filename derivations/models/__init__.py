"""The block-diagram models, written once as signal equations, and the contexts built on them.

* :mod:`.signals` -- a model as a set of signal equations, solved exactly;
* :mod:`.context` -- named quantities and primitives of a model (what records are written in), and their
  exact evaluation; :mod:`.numeric_env` -- their numeric evaluation (the randomized checks' route);
* :mod:`.context_registry` -- contexts by name; every module of this package is discovered;
* :mod:`.elimination` -- a quantity written in chosen coordinates by eliminating primitives;
* :mod:`.lft` -- the linear fractional transformation (general control configuration);
* :mod:`.haptic`, :mod:`.general_config` -- Chapters 2-3; :mod:`.coupler` -- Chapter 4;
  :mod:`.teleoperation` -- Chapters 5-6.
"""
