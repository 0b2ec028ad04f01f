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

from typing import Literal, get_args

from . import hoa
from .automaton import Automaton
from .degeneralize import degeneralize
from .errors import BackendUnavailable, OptionError
from .formula import Formula
from .ltl2tgba import ltl_to_tgba
from .parser import parse
from .postprocess import trim

__all__ = ["translate", "Backend", "AcceptanceKind"]

Backend = Literal["native", "spot"]
AcceptanceKind = Literal["buchi", "generalized"]


def check_choice(name: str, value, options) -> None:
    """Raise :class:`OptionError` unless ``value`` is one of ``options``."""
    if value not in options:
        raise OptionError(f"unknown {name} {value!r}; choose one of "
                          + ", ".join(repr(o) for o in options))


def translate(formula: Formula | str, *, backend: Backend = "native",
              acceptance: AcceptanceKind = "buchi") -> Automaton:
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

    Returns
    -------
    Automaton
        Named after the formula.  Native automata keep provenance in
        ``origins`` (the formula each state stands for, with the
        degeneralization level for Büchi automata).

    Raises
    ------
    ParseError
        If the text is not a formula.
    OptionError
        For an unknown backend or acceptance.
    BackendUnavailable
        If the Spot backend is asked for but Spot is not installed.
    """
    check_choice("backend", backend, get_args(Backend))
    check_choice("acceptance", acceptance, get_args(AcceptanceKind))
    f = parse(formula)
    if backend == "spot":
        return _spot_translate(f, acceptance)
    aut = trim(ltl_to_tgba(f))
    if acceptance == "buchi":
        ba = degeneralize(aut)
        origins = [(aut.origins[q], level) for q, level in ba.origins] if ba.origins else None
        aut = trim(Automaton(aps=ba.aps, num_states=ba.num_states, initial=ba.initial, edges=ba.edges,
                             num_sets=ba.num_sets, state_based=True, origins=origins, name=ba.name))
    return aut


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
