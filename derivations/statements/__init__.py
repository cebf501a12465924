"""What a record states: forms, specifications, measures, records, the registry, sources, one's own records.

* :mod:`.forms` -- the statement forms (:class:`~.forms.IdentityClaim`, :class:`~.forms.Inequality`, ...);
* :mod:`.specs` -- typed specification bounds of inequalities;
* :mod:`.measures` -- the frequency-claim measures, one table row each;
* :mod:`.record` -- the immutable record with its provenance;
* :mod:`.registry` -- the catalog (chapters discovered in :mod:`hapticsym.derivations.catalog`);
* :mod:`.sources` -- the dissertation's own LaTeX of every numbered equation;
* :mod:`.authoring` -- writing records of one's own model;
* :mod:`.loading` -- loading one's own modules, selecting the records of a run, :func:`~.loading.scratch`.
"""
