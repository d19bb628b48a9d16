#!/usr/bin/env python3
"""Writes, from the settings' entries of the compiled core (each plug-in's one
definition of its settings, algorithms/bindings/setting.hpp), the two files that
describe them outside the code: the stubs of serene._core
(python/serene/_core.pyi, the keyword settings as TypedDicts) and docs/cli.md's
settings tables. With --check, writes nothing and exits 1 if either file is not
what the entries give (a test runs it).

Run with the package of a build tree: PYTHONPATH=build/python python3 scripts/settings_reference.py
The ant maze's settings are listed only by a build with MuJoCo.
"""
import argparse
import os
import sys
from typing import Any, Dict, List

from serene import _core

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STUB = os.path.join(ROOT, "python", "serene", "_core.pyi")
CLI_DOC = os.path.join(ROOT, "docs", "cli.md")
BEGIN = "<!-- The settings tables: made by scripts/settings_reference.py from the settings' entries. -->"
END = "<!-- End of the settings tables. -->"

PYTHON_TYPES = {"whole number": "int", "number": "float", "name": "str", "path": "str"}

Entry = Dict[str, Any]


def typed_dict_name(name: str) -> str:
    return name[0].upper() + name[1:] + "Settings"


def python_type(entry: Entry) -> str:
    if entry["choices"]:
        return "Literal[%s]" % ", ".join(repr(choice) for choice in entry["choices"])
    return PYTHON_TYPES[entry["kind"]]


def field_doc(entry: Entry) -> str:
    limits = entry["range"] + "; " if entry["range"] else ""
    symbol = "; the paper's " + entry["symbol"] if entry["symbol"] else ""
    return "%s (%sdefault %s%s)" % (entry["help"], limits, entry["default"] or "none", symbol)


def typed_dict(name: str, what: str, entries: List[Entry]) -> str:
    lines = ["class %s(TypedDict, total=False):" % typed_dict_name(name), '    """%s."""' % what]
    for entry in entries:
        lines.append("    %s: %s" % (entry["keyword"], python_type(entry)))
        lines.append('    """%s"""' % field_doc(entry).replace('"""', "'''"))
    return "\n".join(lines)


STUB_HEAD = '''"""Stubs of serene._core, the package's compiled core (python/src/module.cpp).

Made by scripts/settings_reference.py from the settings' entries; a test checks
that it is current. The keyword settings of each algorithm and task are the
TypedDicts below (the shared ones are in every algorithm's)."""
from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, TypedDict

import numpy as np

default_budget: int
default_metrics_every: int
default_seed: int
max_threads: int


def task_names() -> List[str]: ...
def algorithm_names() -> List[str]: ...
def settings_reference() -> Dict[str, Any]: ...


class Task:
    def __init__(self, name: str, threads: int, episode_steps: int, seed: int, math: str,
                 settings: Dict[str, Any]) -> None: ...
    @property
    def problem(self) -> Tuple[int, List[Tuple[float, float]], int]: ...
    @property
    def state_columns(self) -> List[str]: ...
    @property
    def settings_json(self) -> str: ...
    def evaluate(self, genomes: np.ndarray, threads: int) -> Dict[str, np.ndarray]: ...


class Run:
    def __init__(self, algorithm: str, genome_size: int, bd_bounds: Sequence[Tuple[float, float]],
                 reward_areas: int, seed: int, budget: int, metrics_every: int,
                 settings: Dict[str, Any]) -> None: ...
    def ask(self) -> Optional[np.ndarray]: ...
    def tell(self, bd: np.ndarray, reward: np.ndarray, area: np.ndarray) -> None: ...
    @property
    def done(self) -> bool: ...
    @property
    def evaluations(self) -> int: ...
    @property
    def budget(self) -> int: ...
    @property
    def problem(self) -> Tuple[int, List[Tuple[float, float]], int]: ...
    @property
    def settings_json(self) -> str: ...
    def archives(self) -> Dict[str, Dict[str, np.ndarray]]: ...
    def metrics(self) -> Dict[str, Any]: ...
    def metrics_csv(self) -> str: ...
    def tables_csv(self) -> Dict[str, str]: ...
    def summary(self) -> Dict[str, float]: ...
'''


def stub(reference: Dict[str, Any]) -> str:
    parts = [STUB_HEAD]
    for name, entries in reference["algorithms"].items():
        parts.append(typed_dict(name, "Keyword settings of --algo " + name, reference["shared"] + entries))
    for name, entries in reference["tasks"].items():
        parts.append(typed_dict(name, "Keyword settings of the task " + name, entries))
    return "\n\n\n".join(parts) + "\n"


def cell(text: str) -> str:
    return text.replace("|", "\\|")


def table(entries: List[Entry]) -> List[str]:
    lines = ["| flag | Python | type | default | paper | meaning |", "|---|---|---|---|---|---|"]
    for entry in entries:
        kind = entry["kind"]
        if entry["choices"]:
            kind += ": " + ", ".join("`%s`" % choice for choice in entry["choices"])
        elif entry["range"]:
            kind += " " + entry["range"]
        meaning = entry["help"]
        if not entry["recorded_when_default"]:
            meaning += "; `config.json` records it only when it is not the default"
        default = "`%s`" % entry["default"] if entry["choices"] else entry["default"]
        lines.append("| `%s` | `%s` | %s | %s | %s | %s |" % (entry["flag"], entry["keyword"], cell(kind), cell(default),
                                                          entry["symbol"], cell(meaning)))
    return lines


def cli_tables(reference: Dict[str, Any]) -> str:
    lines = [BEGIN, "", "Settings every algorithm takes:", ""] + table(reference["shared"])
    shared_only = [name for name, entries in reference["algorithms"].items() if not entries]
    lines += ["", "%s: these settings only." % ", ".join("`--algo %s`" % name for name in shared_only)]
    for name, entries in reference["algorithms"].items():
        if entries:
            lines += ["", "`--algo %s`:" % name, ""] + table(entries)
    for name, entries in reference["tasks"].items():
        if entries:
            lines += ["", "`serene_%s`:" % name, ""] + table(entries)
    return "\n".join(lines + ["", END])


def with_tables(document: str, tables: str) -> str:
    if BEGIN not in document or END not in document:
        raise SystemExit("%s: no settings tables between %r and %r" % (CLI_DOC, BEGIN, END))
    before, rest = document.split(BEGIN, 1)
    return before + tables + rest.split(END, 1)[1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if a file is not current; write nothing")
    check = parser.parse_args().check
    reference = _core.settings_reference()
    with open(CLI_DOC, encoding="utf-8") as file:
        document = file.read()
    wanted = {STUB: stub(reference), CLI_DOC: with_tables(document, cli_tables(reference))}
    stale = []
    for path, text in wanted.items():
        current = open(path, encoding="utf-8").read() if os.path.exists(path) else None
        if current == text:
            continue
        stale.append(os.path.relpath(path, ROOT))
        if not check:
            with open(path, "w", encoding="utf-8") as file:
                file.write(text)
    if check and stale:
        print("not current (run scripts/settings_reference.py): " + ", ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
