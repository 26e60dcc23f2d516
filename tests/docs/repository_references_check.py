#!/usr/bin/env python3
"""The repository stands alone: no file names a source outside it, and every repository path a
file names exists.

    python3 tests/docs/repository_references_check.py REPOSITORY_ROOT

The files scanned are the tracked ones and the new ones not yet added (`git ls-files --cached
--others --exclude-standard`) when the root is a git checkout; otherwise the tree, without the
build folders and results/. Text files only: C++, CMake, Markdown, JSON, Python, shell, and
scripts that start with '#!'. In each line:

  (a) a mention of a document or folder outside the repository (FORBIDDEN below) is an error
      wherever it appears;
  (b) a path that starts with a top-level folder of the repository (docs/controllers.md,
      core/suite/suite.cpp, tests/data/...) must exist under the root;
  (c) a bare Markdown name (metrics.md) must exist beside the file that names it, in docs/ or at
      the root;
  (d) in JSON files (suites), a path that starts with ../ or ./ must exist relative to the file
      and stay inside the repository; in Markdown, so must the target of a relative link;
  (e) ${PROJECT_SOURCE_DIR}/... and ${CMAKE_CURRENT_SOURCE_DIR}/... in CMake files must exist;
  (f) "docs/NAME.md, misprint N" must name a heading "Misprint N" of that document;
  (g) any other path to a Markdown document (DIR/NAME.md, ../DIR/NAME.md) must exist, from the root or
      from the file's folder, inside the repository: a folder beside the checkout is caught here.

A path without a suffix names a module (plants/link_scaling: its .hpp and .cpp) and is found when
a file of that name with any suffix exists. Generated outputs (results/, build/, DIR/, OUT/ are no
top-level folder of the repository) are never checked, nor globs and placeholders (*, <...>,
{...}, ${...}, a regular expression, NAME in capitals). The bad-input corpus (tests/bad_inputs/)
names hostile and missing paths on purpose, so (d) skips it.
"""
import os
import re
import subprocess
import sys

# Documents that are not part of the repository, so a reader cannot follow a citation of them
# (matched in any case); what the code needs from them is in docs/aptbc.md and docs/controllers.md.
FORBIDDEN = [
    ("ERRATA", "a document outside the repository"),
    ("aptbc-paper", "a document outside the repository"),
]
# A Markdown document named by a path in any folder (g): it must be a file of the repository.
MARKDOWN_PATH = re.compile(r"(?<![\w./\-$}])((?:\.\.?/)*[A-Za-z0-9_.\-]+(?:/[A-Za-z0-9_.\-]+)+\.md)\b")
SELF = "tests/docs/repository_references_check.py"  # the one file that may spell them out
TEXT_SUFFIXES = {".cpp", ".hpp", ".h", ".cc", ".c", ".cmake", ".md", ".json", ".py", ".sh",
                 ".txt", ".in"}
PATH_CHARS = r"A-Za-z0-9_.+\-/"
# Characters after a token that make it a glob or a placeholder rather than a file name.
GLOB_FOLLOWERS = set("*{<$[\\")
# A name in capitals is a placeholder (DIR/, SUITE.json, NAME.md), but for these real ones.
PLACEHOLDER = re.compile(r"(^|/)([A-Z][A-Z0-9_]*)(\.|/|$)")
REAL_CAPITAL_NAMES = {"README", "LICENSE", "CHANGELOG", "CONTRIBUTING"}
GENERATED_FOLDERS = ("results", "out")  # and build*: what a build or a run writes
# Markdown documents ctrlbench itself writes into an output folder (`ctrlbench tune`, `falsify`).
GENERATED_DOCUMENTS = {"comparison.md", "falsified.md"}
MARKDOWN_LINK = re.compile(r"\]\(([^)\s#]+)(#[^)\s]*)?\)")
RELATIVE = re.compile(r"(?<![\w./\-])((?:\.\.?/)+)([A-Za-z0-9_][" + PATH_CHARS + r"]*)")
BARE_MARKDOWN = re.compile(r"(?<![\w./\-])([A-Za-z0-9_][A-Za-z0-9_\-]*\.md)(?![\w/\-])")
CMAKE_SOURCE = re.compile(
    r"\$\{(PROJECT_SOURCE_DIR|CMAKE_SOURCE_DIR|CMAKE_CURRENT_SOURCE_DIR|CMAKE_CURRENT_LIST_DIR)\}"
    r"/([" + PATH_CHARS + r"]+)")
MISPRINT_CITATION = re.compile(r"(docs/[A-Za-z0-9_\-]+\.md),? misprints? (\d+)")


def listed_files(root):
    """Repository-relative paths of the files to scan."""
    try:
        top = subprocess.run(["git", "-C", root, "rev-parse", "--show-toplevel"],
                             capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        top = ""
    if top and os.path.samefile(top, root):
        out = subprocess.run(["git", "-C", root, "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"],
                             capture_output=True, text=True, check=True).stdout
        names = sorted({n for n in out.split("\0") if n})
        return [n for n in names if os.path.isfile(os.path.join(root, n))]
    names = []
    for folder, subfolders, files in os.walk(root):
        relative = os.path.relpath(folder, root)
        subfolders[:] = sorted(
            s for s in subfolders
            if not (relative == "." and (s == ".git" or is_generated(s))))
        for f in sorted(files):
            names.append(os.path.normpath(os.path.join(relative, f)))
    return names


def is_text(root, name):
    base = os.path.basename(name)
    suffix = os.path.splitext(base)[1]
    if suffix in TEXT_SUFFIXES:
        return True
    if suffix:
        return False
    try:
        with open(os.path.join(root, name), "rb") as f:
            return f.read(2) == b"#!"
    except OSError:
        return False


def clean(token):
    """The token without the punctuation that ends a sentence or a Markdown span."""
    return token.rstrip(".,:;)'\"`-")


def is_placeholder(token):
    if "..." in token:
        return True
    return any(m.group(2) not in REAL_CAPITAL_NAMES for m in PLACEHOLDER.finditer(token))


def exists(root, relative):
    """The file or folder exists, or, for a name without suffix, a module of that name does."""
    path = os.path.join(root, relative)
    if os.path.exists(path):
        return True
    folder, base = os.path.split(path)
    if "." in base or not os.path.isdir(folder):
        return False
    return any(f.startswith(base + ".") for f in os.listdir(folder))


def is_generated(relative):
    first = relative.split("/")[0]
    return first.startswith("build") or first in GENERATED_FOLDERS


class Checker:
    """Collects the problems of every line, and counts the references it checked."""

    def __init__(self, root, top_folders):
        self.root = root
        self.problems = []
        self.checked = 0
        self.headings = {}
        self.top_path = re.compile(r"(?<![\w./\-$}])((?:" + "|".join(map(re.escape, top_folders)) +
                                   r")/[" + PATH_CHARS + r"]*)")

    def problem(self, where, reference, advice):
        self.problems.append(f"{where}: '{reference}': {advice}")

    def headings_of(self, name):
        if name not in self.headings:
            try:
                with open(os.path.join(self.root, name), encoding="utf-8") as f:
                    self.headings[name] = [line.strip() for line in f if line.startswith("#")]
            except OSError:
                self.headings[name] = []
        return self.headings[name]

    def line(self, name, number, text):
        where = f"{name}:{number}"
        folder = os.path.dirname(name)

        if name != SELF:
            for word, what in FORBIDDEN:
                if word.lower() in text.lower():
                    self.problem(where, word,
                                 f"names {what}, which is not in the repository; cite the file "
                                 "inside it that holds the same content (docs/aptbc.md, "
                                 "docs/controllers.md, docs/metrics.md), or add one")

        for match in self.top_path.finditer(text):
            follower = text[match.end():match.end() + 1]
            token = clean(match.group(1))
            if follower in GLOB_FOLLOWERS or is_placeholder(token) or token.endswith("/."):
                continue
            self.checked += 1
            if not exists(self.root, token):
                self.problem(where, token, "no such file or folder in the repository; correct "
                                           "the path, or add the file")

        relative = []
        if name.endswith(".json") and not name.startswith("tests/bad_inputs/"):
            relative = [clean(m.group(1) + m.group(2)) for m in RELATIVE.finditer(text)
                        if text[m.end():m.end() + 1] not in GLOB_FOLLOWERS]
        if name.endswith(".md"):
            relative += [m.group(1) for m in MARKDOWN_LINK.finditer(text)
                         if not re.match(r"[a-z]+:", m.group(1))]
        for token in relative:
            target = os.path.normpath(os.path.join(folder, token))
            if is_placeholder(token) or is_generated(target):
                continue
            self.checked += 1
            if target == ".." or target.startswith("../") or os.path.isabs(token):
                self.problem(where, token, "leads outside the repository; ship what it names "
                                           "inside the repository and point at that")
            elif not exists(self.root, target):
                self.problem(where, token,
                             f"no such file relative to {folder or '.'}/; correct the path")

        for match in BARE_MARKDOWN.finditer(text):
            token = match.group(1)
            if is_placeholder(token) or token in GENERATED_DOCUMENTS:
                continue
            self.checked += 1
            if not any(os.path.isfile(os.path.join(self.root, base, token))
                       for base in (folder, "docs", "")):
                self.problem(where, token,
                             f"no such document beside {name}, in docs/ or at the root; name a "
                             "file of the repository (docs/...) or add it")

        if name.endswith(("CMakeLists.txt", ".cmake")):
            for match in CMAKE_SOURCE.finditer(text):
                follower = text[match.end():match.end() + 1]
                token = clean(match.group(2))
                if follower in GLOB_FOLLOWERS or is_placeholder(token):
                    continue
                self.checked += 1
                from_root = match.group(1) in ("PROJECT_SOURCE_DIR", "CMAKE_SOURCE_DIR")
                base = "" if from_root else folder
                if not exists(self.root, os.path.join(base, token)):
                    self.problem(where, match.group(0),
                                 "no such file in the repository; correct the path")

        for match in MARKDOWN_PATH.finditer(text):
            token = match.group(1)
            if (is_placeholder(token) or self.top_path.fullmatch(token)
                    or is_generated(token.lstrip("./"))):
                continue  # (b) checks paths from a top-level folder
            self.checked += 1
            beside = os.path.normpath(os.path.join(folder, token))
            from_root = os.path.normpath(token)
            inside = [p for p in (beside, from_root) if p != ".." and not p.startswith("../")]
            if not inside:
                self.problem(where, token, "leads outside the repository; ship what it names "
                                           "inside the repository and point at that")
            elif not any(exists(self.root, p) for p in inside):
                self.problem(where, token, "no such document in the repository; name a file of "
                                           "the repository (docs/...) or add it")

        for match in MISPRINT_CITATION.finditer(text):
            document, index = match.group(1), match.group(2)
            heading = re.compile(r"^#+\s+Misprint " + index + r"\b")
            self.checked += 1
            if not any(heading.match(h) for h in self.headings_of(document)):
                self.problem(where, match.group(0),
                             f"{document} has no heading 'Misprint {index}'; cite an existing "
                             "misprint or add it there")


def main():
    if len(sys.argv) != 2:
        print("usage: python3 tests/docs/repository_references_check.py REPOSITORY_ROOT",
              file=sys.stderr)
        return 2
    root = os.path.abspath(sys.argv[1])
    names = listed_files(root)
    checker = Checker(root, sorted({n.split("/")[0] for n in names if "/" in n}))
    scanned = 0
    for name in names:
        if not is_text(root, name):
            continue
        try:
            with open(os.path.join(root, name), encoding="utf-8") as f:
                lines = f.readlines()
        except (OSError, UnicodeDecodeError):
            continue
        scanned += 1
        for number, text in enumerate(lines, start=1):
            checker.line(name, number, text)
    for p in checker.problems:
        print(p)
    if checker.problems:
        print(f"{len(checker.problems)} reference(s) above name nothing inside the repository "
              f"({scanned} files scanned): a user of the repository has only its files, so "
              "point each at a file it ships", file=sys.stderr)
        return 1
    print(f"{scanned} files, {checker.checked} references: every one points inside the "
          "repository")
    return 0


if __name__ == "__main__":
    sys.exit(main())
