#!/usr/bin/env python3
"""The source folders form layers (README, Layout): a folder includes only folders below it, so
there are no import cycles, and the physics folders do not see Teuchos or the deck.

usage: check_layering.py SOURCE_DIR

Fails (exit 1, naming the file and the include) on an include that goes up or sideways in the
order below, on a physics file that includes Teuchos or input/deck.hpp, and on a source folder
that is not in the order (a new folder must be placed in it)."""
import pathlib
import re
import sys

# Lowest first. A folder may include itself and any folder before it in this list.
ORDER = ["core", "input", "geometry", "family", "material", "parallel", "solver", "contact",
         "output", "setup", "driver"]
# Folders with kernels and physics: no Teuchos, no deck. (contact's impactor shape descriptors
# read their own parameters through input/section.hpp, which hides Teuchos.)
PHYSICS = ["geometry", "family", "material", "parallel", "solver", "contact"]
INCLUDE = re.compile(r'#include\s+[<"]([^">]+)[">]')


def folder_of(path, root):
    parts = path.relative_to(root).parts
    return parts[2] if parts[0] == "include" else parts[1]


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    files = sorted(root.glob("include/pdimpact/*/**/*.hpp")) + sorted(root.glob("src/*/**/*.cpp"))
    problems = []
    folders = set()
    for f in files:
        folder = folder_of(f, root)
        folders.add(folder)
        if folder not in ORDER:
            problems.append(f"{f.relative_to(root)}: folder '{folder}' is not in the layer order")
            continue
        for line_no, line in enumerate(f.read_text().splitlines(), 1):
            m = INCLUDE.match(line.strip())
            if not m:
                continue
            inc = m.group(1)
            where = f"{f.relative_to(root)}:{line_no}: includes {inc}"
            if folder in PHYSICS and (inc.startswith("Teuchos") or inc == "pdimpact/input/deck.hpp"):
                problems.append(where + f" (a physics folder, '{folder}', must not see the deck)")
            if not inc.startswith("pdimpact/"):
                continue
            target = inc.split("/")[1]
            if target not in ORDER:
                problems.append(where + f" (folder '{target}' is not in the layer order)")
            elif ORDER.index(target) > ORDER.index(folder):
                problems.append(where + f" ('{folder}' is below '{target}' in the layer order)")
    if len(files) < 50 or "driver" not in folders:
        problems.append(f"found only {len(files)} files under {root}: is it the source tree?")
    for p in problems:
        print(p)
    print(f"{len(files)} files in {len(folders)} folders; {len(problems)} layering problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
