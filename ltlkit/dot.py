"""Write automata in Graphviz DOT.

Examples
--------
>>> from ltlkit import translate
>>> from ltlkit.dot import dumps
>>> print(dumps(translate("F a")).splitlines()[0])
digraph "Fa" {
"""

from __future__ import annotations

from typing import IO

from .automaton import Automaton

__all__ = ["dumps", "dump"]


def _esc(s: str) -> str:
    return s.replace("\\", "\\\\").replace('"', '\\"')


def dumps(aut: Automaton) -> str:
    """The DOT text of ``aut``: accepting states (state-based) are double circles (``peripheries=2``).

    Parameters
    ----------
    aut : Automaton

    Returns
    -------
    str

    Examples
    --------
    >>> from ltlkit import translate
    >>> "peripheries=2" in dumps(translate("G F a"))
    True
    """
    lines = [f'digraph "{_esc(aut.name or "automaton")}" {{', "  rankdir=LR", "  node [shape=circle]",
             '  I [label="", style=invis, width=0]', f"  I -> {aut.initial}"]
    for s in range(aut.num_states):
        extra = ", peripheries=2" if aut.state_based and aut.state_marks(s) else ""
        lines.append(f'  {s} [label="{s}"{extra}]')
    for e in aut.edges:
        text = _esc(e.label.to_text(aut.aps))
        if e.marks and not aut.state_based:
            text += "\\n{" + ",".join(map(str, sorted(e.marks))) + "}"
        lines.append(f'  {e.src} -> {e.dst} [label="{text}"]')
    lines.append("}")
    return "\n".join(lines) + "\n"


def dump(aut: Automaton, stream: IO[str]) -> None:
    """Write the DOT text of ``aut`` to ``stream``.

    Parameters
    ----------
    aut : Automaton
    stream : text stream

    Returns
    -------
    None

    Examples
    --------
    >>> import io
    >>> from ltlkit import translate
    >>> buf = io.StringIO(); dump(translate("a"), buf); buf.getvalue().rstrip().endswith("}")
    True
    """
    stream.write(dumps(aut))
