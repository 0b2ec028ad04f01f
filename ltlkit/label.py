"""Boolean edge labels as sets of cubes over atomic-proposition indices.

A label is a disjunction of cubes; a cube is a pair of bit masks
``(pos, neg)``: the propositions that must be true and those that must be
false.  Satisfiability of a conjunction is a mask test, so no operation ever
enumerates the ``2**|AP|`` letters.  Cubes are kept irredundant: subsumed cubes
are dropped and cubes that differ in one literal are merged.

Examples
--------
>>> from ltlkit.label import Label
>>> a, b = Label.literal(0), Label.literal(1)
>>> (a & ~b).to_hoa()
'0&!1'
>>> (a & ~b | a & b).to_hoa()
'0'
>>> (~(a | b)).evaluate(0b00), (~(a | b)).evaluate(0b01)
(True, False)
"""

from __future__ import annotations

from typing import Iterable, Sequence
from .errors import ArgumentTypeError, OptionError

__all__ = ["Label", "Cube", "truth_table", "from_truth_table", "disjunction", "cover", "MAX_TABLE_APS"]

Cube = tuple  # (pos_mask, neg_mask)


def _popcount(c: Cube) -> int:
    return (c[0] | c[1]).bit_count()


def _check_masks(cubes) -> None:
    # a negative mask has infinitely many bits set: no set of letters, and the bit loops never end
    bits = 0
    for p, n in cubes:
        bits |= p | n
    if bits < 0:
        raise OptionError(f"a label's bit masks must be >= 0, not {min(cubes, key=lambda c: min(c))}")


def _normalize(cubes: Iterable[Cube]) -> frozenset:
    work = set(cubes)
    _check_masks(work)
    while True:
        merged = False
        for cube in list(work):  # x&c | !x&c  ->  c
            if cube not in work:
                continue
            p, n = cube
            bits = p | n
            while bits:
                low = bits & -bits
                bits ^= low
                flipped = (p ^ low, n ^ low)
                if flipped in work:
                    work.discard(cube)
                    work.discard(flipped)
                    work.add((p & ~low, n & ~low))
                    merged = True
                    break
        # Drop cubes implied by a weaker cube.  Kept one-literal cubes are
        # tested as two masks, so many literals (~(p0 & ... & p999)) cost O(n).
        keep: list[Cube] = []
        wide: list[Cube] = []
        pos1 = neg1 = 0
        for p, n in sorted(work, key=_popcount):
            if p & pos1 or n & neg1 or any((kp & p) == kp and (kn & n) == kn for kp, kn in wide):
                continue
            keep.append((p, n))
            bits = p | n
            if not bits:  # the true cube implies away everything after it
                pos1 = neg1 = -1
            elif not bits & (bits - 1):
                pos1 |= p
                neg1 |= n
            else:
                wide.append((p, n))
        if not merged:
            return frozenset(keep)
        work = set(keep)


def _covered(cube: Cube, cubes: tuple) -> bool:
    """Whether the cube implies the disjunction ``cubes`` (Shannon expansion).

    The case split is depth-first with an explicit stack: one level per
    free proposition, so a label over a thousand propositions needs no
    recursion.
    """
    stack = [(cube[0], cube[1], cubes)]
    while stack:
        p, n, cubes = stack.pop()
        relevant = []
        for q, m in cubes:
            if (q & p) == q and (m & n) == m:
                break  # a weaker cube contains it: this branch is covered
            if not (q & n or m & p):
                relevant.append((q, m))
        else:
            if not relevant:
                return False
            q, m = relevant[0]
            free = (q | m) & ~(p | n)
            low = free & -free
            rel = tuple(relevant)
            stack.append((p, n | low, rel))
            stack.append((p | low, n, rel))
    return True


class Label:
    """A Boolean function over proposition indices, as irredundant cubes.

    Build labels with :meth:`true`, :meth:`false`, :meth:`literal`,
    :meth:`cube` and the operators ``&``, ``|`` and ``~``.  Labels are
    immutable and hashable; two labels with the same cubes are equal.

    Parameters
    ----------
    cubes : iterable of (int, int)
        Cubes ``(positive, negative)``: bit masks of the propositions that
        must be true and false; the label is their disjunction (normalised).
    _normalized : bool
        Internal: the cubes are already irredundant.
    """

    __slots__ = ("cubes", "_hash", "_support")

    def __init__(self, cubes: Iterable[Cube] = (), *, _normalized: bool = False):
        cubes = frozenset(cubes) if _normalized else _normalize(c for c in cubes if not (c[0] & c[1]))
        support = 0
        for p, n in cubes:
            support |= p | n
        if support < 0:
            _check_masks(cubes)
        object.__setattr__(self, "cubes", cubes)
        object.__setattr__(self, "_hash", hash(cubes))
        object.__setattr__(self, "_support", support)

    def __setattr__(self, attr, value):
        raise AttributeError("labels are immutable")

    def __reduce__(self):
        return Label, (tuple(self.cubes), )

    @staticmethod
    def true() -> "Label":
        """The label satisfied by every letter."""
        return _TRUE

    @staticmethod
    def false() -> "Label":
        """The label satisfied by no letter."""
        return _FALSE

    @staticmethod
    def literal(index: int, positive: bool = True) -> "Label":
        """Proposition ``index`` (or its negation)."""
        bit = 1 << index
        return Label([(bit, 0) if positive else (0, bit)], _normalized=True)

    @staticmethod
    def cube(pos: int, neg: int) -> "Label":
        """The conjunction of the literals in ``pos`` and the negations in ``neg``."""
        return _FALSE if pos & neg else Label([(pos, neg)], _normalized=True)  # one cube is irredundant

    def __eq__(self, other) -> bool:
        return isinstance(other, Label) and self.cubes == other.cubes

    def __hash__(self) -> int:
        return self._hash

    def __and__(self, other: "Label") -> "Label":
        if not self.cubes or not other.cubes:
            return _FALSE
        key = (self, other)
        hit = _conjunctions.get(key)
        if hit is not None:
            return hit
        if len(self.cubes) == 1 and len(other.cubes) == 1:  # one cube is irredundant
            (p1, n1), = self.cubes
            (p2, n2), = other.cubes
            p, n = p1 | p2, n1 | n2
            result = _FALSE if p & n else Label([(p, n)], _normalized=True)
        else:
            result = Label((p1 | p2, n1 | n2) for p1, n1 in self.cubes for p2, n2 in other.cubes
                           if not ((p1 | p2) & (n1 | n2)))
        return _remember(_conjunctions, key, result)

    def __or__(self, other: "Label") -> "Label":
        if not self.cubes:
            return other
        if not other.cubes:
            return self
        key = (self, other)
        hit = _disjunctions.get(key)
        if hit is not None:
            return hit
        return _remember(_disjunctions, key, Label(self.cubes | other.cubes))

    def __invert__(self) -> "Label":
        hit = _complements.get(self)
        if hit is not None:
            return hit
        return _remember(_complements, self, self._complement())

    def _complement(self) -> "Label":
        result = _TRUE
        for p, n in self.cubes:
            negated = []
            bit = p | n
            while bit:
                low = bit & -bit
                bit ^= low
                negated.append((0, low) if p & low else (low, 0))
            result = result & Label(negated, _normalized=True)
            if not result.cubes:
                break
        return result

    def __bool__(self) -> bool:
        raise ArgumentTypeError("use is_false / is_true; a label's truth depends on the letter")

    @property
    def is_false(self) -> bool:
        """Whether no letter satisfies the label."""
        return not self.cubes

    @property
    def is_true(self) -> bool:
        """Whether every letter satisfies the label (a Shannon case split, not a complement)."""
        return _covered((0, 0), tuple(self.cubes))

    @property
    def support(self) -> int:
        """Bit mask of the propositions the label mentions."""
        return self._support

    def implies(self, other: "Label") -> bool:
        """Whether every letter satisfying ``self`` satisfies ``other``."""
        return all(_covered(c, tuple(other.cubes)) for c in self.cubes)

    def equivalent(self, other: "Label") -> bool:
        """Semantic equality (cube sets of equivalent labels may differ)."""
        return self == other or (self.implies(other) and other.implies(self))

    def evaluate(self, letter: int) -> bool:
        """Whether the letter (bit mask of true propositions) satisfies the label."""
        for p, n in self.cubes:
            if (letter & p) == p and not (letter & n):
                return True
        return False

    def pick(self) -> int:
        """A satisfying letter with as few true propositions as possible."""
        if not self.cubes:
            raise OptionError("the false label has no satisfying letter")
        return min((p for p, _ in self.cubes), key=lambda p: (bin(p).count("1"), p))

    def remap(self, mapping: Sequence[int]) -> "Label":
        """Rename proposition ``i`` to ``mapping[i]``."""
        def move(mask: int) -> int:
            out, i = 0, 0
            while mask:
                if mask & 1:
                    out |= 1 << mapping[i]
                mask >>= 1
                i += 1
            return out
        return Label((move(p), move(n)) for p, n in self.cubes)

    def _sorted_cubes(self) -> list[Cube]:
        def key(c: Cube) -> list:
            return [(i, 0 if (c[0] >> i) & 1 else 1) for i in range((c[0] | c[1]).bit_length())
                    if ((c[0] | c[1]) >> i) & 1]
        return sorted(self.cubes, key=key)

    def _render(self, lit, and_, or_, true, false) -> str:
        if not self.cubes:
            return false
        parts = []
        for p, n in self._sorted_cubes():
            lits = []
            i, m = 0, p | n
            while m >> i:
                if (p >> i) & 1:
                    lits.append(lit(i, True))
                elif (n >> i) & 1:
                    lits.append(lit(i, False))
                i += 1
            parts.append(and_.join(lits) if lits else true)
        return or_.join(parts)

    def to_hoa(self) -> str:
        """HOA label syntax, such as ``0&!1 | 2``."""
        return self._render(lambda i, pos: str(i) if pos else f"!{i}", "&", " | ", "t", "f")

    def to_text(self, aps: Sequence[str]) -> str:
        """Spot-syntax Boolean formula over the names in ``aps``."""
        from .formula import quote_ap

        text = self._render(lambda i, pos: quote_ap(aps[i]) if pos else "!" + quote_ap(aps[i]),
                            " & ", " | ", "1", "0")
        if len(self.cubes) > 1:
            text = " | ".join(f"({p})" if " & " in p else p for p in text.split(" | "))
        return text

    def __repr__(self) -> str:
        return f"Label({self.to_hoa()!r})"


_TRUE = Label([(0, 0)], _normalized=True)
_FALSE = Label([], _normalized=True)

# The operators are pure functions of immutable labels, and the automaton
# algorithms apply them to the same few labels over and over: remember them.
_conjunctions: dict[tuple, Label] = {}
_disjunctions: dict[tuple, Label] = {}
_complements: dict[Label, Label] = {}


def _remember(cache: dict, key, value: Label) -> Label:
    if len(cache) > 100_000:
        cache.clear()
    cache[key] = value
    return value


# Truth tables: a label over propositions 0 .. n-1 as the bit set of the letters
# that satisfy it (bit m for the letter whose true propositions are the bits of m).
# Conjunction, union, complement and inclusion are then single integer operations,
# which the automaton algorithms (simulation, powerset) use in their inner loops.
MAX_TABLE_APS = 14
"""Truth tables are used for at most this many propositions (2**14 bits per table)."""

_variables: dict[int, tuple[int, tuple, tuple]] = {}
_tables: dict[tuple, int] = {}
_from_tables: dict[tuple, "Label"] = {}


def _variable_tables(n: int) -> tuple[int, tuple, tuple]:
    """``(all letters, letters with i true, letters with i false)`` over ``n`` propositions."""
    hit = _variables.get(n)
    if hit is None:
        size = 1 << n
        full = (1 << size) - 1
        pos = []
        for i in range(n):
            width = 1 << i
            x = ((1 << width) - 1) << width  # one period: width zeros, then width ones
            period = 2 * width
            while period < size:
                x |= x << period
                period *= 2
            pos.append(x)
        hit = _variables[n] = (full, tuple(pos), tuple(full ^ x for x in pos))
    return hit


def _cubes_table(cubes, num_aps: int) -> int:
    full, pos, neg = _variable_tables(num_aps)
    table = 0
    for p, n in cubes:
        t = full
        while p:
            low = p & -p
            p ^= low
            t &= pos[low.bit_length() - 1]
        while n:
            low = n & -n
            n ^= low
            t &= neg[low.bit_length() - 1]
        table |= t
    return table


def _check_table_size(num_aps: int) -> None:
    if not 0 <= num_aps <= MAX_TABLE_APS:
        raise OptionError(f"truth tables are for 0..{MAX_TABLE_APS} propositions, not {num_aps}")


def truth_table(label: Label, num_aps: int) -> int:
    """The letters satisfying ``label``, as a bit set over the ``2**num_aps`` letters.

    Parameters
    ----------
    label : Label
        A label over propositions ``0 .. num_aps-1``.
    num_aps : int
        At most :data:`MAX_TABLE_APS`.

    Returns
    -------
    int
        Bit ``m`` is set when the letter ``m`` (bit ``i``: proposition ``i``
        is true) satisfies the label.

    Raises
    ------
    OptionError
        If ``num_aps`` is out of range or the label mentions a proposition
        beyond it.

    Examples
    --------
    >>> a, b = Label.literal(0), Label.literal(1)
    >>> bin(truth_table(a & ~b, 2)), bin(truth_table(a | b, 2))
    ('0b10', '0b1110')
    """
    key = (label, num_aps)
    hit = _tables.get(key)
    if hit is not None:
        return hit
    _check_table_size(num_aps)
    if label.support >> num_aps:
        raise OptionError(f"label {label} mentions propositions beyond the {num_aps} given")
    table = _cubes_table(label.cubes, num_aps)
    if len(_tables) > 200_000:
        _tables.clear()
    _tables[key] = table
    return table


def _isop(lower: int, upper: int, n: int) -> tuple[list, int]:
    """Minato-Morreale irredundant sum of products between ``lower`` and ``upper``.

    Returns the cubes and their truth table (over ``n`` propositions).
    """
    if not lower:
        return [], 0
    full = (1 << (1 << n)) - 1
    if upper == full:
        return [(0, 0)], full
    i = n - 1
    half = 1 << i  # the letters of proposition i false are the low half of the table
    low_mask = (1 << half) - 1
    l0, l1 = lower & low_mask, lower >> half
    u0, u1 = upper & low_mask, upper >> half
    if l0 == l1 and u0 == u1:  # independent of proposition i
        cubes, r = _isop(l0, u0, i)
        return cubes, r | (r << half)
    c0, r0 = _isop(l0 & ~u1, u0, i)
    c1, r1 = _isop(l1 & ~u0, u1, i)
    cs, rs = _isop((l0 & ~r0) | (l1 & ~r1), u0 & u1, i)
    bit = 1 << i
    cubes = [(p, m | bit) for p, m in c0] + [(p | bit, m) for p, m in c1] + cs
    return cubes, (r0 | rs) | ((r1 | rs) << half)


def from_truth_table(table: int, num_aps: int) -> Label:
    """The label whose letters are the bits of ``table`` (the inverse of :func:`truth_table`).

    Parameters
    ----------
    table : int
        A bit set over the ``2**num_aps`` letters.
    num_aps : int
        At most :data:`MAX_TABLE_APS`.

    Returns
    -------
    Label
        An irredundant sum of products (Minato and Morreale's construction).

    Raises
    ------
    OptionError
        If ``num_aps`` is out of range or ``table`` has bits beyond its letters.

    Examples
    --------
    >>> from_truth_table(0b1110, 2).to_hoa()
    '0 | 1'
    >>> all(truth_table(from_truth_table(t, 2), 2) == t for t in range(16))
    True
    """
    key = (table, num_aps)
    hit = _from_tables.get(key)
    if hit is not None:
        return hit
    _check_table_size(num_aps)
    if table < 0 or table >> (1 << num_aps):
        raise OptionError(f"the table has bits beyond the {1 << num_aps} letters of {num_aps} propositions")
    cubes, _ = _isop(table, table, num_aps)
    label = Label(cubes)
    if len(_from_tables) > 200_000:
        _from_tables.clear()
    _from_tables[key] = label
    return label


def disjunction(labels, num_aps: int | None = None) -> Label:
    """The union of ``labels``, normalised once rather than pair by pair.

    Parameters
    ----------
    labels : iterable of Label
    num_aps : int, optional
        The number of propositions the labels range over.  Up to
        :data:`MAX_TABLE_APS`, the union is taken on truth tables and read
        back as an irredundant sum of products.

    Returns
    -------
    Label
        The one distinct label itself, or their union.

    Examples
    --------
    >>> a, b = Label.literal(0), Label.literal(1)
    >>> disjunction([a & b, a & ~b, b], 2).equivalent(a | b)
    True
    >>> disjunction([a & b, a & ~b, b]).equivalent(a | b)
    True
    """
    distinct = list(dict.fromkeys(labels))
    if len(distinct) == 1:
        return distinct[0]
    return cover([c for lab in distinct for c in lab.cubes], num_aps)


def cover(cubes: Sequence[Cube], num_aps: int | None = None) -> Label:
    """The disjunction of ``cubes`` (pairs of masks), as a normalised label.

    Parameters
    ----------
    cubes : sequence of (int, int)
    num_aps : int, optional
        The number of propositions the cubes range over.  Many cubes over at
        most :data:`MAX_TABLE_APS` propositions are joined on truth tables and
        read back as an irredundant sum of products; otherwise the cubes are
        normalised directly.

    Returns
    -------
    Label

    Examples
    --------
    >>> cover([(0b01, 0b10), (0b11, 0)]).to_hoa()
    '0'
    """
    if len(cubes) == 1:
        p, n = cubes[0]
        return Label.cube(p, n)
    if num_aps is not None and num_aps <= MAX_TABLE_APS and len(cubes) > 8:
        return from_truth_table(_cubes_table(cubes, num_aps), num_aps)
    return Label(cubes)
