"""Minimal weak deterministic Büchi automata for obligation properties.

Safety, guarantee and obligation properties (reach-avoid missions, bounded
response, ...) have weak deterministic Büchi automata (WDBA), which are often
much smaller than a nondeterministic translation and make smaller products.
:func:`minimize_wdba` builds one by the powerset construction, decides the
acceptance of each of its SCCs from the original automaton [1]_, checks that
the result is equivalent to the original (so it is exact for every formula:
when the property is not an obligation, the check fails and ``None`` is
returned; a property known to be an obligation needs no check [1]_), and
merges states that no finite word can tell apart.

References
----------
.. [1] C. Dax, J. Eisinger and F. Klaedtke, "Mechanizing the powerset
   construction for restricted classes of ω-automata", ATVA 2007.

Examples
--------
>>> from ltlkit import parse, translate
>>> from ltlkit.wdba import minimize_wdba
>>> f = parse("G(request -> X grant) & F done")
>>> w = minimize_wdba(translate(f, acceptance="generalized"), negation=translate(f"!({f})"))
>>> w is not None and w.is_deterministic()
True
"""

from __future__ import annotations

from collections import deque
from typing import Callable

from .automaton import Automaton
from .emptiness import accepts
from .errors import OptionError
from .graph import accepting_lasso, strongly_connected
from .label import MAX_TABLE_APS, Label, from_truth_table, truth_table
from .lasso import Lasso

__all__ = ["powerset", "minimize_wdba", "minimize_weak_deterministic"]


class _TooLarge(Exception):
    pass


#: Work allowed to :func:`powerset` beyond :data:`~ltlkit.label.MAX_TABLE_APS` propositions, in cube
#: pairs conjoined while splitting letters (about 0.1 s at 40 propositions); the construction gives up beyond it.
LABEL_WORK = 25_000


def _split(edges, care: Label, num_aps: int, max_regions: int = 256, work: list | None = None
           ) -> list[tuple[Label, frozenset]]:
    """Partition the letters of ``care`` by the set of destinations they lead to.

    Up to :data:`~ltlkit.label.MAX_TABLE_APS` propositions the regions are
    truth tables (one integer operation per split); beyond, labels, and each
    conjunction of a region with a label (or its complement) spends the
    product of their cube counts from ``work[0]``: :class:`_TooLarge` when
    it runs out.  More than ``max_regions`` regions before a split raise
    :class:`_TooLarge` too.
    """
    tables = num_aps <= MAX_TABLE_APS
    regions: list[tuple] = [(truth_table(care, num_aps) if tables else care, frozenset())]
    if tables:  # one split per destination: the letters that lead there
        joined: dict[int, int] = {}
        for lab, dst in edges:
            joined[dst] = joined.get(dst, 0) | truth_table(lab, num_aps)
        edges = [(t, dst) for dst, t in joined.items()]
    for t, dst in edges:
        if len(regions) > max_regions:
            raise _TooLarge
        nt = ~t
        nxt = []
        if not tables and work is not None:
            work[0] -= sum(len(r.cubes) for r, _ in regions) * (len(t.cubes) + len(nt.cubes))
            if work[0] < 0:
                raise _TooLarge
        for r, dests in regions:
            inside = r & t
            if inside if tables else not inside.is_false:
                nxt.append((inside, dests | {dst}))
            outside = r & nt
            if outside if tables else not outside.is_false:
                nxt.append((outside, dests))
        regions = nxt
    merged: dict[frozenset, object] = {}
    for r, dests in regions:
        if dests:
            merged[dests] = merged[dests] | r if dests in merged else r
    return [(from_truth_table(r, num_aps) if tables else r, dests) for dests, r in merged.items()]


def powerset(aut: Automaton, *, max_states: int, care: Label | None = None
             ) -> tuple[list[frozenset], list[tuple]] | None:
    """Subset construction (acceptance ignored) over the letters of ``care``.

    Returns None beyond ``max_states`` subsets, when the letters of one subset fall into more than 256
    regions before its next destination splits them, or beyond :data:`LABEL_WORK` (labels over more
    than :data:`~ltlkit.label.MAX_TABLE_APS` propositions).
    """
    care = Label.true() if care is None else care
    try:
        return _powerset(aut, max_states, care)
    except _TooLarge:
        return None


def _powerset(aut, max_states, care):
    start = frozenset([aut.initial])
    index = {start: 0}
    subsets = [start]
    queue = deque([start])
    edges = []
    work = [LABEL_WORK]
    while queue:
        s = queue.popleft()
        for lab, dests in _split([(e.label, e.dst) for q in s for e in aut.out(q)], care, len(aut.aps),
                                 work=work):
            if dests not in index:
                if len(subsets) >= max_states:
                    return None
                index[dests] = len(subsets)
                subsets.append(dests)
                queue.append(dests)
            edges.append((index[s], index[dests], lab))
    return subsets, edges


def _letter(aps, label: Label) -> frozenset:
    m = label.pick()
    return frozenset(a for i, a in enumerate(aps) if (m >> i) & 1)


def _lassos(aut: Automaton, n: int, edges):
    """The powerset's SCCs and, for a state, a lasso that ends in a cycle through it inside its SCC.

    Returns ``comp`` and a function from a state to that lasso (a word over
    ``aut.aps``), or to None when the state is on no cycle.
    """
    comp = strongly_connected(n, [e[0] for e in edges], [e[1] for e in edges]).tolist()
    out: list[list[tuple]] = [[] for _ in range(n)]
    for s, d, lab in edges:
        out[s].append((d, lab))
    parent: dict[int, tuple] = {0: None}
    queue = deque([0])
    while queue:  # shortest letter paths from the initial subset
        u = queue.popleft()
        for v, lab in out[u]:
            if v not in parent:
                parent[v] = (u, lab)
                queue.append(v)

    def lasso(s: int) -> Lasso | None:
        c = comp[s]
        # a cycle through s inside its SCC, by BFS back to s
        back = {s: None}
        queue = deque([s])
        cycle = None
        while queue and cycle is None:
            u = queue.popleft()
            for v, lab in out[u]:
                if comp[v] != c:
                    continue
                if v == s:
                    cycle = [lab]
                    w = u
                    while back[w] is not None:
                        w, l2 = back[w]
                        cycle.append(l2)
                    cycle.reverse()
                    break
                if v not in back:
                    back[v] = (u, lab)
                    queue.append(v)
        if cycle is None:
            return None  # trivial SCC: no run stays there
        prefix, w = [], s
        while parent[w] is not None:
            w, lab = parent[w]
            prefix.append(lab)
        prefix.reverse()
        return Lasso([_letter(aut.aps, x) for x in prefix], [_letter(aut.aps, x) for x in cycle])

    return comp, lasso


def _scc_acceptance(aut: Automaton, comp: list[int], lasso) -> tuple[list[bool], set[int]]:
    """Accepting status of each powerset state: that of a sample cycle of its SCC (see :func:`_lassos`).

    Also returns the states whose sample word was tried (one per SCC with a cycle).
    """
    n = len(comp)
    status: dict[int, bool] = {}
    tried = set()
    for s in range(n):
        if comp[s] not in status and (word := lasso(s)) is not None:
            status[comp[s]] = accepts(aut, word)
            tried.add(s)
    return [status.get(comp[s], False) for s in range(n)], tried


def _refuted(aut: Automaton, lasso, accepting: list[bool], tried: set[int] = frozenset()) -> bool:
    """Whether a word through some state of an accepting SCC of the powerset is one ``aut`` rejects.

    Such a word is in the candidate's language and not in ``aut``'s, so the
    candidate is not exact; finding it is much cheaper than translating the
    negation, which the full check needs (a recurrence such as
    ``G(a -> F b)`` is usually refuted here).  The states of ``tried``
    are skipped: ``aut`` accepts the word of each (that made its SCC accepting).
    """
    return any((word := lasso(s)) is not None and not accepts(aut, word)
               for s in range(len(accepting)) if accepting[s] and s not in tried)


def _missing(n: int, edges, care: Label, num_aps: int | None) -> list[Label]:
    """For each state, the letters of ``care`` that none of its edges takes (false when there are none).

    Up to :data:`~ltlkit.label.MAX_TABLE_APS` propositions (``num_aps``
    given) the letters are found on truth tables.
    """
    if num_aps is not None and num_aps <= MAX_TABLE_APS:
        full = truth_table(care, num_aps)
        out_table = [0] * n
        for s, _, lab in edges:
            out_table[s] |= truth_table(lab, num_aps)
        return [from_truth_table(full & ~t, num_aps) for t in out_table]
    out_label = [Label.false() for _ in range(n)]
    for s, _, lab in edges:
        out_label[s] = out_label[s] | lab
    return [Label.false() if care.implies(out_label[s]) else care & ~out_label[s] for s in range(n)]


def _complete(n: int, edges, accepting: list[bool], care: Label, num_aps: int):
    """Add a rejecting sink so that every letter of ``care`` has a successor (see :func:`_missing`)."""
    sink = n
    extra = [(s, sink, lab) for s, lab in enumerate(_missing(n, edges, care, num_aps)) if not lab.is_false]
    extra.append((sink, sink, care))
    return edges + extra, accepting + [False]


def _as_automaton(aps, n, edges, accepting, name, complement=False) -> Automaton:
    return Automaton(aps=aps, num_states=n, initial=0, num_sets=1, state_based=True, name=name,
                     edges=[(s, d, lab, {0} if accepting[s] != complement else ()) for s, d, lab in edges])


def _normal_acceptance(n: int, edges, accepting: list[bool], care: Label, num_aps: int | None = None
                       ) -> list[bool]:
    """Löding's normal acceptance of a weak deterministic automaton, for minimization.

    Only the verdicts of SCCs with a cycle matter; a state on no cycle may
    take either.  Each SCC gets a colour, sink SCCs first: the least colour
    of its successor SCCs (a state missing some letter of ``care`` has the
    rejecting sink as a successor), lowered by one where its parity (even:
    accepting) disagrees with the SCC's verdict; an SCC without a cycle
    keeps the least colour unchanged.  A state accepts when its colour is
    even (a state misses letters when :func:`_missing` finds some, on truth tables when
    ``num_aps`` is given).  Moore minimization of this normal form gives the minimal weak
    deterministic automaton [2]_; with every transient state rejecting it
    can leave several times more states.

    References
    ----------
    .. [2] C. Löding, "Efficient minimization of deterministic weak
       ω-automata", Information Processing Letters 79(3), 2001.
    """
    comp = strongly_connected(n, [e[0] for e in edges], [e[1] for e in edges]).tolist()
    count = max(comp) + 1  # n >= 1: every automaton has a state
    succ: list[set[int]] = [set() for _ in range(count)]
    cyclic = [False] * count
    for s, d, lab in edges:
        if comp[s] == comp[d]:
            cyclic[comp[s]] = True
        else:
            succ[comp[s]].add(comp[d])
    # colours count down from an even top; only their order and parities are read (and Python's % 2
    # takes negative colours too), so every even top gives the same verdicts
    top = 0
    least = [top] * count
    verdict = [False] * count
    missing = _missing(n, edges, care, num_aps)
    for s in range(n):
        verdict[comp[s]] = accepting[s]
        if not missing[s].is_false:
            least[comp[s]] = top - 1  # the implicit rejecting sink
    # successors first: Kahn's algorithm on the reversed condensation
    pending = [len(x) for x in succ]
    preds: list[list[int]] = [[] for _ in range(count)]
    for c in range(count):
        for d in succ[c]:
            preds[d].append(c)
    ready = deque(c for c in range(count) if pending[c] == 0)
    colour: dict[int, int] = {}  # filled successors first: every SCC's before a predecessor reads it
    while ready:
        c = ready.popleft()
        m = min([least[c]] + [colour[d] for d in succ[c]])
        if cyclic[c] and (m % 2 == 0) != verdict[c]:
            m -= 1
        colour[c] = m
        for p in preds[c]:
            pending[p] -= 1
            if pending[p] == 0:
                ready.append(p)
    return [colour[comp[s]] % 2 == 0 for s in range(n)]


def _signature(out_s, cls, acc) -> tuple:
    # class of each destination on each letter region (canonical: truth tables, or labels)
    by_class: dict[int, object] = {}
    for d, lab in out_s:
        by_class[cls[d]] = by_class[cls[d]] | lab if cls[d] in by_class else lab
    return acc, frozenset(by_class.items())


def _moore(n: int, edges, accepting: list[bool], num_aps: int) -> list[int]:
    """Classes of states that reach the same acceptance statuses on every finite word.

    Signature refinement on the states that can reach a cycle is followed by
    one pass over the other states, successors first: their futures are
    finite trees over already-final classes, so a chain of ``n`` such states
    costs ``n`` signatures rather than ``n`` refinement rounds.  Up to
    :data:`~ltlkit.label.MAX_TABLE_APS` propositions the letters of a
    signature are truth tables, so that equal letter sets always compare equal;
    beyond it labels are compared by their cubes, which may keep apart two
    states with the same future (never join two with different ones), so the
    classes are stable but may be more than the minimum.
    """
    out: list[list[tuple]] = [[] for _ in range(n)]
    preds: list[list[int]] = [[] for _ in range(n)]
    tables = num_aps <= MAX_TABLE_APS
    for s, d, lab in edges:
        out[s].append((d, truth_table(lab, num_aps) if tables else lab))
        preds[d].append(s)
    comp = strongly_connected(n, [e[0] for e in edges], [e[1] for e in edges]).tolist()
    closed = [False] * n  # reachable from a cycle, so closed under successors
    queue = deque(s for s, d, _ in edges if comp[s] == comp[d])
    for s in queue:
        closed[s] = True
    while queue:
        u = queue.popleft()
        for d, _ in out[u]:
            if not closed[d]:
                closed[d] = True
                queue.append(d)
    inside = [s for s in range(n) if closed[s]]
    cls = [-1] * n
    for s in inside:
        cls[s] = int(accepting[s])
    table: dict = {}
    while inside:
        table = {}
        # the class so far is part of the key, so each round refines the last: with labels compared by
        # their cubes (beyond MAX_TABLE_APS) a union's cubes depend on the order of its edges, and without
        # it a round could split one class and merge two others, keeping the count of an unstable partition
        new = {s: table.setdefault((cls[s], _signature(out[s], cls, accepting[s])), len(table)) for s in inside}
        stable = len(table) == len({cls[s] for s in inside})
        for s, c in new.items():
            cls[s] = c
        if stable:
            break
    table = {_signature(out[s], cls, accepting[s]): cls[s] for s in inside}  # in the final ids
    fresh = len(set(table.values()))
    pending = [sum(1 for d, _ in out[s] if not closed[d]) for s in range(n)]
    ready = deque(s for s in range(n) if not closed[s] and pending[s] == 0)
    while ready:
        t = ready.popleft()
        sig = _signature(out[t], cls, accepting[t])
        if sig not in table:
            table[sig] = fresh
            fresh += 1
        cls[t] = table[sig]
        for p in preds[t]:
            if not closed[p]:
                pending[p] -= 1
                if pending[p] == 0:
                    ready.append(p)
    return cls


def minimize_wdba(aut: Automaton, *, negation: Automaton | Callable[[], Automaton] | None,
                  max_states: int | None = None, partition=None,
                  obligation: bool = False) -> Automaton | None:
    """An equivalent minimal weak deterministic Büchi automaton, or None.

    Beyond :data:`~ltlkit.label.MAX_TABLE_APS` propositions its states may
    be more than the minimum (letters are compared by their cubes), never
    fewer.

    Parameters
    ----------
    aut : Automaton
        An automaton for the property.
    negation : Automaton or callable
        An automaton for its complement (e.g. the translation of the negated
        formula); it is used to check that the result is exact.  A callable
        without arguments that returns it is called only when that check is
        reached (not when the powerset is too large or the first half of the
        check already fails).  May be None with ``obligation=True``.
    max_states : int, optional
        Give up when the powerset construction exceeds this many subsets
        (default ``max(64, 8 * aut.num_states)``).
    partition : Partition, optional
        Only letters allowed by this region partition are considered (and
        ``negation`` must use the same partition).
    obligation : bool, optional
        The language is known to be an obligation (``aut`` translates a
        syntactic obligation formula,
        :func:`ltlkit.simplify.is_syntactic_obligation`).  The powerset
        automaton is then exact (the theorem of Dax, Eisinger and Klaedtke,
        ATVA 2007, which Spot's ``minimize_obligation`` relies on too), so
        the check is skipped.

    Returns
    -------
    Automaton or None
        A deterministic, state-based Büchi automaton with the same language,
        or None if the property has no WDBA or the construction is too large.
        ``origins[s]`` is the set of origins of ``aut``'s states in the
        powerset state that represents ``s``'s class (its first member, in
        the powerset's numbering).
    """
    if not isinstance(obligation, bool):
        raise OptionError(f"obligation must be True or False, not {obligation!r}")
    if negation is None and not obligation:
        raise OptionError("minimize_wdba needs the negation's automaton unless obligation=True")
    limit = max_states if max_states is not None else max(64, 8 * aut.num_states)
    care = partition.care() if partition is not None else Label.true()
    built = powerset(aut, max_states=limit, care=care)
    if built is None:
        return None
    subsets, edges = built
    n = len(subsets)
    comp, lasso = _lassos(aut, n, edges)
    accepting, tried = _scc_acceptance(aut, comp, lasso)
    if not obligation:
        # Exactness: L(aut) ⊆ L(candidate) and L(candidate) ∩ L(negation) = ∅.  Sample words of
        # the candidate refute most inexact candidates first, before the complement is built; the
        # negation is translated last, when the cheaper tests have passed
        if _refuted(aut, lasso, accepting, tried):
            return None
        full_edges, full_acc = _complete(n, edges, accepting, care, len(aut.aps))
        complement = _as_automaton(aut.aps, n + 1, full_edges, full_acc, aut.name, complement=True)
        candidate = _as_automaton(aut.aps, n, edges, accepting, aut.name)
        if _meet(aut, complement) or _meet(candidate, negation() if callable(negation) else negation):
            return None
    # the powerset numbers the initial subset 0
    return _quotient(aut, n, edges, _normal_acceptance(n, edges, accepting, care, len(aut.aps)), subsets, 0)


def _meet(left: Automaton, right: Automaton) -> bool:
    """Whether the languages of ``left`` and ``right`` intersect.

    The emptiness check of their :func:`~ltlkit.product.product`, explored
    on the fly without building the product's labels: up to
    :data:`~ltlkit.label.MAX_TABLE_APS` propositions two labels meet when
    their truth tables do.
    """
    aps = tuple(dict.fromkeys(left.aps + right.aps))
    pos = {a: i for i, a in enumerate(aps)}
    n = len(aps)
    tables = n <= MAX_TABLE_APS

    def moves(aut: Automaton, shift: int) -> list[list[tuple]]:
        mapping = [pos[a] for a in aut.aps]
        same = mapping == list(range(len(mapping)))
        marks = {m: sum(1 << (k + shift) for k in m) for m in {e.marks for e in aut.edges}}  # bit masks
        labels = {}
        for e in aut.edges:
            if e.label not in labels:
                lab = e.label if same else e.label.remap(mapping)
                labels[e.label] = truth_table(lab, n) if tables else lab
        return [[(labels[e.label], marks[e.marks], e.dst) for e in aut.out(s)] for s in range(aut.num_states)]

    lout, rout = moves(left, 0), moves(right, left.num_sets)

    def successors(node):
        p, q = node
        for l1, m1, d1 in lout[p]:
            for l2, m2, d2 in rout[q]:
                if (l1 & l2) if tables else not (l1 & l2).is_false:
                    yield (d1, d2), m1 | m2, None

    return accepting_lasso([(left.initial, right.initial)], successors,
                           left.num_sets + right.num_sets) is not None


def _quotient(aut: Automaton, n: int, edges, accepting: list[bool], subsets: list[frozenset],
              initial: int) -> Automaton:
    """Merge the states of a deterministic automaton (initial state ``initial``) that no finite word
    tells apart."""
    classes = _moore(n, edges, accepting, len(aut.aps))
    k = max(classes) + 1
    rep_edges = {}
    for s, d, lab in edges:
        key = (classes[s], classes[d])
        rep_edges[key] = rep_edges[key] | lab if key in rep_edges else lab
    acc = [False] * k
    for s in range(n):
        acc[classes[s]] = accepting[s]
    init = classes[initial]
    order = [init] + [c for c in range(k) if c != init]  # initial state first
    num = {c: i for i, c in enumerate(order)}
    member = {}
    for s in range(n):
        member.setdefault(classes[s], subsets[s])
    origins = [frozenset(aut.origins[q] for q in member[c]) if aut.origins else member[c] for c in order]
    return Automaton(aps=aut.aps, num_states=k, initial=0, num_sets=1, state_based=True, name=aut.name,
                     origins=origins,
                     edges=[(num[s], num[d], lab, {0} if acc[s] else ()) for (s, d), lab in rep_edges.items()])


def minimize_weak_deterministic(aut: Automaton) -> Automaton | None:
    """Minimize a weak deterministic state-based Büchi automaton, or return None.

    When ``aut`` is deterministic, state-based, with one acceptance set, and
    weak (in every SCC with a cycle, all states are accepting or none is), it
    is its own powerset automaton with the acceptance the powerset
    construction would give each SCC, so merging the states that no finite
    word tells apart yields the minimal weak deterministic automaton of
    :func:`minimize_wdba` without the complement that proves it exact
    (beyond :data:`~ltlkit.label.MAX_TABLE_APS` propositions, an equivalent
    deterministic one that may have more states: see ``_moore``).

    Parameters
    ----------
    aut : Automaton

    Returns
    -------
    Automaton or None
        As :func:`minimize_wdba` returns (``origins[s]`` is a frozenset of
        the origin of the class's first member), or None when ``aut`` is not a weak deterministic automaton.

    Examples
    --------
    >>> from ltlkit import translate
    >>> from ltlkit.wdba import minimize_weak_deterministic
    >>> minimize_weak_deterministic(translate("F(a & F b)")).num_states
    3
    >>> minimize_weak_deterministic(translate("G F a")) is None  # not weak
    True
    """
    if not (aut.state_based and aut.num_sets == 1 and aut.is_deterministic()):
        return None
    n = aut.num_states
    accepting = [bool(aut.state_marks(s)) for s in range(n)]
    comp = strongly_connected(n, [e.src for e in aut.edges], [e.dst for e in aut.edges]).tolist()
    status: dict[int, bool] = {}
    for e in aut.edges:  # every state of a cyclic SCC is the source of one of its internal edges
        if comp[e.src] == comp[e.dst]:
            c = comp[e.src]
            if status.setdefault(c, accepting[e.src]) != accepting[e.src]:
                return None
    # states on no cycle: their acceptance does not matter; take Löding's normal form
    edges = [(e.src, e.dst, e.label) for e in aut.edges]
    accepting = _normal_acceptance(n, edges, [status.get(comp[s], False) for s in range(n)], Label.true(),
                                   len(aut.aps))
    return _quotient(aut, n, edges, accepting, [frozenset([s]) for s in range(n)], aut.initial)
