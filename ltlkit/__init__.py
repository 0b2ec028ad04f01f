"""ltlkit: linear temporal logic for robot planning.

Write a mission in LTL, translate it to a Büchi automaton, plan on the
product with a transition system, and verify what the robot did.

The names below load their modules on first use (PEP 562), so that
``import ltlkit.control`` or ``import ltlkit.geometry`` loads neither the
parser (lark) nor the translator.

>>> import ltlkit
>>> aut = ltlkit.translate("G F a")
>>> ltlkit.accepts(aut, ltlkit.Lasso([], [{"a"}, set()]))
True
"""

from __future__ import annotations

import importlib
import sys
import types

__version__ = "0.1.0"

# public name -> (module, attribute); attribute None means the module itself
_EXPORTS: dict[str, tuple[str, str | None]] = {
    # formulas
    "Formula": ("formula", "Formula"), "nnf": ("formula", "nnf"), "to_spin": ("formula", "to_spin"),
    "parse": ("parser", "parse"),
    # semantics and monitoring
    "Lasso": ("lasso", "Lasso"), "holds": ("semantics", "holds"), "holds_finite": ("semantics", "holds_finite"),
    "check_finite": ("monitor", "check_finite"), "Monitor": ("monitor", "Monitor"),
    # automata and algorithms
    "Automaton": ("automaton", "Automaton"), "Edge": ("automaton", "Edge"), "Label": ("label", "Label"),
    "letter_mask": ("automaton", "letter_mask"), "translate": ("translate", "translate"),
    "degeneralize": ("degeneralize", "degeneralize"), "RunStep": ("emptiness", "RunStep"),
    "accepts": ("emptiness", "accepts"), "accepting_run": ("emptiness", "accepting_run"),
    "accepting_word": ("emptiness", "accepting_word"), "is_empty": ("emptiness", "is_empty"),
    # products and plans on abstract systems
    "product": ("product", "product"), "SystemProduct": ("product", "SystemProduct"),
    "IndexedSystem": ("system", "IndexedSystem"), "LabelledSystem": ("system", "LabelledSystem"),
    "optimal_lasso": ("optimal", "optimal_lasso"), "OptimalLasso": ("optimal", "OptimalLasso"),
    # I/O and strategies (hypothesis is optional: loaded only when asked for)
    "hoa": ("hoa", None), "dot": ("dot", None), "strategies": ("strategies", None),
    # errors
    "LtlkitError": ("errors", "LtlkitError"), "ParseError": ("errors", "ParseError"),
    "HOAError": ("errors", "HOAError"), "TraceError": ("errors", "TraceError"),
    "ScenarioError": ("errors", "ScenarioError"), "GeometryError": ("errors", "GeometryError"),
    "NoAcceptingRun": ("errors", "NoAcceptingRun"), "BackendUnavailable": ("errors", "BackendUnavailable"),
    "OptionError": ("errors", "OptionError"),
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    try:
        module, attr = _EXPORTS[name]
    except KeyError:
        raise AttributeError(f"module 'ltlkit' has no attribute {name!r}") from None
    mod = importlib.import_module(f".{module}", __name__)
    value = mod if attr is None else getattr(mod, attr)
    globals()[name] = value  # later look-ups skip __getattr__
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


class _Package(types.ModuleType):
    """Keeps ``ltlkit.translate`` and ``ltlkit.product`` the functions once their modules are imported.

    Importing a submodule binds it as an attribute of the package; the
    functions named like their modules would be shadowed by the modules.
    """

    def __setattr__(self, name, value):
        if isinstance(value, types.ModuleType) and _EXPORTS.get(name, (None, None))[1] == name:
            return
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package
