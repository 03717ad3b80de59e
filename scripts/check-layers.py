#!/usr/bin/env python3
"""Checks littoral's include structure: exits 1, naming each offence, when

  * a module includes a module above it in LAYERS (dependencies point down: docs/design.md), or
  * components (a header and its source, e.g. render/view.hpp + render/view.cpp) include each
    other in a cycle, inside a module or across modules.

A component depends on another when its header or source includes the other's header.
`check-layers.py [ROOT]` checks the tree at ROOT (default: the repository); `--self-test` runs
the checker on small trees with a known offence each and fails if it misses one.
"""

import re
import sys
import tempfile
from pathlib import Path

# The modules from the bottom up: each may include only itself and those before it. The same
# order as src/CMakeLists.txt; data-prep lives beside src/ but is a module like the others.
LAYERS = [
    "core", "geo", "radiometry", "lcc", "terrain", "package", "data-prep", "clipmap", "ocean", "wake", "emitters",
    "ladar", "vessel", "output", "points", "scene", "world", "gl", "render", "app",
]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.MULTILINE)


def module_dirs(root):
    dirs = {}
    for name in LAYERS:
        for base in (root / "src" / name, root / name):
            if base.is_dir():
                dirs[name] = base
    return dirs


def component_of(path, base, module):
    """render/detail/x.cpp -> render/detail/x"""
    return module + "/" + str(path.relative_to(base).with_suffix(""))


def scan(root):
    """Components with their module and the components they include."""
    components = {}
    for module, base in module_dirs(root).items():
        for path in sorted(base.rglob("*")):
            if path.suffix not in (".hpp", ".cpp") or not path.is_file():
                continue
            name = component_of(path, base, module)
            entry = components.setdefault(name, {"module": module, "includes": set(), "files": []})
            entry["files"].append(str(path.relative_to(root)))
            for target in INCLUDE.findall(path.read_text(errors="replace")):
                head = target.split("/", 1)[0]
                if head in LAYERS and target.endswith(".hpp"):
                    entry["includes"].add((target[: -len(".hpp")], str(path.relative_to(root))))
    return components


def upward_includes(components):
    rank = {name: i for i, name in enumerate(LAYERS)}
    offences = []
    for name, entry in sorted(components.items()):
        for target, file in sorted(entry["includes"]):
            target_module = target.split("/", 1)[0]
            if rank[target_module] > rank[entry["module"]]:
                offences.append(f"{file}: module '{entry['module']}' includes \"{target}.hpp\" of "
                                f"'{target_module}', which lies above it")
    return offences


def cycles(components):
    graph = {name: sorted({t for t, _ in entry["includes"] if t in components and t != name})
             for name, entry in components.items()}
    index, low, stack, on_stack, found = {}, {}, [], set(), []
    counter = [0]

    def strongconnect(v):  # Tarjan's strongly connected components, iterative
        work = [(v, 0)]
        while work:
            node, i = work.pop()
            if i == 0:
                index[node] = low[node] = counter[0]
                counter[0] += 1
                stack.append(node)
                on_stack.add(node)
            recurse = False
            for j in range(i, len(graph[node])):
                w = graph[node][j]
                if w not in index:
                    work.append((node, j + 1))
                    work.append((w, 0))
                    recurse = True
                    break
                if w in on_stack:
                    low[node] = min(low[node], index[w])
            if recurse:
                continue
            if low[node] == index[node]:
                group = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    group.append(w)
                    if w == node:
                        break
                if len(group) > 1:
                    found.append(sorted(group))
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[node])

    for v in sorted(graph):
        if v not in index:
            strongconnect(v)
    return [f"include cycle between components: {' <-> '.join(group)}" for group in found]


def check(root):
    components = scan(root)
    return upward_includes(components) + cycles(components)


def self_test():
    cases = {
        "upward": {"src/core/a.hpp": '#include "render/b.hpp"\n', "src/render/b.hpp": ""},
        "cycle": {"src/render/a.hpp": '#include "render/b.hpp"\n', "src/render/b.hpp": "",
                  "src/render/b.cpp": '#include "render/a.hpp"\n'},
        "clean": {"src/render/a.hpp": '#include "core/b.hpp"\n', "src/core/b.hpp": ""},
    }
    ok = True
    for name, files in cases.items():
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            for path, text in files.items():
                (root / path).parent.mkdir(parents=True, exist_ok=True)
                (root / path).write_text(text)
            offences = check(root)
            if (name == "clean") != (not offences):
                print(f"self-test '{name}': expected {'none' if name == 'clean' else 'an offence'}, "
                      f"got {offences}")
                ok = False
    print("check-layers self-test:", "passed" if ok else "FAILED")
    return 0 if ok else 1


def main(argv):
    if "--self-test" in argv:
        return self_test()
    root = Path(argv[1]) if len(argv) > 1 else Path(__file__).resolve().parent.parent
    offences = check(root)
    for offence in offences:
        print(offence)
    count = len(scan(root))
    print(f"check-layers: {count} components in {len(LAYERS)} layers, {len(offences)} offence(s)")
    return 1 if offences else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
