"""SCC-aware reductions of generalized Büchi automata: per-SCC acceptance and transient states.

A run eventually stays in one strongly connected component (SCC), and it
takes an edge that lies on no cycle (a *transient* edge) at most once.  Two
language-preserving reductions follow:

* :func:`reduce_marks_per_scc`: inside an accepting SCC, a mark carried by
  every internal edge, or implied by another mark of the SCC (every internal
  edge carrying ``i`` carries ``j``), constrains nothing there.  Each SCC keeps
  only the marks it needs, renumbered from 0, and the remaining sets are put
  on every internal edge; the automaton then needs only as many sets as its
  most demanding SCC.  Internal edges of a non-accepting SCC and transient
  edges lose their marks (neither can change a verdict), as in Spot's
  ``scc_filter``: marks there would only keep simulation from relating states.
* :func:`merge_transient`: a *transient state* (one on no cycle) is visited
  at most once by a run, so its own marks never matter.  When it has exactly
  the outgoing edges (destinations and letters) of another state, the two
  accept the same words and the transient state is merged into the other.

Examples
--------
>>> from ltlkit import translate
>>> from ltlkit.sccreduce import merge_transient, reduce_marks_per_scc
>>> tgba = translate("(GF a & GF b) | (GF c & GF d & GF e)", acceptance="generalized", level="medium")
>>> tgba.num_sets, reduce_marks_per_scc(tgba).num_sets
(5, 3)

State 0 below is transient and moves exactly as state 2 does, so the two
merge although only state 2 is accepting:

>>> from ltlkit import hoa
>>> ba = hoa.loads(_EXAMPLE)
>>> ba.num_states, merge_transient(ba).num_states
(4, 3)
"""



from __future__ import annotations

from collections import defaultdict

from .automaton import Automaton
from .graph import strongly_connected
from .postprocess import trim

__all__ = ["reduce_marks_per_scc", "merge_transient", "transient_states"]

# A Büchi automaton for (p1 U p0) | G !p0 whose transient initial state copies state 2.
_EXAMPLE = """HOA: v1
States: 4
Start: 0
AP: 2 "p0" "p1"
Acceptance: 1 Inf(0)
--BODY--
State: 0
[0] 1
[!0&1] 2
[!0&!1] 3
State: 1 {0}
[t] 1
State: 2 {0}
[0] 1
[!0&1] 2
[!0&!1] 3
State: 3 {0}
[!0] 3
--END--"""


def _components(aut: Automaton):
    return strongly_connected(aut.num_states, [e.src for e in aut.edges], [e.dst for e in aut.edges])


def transient_states(aut: Automaton) -> list[bool]:
    """For each state, whether it lies on no cycle (a run visits it at most once).

    >>> from ltlkit import translate
    >>> transient_states(translate("X G a"))
    [True, False]
    """
    comp = _components(aut)
    size = defaultdict(int)
    for c in comp.tolist():
        size[c] += 1
    loop = [False] * aut.num_states
    for e in aut.edges:
        if e.src == e.dst:
            loop[e.src] = True
    return [size[c] == 1 and not loop[s] for s, c in enumerate(comp.tolist())]


def _needed(marks: list[frozenset], k: int) -> list[int]:
    """The marks of one accepting SCC (internal edge marks given) that its acceptance needs."""
    need = [j for j in range(k) if not all(j in m for m in marks)]
    changed = True
    while changed:  # drop j when some other needed i implies it (one of two equivalent marks)
        changed = False
        for j in need:
            if any(i != j and all(j in m for m in marks if i in m) for i in need):
                need = [x for x in need if x != j]
                changed = True
                break
    return need


def reduce_marks_per_scc(aut: Automaton) -> Automaton:
    """The same automaton with each SCC's acceptance reduced to the marks it needs.

    Parameters
    ----------
    aut : Automaton
        A transition-based generalized Büchi automaton (a state-based one is
        returned unchanged).

    Returns
    -------
    Automaton
        Same states, edges and language; ``num_sets`` is the largest number
        of marks an SCC needs (at least 1 when ``aut`` had a set).  Inside an
        accepting SCC the needed marks are renumbered ``0, 1, ...`` in their
        original order and the other sets are on every internal edge;
        internal edges of other SCCs and transient edges carry no mark.
        ``aut`` itself when that changes no mark and not ``num_sets``.

    Examples
    --------
    >>> from ltlkit import translate
    >>> tgba = translate("G F a & G F b", acceptance="generalized", level="medium")
    >>> reduce_marks_per_scc(tgba).num_sets
    2
    """
    k = aut.num_sets
    if k == 0 or aut.state_based:
        return aut
    comp = _components(aut).tolist()
    inner: dict[int, list[frozenset]] = defaultdict(list)
    for e in aut.edges:
        if comp[e.src] == comp[e.dst]:
            inner[comp[e.src]].append(e.marks)
    full = frozenset(range(k))
    rank: dict[int, dict[int, int] | None] = {}  # component -> needed mark -> new number; None: rejecting
    for c, marks in inner.items():
        seen = frozenset().union(*marks)
        rank[c] = {j: n for n, j in enumerate(_needed(marks, k))} if seen == full else None
    width = max([1] + [len(r) for r in rank.values() if r is not None])
    edges = []
    for e in aut.edges:
        c = comp[e.src]
        if c != comp[e.dst] or rank[c] is None:
            marks = frozenset()
        else:
            r = rank[c]
            marks = frozenset(r[j] for j in e.marks if j in r) | frozenset(range(len(r), width))
        edges.append((e.src, e.dst, e.label, marks))
    if width == k and all(m == e.marks for e, (_, _, _, m) in zip(aut.edges, edges)):
        return aut  # every edge keeps its marks
    return Automaton(aps=aut.aps, num_states=aut.num_states, initial=aut.initial, edges=edges,
                     num_sets=width, origins=aut.origins, name=aut.name)


def _successors(aut: Automaton, s: int) -> dict:
    out: dict[int, object] = {}
    for e in aut.out(s):
        out[e.dst] = out[e.dst] | e.label if e.dst in out else e.label
    return out


def _same_moves(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(a[d].equivalent(b[d]) for d in a)  # equivalent() tries == first


def merge_transient(aut: Automaton) -> Automaton:
    """Merge every transient state into a state with the same outgoing letters and destinations.

    Parameters
    ----------
    aut : Automaton
        Any generalized Büchi automaton.

    Returns
    -------
    Automaton
        Trimmed, with the same language; ``aut`` itself when nothing merges.

    Notes
    -----
    Let ``q`` be transient and ``p`` a state with the same successors on the
    same letters.  Every run from ``q`` is, but for its first state, a run
    from ``p``, so ``q`` and ``p`` accept the same words.  Redirecting the
    edges into ``q`` to ``p`` keeps every language: a cycle through a
    redirected edge would map back to a cycle through ``q``, so a run takes
    redirected edges finitely often and differs from a run of ``aut`` at
    finitely many positions.  The representative of a group is a state on a
    cycle when the group has one (its marks are the ones that count), and the
    merging is repeated until no group remains.

    Examples
    --------
    >>> from ltlkit import hoa
    >>> ba = hoa.loads(_EXAMPLE)
    >>> [s for s, t in enumerate(transient_states(ba)) if t]
    [0]
    >>> merge_transient(ba).num_states
    3
    """
    result = aut
    while True:
        transient = transient_states(result)
        if not any(transient):
            return result
        moves = [_successors(result, s) for s in range(result.num_states)]
        buckets: dict[frozenset, list[int]] = defaultdict(list)
        for s in range(result.num_states):
            buckets[frozenset(moves[s])].append(s)
        target = list(range(result.num_states))
        for members in buckets.values():
            if not any(transient[s] for s in members):  # a lone member matches no earlier one below
                continue
            # cycle states first: a transient state joins the first kept state it matches, else it is kept
            members.sort(key=lambda s: (transient[s], s))
            kept: list[int] = []
            for q in members:
                p = next((r for r in kept if _same_moves(moves[q], moves[r])), None) if transient[q] else None
                if p is None:
                    kept.append(q)
                else:
                    target[q] = p
        if target == list(range(result.num_states)):
            return result
        edges = [(target[e.src], target[e.dst], e.label, e.marks) for e in result.edges
                 if target[e.src] == e.src]
        result = trim(Automaton(aps=result.aps, num_states=result.num_states,
                                initial=target[result.initial], edges=edges, num_sets=result.num_sets,
                                state_based=result.state_based, origins=result.origins, name=result.name))

