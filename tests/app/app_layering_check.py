#!/usr/bin/env python3
"""The command-line app stands on the library API alone.

Every core header that a file of app/ includes must be one of the API's umbrella headers
(core/run/run_api.hpp: runs specified and executed in memory; core/run/file_output.hpp: the
files written and read around them; core/run/catalogue.hpp: the registered components and
plugins) or one of the text helpers every command prints with. The simulator, the suite reader's
parts and the metrics' internals stay behind the API, so they can change without the app.

usage: app_layering_check.py REPOSITORY_ROOT
"""
import pathlib
import re
import sys

ALLOWED = {
    "core/run/run_api.hpp",
    "core/run/file_output.hpp",
    "core/run/catalogue.hpp",
    # Text helpers: escaping file-borne text, "did you mean", the version string.
    "core/support/printable_text.hpp",
    "core/support/nearest_name.hpp",
    "core/report/build_info.hpp",
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"(core/[^"]+)"', re.MULTILINE)


def main() -> int:
    root = pathlib.Path(sys.argv[1])
    problems = []
    files = sorted(root.glob("app/*.cpp")) + sorted(root.glob("app/*.hpp"))
    for path in files:
        for header in INCLUDE.findall(path.read_text(encoding="utf-8")):
            if header not in ALLOWED:
                problems.append(f"{path.relative_to(root)}: includes {header}; the app uses the "
                                f"library API only: include one of {', '.join(sorted(ALLOWED))} "
                                f"(add what it needs to the umbrella header of its layer)")
    for problem in problems:
        print(problem)
    print(f"{len(files)} files of app/ checked, {len(problems)} problems")
    return 1 if problems or not files else 0


if __name__ == "__main__":
    sys.exit(main())
