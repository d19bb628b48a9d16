"""One version: the package's, every binary's --version and config.json's (docs/cli.md, "Versions")."""
import json
import os
import re
import subprocess

from conftest import run_binary, task_binary

import serene

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def test_one_version_in_the_package_the_binaries_and_config_json(tmp_path):
    with open(os.path.join(ROOT, "VERSION")) as file:
        version = file.read().strip()
    assert serene.__version__ == version
    assert re.fullmatch(r"[0-9a-f]{40}(-dirty)?", serene.commit), serene.commit
    line = subprocess.run([task_binary("redarm"), "--version"], capture_output=True, text=True, check=True).stdout
    assert line == "serene_redarm %s (commit %s)\n" % (version, serene.commit)
    run_binary("redarm", "--algo", "rnd", "--budget", 100, "--out", tmp_path / "run", "--quiet")
    config = json.loads((tmp_path / "run" / "config.json").read_text())
    assert (config["version"], config["commit"]) == (version, serene.commit)
