"""The layer check (cmake/check_layers.py) fails on what breaks the layering and passes the tree.

Each case builds a small tree and a layer table whose verdict is known by construction, and
runs the checker as the build runs it. The last case runs it on the repository with the table
this build wrote.
"""
import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CHECKER = ROOT / "cmake" / "check_layers.py"


def run_checker(table, root, *extra):
    table_file = root / "layers.json"
    table_file.write_text(json.dumps(table), encoding="utf-8")
    return subprocess.run([sys.executable, str(CHECKER), "--layers", str(table_file), "--root",
                           str(root), *extra], capture_output=True, text=True, check=False)


def write(root, path, text):
    file = root / path
    file.parent.mkdir(parents=True, exist_ok=True)
    file.write_text(text, encoding="utf-8")


TABLE = [
    {"name": "base", "paths": ["lib/base/"], "depends": []},
    {"name": "json", "paths": ["lib/json/"], "depends": ["base"]},
    {"name": "sdk", "paths": ["lib/control/", "lib/model/interface.hpp"], "depends": ["json"]},
    {"name": "model", "paths": ["lib/model/"], "depends": ["sdk"]},
    {"name": "library", "paths": ["controllers/"], "depends": ["model"]},
]


@pytest.fixture
def tree(tmp_path):
    write(tmp_path, "lib/base/error.hpp", "#pragma once\n#include <string>\n")
    write(tmp_path, "lib/json/reader.hpp", '#include "lib/base/error.hpp"\n')
    write(tmp_path, "lib/model/interface.hpp", '#include "lib/json/reader.hpp"\n')
    write(tmp_path, "lib/control/controller.hpp", '#include "lib/model/interface.hpp"\n')
    write(tmp_path, "lib/model/plant.cpp",
          '#include "lib/control/controller.hpp"\n#include <nlohmann/json.hpp>\n')
    write(tmp_path, "controllers/pd.cpp", '#include "lib/model/plant.hpp"\n')
    return tmp_path


def test_a_downward_tree_passes_and_writes_its_stamp(tree):
    stamp = tree / "checked"
    result = run_checker(TABLE, tree, "--stamp", str(stamp))
    assert result.returncode == 0, result.stderr
    assert stamp.is_file()


def test_an_upward_include_fails_with_file_line_and_what_is_allowed(tree):
    write(tree, "lib/json/reader.hpp",
          '#include "lib/base/error.hpp"\n#include "lib/model/plant.hpp"\n')
    stamp = tree / "checked"
    result = run_checker(TABLE, tree, "--stamp", str(stamp))
    assert result.returncode == 1
    assert ("lib/json/reader.hpp:2: layer 'json' includes lib/model/plant.hpp of layer "
            "'model'; 'json' may include: base, json") in result.stderr
    assert not stamp.exists()


def test_a_file_owned_apart_from_its_folder_takes_its_own_layer(tree):
    # The interface header sits in model's folder but belongs to the SDK layer below it, so it
    # may not include the rest of its folder.
    write(tree, "lib/model/interface.hpp", '#include "lib/model/plant.hpp"\n')
    result = run_checker(TABLE, tree)
    assert result.returncode == 1
    assert "lib/model/interface.hpp:1: layer 'sdk' includes lib/model/plant.hpp" in result.stderr


def test_a_cycle_in_the_declarations_is_named(tree):
    table = [dict(layer) for layer in TABLE]
    table[0] = {"name": "base", "paths": ["lib/base/"], "depends": ["model"]}
    result = run_checker(table, tree)
    assert result.returncode == 1
    assert "the dependencies have a cycle: base -> model -> sdk -> json -> base" in result.stderr


def test_a_file_outside_every_layer_is_refused(tree):
    write(tree, "lib/orphan/thing.hpp", "#pragma once\n")
    result = run_checker(TABLE, tree)
    assert result.returncode == 1
    assert "lib/orphan/thing.hpp: belongs to no layer" in result.stderr


def test_a_dependency_on_an_undeclared_layer_is_refused(tree):
    table = TABLE + [{"name": "extra", "paths": ["lib/extra/"], "depends": ["nowhere"]}]
    result = run_checker(table, tree)
    assert result.returncode == 1
    assert "extra depends on 'nowhere', which is no layer" in result.stderr


def test_the_repository_passes_with_the_table_of_this_build():
    table = pathlib.Path(os.environ["CTRLBENCH_LAYERS_TABLE"])
    result = subprocess.run([sys.executable, str(CHECKER), "--layers", str(table), "--root",
                             str(ROOT)], capture_output=True, text=True, check=False)
    assert result.returncode == 0, result.stderr
    layers = {layer["name"] for layer in json.loads(table.read_text(encoding="utf-8"))}
    # The five formats of the split are layers of their own, below the library API.
    assert {"json", "params", "files", "suite", "report", "run", "library"} <= layers


def test_the_graph_in_docs_architecture_is_the_build_s_table():
    table = pathlib.Path(os.environ["CTRLBENCH_LAYERS_TABLE"])
    graph = subprocess.run([sys.executable, str(CHECKER), "--layers", str(table), "--root",
                            str(ROOT), "--graph"], capture_output=True, text=True,
                           check=True).stdout
    text = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    documented = text.split("```dot\n", 1)[1].split("```", 1)[0]
    assert documented == graph, ("docs/architecture.md: replace the dot block with the output "
                                 "of cmake/check_layers.py --graph")
