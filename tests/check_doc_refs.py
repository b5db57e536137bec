#!/usr/bin/env python3
"""Checks that every document reference in the repository resolves.

Scanned: sources (*.cpp *.hpp *.h *.idl *.py *.sh *.yaml *.cmake, CMakeLists.txt) and docs
(*.md), outside .git, build*/, out/ and bench/data/ (downloaded benchmark files).

Checked, in every scanned file:
  - docs/NAME.md must exist; a reference may name a part of it, and that part must exist too:
      docs/NAME.md section 4         a heading "4. ..." (also "sections 3 and 4")
      docs/NAME.md, "Heading"        a heading that is, or starts with, Heading (`...` allowed)
      docs/NAME.md#anchor            a heading with that GitHub anchor
  - the design notes' old name (upper-case DESIGN followed by .md) must not appear at all:
    that file is not in the repository; cite docs/design.md section N.
Checked in docs (*.md) only:
  - markdown links [text](target): the target file (relative to the document) must exist in
    the repository, and its #anchor must be a heading there (web links are not checked);
  - repository paths in `inline code` and in fenced code blocks (e.g. `common/src/sipp.cpp`,
    tests/soak.py in a command) must exist, when their first part is a top-level folder of
    the repository (build*/, out/ and bench/data/ excepted: they are made by a build or a
    script).

Prints FILE:LINE: what is wrong, for each bad reference, and exits 1 if there is one.

    tests/check_doc_refs.py [REPO_ROOT]     check the repository (default: this file's parent's)
    tests/check_doc_refs.py --self-test     check a small made-up tree with known good and bad
                                            references, to prove the checker finds the bad ones
"""

import argparse
import os
import pathlib
import re
import sys
import tempfile

SOURCE_SUFFIXES = {".cpp", ".hpp", ".h", ".idl", ".py", ".sh", ".yaml", ".yml", ".cmake"}
SOURCE_NAMES = {"CMakeLists.txt"}
OLD_DESIGN = "DESIGN" + ".md"  # spelt so that this file does not cite it itself

DOC_REF = re.compile(
    r"(?<![\w/.-])(?P<path>docs/[\w.-]+\.md)(?P<anchor>#[\w-]+)?`?"
    r"(?:,?\s*(?:\"(?P<heading>[^\"]+)\"|sections?\s+(?P<sections>\d+(?:(?:\s*,\s*|\s+and\s+)\d+)*)))?"
)
OLD_DESIGN_REF = re.compile(r"(?<![\w/])" + re.escape(OLD_DESIGN))
MD_LINK = re.compile(r"!?\[[^\]]*\]\((?P<target>[^)\s]+)(?:\s+\"[^\"]*\")?\)")
INLINE_CODE = re.compile(r"`([^`\n]+)`")
REPO_PATH = re.compile(r"^(?:\./)?(?P<path>[\w.-]+(?:/[\w.+-]+)+/?)$")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
FENCE = re.compile(r"^\s*(```|~~~)")


def skipped_dir(rel):
    """Folders made by builds or scripts, never part of a fresh clone."""
    parts = rel.parts
    if not parts:
        return False
    return (
        parts[0] == ".git"
        or parts[0].startswith("build")
        or parts[0] == "out"
        or parts[:2] == ("bench", "data")
    )


def scanned_files(root):
    for dirpath, dirnames, filenames in os.walk(root):
        rel_dir = pathlib.Path(dirpath).relative_to(root)
        dirnames[:] = sorted(d for d in dirnames if not skipped_dir(rel_dir / d))
        for name in sorted(filenames):
            path = pathlib.Path(dirpath) / name
            if path.suffix in SOURCE_SUFFIXES or name in SOURCE_NAMES or path.suffix == ".md":
                yield path


def plain(text):
    """A heading's text as a reader sees it: no markup of inline code, emphasis or links."""
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    return re.sub(r"[`*_]", "", text).strip()


def slug(text):
    """GitHub's anchor for a heading."""
    text = plain(text).lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


class Doc:
    def __init__(self, path):
        self.headings = []
        self.anchors = set()
        counts = {}
        in_fence = False
        for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
            if FENCE.match(line):
                in_fence = not in_fence
                continue
            m = HEADING.match(line)
            if in_fence or not m:
                continue
            text = plain(m.group(2))
            self.headings.append(text)
            base = slug(m.group(2))
            n = counts.get(base, 0)
            counts[base] = n + 1
            self.anchors.add(base if n == 0 else f"{base}-{n}")

    def has_section(self, number):
        return any(re.match(rf"{number}(\.|\s)", h) for h in self.headings)

    def has_heading(self, wanted):
        wanted = plain(wanted).lower()
        for h in self.headings:
            h = h.lower()
            if h == wanted or (h.startswith(wanted) and not h[len(wanted)].isalnum()):
                return True
        return False


class Checker:
    def __init__(self, root, exclude=()):
        self.root = pathlib.Path(root).resolve()
        self.exclude = {pathlib.Path(p).resolve() for p in exclude}
        self.docs = {}
        self.errors = []
        self.checked = 0
        top = [p for p in self.root.iterdir() if p.is_dir()]
        self.top_dirs = {p.name for p in top if not skipped_dir(pathlib.Path(p.name))}

    def doc(self, path):
        if path not in self.docs:
            self.docs[path] = Doc(path) if path.is_file() else None
        return self.docs[path]

    def error(self, file, line, what):
        self.errors.append((file.relative_to(self.root).as_posix(), line, what))

    def check_part(self, file, line, target, ref, anchor=None, heading=None, sections=None):
        """`target`: an absolute path inside the repository; `ref`: how the reference reads."""
        self.checked += 1
        if self.root not in target.parents and target != self.root:
            return self.error(file, line, f"{ref}: outside the repository")
        if not target.exists():
            return self.error(file, line, f"{ref}: no such file in the repository")
        if not (anchor or heading or sections):
            return
        doc = self.doc(target) if target.suffix == ".md" else None
        if doc is None:
            return self.error(file, line, f"{ref}: cites a part of a file that is not markdown")
        if anchor and anchor.lstrip("#") not in doc.anchors:
            self.error(file, line, f"{ref}: no heading with the anchor {anchor}")
        if heading and not doc.has_heading(heading):
            self.error(file, line, f'{ref}: no heading "{heading}"')
        for number in re.findall(r"\d+", sections or ""):
            if not doc.has_section(number):
                self.error(file, line, f'{ref}: no section {number} (a heading "{number}. ...")')

    def check_line(self, file, number, line, is_doc, in_fence):
        for m in OLD_DESIGN_REF.finditer(line):
            self.checked += 1
            self.error(file, number, f"{OLD_DESIGN} is not in the repository: cite docs/design.md section N")
        for m in DOC_REF.finditer(line):
            self.check_part(
                file, number, self.root / m.group("path"), m.group(0).rstrip(),
                anchor=m.group("anchor"), heading=m.group("heading"), sections=m.group("sections"))
        if not is_doc:
            return
        if in_fence:
            for token in re.split(r"[\s=;|&<>()'\"]+", line):
                self.check_repo_path(file, number, token)
            return
        for m in MD_LINK.finditer(line):
            self.check_link(file, number, m.group("target"))
        for m in INLINE_CODE.finditer(line):
            self.check_repo_path(file, number, m.group(1).strip())

    def check_link(self, file, number, target):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I) or target.startswith("<"):
            return  # a web or mail link
        path, _, anchor = target.partition("#")
        resolved = (file.parent / path).resolve() if path else file
        self.check_part(file, number, resolved, f"({target})", anchor=f"#{anchor}" if anchor else None)

    def check_repo_path(self, file, number, token):
        m = REPO_PATH.match(token)
        if not m:
            return
        rel = pathlib.Path(m.group("path"))
        if rel.parts[0] not in self.top_dirs or skipped_dir(rel) or rel.parts[0] == "docs" and rel.suffix == ".md":
            return  # not a repository path, or a docs/ reference (checked above)
        self.check_part(file, number, self.root / rel, token)

    def run(self):
        for file in scanned_files(self.root):
            if file.resolve() in self.exclude:
                continue
            is_doc = file.suffix == ".md"
            in_fence = False
            text = file.read_text(encoding="utf-8", errors="replace")
            for number, line in enumerate(text.splitlines(), 1):
                if is_doc and FENCE.match(line):
                    in_fence = not in_fence
                    continue
                self.check_line(file, number, line, is_doc, in_fence)
        return self.errors


SELF_TEST_FILES = {
    "docs/guide.md": """# Guide
## 1. The model
## 2. Planning
### Fencing: a robot declared dead is where the others think
### A `rogue` participant
See [the model](#1-the-model), [code](../src/good.cpp) and `src/good.cpp`.
Bad: [gone](missing.md), [bad anchor](guide.md#no-such-heading), `src/missing.cpp`.
```sh
src/good.sh --flag build/not-checked bench/data/not-checked
src/missing.sh > out.txt
```
`src/missing-but-in-fence-above-is-not-here.cpp`
""",
    "src/good.cpp": """// docs/guide.md section 1 and docs/guide.md sections 1 and 2
// docs/guide.md, "Fencing" and `docs/guide.md`, "A rogue participant" and docs/guide.md#fencing-a-robot-declared-dead-is-where-the-others-think
// BAD docs/guide.md section 7
// BAD docs/guide.md, "Fenc"
// BAD docs/missing.md
// BAD docs/guide.md#nope
// BAD """ + OLD_DESIGN + """ section 4
""",
    "src/good.sh": "# docs/guide.md sections 1, 2 and 9 (BAD: 9)\n",
    "build/ignored.cpp": "// docs/missing.md is in a build folder: not scanned\n",
}
# (file, line) of every bad reference above, and how many errors each gives.
SELF_TEST_EXPECTED = {
    ("docs/guide.md", 7): 3,
    ("docs/guide.md", 10): 1,
    ("docs/guide.md", 12): 1,
    ("src/good.cpp", 3): 1,
    ("src/good.cpp", 4): 1,
    ("src/good.cpp", 5): 1,
    ("src/good.cpp", 6): 1,
    ("src/good.cpp", 7): 1,
    ("src/good.sh", 1): 1,
}


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        for rel, text in SELF_TEST_FILES.items():
            (root / rel).parent.mkdir(parents=True, exist_ok=True)
            (root / rel).write_text(text)
        checker = Checker(root)
        errors = checker.run()
    found = {}
    for file, line, what in errors:
        found[(file, line)] = found.get((file, line), 0) + 1
        print(f"  found {file}:{line}: {what}")
    if found != SELF_TEST_EXPECTED:
        print("check_doc_refs self-test FAILED", file=sys.stderr)
        for key in sorted(set(found) | set(SELF_TEST_EXPECTED)):
            if found.get(key, 0) != SELF_TEST_EXPECTED.get(key, 0):
                print(f"  {key[0]}:{key[1]}: expected {SELF_TEST_EXPECTED.get(key, 0)} errors, "
                      f"found {found.get(key, 0)}", file=sys.stderr)
        return 1
    print(f"check_doc_refs self-test passed: {len(errors)} bad references found, "
          f"{checker.checked - len(errors)} good ones accepted")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("root", nargs="?", default=pathlib.Path(__file__).resolve().parent.parent)
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    checker = Checker(args.root, exclude=[__file__])
    errors = checker.run()
    for file, line, what in errors:
        print(f"{file}:{line}: {what}")
    if errors:
        print(f"check_doc_refs: {len(errors)} of {checker.checked} references do not resolve",
              file=sys.stderr)
        return 1
    print(f"check_doc_refs: all {checker.checked} references resolve")
    return 0


if __name__ == "__main__":
    sys.exit(main())
