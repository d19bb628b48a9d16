"""docs/tutorial.md's code is examples/tutorial_own_task.py, which ctest runs
(python.example.tutorial_own_task): what the tutorial shows is what CI runs."""
import os
import re

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def code_lines(text):
    return [line for line in text.splitlines() if line.strip() and not line.startswith("#")]


def test_the_tutorials_code_blocks_are_the_example_in_order():
    with open(os.path.join(ROOT, "docs", "tutorial.md")) as tutorial:
        blocks = re.findall(r"```python\n(.*?)```", tutorial.read(), re.S)
    with open(os.path.join(ROOT, "examples", "tutorial_own_task.py")) as example:
        assert code_lines("".join(blocks)) == code_lines(example.read())
