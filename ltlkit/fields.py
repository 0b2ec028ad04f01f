"""Dataclass fields that carry their description and unit.

The scenario sections and the models they reuse (``RSSModel``,
``RHCSettings``) declare their fields with :func:`described`, so the
scenario format reference in the documentation is generated from the
schema itself and a test fails when a field has no description.

The class decorator :func:`documented` writes the numpydoc ``Parameters``
section of such a dataclass from the same metadata, so the descriptions are
written once.

Examples
--------
>>> from dataclasses import dataclass, fields
>>> from ltlkit.fields import described, description, documented, unit
>>> @documented
... @dataclass(frozen=True)
... class Robot:
...     "A robot."
...     max_speed: float = described("Top forward speed.", default=0.3, unit="m/s")
>>> f = fields(Robot)[0]
>>> description(f), unit(f), Robot().max_speed
('Top forward speed.', 'm/s', 0.3)
>>> print(Robot.__doc__)
A robot.
<BLANKLINE>
Parameters
----------
max_speed : float, default 0.3
    Top forward speed. In m/s.
<BLANKLINE>
"""

from __future__ import annotations

import dataclasses
import inspect
import types
import typing
from typing import Any, Literal, Union

from .errors import OptionError

__all__ = ["described", "description", "unit", "documented"]


def described(text: str, *, default: Any = dataclasses.MISSING, unit: str | None = None) -> Any:
    """A dataclass field with a description and an optional unit in its metadata.

    Parameters
    ----------
    text : str
        What the field means, one or two sentences.
    default : object, optional
        The default value; omit it for a required field.  Defaults must be
        immutable (numbers, strings, tuples, frozen dataclasses).
    unit : str, optional
        The unit of the value (``"m"``, ``"s"``, ``"rad/s"``), if it has one.

    Returns
    -------
    dataclasses.Field
        The field, to assign in the class body.
    """
    return dataclasses.field(default=default, metadata={"description": text, "unit": unit})


def description(f: dataclasses.Field) -> str | None:
    """The description of a field declared with :func:`described` (None otherwise).

    Parameters
    ----------
    f : dataclasses.Field
        A field, from :func:`dataclasses.fields`.

    Returns
    -------
    str or None
        The description.
    """
    return f.metadata.get("description")


def unit(f: dataclasses.Field) -> str | None:
    """The unit of a field declared with :func:`described` (None when it has none).

    Parameters
    ----------
    f : dataclasses.Field
        A field, from :func:`dataclasses.fields`.

    Returns
    -------
    str or None
        The unit.
    """
    return f.metadata.get("unit")


def _type_name(tp) -> str:
    origin = typing.get_origin(tp)
    args = typing.get_args(tp)
    if origin in (Union, types.UnionType):
        rest = [a for a in args if a is not type(None)]
        return " or ".join(_type_name(a) for a in rest) + (" or None" if len(rest) < len(args) else "")
    if origin is Literal:
        return "{" + ", ".join(repr(a).replace("'", '"') for a in args) + "}"
    if origin in (tuple, list):
        return "tuple"
    return getattr(tp, "__name__", str(tp))


def documented(cls):
    """Append a numpydoc ``Parameters`` section, built from the fields' metadata, to a dataclass's docstring.

    Parameters
    ----------
    cls : type
        A dataclass whose fields were declared with :func:`described`.

    Returns
    -------
    type
        The same class, its ``__doc__`` extended.

    Raises
    ------
    ltlkit.OptionError
        If ``cls`` is not a dataclass, or a field has no description.
    """
    if not dataclasses.is_dataclass(cls):
        raise OptionError(f"{cls.__name__} is not a dataclass")
    hints = typing.get_type_hints(cls)
    lines = ["", "Parameters", "----------"]
    for f in dataclasses.fields(cls):
        text = description(f)
        if not text:
            raise OptionError(f"{cls.__name__}.{f.name} has no description; declare it with described()")
        head = f"{f.name} : {_type_name(hints[f.name])}"
        if f.default is not dataclasses.MISSING and not dataclasses.is_dataclass(f.default):
            head += f", default {f.default!r}"
        lines += [head, "    " + text + (f" In {unit(f)}." if unit(f) else "")]
    cls.__doc__ = inspect.cleandoc(cls.__doc__ or "") + "\n" + "\n".join(lines) + "\n"
    return cls
