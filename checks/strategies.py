"""Hypothesis strategies for random plants and evaluation points: the one source of randomness.

Both the randomized checkers and the test suite draw from here.

* :func:`transfer_functions` -- exact rational transfer functions of degree 0-4
  built from their roots, so the class is exact: ``stable`` (no CRHP poles),
  ``minimum_phase`` (no CRHP zeros), ``unstable`` / ``nonminimum_phase`` (at
  least one CRHP pole / zero), ``strictly_proper``, ``relative_degree=k``.
* :func:`complex_points` and :func:`frequencies` -- evaluation points ``s`` in
  the complex plane and frequencies ``omega`` for ``s = j omega``.

Speed and shrinking.  Hypothesis spends about 0.07 ms on every primitive draw,
so a plant drawn value by value costs milliseconds.  Each structure here is
instead decoded from one ``st.binary`` block by a :class:`ByteSource`: a zero
byte decodes to the simplest choice (degree 0, a root at the grid point
nearest zero, gain 1), so hypothesis' shrinking of the bytes toward zero
shrinks a counterexample toward a small, readable plant.  Root parts lie on a
grid of step 1/64 in [-8, 8].
"""

from __future__ import annotations

import random
from fractions import Fraction
from functools import cache

import hypothesis.strategies as st
import mpmath

from hapticsym.checks.plants import RationalTF
from hapticsym.derivations.errors import InvalidValue
from hapticsym.derivations.statements.record import TFClass

__all__ = [
    "ByteSource", "transfer_functions", "tf_of_class", "complex_points", "frequencies", "unit_phases",
    "small_offsets", "slack_values", "grid", "build_transfer_function", "TF_BYTES", "cases", "case_decoder",
    "search_bytes",
]

_GRID = 64
_MAX = 8
#: bytes consumed by one transfer function (at most 4 + 4 roots of 4 bytes, degrees, gain)
TF_BYTES = 40


class ByteSource:
    """Decode choices from bytes; a zero byte (or exhausted input) is the simplest choice.

    Parameters
    ----------
    data : bytes
        The block drawn by hypothesis (``st.binary``).
    """

    def __init__(self, data: bytes) -> None:
        self.data = data
        self.pos = 0

    def _take(self, n: int) -> int:
        chunk = self.data[self.pos:self.pos + n]
        self.pos += n
        return int.from_bytes(chunk.ljust(n, b"\0"), "big")

    def choice(self, k: int) -> int:
        """Decode an integer in ``[0, k)``, 0 simplest (one byte).

        Parameters
        ----------
        k : int
            The number of choices (``k <= 1`` consumes nothing and gives 0).

        Returns
        -------
        int
            The choice.
        """
        return self._take(1) % k if k > 1 else 0

    def grid_value(self, lo: Fraction, hi: Fraction, simplest: Fraction) -> Fraction:
        """Decode a multiple of 1/64 in ``[lo, hi]``; small byte values stay near ``simplest`` (two bytes).

        Parameters
        ----------
        lo, hi : Fraction
            The range (multiples of 1/64).
        simplest : Fraction
            The value of the zero bytes.

        Returns
        -------
        Fraction
            The value.
        """
        return Fraction(self.grid_index(int(lo * _GRID), int(hi * _GRID), int(simplest * _GRID)), _GRID)

    def grid_index(self, klo: int, khi: int, k0: int) -> int:
        """Decode an integer in ``[klo, khi]``; small byte values stay near ``k0`` (two bytes).

        The byte value ``0, 1, 2, 3, ...`` maps to ``k0, k0 + 1, k0 - 1, k0 + 2, ...`` (zigzag), folded
        into the range.

        Parameters
        ----------
        klo, khi : int
            The range.
        k0 : int
            The value of the zero bytes.

        Returns
        -------
        int
            The value.
        """
        raw = self._take(2) % (khi - klo + 1)
        # zigzag around k0: 0, +1, -1, +2, -2, ... folded into [klo, khi]
        step = (raw + 1) // 2 if raw % 2 else -(raw // 2)
        k = k0 + step
        if k > khi:
            k = k0 - (k - k0) if k0 - (k - k0) >= klo else klo + (k - khi - 1) % (khi - klo + 1)
        if k < klo:
            k = k0 + (k0 - k) if k0 + (k0 - k) <= khi else khi - (klo - k - 1) % (khi - klo + 1)
        return max(klo, min(khi, k))


# root-part ranges as (klo, khi, k0) in units of 1/64
_LEFT = (-_MAX * _GRID, -_GRID // 16, -_GRID)
_RIGHT = (_GRID // 16, _MAX * _GRID, _GRID)
_ANY = (-_MAX * _GRID, _MAX * _GRID, 0)
_IMAG = (_GRID // 16, _MAX * _GRID, _GRID)
_GAIN = (_GRID // 8, _MAX * _GRID, _GRID)


def _roots(src: ByteSource, count: int, side: tuple, force_right: bool) -> tuple[list, list]:
    """Real roots and conjugate pairs, as integers in units of 1/64."""
    reals, pairs = [], []
    remaining = count
    first = True
    while remaining > 0:
        rng = _RIGHT if (force_right and first) else side
        if remaining >= 2 and src.choice(2) == 1:
            pairs.append((src.grid_index(*rng), src.grid_index(*_IMAG)))
            remaining -= 2
        else:
            reals.append(src.grid_index(*rng))
            remaining -= 1
        first = False
    return reals, pairs


def _grid_poly(reals: list, pairs: list) -> list:
    """Integer coefficients of prod (64 s - k) prod ((64 s - a)^2 + b^2): 64^n times the monic polynomial."""
    c = [1]

    def mul(c, f):
        out = [0] * (len(c) + len(f) - 1)
        for i, x in enumerate(c):
            for j, y in enumerate(f):
                out[i + j] += x * y
        return out

    for k in reals:
        c = mul(c, [_GRID, -k])
    for a, b in pairs:
        c = mul(c, [_GRID * _GRID, -2 * a * _GRID, a * a + b * b])
    return c


def build_transfer_function(src: ByteSource, max_degree: int = 4, stable: bool = False,
                            minimum_phase: bool = False, unstable: bool = False, nonminimum_phase: bool = False,
                            strictly_proper: bool = False, relative_degree: int | None = None,
                            proper: bool = False) -> RationalTF:
    """Decode one transfer function of the given class from ``src`` (see :func:`transfer_functions`).

    Parameters
    ----------
    src : ByteSource
        Where the choices come from (at most :data:`TF_BYTES` bytes are consumed).
    max_degree : int
        Largest numerator and denominator degree.
    stable, minimum_phase : bool
        All poles / zeros in the open left half plane.
    unstable, nonminimum_phase : bool
        At least one pole / zero in the open right half plane.
    strictly_proper : bool
        Relative degree at least 1.
    relative_degree : int, optional
        Exact relative degree.
    proper : bool
        Relative degree at least 0.

    Returns
    -------
    RationalTF
        Gain times monic zero polynomial over monic pole polynomial, roots on the grid of step 1/64.
    """
    lo_den = 1 if unstable else 0
    nden = lo_den + src.choice(max_degree - lo_den + 1)
    if relative_degree is not None:
        nden = max(nden, relative_degree)
        nnum = nden - relative_degree
    else:
        if strictly_proper and nden == 0:
            nden = 1
        hi = nden - 1 if strictly_proper else (nden if proper else max_degree)
        lo = 1 if nonminimum_phase else 0
        hi = max(hi, lo)
        nnum = lo + src.choice(hi - lo + 1)
        if strictly_proper and nnum >= nden:
            nden = nnum + 1
    zero_side = _LEFT if minimum_phase else _ANY
    pole_side = _LEFT if stable else _ANY
    zr, zp = _roots(src, nnum, zero_side, nonminimum_phase)
    pr, pp = _roots(src, nden, pole_side, unstable)
    sign = -1 if src.choice(2) else 1
    gain = sign * src.grid_index(*_GAIN)  # in units of 1/64
    # num = (gain/64) * monic zeros, den = monic poles; the integer polynomials carry 64^n
    num_int = [gain * c for c in _grid_poly(zr, zp)]
    den_int = _grid_poly(pr, pp)
    num = tuple(Fraction(c, _GRID ** (nnum + 1)) for c in num_int)
    den = tuple(Fraction(c, _GRID ** nden) for c in den_int)

    def listed(reals, pairs):
        return tuple(complex(r / _GRID) for r in reals) + tuple(
            z for a, b in pairs for z in (complex(a / _GRID, b / _GRID), complex(a / _GRID, -b / _GRID)))

    tf = RationalTF(num, den, listed(zr, zp), listed(pr, pp))
    # binary fractions: the mpmath coefficients are exact shifts of the integers
    tf.__dict__["_shifts"] = (num_int, 6 * (nnum + 1), den_int, 6 * nden)
    return tf


@cache
def transfer_functions(max_degree: int = 4, stable: bool = False, minimum_phase: bool = False,
                       unstable: bool = False, nonminimum_phase: bool = False, strictly_proper: bool = False,
                       relative_degree: int | None = None, proper: bool = False) -> st.SearchStrategy[RationalTF]:
    """Random exact rational transfer functions, numerator and denominator degree at most ``max_degree``.

    Parameters
    ----------
    max_degree : int
        Largest numerator and denominator degree.
    stable, minimum_phase : bool
        All poles / zeros in the open left half plane.
    unstable, nonminimum_phase : bool
        At least one pole / zero in the open right half plane.
    strictly_proper, proper : bool
        Relative degree >= 1 / >= 0 (default: improper allowed).
    relative_degree : int, optional
        Exact relative degree.

    Returns
    -------
    hypothesis strategy of RationalTF
        One transfer function per draw, decoded from :data:`TF_BYTES` bytes (cached per arguments).

    Examples
    --------
    >>> from hypothesis import given
    >>> @given(transfer_functions(stable=True))
    ... def test_stable(tf):
    ...     assert all(complex(p).real < 0 for p in tf.poles)
    >>> test_stable()
    """
    opts = dict(max_degree=max_degree, stable=stable, minimum_phase=minimum_phase, unstable=unstable,
                nonminimum_phase=nonminimum_phase, strictly_proper=strictly_proper,
                relative_degree=relative_degree, proper=proper)
    return st.binary(min_size=TF_BYTES, max_size=TF_BYTES).map(
        lambda b: build_transfer_function(ByteSource(b), **opts))


def tf_of_class(cls: TFClass | None, max_degree: int = 4) -> st.SearchStrategy[RationalTF]:
    """Draw transfer functions of a hypothesis class (:func:`transfer_functions` with its flags).

    Parameters
    ----------
    cls : TFClass or None
        The class; None draws any rational transfer function.
    max_degree : int
        Largest numerator and denominator degree.

    Returns
    -------
    hypothesis strategy of RationalTF
        The strategy.
    """
    if cls is None:
        return transfer_functions(max_degree=max_degree)
    return transfer_functions(max_degree=max_degree, stable=cls.stable, minimum_phase=cls.minimum_phase,
                              unstable=cls.unstable, nonminimum_phase=cls.nonminimum_phase,
                              strictly_proper=cls.strictly_proper, relative_degree=cls.relative_degree)


def _decode_point(b: bytes) -> mpmath.mpc:
    src = ByteSource(b)
    re_ = src.grid_value(Fraction(-_MAX), Fraction(_MAX), Fraction(0))
    im_ = src.grid_value(Fraction(-_MAX), Fraction(_MAX), Fraction(1))
    return mpmath.mpc(mpmath.mpf(re_.numerator) / re_.denominator, mpmath.mpf(im_.numerator) / im_.denominator)


@cache
def complex_points() -> st.SearchStrategy[mpmath.mpc]:
    """Draw points ``s = sigma + j w`` on a grid in [-8, 8]^2 (the simplest is ``s = j``).

    Poles are avoided by the checkers, not here.

    Returns
    -------
    hypothesis strategy of mpmath.mpc
        The strategy.
    """
    return st.binary(min_size=4, max_size=4).map(_decode_point)


def _decode_frequency(b: bytes) -> mpmath.mpf:
    k = ByteSource(b).grid_value(Fraction(-3), Fraction(3), Fraction(0))
    return mpmath.mpf(10) ** (mpmath.mpf(k.numerator) / k.denominator)


@cache
def frequencies() -> st.SearchStrategy[mpmath.mpf]:
    """Draw frequencies ``omega = 10**x`` with x on a grid in [-3, 3] (1e-3 to 1e3 rad/s; simplest 1 rad/s).

    Returns
    -------
    hypothesis strategy of mpmath.mpf
        The strategy.
    """
    return st.binary(min_size=2, max_size=2).map(_decode_frequency)


@cache
def unit_phases() -> st.SearchStrategy[mpmath.mpc]:
    """Draw unit complex numbers ``exp(j pi k/8)``: directions of approach for complex limits.

    Returns
    -------
    hypothesis strategy of mpmath.mpc
        The strategy (``k`` from 0 to 15).
    """
    return st.integers(0, 15).map(lambda k: mpmath.expjpi(mpmath.mpf(k) / 8))


@cache
def grid(lo: float, hi: float) -> st.SearchStrategy[Fraction]:
    """Draw fractions k/64 in [lo, hi], the simplest being the point nearest zero.

    Parameters
    ----------
    lo, hi : float
        The range (rounded to the nearest multiples of 1/64).

    Returns
    -------
    hypothesis strategy of Fraction
        The strategy.
    """
    flo, fhi = Fraction(lo).limit_denominator(_GRID), Fraction(hi).limit_denominator(_GRID)
    simplest = min(max(Fraction(0), flo), fhi)
    return st.binary(min_size=2, max_size=2).map(lambda b: ByteSource(b).grid_value(flo, fhi, simplest))


def small_offsets() -> st.SearchStrategy[Fraction]:
    """Draw relative perturbations in [-1/2, 1/2], shrinking to 0.

    Returns
    -------
    hypothesis strategy of Fraction
        ``grid(-0.5, 0.5)``.
    """
    return grid(-0.5, 0.5)


@cache
def slack_values() -> st.SearchStrategy[Fraction]:
    """Draw the slack added to a specification bound: 0 (tight) or up to 2.

    Returns
    -------
    hypothesis strategy of Fraction
        The strategy.
    """
    return st.one_of(st.just(Fraction(0)), grid(0, 2))


_ITEM_BYTES = {"tf": TF_BYTES, "point": 4, "frequency": 2, "grid": 2, "phase": 1, "bool": 1, "often": 1,
               "slack": 3}


@cache
def _frequency(k: int, prec: int) -> mpmath.mpf:
    """``10 ** (k/64)`` at ``prec`` bits (mpf values are immutable: one power per grid point, not per case)."""
    with mpmath.workprec(prec):
        return mpmath.mpf(10) ** (mpmath.mpf(k) / _GRID)


def _decode_item(src: ByteSource, item: tuple):
    kind = item[0]
    if kind == "tf":
        cls = item[1]
        if cls is None:
            return build_transfer_function(src)
        return build_transfer_function(src, stable=cls.stable, minimum_phase=cls.minimum_phase,
                                       unstable=cls.unstable, nonminimum_phase=cls.nonminimum_phase,
                                       strictly_proper=cls.strictly_proper, relative_degree=cls.relative_degree)
    if kind == "point":
        re_ = src.grid_index(-_MAX * _GRID, _MAX * _GRID, 0)
        im_ = src.grid_index(-_MAX * _GRID, _MAX * _GRID, _GRID)
        return mpmath.mpc(mpmath.ldexp(re_, -6), mpmath.ldexp(im_, -6))
    if kind == "frequency":
        return _frequency(src.grid_index(-3 * _GRID, 3 * _GRID, 0), mpmath.mp.prec)
    if kind == "grid":
        lo, hi = Fraction(item[1]).limit_denominator(_GRID), Fraction(item[2]).limit_denominator(_GRID)
        return src.grid_value(lo, hi, min(max(Fraction(0), lo), hi))
    if kind == "phase":
        return mpmath.expjpi(mpmath.mpf(src.choice(16)) / 8)
    if kind == "bool":
        return bool(src.choice(2))
    if kind == "often":  # True three times in four; the zero byte (simplest) is True
        return src.choice(4) != 3
    if kind == "slack":
        tight = src.choice(2) == 0
        v = src.grid_value(Fraction(0), Fraction(2), Fraction(0))
        return Fraction(0) if tight else v
    raise ValueError(f"unknown case item {item!r}")


#: offset of the integer behind :func:`search_bytes`: far from zero, hypothesis draws it uniformly
_BLOCK_OFFSET = 2 ** 256


@cache
def search_bytes(size: int) -> st.SearchStrategy[bytes]:
    """Uniform random blocks of ``size`` bytes in ONE hypothesis choice (for draws that are never shrunk).

    ``st.binary`` draws its bytes one at a time (hypothesis 6.175's ``many`` loop: about 0.8 ms for
    the 1,300 bytes of a batch of ten cases, against 0.4 ms for the whole example here); this block is
    one integer ``2**256 + k``, ``0 <= k < 256**size``, which hypothesis draws uniformly (a range that
    far from zero is outside its small-integer distribution); ``k`` XOR a fixed random pad gives the
    ``size`` big-endian bytes, ``k = 0`` the all-zero block (the simplest), still drawn first; the next
    values hypothesis tries on purpose (``k = 1``, the largest ``k``) are random-looking blocks, as
    with ``st.binary``.  Shrinking works on the one integer, whose smaller values (but zero) are no
    simpler blocks: :func:`case_decoder` uses this only for the batches of the search, which the
    driver never shrinks (it shrinks single cases drawn by ``st.binary``, byte by byte).

    Parameters
    ----------
    size : int
        Bytes per block (at least 1).

    Returns
    -------
    hypothesis strategy of bytes
        The strategy (cached per size).

    Raises
    ------
    InvalidValue
        ``size`` is below 1.
    """
    if size < 1:
        raise InvalidValue(f"search_bytes: size must be at least 1, got {size!r}")
    # a fixed random pad XORed onto every block but the first: the values hypothesis tries early on
    # purpose (the lower bound plus one, the upper bound) become random-looking blocks, not blocks of
    # zero bytes (cases all at their simplest, which a search may skip as trivial); a uniform k stays
    # uniform (an XOR costs a microsecond, a modular multiplication of these integers 0.1-0.3 ms)
    pad = random.Random(size).getrandbits(8 * size)

    def block(k: int) -> bytes:
        k -= _BLOCK_OFFSET
        return (k ^ pad if k else 0).to_bytes(size, "big")

    return st.integers(_BLOCK_OFFSET, _BLOCK_OFFSET + 256 ** size - 1).map(block)


@cache
def case_decoder(items: tuple, batch: int = 1, shrinkable: bool | None = None) -> tuple:
    """``(bytes strategy, decode)`` for :func:`cases`: decoding can then be deferred by the caller.

    Parameters
    ----------
    items : tuple
        What a case holds, as for :func:`cases`.
    batch : int
        Cases per draw.
    shrinkable : bool, optional
        Draw the block with ``st.binary`` (shrunk byte by byte toward the simplest case) rather than
        :func:`search_bytes` (one choice, cheaper to generate, poorly shrunk).  Default: ``batch == 1``
        -- the randomized driver searches in batches, which it never shrinks, and shrinks single cases.
    shrinkable : bool, optional
        Draw the block with ``st.binary`` (shrunk byte by byte toward the simplest case) rather than
        :func:`search_bytes` (one choice, three times cheaper to generate, poorly shrunk).  Default:
        ``batch == 1`` -- the randomized driver searches in batches, which it never shrinks, and
        shrinks single cases.

    Returns
    -------
    (hypothesis strategy of bytes, callable)
        The strategy of the raw block and ``decode(bytes) -> list`` of ``batch`` case tuples.

    Raises
    ------
    KeyError
        An item kind is unknown.
    """
    size = sum(_ITEM_BYTES[it[0]] for it in items)

    def decode_one(b: bytes) -> tuple:
        out = []
        pos = 0
        for it in items:
            n = _ITEM_BYTES[it[0]]
            out.append(_decode_item(ByteSource(b[pos:pos + n]), it))
            pos += n
        return tuple(out)

    def decode(b: bytes) -> list:
        return [decode_one(b[i * size:(i + 1) * size]) for i in range(batch)]

    if shrinkable is None:
        shrinkable = batch == 1
    n = size * batch
    raw = st.binary(min_size=n, max_size=n) if shrinkable or n == 0 else search_bytes(n)
    return raw, decode


@cache
def cases(items: tuple, batch: int = 1) -> st.SearchStrategy:
    """Random cases decoded from a single ``st.binary`` block (one hypothesis draw).

    The strategy yields a list of ``batch`` independent cases (tuples); more
    than one amortizes hypothesis' per-example cost over several evaluations.

    Parameters
    ----------
    items : tuple
        What the case holds, in order: ``("tf", TFClass or None)``, ``("point",)``,
        ``("frequency",)``, ``("grid", lo, hi)``, ``("phase",)``, ``("bool",)``, ``("often",)``
        (True 3 times in 4), ``("slack",)``.
    batch : int
        Independent cases per draw.

    Returns
    -------
    hypothesis strategy of list of tuple
        ``batch`` cases per draw, each a tuple in the order of ``items``.

    Examples
    --------
    >>> from hypothesis import given
    >>> @given(cases((("tf", None), ("frequency",))))
    ... def test_case(batch):
    ...     (tf, w), = batch
    ...     assert 1e-3 <= w <= 1e3
    >>> test_case()
    """
    raw, decode = case_decoder(items, batch, shrinkable=True)
    return raw.map(decode)
