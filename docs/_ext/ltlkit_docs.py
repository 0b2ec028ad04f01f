"""Sphinx directives that generate ltlkit's references from the code itself.

``.. ltlkit-scenario-reference::`` walks the scenario dataclasses
(:class:`ltlkit.planning.scenario.Scenario` and the sections it holds) and
writes one table per TOML section: every key, its type, default, unit and
description (from the fields' metadata, see :mod:`ltlkit.fields`).

``.. ltlkit-cli-reference::`` walks the ``argparse`` parser of ``ltlkit``
and writes each subcommand's usage, arguments, choices and defaults.
"""

from __future__ import annotations

import argparse
import dataclasses
import types
from typing import Any, Literal, Union, get_args, get_origin, get_type_hints

from docutils import nodes
from docutils.statemachine import StringList
from sphinx.util.docutils import SphinxDirective

EXAMPLE_ORDER = ["first_mission", "verify_trajectory", "online_monitor", "building_graph", "warehouse_grid",
                 "roadmap_dubins", "property_testing", "robustness", "least_violating", "paper_case1",
                 "dask_monte_carlo"]


class ExampleOrder:
    """sphinx-gallery sort key: the learning order above, then the rest by name."""

    def __init__(self, src_dir):
        self.src_dir = src_dir

    def __call__(self, filename: str):
        stem = filename.rsplit(".", 1)[0]
        return (EXAMPLE_ORDER.index(stem) if stem in EXAMPLE_ORDER else len(EXAMPLE_ORDER), stem)

    def __repr__(self):  # sphinx-gallery hashes the configuration by repr
        return "ExampleOrder"


# --- the scenario schema ---------------------------------------------------------------------------

def _strip_optional(tp):
    if get_origin(tp) in (Union, types.UnionType):
        args = [a for a in get_args(tp) if a is not type(None)]
        if len(args) == 1:
            return args[0], True
    return tp, False


def type_text(tp) -> str:
    """A reader's name for a schema type: ``number``, ``list of [x, y]``, ``"grid" or "roadmap"``."""
    tp, _ = _strip_optional(tp)
    origin = get_origin(tp)
    if origin is Literal:
        return " or ".join(f'``{a!r}``'.replace("'", '"') for a in get_args(tp))
    if origin in (tuple, list):
        (item, *_) = get_args(tp) or (Any,)
        inner, _ = _strip_optional(item)
        if get_origin(inner) in (tuple, list):
            return "list of lists of numbers"
        if dataclasses.is_dataclass(inner):
            return "list of tables"
        return {float: "list of numbers", str: "list of strings", int: "list of integers"}.get(inner, "list")
    if dataclasses.is_dataclass(tp):
        return "table"
    return {float: "number", int: "integer", str: "string", bool: "boolean"}.get(tp, str(tp))


def default_text(f: dataclasses.Field) -> str:
    """The default in TOML spelling, ``required``, or ``unset`` for None."""
    if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
        return "required"
    value = f.default if f.default is not dataclasses.MISSING else f.default_factory()
    if value is None:
        return "unset"
    if dataclasses.is_dataclass(value):
        return "(its defaults)"
    if isinstance(value, bool):
        return f"``{str(value).lower()}``"
    if isinstance(value, str):
        return f'``"{value}"``'
    if isinstance(value, tuple):
        return "``[" + ", ".join(repr(v).replace("'", '"') for v in value) + "]``"
    return f"``{value!r}``"


def sections(cls=None, prefix: str = "", array: bool = False):
    """``(heading, dataclass, fields)`` for every TOML table of the schema, depth first."""
    if cls is None:
        from ltlkit.planning.scenario import Scenario

        cls = Scenario
    hints = get_type_hints(cls)
    keys = [f for f in dataclasses.fields(cls) if not (cls.__name__ == "Scenario" and f.name == "path")]
    heading = "top level" if not prefix else (f"[[{prefix}]]" if array else f"[{prefix}]")
    out = [(heading, cls, keys, hints)]
    for f in keys:
        tp, _ = _strip_optional(hints[f.name])
        sub = f"{prefix}.{f.name}" if prefix else f.name
        if dataclasses.is_dataclass(tp):
            out += sections(tp, sub)
        elif get_origin(tp) in (tuple, list) and get_args(tp) and dataclasses.is_dataclass(get_args(tp)[0]):
            out += sections(get_args(tp)[0], sub, array=True)
    return out


def scenario_reference_rst() -> list[str]:
    from ltlkit.fields import description, unit

    lines = []
    seen = {}
    for heading, cls, fields, hints in sections():
        if heading == "top level":
            continue
        lines += [heading, "-" * len(heading), ""]
        doc = (cls.__doc__ or "").strip().split("\n\n")[0].replace("\n", " ")
        if cls in seen:
            lines += [f"The same keys as ``{seen[cls]}``.", ""]
        elif doc and not doc.startswith(cls.__name__ + "("):
            lines += [doc, ""]
        seen.setdefault(cls, heading)
        lines += [".. list-table::", "   :header-rows: 1", "   :widths: 18 16 14 10 42", "",
                  "   * - key", "     - type", "     - default", "     - unit", "     - description"]
        for f in fields:
            lines += [f"   * - ``{f.name}``", f"     - {type_text(hints[f.name])}", f"     - {default_text(f)}",
                      f"     - {unit(f) or ''}", f"     - {description(f) or ''}"]
        lines.append("")
    return lines


# --- the command line ------------------------------------------------------------------------------

def _parser() -> argparse.ArgumentParser:
    from ltlkit import cli

    for name in ("build_parser", "_build_parser", "parser"):
        build = getattr(cli, name, None)
        if callable(build):
            return build()
    raise RuntimeError("ltlkit.cli has no parser builder (build_parser or _build_parser)")


def _escape(text: str) -> str:
    return text.replace("\\", "\\\\").replace("*", "\\*").replace("`", "\\`").replace("|", "\\|")


def _argument_rows(parser: argparse.ArgumentParser) -> list[str]:
    rows = []
    for a in parser._actions:
        if isinstance(a, (argparse._HelpAction, argparse._SubParsersAction)):
            continue
        if a.option_strings:
            name = ", ".join(a.option_strings)
            if a.nargs != 0:
                name += " " + (a.metavar or a.dest.upper())
        else:
            name = a.metavar or a.dest
            if a.nargs in ("*", "+"):
                name += " ..."
        notes = []
        if a.choices:
            notes.append("one of " + ", ".join(f"``{c}``" for c in a.choices))
        if a.default not in (None, False, argparse.SUPPRESS) and a.nargs != 0:
            notes.append(f"default ``{a.default}``")
        if a.required and a.option_strings:
            notes.append("required")
        help_text = _escape(a.help or "")
        text = "; ".join(filter(None, [help_text] + notes)) or "(no description)"
        rows += [f"   * - ``{name}``", f"     - {text}"]
    return rows


def cli_reference_rst() -> list[str]:
    p = _parser()
    lines = [_escape(p.description or ""), "", ".. code-block:: text", "",
             "   " + p.format_usage().strip(), ""]
    sub = next(a for a in p._actions if isinstance(a, argparse._SubParsersAction))
    helps = {c.dest: c.help for c in sub._choices_actions}
    for name, sp in sub.choices.items():
        title = f"ltlkit {name}"
        lines += [title, "-" * len(title), "", _escape(helps.get(name) or ""), "", ".. code-block:: text", ""]
        lines += ["   " + line for line in sp.format_usage().strip().splitlines()] + [""]
        rows = _argument_rows(sp)
        if rows:
            lines += [".. list-table::", "   :header-rows: 1", "   :widths: 30 70", "",
                      "   * - argument", "     - meaning"] + rows + [""]
    return lines


def _directive(generate):
    """A directive without arguments whose body is the reStructuredText that ``generate()`` returns."""

    class Generated(SphinxDirective):
        has_content = False

        def run(self):
            node = nodes.section()
            node.document = self.state.document
            self.state.nested_parse(StringList(generate(), source=generate.__name__), self.content_offset, node,
                                    match_titles=True)
            return node.children

    return Generated


def setup(app):
    app.add_directive("ltlkit-scenario-reference", _directive(scenario_reference_rst))
    app.add_directive("ltlkit-cli-reference", _directive(cli_reference_rst))
    return {"parallel_read_safe": True, "parallel_write_safe": True}
