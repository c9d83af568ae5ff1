#!/usr/bin/python3
"""Checks every #include "x/..." of src/, apps/, tests/ and bench/ against the layer
table of the README ("Layout") and docs/architecture.md; prints file:line for each
include that crosses a forbidden edge and exits 1 if there is one.

Run from the repository root (ctest runs it as the test check_layers). Debian's
/usr/bin/python3, standard library only.
"""
import os
import re
import sys

# Layer -> the layers it may include besides itself (README "Layout").
ALLOWED = {
    "core": set(),
    "system": {"core"},
    "blade": {"core"},
    "fem": {"blade", "core"},
    "aero": {"core"},
    "model": {"system", "fem", "aero", "blade", "core"},
    "solve": {"system", "core"},
    "analysis": {"model", "solve", "fem", "aero", "blade", "system", "core"},
    "io": {"analysis", "model", "solve", "fem", "aero", "blade", "system", "core"},
    "study": {"io", "analysis", "model", "solve", "fem", "aero", "blade", "system", "core"},
}
ALLOWED["apps"] = set(ALLOWED) | {"apps"}

FILE_LAYER = {}

# Test-only folders of tests/: the layers they may include.
TEST_FOLDERS = {
    "problems": {"system", "core"},  # the test problems (rotoraero::problems)
    "apps": set(ALLOWED["apps"]),
    "verification": set(ALLOWED["apps"]),
    "support": set(ALLOWED["apps"]),
    "fuzz": set(ALLOWED["study"]),
    "python": set(ALLOWED["apps"]),
}
# Includes of tests/ folders (not layers) that a test may use.
TEST_INCLUDES = {"problems", "support", "fuzz"}
# Tests read the shipped case files with the case reader (fixtures), whatever their layer.
TEST_FIXTURES = {"io/case_reader.h"}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([A-Za-z0-9_]+)/([^"]+)"')


def layer_of_include(path):
    """The layer an included "dir/file" belongs to (None: not a layer)."""
    if path in FILE_LAYER:
        return FILE_LAYER[path]
    top = path.split("/", 1)[0]
    return top if top in ALLOWED else None


def owner(relpath):
    """(layer of a source file, the set it may include, is_test)."""
    parts = relpath.split("/")
    if parts[0] == "src":
        inner = "/".join(parts[1:])
        layer = FILE_LAYER.get(inner, parts[1])
        if layer not in ALLOWED:
            return None, None, False
        return layer, ALLOWED[layer] | {layer}, False
    if parts[0] == "apps":
        return "apps", ALLOWED["apps"], False
    if parts[0] == "bench":
        return "bench", set(ALLOWED["apps"]), False
    if parts[0] == "tests" and len(parts) > 2:
        folder = parts[1]
        if folder in ALLOWED:
            return folder, ALLOWED[folder] | {folder}, True
        if folder in TEST_FOLDERS:
            return folder, TEST_FOLDERS[folder], True
    return None, None, False


def main():
    root = os.getcwd()
    errors = []
    checked = 0
    for top in ("src", "apps", "tests", "bench"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith((".h", ".cc", ".h.in")):
                    continue
                full = os.path.join(dirpath, name)
                rel = os.path.relpath(full, root).replace(os.sep, "/")
                layer, allowed, is_test = owner(rel)
                if layer is None:
                    continue
                with open(full, encoding="utf-8") as f:
                    for lineno, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        checked += 1
                        path = m.group(1) + "/" + m.group(2)
                        if is_test and (m.group(1) in TEST_INCLUDES or path in TEST_FIXTURES):
                            continue
                        if layer == "bench" and m.group(1) == "problems":
                            continue
                        target = layer_of_include(path)
                        if target is None:
                            if top == "apps" and m.group(1) == "apps":
                                continue
                            errors.append(f"{rel}:{lineno}: #include \"{path}\": "
                                          f"\"{m.group(1)}/\" is not a layer")
                            continue
                        if target not in allowed:
                            errors.append(f"{rel}:{lineno}: #include \"{path}\": "
                                          f"{layer} may not use {target} (may use: "
                                          f"{', '.join(sorted(allowed - {layer})) or 'nothing'})")
    for e in errors:
        print(e)
    if errors:
        print(f"check_layers: {len(errors)} forbidden include(s) (docs/architecture.md)")
        return 1
    print(f"check_layers: {checked} includes follow the layer table")
    return 0


if __name__ == "__main__":
    sys.exit(main())
