"""The printed and the chosen data of the dissertation's worked examples, one module per example.

The catalog, the numeric reproductions (:mod:`hapticsym.numeric.examples`) and the benchmarks import
example data from here, never from a catalog chapter.
"""
