"""Dataclass fields that carry their description and unit.

The scenario sections and the models they reuse (``RSSModel``,
``RHCSettings``) declare their fields with :func:`described`, so the
scenario format reference in the documentation is generated from the
schema itself and a test fails when a field has no description.

Examples
--------
>>> from dataclasses import dataclass, fields
>>> from ltlkit.fields import described, description, unit
>>> @dataclass(frozen=True)
... class Robot:
...     max_speed: float = described("Top forward speed.", default=0.3, unit="m/s")
>>> f = fields(Robot)[0]
>>> description(f), unit(f), Robot().max_speed
('Top forward speed.', 'm/s', 0.3)
"""

from __future__ import annotations

import dataclasses
from typing import Any

__all__ = ["described", "description", "unit"]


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
