#!/usr/bin/env python3
"""The library's layers include only downward.

Reads the layer table that CMake writes from its ctrlbench_layer() calls (cmake/ctrlbench_layers.cmake):
each layer's name, the paths it owns and the layers it depends on. Fails (exit 1, one line per
problem) when

- the declared dependencies have a cycle;
- a file under a layered folder belongs to no layer;
- a file includes a project header of a layer that is neither its own nor one it depends on,
  directly or through its dependencies.

A file belongs to the layer with the longest path that matches it, so a layer may own single
files inside another's folder (the plugin SDK's interface headers). With --graph, prints the
declared graph in Graphviz dot instead; with --stamp FILE, writes FILE when the check passes
(the build step's output).
"""
from __future__ import annotations

import argparse
import json
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')
SOURCE_SUFFIXES = (".hpp", ".cpp")


class Layers:
    def __init__(self, table: list[dict]):
        self.depends = {layer["name"]: list(layer["depends"]) for layer in table}
        self.owner = {}
        for layer in table:
            for path in layer["paths"]:
                if path in self.owner:
                    raise SystemExit(f"layers: '{path}' is owned by both {self.owner[path]} and "
                                     f"{layer['name']}")
                self.owner[path] = layer["name"]

    def layer_of(self, path: str) -> str | None:
        best = None
        for owned, name in self.owner.items():
            matches = path.startswith(owned) if owned.endswith("/") else path == owned
            if matches and (best is None or len(owned) > len(best[0])):
                best = (owned, name)
        return None if best is None else best[1]

    def folders(self) -> set[str]:
        """The top folders whose files must all belong to a layer."""
        return {path.split("/", 1)[0] for path in self.owner}

    def cycle(self) -> list[str] | None:
        """A cycle of the declared dependencies, as a path of names, or None."""
        state: dict[str, int] = {}  # 1: on the current path, 2: done
        path: list[str] = []

        def visit(name: str) -> list[str] | None:
            state[name] = 1
            path.append(name)
            for dependency in self.depends.get(name, []):
                if state.get(dependency) == 1:
                    return path[path.index(dependency):] + [dependency]
                if dependency not in state:
                    found = visit(dependency)
                    if found:
                        return found
            path.pop()
            state[name] = 2
            return None

        for name in self.depends:
            if name not in state:
                found = visit(name)
                if found:
                    return found
        return None

    def reachable(self, name: str) -> set[str]:
        seen = {name}
        stack = [name]
        while stack:
            for dependency in self.depends.get(stack.pop(), []):
                if dependency not in seen:
                    seen.add(dependency)
                    stack.append(dependency)
        return seen


def problems(root: pathlib.Path, layers: Layers) -> list[str]:
    out = []
    for name, dependencies in layers.depends.items():
        for dependency in dependencies:
            if dependency not in layers.depends:
                out.append(f"layers: {name} depends on '{dependency}', which is no layer")
    found = layers.cycle()
    if found:
        out.append("layers: the dependencies have a cycle: " + " -> ".join(found))
        return out
    reach = {name: layers.reachable(name) for name in layers.depends}
    for folder in sorted(layers.folders()):
        for file in sorted((root / folder).rglob("*")):
            if file.suffix not in SOURCE_SUFFIXES or not file.is_file():
                continue
            relative = file.relative_to(root).as_posix()
            own = layers.layer_of(relative)
            if own is None:
                out.append(f"{relative}: belongs to no layer; add its folder to a "
                           "ctrlbench_layer() call")
                continue
            text = file.read_text(encoding="utf-8", errors="replace")
            for number, line in enumerate(text.splitlines(), 1):
                match = INCLUDE.match(line)
                if not match or "/" not in match.group(1):
                    continue
                included = match.group(1)
                target = layers.layer_of(included)
                if target is None or target in reach[own]:
                    continue
                out.append(f"{relative}:{number}: layer '{own}' includes {included} of layer "
                           f"'{target}'; '{own}' may include: "
                           + ", ".join(sorted(reach[own])))
    return out


def dot(layers: Layers) -> str:
    lines = ["digraph layers {", "  rankdir=BT;", "  node [shape=box];"]
    for name, dependencies in layers.depends.items():
        for dependency in dependencies:
            lines.append(f"  {name} -> {dependency};")
    lines.append("}")
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layers", required=True, type=pathlib.Path)
    parser.add_argument("--root", required=True, type=pathlib.Path)
    parser.add_argument("--stamp", type=pathlib.Path)
    parser.add_argument("--graph", action="store_true")
    arguments = parser.parse_args()
    layers = Layers(json.loads(arguments.layers.read_text(encoding="utf-8")))
    if arguments.graph:
        sys.stdout.write(dot(layers))
        return 0
    found = problems(arguments.root, layers)
    for problem in found:
        print(problem, file=sys.stderr)
    if found:
        print(f"{len(found)} layer problem(s); docs/architecture.md says what each layer may "
              "include", file=sys.stderr)
        return 1
    if arguments.stamp:
        arguments.stamp.write_text("layers checked\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
