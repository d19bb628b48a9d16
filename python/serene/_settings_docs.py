"""The keyword settings' part of the tasks' and algorithms' docstrings, made from
their entries in the compiled core (``_core.settings_reference()``), the entries
the binaries' flags, config.json and docs/cli.md are made from too."""
from typing import Any, Dict, List

from serene import _core

REFERENCE: Dict[str, Any] = _core.settings_reference()

PYTHON_TYPES = {"whole number": "int", "number": "float", "name": "str", "path": "str"}


def describe(entry: Dict[str, Any]) -> str:
    """One setting: ``chunk_size (int, >= 3, default 1000; K): help``."""
    kind = PYTHON_TYPES[entry["kind"]]
    if entry["choices"]:
        kind += " in " + ", ".join(repr(choice) for choice in entry["choices"])
    elif entry["range"]:
        kind += ", " + entry["range"]
    symbol = "; " + entry["symbol"] if entry["symbol"] else ""
    return "%s (%s, default %s%s): %s" % (entry["keyword"], kind, entry["default"] or "none", symbol, entry["help"])


def settings_doc(title: str, entries: List[Dict[str, Any]]) -> str:
    if not entries:
        return ""
    return "\n\n%s (the binary's flags, docs/cli.md):\n\n" % title + "\n".join("- " + describe(e) for e in entries)


def document(cls: type, title: str, entries: List[Dict[str, Any]]) -> None:
    cls.__doc__ = (cls.__doc__ or "") + settings_doc(title, entries)
