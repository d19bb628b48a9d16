"""Shared helpers: the task binaries of the build tree under test, and random genomes."""
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import serene
from serene import _core

BUILD_DIR = os.environ.get("SERENE_BUILD_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "build"))


def task_binary(task_name):
    path = os.path.join(BUILD_DIR, "tasks", task_name, "serene_" + task_name)
    if not os.path.exists(path):
        pytest.fail("no %s: build the task binaries first (SERENE_BUILD_DIR=%s)" % (path, BUILD_DIR))
    return path


def run_binary(task_name, *arguments):
    """Runs serene_<task> with arguments (str), failing the test on a non-zero exit."""
    command = [task_binary(task_name)] + [str(argument) for argument in arguments]
    result = subprocess.run(command, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, "%s failed: %s" % (" ".join(command), result.stderr)
    return result


def run_python(code, timeout=120):
    """Runs code in a fresh interpreter (a deadlock or std::terminate must not take the tests down)."""
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True,
                          timeout=timeout)


def flags_of(settings):
    """Python keyword settings as the binary's flags: pop_size=5 -> --pop-size 5."""
    flags = []
    for keyword, value in settings.items():
        flags += ["--" + keyword.replace("_", "-"), str(value)]
    return flags


def random_genomes(problem, count, seed):
    return np.random.default_rng(seed).uniform(-1.0, 1.0, size=(count, problem.genome_size))


def requires_task(task_name):
    return pytest.mark.skipif(task_name not in _core.task_names(), reason=task_name + " is not built (MuJoCo)")


@pytest.fixture
def arm():
    return serene.tasks.RedundantArm(threads=1)
