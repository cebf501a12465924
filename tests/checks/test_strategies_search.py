"""The search blocks of the randomized driver: one uniform choice per batch, decoded like ``st.binary``."""

from __future__ import annotations

import zlib
from fractions import Fraction

import hypothesis as hyp
import pytest
from hypothesis import HealthCheck, Phase

from hapticsym.checks.strategies import case_decoder, search_bytes
from hapticsym.derivations.errors import InvalidValue
from hapticsym.derivations.statements.record import TFClass

_ITEMS = (("tf", TFClass(unstable=True, nonminimum_phase=True)), ("tf", TFClass(stable=True)), ("frequency",),
          ("grid", 0, 2))


def _drawn(strategy, n: int, seed: int = 0) -> list:
    """The first ``n`` values hypothesis generates from ``strategy`` (generation only, a fixed seed)."""
    out = []

    @hyp.seed(seed)
    @hyp.settings(max_examples=n, database=None, deadline=None, phases=[Phase.generate],
                  suppress_health_check=list(HealthCheck))
    @hyp.given(strategy)
    def run(value):
        out.append(value)

    run()
    return out


def test_search_blocks_start_at_zero_then_spread_over_all_byte_values():
    blocks = _drawn(search_bytes(400), 30)
    assert blocks[0] == bytes(400)  # the simplest block first, as st.binary
    assert all(len(b) == 400 for b in blocks)
    # hypothesis' early special values (k = 1, the largest k) are mixed into random-looking blocks:
    # no later block is mostly zero bytes, and the bytes cover the whole range about evenly
    assert all(sum(1 for x in b if x == 0) < 20 for b in blocks[1:])
    later = b"".join(blocks[1:])
    assert len(set(later)) == 256
    assert 110 < sum(later) / len(later) < 145


def test_search_blocks_are_reproducible_under_a_fixed_seed():
    seed = zlib.crc32(b"some.record")
    assert _drawn(search_bytes(64), 12, seed) == _drawn(search_bytes(64), 12, seed)
    assert _drawn(search_bytes(64), 12, seed) != _drawn(search_bytes(64), 12, seed + 1)


def test_search_blocks_reject_an_empty_size():
    with pytest.raises(InvalidValue, match="at least 1"):
        search_bytes(0)


def test_batches_are_search_blocks_and_single_cases_stay_shrinkable():
    raw1, _ = case_decoder(_ITEMS, 1)
    raw10, _ = case_decoder(_ITEMS, 10)
    assert "binary" in repr(raw1)  # the driver shrinks single cases byte by byte
    assert "binary" not in repr(raw10) and "integers" in repr(raw10)
    assert "binary" in repr(case_decoder(_ITEMS, 10, shrinkable=True)[0])


def test_search_batches_decode_cases_of_their_classes():
    raw, decode = case_decoder(_ITEMS, 10)
    batches = _drawn(raw, 8, seed=3)
    cases = [case for b in batches for case in decode(b)]
    assert len(cases) == 80
    for unstable, stable, w, g in cases:
        assert any(p.real > 0 for p in unstable.poles) and any(z.real > 0 for z in unstable.zeros)
        assert all(p.real < 0 for p in stable.poles)
        assert 1e-3 <= w <= 1e3
        assert Fraction(0) <= g <= Fraction(2)
    # random cases, not the simplest one repeated: many distinct plants and frequencies
    assert len({(u.num, u.den) for u, *_ in cases}) > 60
    assert len({float(w) for _, _, w, _ in cases}) > 40
