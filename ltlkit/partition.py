"""Region partitions: groups of propositions of which at most (or exactly) one holds.

Workspace regions are the usual example: the robot is in exactly one of the
regions A, B, C, D at every instant.  Telling the translator lets it drop
impossible letters: a cube is *consistent* with the partition when some
letter satisfies both, and labels are put in a canonical form in which each
cube names at most one member of each group positively and mentions no other
member (for a non-exhaustive group, a cube may instead negate every member).
In that form, implication between labels relative to the partition is plain
cube containment, which keeps simulation and determinization exact.

Examples
--------
>>> from ltlkit.partition import Partition
>>> from ltlkit.label import Label
>>> part = Partition(("A", "B", "C"), [{"A", "B", "C"}], exhaustive=True)
>>> part.canonical(~Label.literal(0)).to_text(("A", "B", "C"))
'B | C'
>>> part.consistent(0b011, 0)  # A and B together
False
"""

from __future__ import annotations

from typing import Collection, Sequence

from .errors import OptionError
from .label import Label

__all__ = ["Partition"]


class Partition:
    """Exclusive (optionally exhaustive) groups over the propositions ``aps``.

    Parameters
    ----------
    aps : sequence of str
        The propositions; bit ``i`` of a cube is ``aps[i]``.
    groups : sequence of collections of str
        Each group's members, all in ``aps``.
    exhaustive : bool
        Whether some member of every group always holds (so exactly one).
    """

    def __init__(self, aps: Sequence[str], groups: Sequence[Collection[str]], *, exhaustive: bool):
        index = {a: i for i, a in enumerate(aps)}
        masks = []
        for g in groups:
            missing = [a for a in g if a not in index]
            if missing:
                raise OptionError(f"partition members {missing} are not propositions of the automaton")
            m = 0
            for a in g:
                m |= 1 << index[a]
            if m:
                masks.append(m)
        self.aps = tuple(aps)
        self.masks = tuple(masks)
        self.exhaustive = bool(exhaustive)

    def consistent(self, pos: int, neg: int) -> bool:
        """Whether some letter allowed by the partition satisfies the cube."""
        for g in self.masks:
            chosen = pos & g
            if chosen & (chosen - 1):
                return False  # two members at once
            if self.exhaustive and not chosen and not (g & ~neg):
                return False  # every member excluded
        return True

    def _canonical_cubes(self, pos: int, neg: int) -> list[tuple[int, int]]:
        cubes = [(pos, neg)]
        for g in self.masks:
            nxt = []
            for p, n in cubes:
                chosen = p & g
                if chosen & (chosen - 1) or chosen & n:
                    continue
                if chosen:
                    nxt.append((p, n & ~g))
                    continue
                allowed = g & ~n
                while allowed:
                    low = allowed & -allowed
                    allowed ^= low
                    nxt.append((p | low, n & ~g))
                if not self.exhaustive:
                    nxt.append((p, n | g))
            cubes = nxt
        return cubes

    def canonical(self, label: Label) -> Label:
        """An equivalent label on the partition's letters, in canonical form.

        Its value on letters the partition forbids is unspecified (that is
        what lets it omit the other members' negations); cubes with no
        allowed letter disappear.
        """
        if not self.masks:
            return label
        return Label(c for p, n in label.cubes for c in self._canonical_cubes(p, n))

    def care(self) -> Label:
        """A canonical label true on every allowed letter."""
        return self.canonical(Label.true())
