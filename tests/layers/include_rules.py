#!/usr/bin/env python3
"""The include rules of docs/architecture.md, as a test.

Reads the allowed module edges from the ```include-rules block of docs/architecture.md, derives
the include graph from the sources (every `#include "module/..."` of every .h/.cpp of a module)
and fails on
  - an include edge the block does not allow,
  - a module missing from the block (a new folder must say what it may include),
  - an include edge that CMake does not link: module A includes B, but B's library is not
    reachable from A's target through target_link_libraries (PUBLIC links are transitive),
  - a header of A that includes B while A reaches B only through PRIVATE links (users of A's
    header would then compile against B without linking it).

Usage: include_rules.py SOURCE_ROOT
"""
import os
import re
import sys

ROOT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")

# The library target of each module whose CMake links are checked.
TARGETS = {
    "learning": "pitch_learning", "sim": "pitch_sim", "render": "pitch_render",
    "agents": "pitch_agents", "worlds": "pitch_worlds", "tools/runs": "pitch_runs",
    "tools/stats": "pitch_stats", "tools/report": "pitch_report", "tools/check": "pitch_check",
    "tools/pitch": "pitch", "tools/python": "pitch_python",
}
# Targets nothing links (a program, the Python extension): their headers expose nobody.
LEAVES = {"pitch", "pitch_python"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def read_rules():
    text = open(os.path.join(ROOT, "docs", "architecture.md"), encoding="utf-8").read()
    m = re.search(r"```include-rules\n(.*?)```", text, re.S)
    if not m:
        sys.exit("docs/architecture.md: no ```include-rules block")
    rules = {}
    for n, line in enumerate(m.group(1).splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        module, _, allowed = line.partition(":")
        rules[module.strip()] = {a.strip() for a in allowed.split(",") if a.strip()}
    return rules


def module_of(path, modules):
    best = None
    for m in modules:
        if path == m or path.startswith(m + "/"):
            if best is None or len(m) > len(best):
                best = m
    return best


def source_modules():
    """Every folder holding C++ sources outside tests/ and build trees, as module names."""
    found = set()
    for top in ("learning", "sim", "render", "agents", "worlds", "tools"):
        for root, dirs, files in os.walk(os.path.join(ROOT, top)):
            dirs[:] = [d for d in dirs if d not in ("build", "findings", "seeds", "examples")]
            if any(f.endswith((".h", ".cpp")) for f in files):
                rel = os.path.relpath(root, ROOT)
                found.add(rel if top == "tools" else top)
    return found


def include_edges(modules):
    edges = {}  # (from, to) -> [(file, is_header)]
    for m in modules:
        for root, dirs, files in os.walk(os.path.join(ROOT, m)):
            dirs[:] = [d for d in dirs if d not in ("build",)]
            for f in files:
                if not f.endswith((".h", ".cpp")):
                    continue
                path = os.path.join(root, f)
                rel = os.path.relpath(path, ROOT)
                if module_of(rel, modules) != m:
                    continue
                for inc in INCLUDE.findall(open(path, encoding="utf-8", errors="replace").read()):
                    to = module_of(inc, modules)
                    if to and to != m:
                        edges.setdefault((m, to), []).append((rel, f.endswith(".h")))
    return edges


def cmake_links():
    """target -> [(scope, linked target)] from every CMakeLists.txt of the project."""
    links = {}
    alias = re.compile(r"pitch::(\w+)")
    for top in ("learning", "sim", "render", "agents", "worlds", "tools"):
        for root, dirs, files in os.walk(os.path.join(ROOT, top)):
            if "CMakeLists.txt" not in files:
                continue
            text = open(os.path.join(root, "CMakeLists.txt"), encoding="utf-8").read()
            for m in re.finditer(r"target_link_libraries\(\s*(\S+)(.*?)\)", text, re.S):
                target, body = m.group(1), m.group(2)
                scope = "PUBLIC"
                for tok in body.split():
                    if tok in ("PUBLIC", "PRIVATE", "INTERFACE"):
                        scope = tok
                        continue
                    tok = alias.sub(r"pitch_\1", tok)
                    links.setdefault(target, []).append((scope, tok))
    return links


def reachable(target, links, public_only):
    """Targets linked from `target`; through their PUBLIC/INTERFACE links onwards."""
    seen, stack = set(), []
    for scope, t in links.get(target, []):
        if not public_only or scope != "PRIVATE":
            stack.append(t)
    while stack:
        t = stack.pop()
        if t in seen:
            continue
        seen.add(t)
        stack += [u for s, u in links.get(t, []) if s != "PRIVATE"]
    return seen


def main():
    rules = read_rules()
    modules = source_modules()
    problems = []
    for m in sorted(modules - rules.keys()):
        problems.append(f"{m}: a module docs/architecture.md's include-rules block does not list")
    edges = include_edges(modules | rules.keys())
    links = cmake_links()
    for (a, b), where in sorted(edges.items()):
        files = ", ".join(sorted({w for w, _ in where})[:3])
        if a in rules and b not in rules[a]:
            problems.append(f"{a} -> {b}: not allowed by docs/architecture.md ({files})")
            continue
        ta, tb = TARGETS.get(a), TARGETS.get(b)
        if not ta or not tb:
            continue
        if tb not in reachable(ta, links, public_only=False):
            problems.append(f"{a} -> {b}: {ta} includes {tb}'s headers without linking it ({files})")
        elif ta not in LEAVES and any(h for _, h in where) and tb not in reachable(ta, links, public_only=True):
            headers = ", ".join(sorted({w for w, h in where if h})[:3])
            problems.append(f"{a} -> {b}: a header of {ta} exposes {tb}, linked PRIVATE only "
                            f"({headers})")
    print(f"include rules: {len(modules)} modules, {len(edges)} module edges, "
          f"{len(problems)} problems")
    for p in problems:
        print("  " + p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
