"""The keyword settings come from the settings' entries of the compiled core: their
types are checked in one line naming the setting, the CLI and Python take the same
names, and the stubs and docs/cli.md's tables made from the entries are current."""
import ast
import inspect
import os
import re
import subprocess
import sys

import pytest

import serene
from serene import _core, algorithms
from conftest import task_binary

REFERENCE = _core.settings_reference()
POINT = serene.Problem(genome_size=4, bd_bounds=[(0.0, 1.0), (0.0, 1.0)])
ALGORITHMS = {cls.name: cls for cls in (algorithms.Serene, algorithms.NoveltySearch, algorithms.Nsga2,
                                        algorithms.MapElites, algorithms.CmaMe, algorithms.RandomSearch)}
SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "settings_reference.py")


def wrong_type_value(entry):
    """A value of a type the setting does not take."""
    return "many" if entry["kind"] in ("whole number", "number") else 25


@pytest.mark.parametrize("name", sorted(ALGORITHMS))
def test_a_value_of_the_wrong_type_is_one_line_naming_the_setting(name):
    for entry in REFERENCE["shared"] + REFERENCE["algorithms"][name]:
        with pytest.raises(TypeError) as raised:
            ALGORITHMS[name](POINT, **{entry["keyword"]: wrong_type_value(entry)})
        message = str(raised.value)
        assert "\n" not in message and entry["keyword"] in message and "must be a" in message, message


def test_a_float_for_a_whole_number_is_named_not_written_in_hex():
    with pytest.raises(TypeError) as raised:
        algorithms.Serene(POINT, chunk_size=32.5)
    assert str(raised.value) == "serene: chunk_size must be a whole number (got float 32.5)"
    assert "0x" not in str(raised.value)
    # A whole number where a real is taken is that real.
    assert algorithms.Serene(POINT, sigma=1).settings["sigma"] == 1.0


def test_a_task_setting_of_the_wrong_type_is_one_line():
    with pytest.raises(TypeError, match=re.escape("redarm: reward_mode must be a name (final, stop) (got int 3)")):
        serene.tasks.RedundantArm(threads=1, reward_mode=3)


def unknown_setting_lists(make):
    with pytest.raises(ValueError) as raised:
        make(no_such_setting=1)
    return set(re.search(r"it takes: (.*)\)$", str(raised.value)).group(1).split(", ")) - {"none"}


@pytest.mark.parametrize("name", sorted(ALGORITHMS))
def test_python_takes_exactly_the_keywords_of_the_entries(name):
    keywords = {entry["keyword"] for entry in REFERENCE["shared"] + REFERENCE["algorithms"][name]}
    assert unknown_setting_lists(lambda **bad: ALGORITHMS[name](POINT, **bad)) == keywords


@pytest.mark.parametrize("task_name", sorted(REFERENCE["tasks"]))
def test_the_binary_has_a_flag_for_every_entry_and_python_its_keyword(task_name):
    help_text = subprocess.run([task_binary(task_name), "--help"], capture_output=True, text=True).stdout
    flags = set(re.findall(r"(--[a-z0-9-]+)", help_text))
    entries = REFERENCE["shared"] + REFERENCE["tasks"][task_name]
    for entries_of in REFERENCE["algorithms"].values():
        entries = entries + entries_of
    assert {entry["flag"] for entry in entries} <= flags
    keywords = {entry["keyword"] for entry in REFERENCE["tasks"][task_name]}
    assert unknown_setting_lists(lambda **bad: _core.Task(task_name, 1, 0, 1, "exact", bad)) == keywords


def test_docstrings_list_every_setting_with_its_type_and_default():
    for name, cls in ALGORITHMS.items():
        for entry in REFERENCE["algorithms"][name]:
            assert "- %s (" % entry["keyword"] in cls.__doc__
    assert "- chunk_size (int, >= 3, default 1000; K):" in algorithms.Serene.__doc__
    assert "- pop_size (int, >= 1, default 100; M):" in algorithms.Algorithm.__doc__
    assert "- reward_mode (str in 'final', 'stop', default final):" in serene.tasks.RedundantArm.__doc__


@pytest.mark.skipif("antmaze" not in _core.task_names(), reason="the ant maze's settings need a build with MuJoCo")
def test_stubs_and_cli_tables_are_those_the_entries_make():
    result = subprocess.run([sys.executable, SCRIPT, "--check"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


def typed_dicts_of_the_stubs():
    """Each TypedDict of serene/_core.pyi: its keys."""
    stub = ast.parse(open(os.path.join(os.path.dirname(_core.__file__), "_core.pyi"), encoding="utf-8").read())
    return {node.name: {field.target.id for field in node.body if isinstance(field, ast.AnnAssign)}
            for node in stub.body if isinstance(node, ast.ClassDef) and "TypedDict" in map(ast.unparse, node.bases)}


def typed_keywords(module):
    """For each class of `module` with a name: the TypedDict its typed __init__ unpacks."""
    typed = {}
    for node in ast.walk(ast.parse(inspect.getsource(module))):
        if isinstance(node, ast.ClassDef):
            names = [statement.value.value for statement in node.body if isinstance(statement, ast.Assign)
                     and ast.unparse(statement.targets[0]) == "name"]
            inits = [init for init in ast.walk(node) if isinstance(init, ast.FunctionDef) and init.name == "__init__"
                     and init.args.kwarg is not None and "Unpack" in ast.unparse(init.args.kwarg.annotation)]
            if names and names[0] and inits:  # the base classes, named "", take any
                typed[names[0]] = re.fullmatch(r"Unpack\[(\w+)\]", ast.unparse(inits[0].args.kwarg.annotation)).group(1)
    return typed


def test_each_algorithm_and_task_types_its_keywords_with_the_typed_dict_of_its_entries():
    typed_dicts = typed_dicts_of_the_stubs()
    typed = typed_keywords(algorithms)
    assert set(typed) == set(ALGORITHMS)
    for name, typed_dict in typed.items():
        keywords = {entry["keyword"] for entry in REFERENCE["shared"] + REFERENCE["algorithms"][name]}
        assert typed_dicts[typed_dict] == keywords, name
    typed = typed_keywords(serene.tasks)
    assert set(REFERENCE["tasks"]) <= set(typed)
    for name, entries in REFERENCE["tasks"].items():
        assert typed_dicts[typed[name]] == {entry["keyword"] for entry in entries}, name
