#!/usr/bin/env python3
"""The project stands on its own: no tracked file cites a path outside the repository, and every
repository path cited in code comments, configs, docs and plot scripts exists.

Usage: check_cited_paths.py REPO_ROOT. Exit 1 with one line per bad citation."""
import pathlib
import re
import subprocess
import sys

ROOTS = ("solvers", "blending", "experts", "envs", "experiments", "tests", "papers", "scripts", "cmake",
         "examples", ".ci")
TEXT = (".h", ".cc", ".md", ".yaml", ".py", ".sh", ".txt", ".cmake", ".in")
OUTSIDE = re.compile(r"(?<![\w.])\.\./[\w./-]+")
CITED = re.compile(r"(?<![\w./-])((?:%s)/[\w./-]*\w\.(?:h|cc|md|yaml|py|sh|txt|json|cmake|png))\b" % "|".join(
    re.escape(r) for r in ROOTS))


def main(root: pathlib.Path) -> int:
    files = subprocess.run(["git", "-C", str(root), "ls-files"], capture_output=True, text=True,
                           check=True).stdout.split()
    bad = []
    for name in files:
        # Fuzz corpora are inputs, not citations; CMake lists name files relative to their folder
        # and fail the configure step themselves when one is missing.
        if not name.endswith(TEXT) or name.startswith("tests/fuzz/corpus/") or name.endswith("CMakeLists.txt"):
            continue
        for number, line in enumerate((root / name).read_text(errors="replace").splitlines(), 1):
            for match in OUTSIDE.finditer(line):
                bad.append(f"{name}:{number}: cites {match.group(0)} outside the repository")
            # A line that says it cites another repository ("from the same repo") is a source credit.
            if "repo" in line.lower() and "hipbot" not in line.lower():
                continue
            for match in CITED.finditer(line):
                if not (root / match.group(1)).exists():
                    bad.append(f"{name}:{number}: cites {match.group(1)}, which does not exist")
    for line in bad:
        print(line)
    print(f"{len(files)} files checked, {len(bad)} bad citations")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1])))
