#!/usr/bin/env python3
"""The core's layer rule, checked: a file of core/src/<layer>/ includes only
its own layer and the layers below it (core/CMakeLists.txt lists them bottom
to top), and an installed header (core/include/ralign/) counts as the layer
that implements it. Prints every include that points up and exits 1 if
there is one; with no finding, the folders cannot form a cycle.

Usage: check_layers.py CORE_DIR
"""
import os
import re
import sys

# The layer of each installed header: where its declarations are implemented.
FACE = {
    "errors": "support", "stop_check": "support", "types": "support", "allocator": "support",
    "mesh": "mesh", "tet_mesh": "mesh",
    "quality": "metric",
    "curve_spec": "curves", "spline": "curves", "surface_spec": "curves",
    "options": "state", "tuning": "state", "report": "state", "alignment_state": "state",
    "aligner": "step", "tet_aligner": "step",
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def layers(core):
    text = open(os.path.join(core, "CMakeLists.txt")).read()
    m = re.search(r"set\(ralign_core_layers\s+([^)]*)\)", text)
    return m.group(1).split()


def layer_of_include(path, order):
    head, _, name = path.partition("/")
    if head == "ralign":
        stem = os.path.splitext(name)[0]
        return FACE.get(stem, "?" + stem)
    return head if head in order else None


def main(core):
    order = layers(core)
    rank = {name: i for i, name in enumerate(order)}
    findings = []
    files = []
    for layer in order:
        folder = os.path.join(core, "src", layer)
        if not os.path.isdir(folder):
            findings.append(f"core/src/{layer}: a layer CMakeLists.txt names has no folder")
            continue
        for name in sorted(os.listdir(folder)):
            files.append((os.path.join(folder, name), layer, f"core/src/{layer}/{name}"))
    for name in sorted(os.listdir(os.path.join(core, "src"))):
        if name not in rank:
            findings.append(f"core/src/{name}: not a layer of core/CMakeLists.txt")
    face_dir = os.path.join(core, "include", "ralign")
    for name in sorted(os.listdir(face_dir)):
        stem = os.path.splitext(name)[0]
        if stem not in FACE:
            findings.append(f"core/include/ralign/{name}: an installed header with no layer "
                            "(tests/layers/check_layers.py FACE)")
            continue
        files.append((os.path.join(face_dir, name), FACE[stem], f"core/include/ralign/{name}"))
    for path, layer, shown in files:
        installed = shown.startswith("core/include/")
        for line_no, inc in enumerate_includes(path):
            target = layer_of_include(inc, order)
            if target is None:
                continue  # a file of its own folder by bare name, or a system header
            if target.startswith("?"):
                findings.append(f"{shown}:{line_no}: includes {inc}, not an installed header")
            elif installed and not inc.startswith("ralign/"):
                findings.append(f"{shown}:{line_no}: an installed header includes the "
                                f"internal {inc}")
            elif rank[target] > rank[layer]:
                findings.append(f"{shown}:{line_no}: layer {layer} includes {inc} of the "
                                f"higher layer {target}")
    for f in findings:
        print(f)
    print(f"{len(files)} files of {len(order)} layers checked, {len(findings)} findings")
    return 1 if findings else 0


def enumerate_includes(path):
    text = open(path).read()
    for m in INCLUDE.finditer(text):
        yield text.count("\n", 0, m.start()) + 1, m.group(1)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
