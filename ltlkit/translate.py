"""``translate()``: LTL to Büchi automata, with interchangeable backends.

Examples
--------
>>> from ltlkit import translate
>>> aut = translate("G(a -> F b)")
>>> aut.num_sets, aut.state_based
(1, True)
>>> translate("G F a & G F b", acceptance="generalized").num_sets
2
>>> translate("F a", backend="dreams")
Traceback (most recent call last):
...
ltlkit.errors.OptionError: unknown backend 'dreams'; choose one of 'native', 'spot'
"""

from __future__ import annotations

import itertools
from typing import Collection, Literal, Sequence, get_args

from . import hoa
from .automaton import Automaton
from .degeneralize import degeneralize, single_mark
from .errors import BackendUnavailable, OptionError
from .formula import Formula
from .containment import simplify_by_containment
from .ltl2tgba import ltl_to_tgba, natural_aps
from .parser import parse
from .postprocess import trim
from .simplify import is_syntactic_obligation, simplify
from .formula import nnf
from .simulation import reduce_by_simulation
from .wdba import minimize_wdba, minimize_weak_deterministic
from .postprocess import simplify_acceptance
from .partition import Partition
from .sccreduce import merge_transient, reduce_marks_per_scc
from . import formula as fm

__all__ = ["translate", "Backend", "AcceptanceKind", "Level"]

Backend = Literal["native", "spot"]
AcceptanceKind = Literal["buchi", "generalized"]
Level = Literal["low", "medium", "high"]


def check_choice(name: str, value, options) -> None:
    """Raise :class:`OptionError` unless ``value`` is one of ``options``."""
    if value not in options:
        raise OptionError(f"unknown {name} {value!r}; choose one of "
                          + ", ".join(repr(o) for o in options))


def translate(formula: Formula | str, *, backend: Backend = "native",
              acceptance: AcceptanceKind = "buchi", level: Level = "high",
              exclusive: Sequence[Collection[str]] = (), exhaustive: bool = False) -> Automaton:
    """Translate an LTL formula into an ω-automaton with the same language.

    Parameters
    ----------
    formula : Formula or str
        The formula; text is read with :func:`ltlkit.parse`.
    backend : {"native", "spot"}
        ``"native"`` is ltlkit's own translator (:mod:`ltlkit.ltl2tgba`);
        ``"spot"`` calls Spot (``pip install ltlkit[spot]``) and converts its
        result through HOA.
    acceptance : {"buchi", "generalized"}
        ``"buchi"``: state-based Büchi (one acceptance set, on states).
        ``"generalized"``: transition-based generalized Büchi.
    level : {"low", "medium", "high"}
        Effort of the native translator.  ``"low"``: the plain tableau,
        trimmed.  ``"medium"``: formula simplification (:mod:`ltlkit.simplify`)
        before translation and on every state.  ``"high"``: also
        simulation-based reduction (:mod:`ltlkit.simulation`) before and
        after degeneralization with several acceptance-set orders, a minimal
        weak deterministic automaton when the property is an obligation
        (:mod:`ltlkit.wdba`; tried for syntactic obligations and for small
        automata) and no larger (at equal size the deterministic one), and
        for generalized acceptance the smallest of these automata.
    exclusive : sequence of sets of str
        Region partitions: at most one proposition of each group holds at any
        instant (workspace regions, say).  The translator drops letters that
        break this, so the automaton is only meaningful on such words; its
        labels are canonical modulo the partition.  Group members that the
        formula does not mention are added to the automaton's propositions.
    exhaustive : bool
        With ``exclusive``: exactly one proposition of each group holds.

    Returns
    -------
    Automaton
        Named after the formula.  Native automata keep provenance in
        ``origins``: the formula each state stands for; for Büchi automata
        the pair (formula, degeneralization level), or, when the result is a
        minimized weak deterministic automaton, the frozenset of the origins
        of one member of its class: formulas when it is built from the
        TGBA's powerset, (formula, level) pairs when the Büchi automaton was
        already weak and deterministic and is minimized directly.

    Raises
    ------
    ParseError
        If the text is not a formula.
    OptionError
        For an unknown backend or acceptance.
    BackendUnavailable
        If the Spot backend is asked for but Spot is not installed.

    Examples
    --------
    >>> aut = translate("G F a")
    >>> aut.num_states, aut.state_based, aut.num_sets
    (2, True, 1)
    >>> translate("a U b", acceptance="generalized").state_based
    False
    """
    check_choice("backend", backend, get_args(Backend))
    check_choice("acceptance", acceptance, get_args(AcceptanceKind))
    check_choice("level", level, get_args(Level))
    groups = _check_groups(exclusive, exhaustive)
    f = parse(formula)
    if backend == "spot":
        if groups:
            raise OptionError("region partitions (exclusive=) are only supported by the native backend")
        return _spot_translate(f, acceptance)
    normal = nnf(f) if level == "high" else None  # for the containment rules and the obligation test
    tgba = trim(ltl_to_tgba(simplify_by_containment(normal) if level == "high" else f,
                            simplify=None if level == "low" else simplify,
                            aps=natural_aps(f.aps | {a for g in groups for a in g}),
                            exclusive=groups, exhaustive=exhaustive))
    if tgba.name != str(f):
        tgba = _renamed(tgba, str(f))
    part = Partition(tgba.aps, groups, exhaustive=exhaustive) if groups else None
    if level == "medium":  # at high, reduce_marks_per_scc drops these sets too, SCC by SCC
        tgba = simplify_acceptance(tgba)
    if level == "high":  # marks off transient edges first: they would keep states apart
        tgba = reduce_marks_per_scc(reduce_by_simulation(reduce_marks_per_scc(tgba), partition=part))
    if acceptance == "generalized" and level != "high":
        return tgba
    ba = _buchi(tgba, tries=6 if level == "high" else 1, partition=part)
    weak = minimize_weak_deterministic(ba) if level == "high" else None
    if weak is not None:  # already a weak deterministic automaton: minimize it directly (a quotient
        ba = weak  # of ba's states, so never larger)
    elif level == "high" and ((obligation := is_syntactic_obligation(normal)) or tgba.num_edges <= 64):
        def negation():
            # the plain tableau costs about half the simplified one and only serves the exactness
            # check, whose verdict does not depend on the negation's size; when it grows beyond
            # the bound, the simplified translation is used instead
            plain = ltl_to_tgba(fm.Not(f), aps=tgba.aps, exclusive=groups, exhaustive=exhaustive,
                                max_states=max(0, NEGATION_STATES + 4 * tgba.num_states))
            if plain is not None:
                return trim(plain)
            return translate(fm.Not(f), acceptance="generalized", level="medium", exclusive=groups,
                             exhaustive=exhaustive)
        # the negation is translated only when the check needs it; a syntactic obligation needs none
        wdba = minimize_wdba(tgba, negation=None if obligation else negation, partition=part,
                             obligation=obligation)
        if wdba is not None and wdba.num_states <= ba.num_states:
            ba = wdba
    if level == "high":
        ba = merge_transient(ba)
    if acceptance == "generalized" and tgba.num_states <= ba.num_states:
        return tgba
    return ba


#: The plain tableau of the negation, for the WDBA exactness check, is given up beyond this many
#: states plus four per state of the formula's automaton (and the simplified one built instead).
NEGATION_STATES = 16


def _check_groups(exclusive, exhaustive) -> tuple:
    if not isinstance(exhaustive, bool):
        raise OptionError(f"exhaustive must be True or False, not {exhaustive!r}")
    if isinstance(exclusive, (str, bytes)) or not hasattr(exclusive, "__iter__"):
        raise OptionError("exclusive must be a sequence of groups of proposition names, "
                          "such as [{'A', 'B', 'C'}]")
    groups = []
    for g in exclusive:
        if isinstance(g, (str, bytes)) or not hasattr(g, "__iter__"):
            raise OptionError(f"each exclusive group must be a collection of names, not {g!r}")
        members = tuple(g)
        if not members or not all(isinstance(a, str) and a for a in members):
            raise OptionError(f"exclusive group {g!r} must hold non-empty proposition names")
        members = tuple(sorted(set(members)))
        groups.append(members)
    if exhaustive and not groups:
        raise OptionError("exhaustive=True needs exclusive groups")
    return tuple(groups)


def _renamed(aut: Automaton, name: str) -> Automaton:
    """``aut`` named ``name`` (the formula as given, not as simplified)."""
    return aut._replaced(name=name)


def _with_levels(tgba: Automaton, ba: Automaton) -> Automaton:
    """Trimmed ``ba``, a degeneralization of ``tgba``, with origins (formula, level)."""
    if ba is not tgba:
        ba = ba._with_origins([(tgba.origins[q], lvl) for q, lvl in ba.origins])
    return trim(ba)


def _buchi(tgba: Automaton, *, tries: int, partition=None) -> Automaton:
    """The smallest degeneralization over up to ``tries`` acceptance-set orders.

    With more than one try, the two smallest candidates (by states, then edges) are reduced by
    simulation, the costly step, and the smaller result is returned.
    """
    k = tgba.num_sets
    orders = list(itertools.islice(itertools.permutations(range(k)), tries)) if k <= 3 else \
        [tuple(range(k)), tuple(reversed(range(k)))][:tries]
    candidates = []
    one = single_mark(tgba) if k > 1 else None
    if one is not None:
        candidates.append(_with_levels(tgba, degeneralize(one)))
    for order in orders:
        candidates.append(_with_levels(tgba, degeneralize(tgba, order=order)))
    candidates.sort(key=lambda a: (a.num_states, a.num_edges))
    if tries == 1:
        return candidates[0]
    # simulation is the costly step: reduce the two smallest only
    return min((reduce_by_simulation(a, partition=partition) for a in candidates[:2]),
               key=lambda a: a.num_states)


def _spot_translate(f: Formula, acceptance: str) -> Automaton:
    spot = import_spot()
    sf = spot.formula(str(f))
    if acceptance == "buchi":
        aut = spot.translate(sf, "BA", "sbacc")
    else:
        aut = spot.translate(sf, "TGBA")
    result = hoa.loads(aut.to_str("hoa"))
    return result


def import_spot():
    """Import Spot's Python bindings, or explain how to install them."""
    try:
        import spot
    except ImportError:
        raise BackendUnavailable("the 'spot' backend needs Spot's Python bindings: "
                                 "pip install ltlkit[spot]") from None
    return spot
