"""Data of Example 7.2.1: the damped mass and the spring-damper (7.20), which Section 8.4 uses again."""

from __future__ import annotations

from hapticsym.derivations.symbols import s

__all__ = ["P78", "RD78"]

P78 = 1 / (s * (s + 1))
RD78 = 1 / (s + 10)
