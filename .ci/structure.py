#!/usr/bin/env python3
"""Structure checks run by CI: no import circle between the files of any crate, and no
source file (Rust, and the Python package's) over 500 lines outside tests and SIMD kernels.

An edge A -> B means file A names an item that file B defines: through `use`, or a path
in code starting with `crate::`, `super::`, `self::` or a submodule's name. A name imported
through a re-export (`pub use`, or a `use` that a child reaches by `super::`) counts as an
edge to the file that defines it, not to the file that re-exports it. Module declarations
(`mod x;`) are not edges.
"""

import os
import re
import sys

MAX_LINES = 500
ITEM = re.compile(
    r"^(?:pub(?:\([^)]*\))?\s+)?(?:unsafe\s+)?(?:async\s+)?(?:const\s+)?"
    r"(?:struct|enum|fn|trait|type|const|static|union)\s+(\w+)",
    re.M,
)
MACRO = re.compile(r"^macro_rules!\s*(\w+)", re.M)
MOD_DECL = re.compile(r"^(?:pub(?:\([^)]*\))?\s+)?mod\s+(\w+)\s*;", re.M)
USE = re.compile(r"^\s*(?:pub(?:\([^)]*\))?\s+)?use\s+([^;]+);", re.M)
PATH = re.compile(r"(?<!\$)\b((?:crate|super|self|[a-z_][a-z0-9_]*)(?:::[A-Za-z_][A-Za-z0-9_]*)+)")
MACRO_BODY = re.compile(r"^\s*\$\(pub mod \$\w+;\)\*", re.M)


def strip(text):
    """Source without comments, strings and char literals (kept line structure)."""
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r'r#*"(?:.|\n)*?"#*', '""', text)
    text = re.sub(r'"(?:\\.|[^"\\])*"', '""', text, flags=re.S)
    text = re.sub(r"'(?:\\.|[^'\\])'", "' '", text)
    return text


def inline_modules(text):
    """Text with `super::` inside inline `mod name { ... }` blocks read as the file's own
    module (a test module's `use super::*` names its own file)."""
    out, pos = [], 0
    for m in re.finditer(r"\bmod\s+\w+\s*\{", text):
        if m.start() < pos:
            continue
        depth, i = 0, m.end() - 1
        while i < len(text):
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            if depth == 0:
                break
            i += 1
        out.append(text[pos : m.start()])
        out.append(text[m.start() : i + 1].replace("super::", "self::"))
        pos = i + 1
    out.append(text[pos:])
    return "".join(out)


def expand_use(tree):
    """`a::{b, c::{d as e}}` -> [(['a','b'], 'b'), (['a','c','d'], 'e')]."""
    out = []

    def walk(prefix, t):
        t = t.strip()
        if "{" in t:
            i = t.index("{")
            head = [s.strip() for s in t[:i].split("::") if s.strip()]
            for part in split_top(t[i + 1 : t.rindex("}")]):
                walk(prefix + head, part)
            return
        m = re.match(r"^(.*?)(?: as (\w+))?$", t)
        segs = [s.strip() for s in m.group(1).split("::") if s.strip()]
        if segs:
            out.append((prefix + segs, m.group(2) or segs[-1]))

    walk([], re.sub(r"\s+", " ", tree))
    return out


def split_top(t):
    parts, depth, cur = [], 0, ""
    for ch in t:
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append(cur)
            cur = ""
        else:
            cur += ch
    if cur:
        parts.append(cur)
    return [p for p in parts if p]


class Crate:
    def __init__(self, root_file):
        self.files = {}  # module path tuple -> file
        self.text = {}
        self.items = {}  # module -> names it defines
        self.uses = {}  # module -> {name bound by a use: its path}
        self.children = {}  # module -> its submodules' names
        self.load((), root_file)

    def load(self, module, path):
        self.files[module] = path
        text = inline_modules(strip(open(path, encoding="utf-8").read()))
        self.text[module] = text
        names = set(ITEM.findall(text)) | set(MACRO.findall(text))
        self.items[module] = names
        binds = {}
        for tree in USE.findall(text):
            for segs, alias in expand_use(tree):
                if alias == "self":
                    alias = segs[-2] if len(segs) > 1 else alias
                    segs = segs[:-1]
                binds[alias] = segs
        self.uses[module] = binds
        base = os.path.dirname(path)
        stem = os.path.splitext(os.path.basename(path))[0]
        sub = base if stem in ("lib", "main", "mod") else os.path.join(base, stem)
        kids = MOD_DECL.findall(text)
        # A macro that declares modules (the scene registry): its list names them.
        if MACRO_BODY.search(text):
            kids += re.findall(r"^\s*(\w+)\s*::\s*\w+\s*,", text, re.M)
        self.children[module] = set()
        for kid in kids:
            for cand in (os.path.join(sub, kid + ".rs"), os.path.join(sub, kid, "mod.rs")):
                if os.path.exists(cand):
                    self.children[module].add(kid)
                    self.load(module + (kid,), cand)
                    break

    def start(self, module, first):
        """The module a path starting with `first` begins in, or None (another crate)."""
        if first == "crate":
            return ()
        if first == "self":
            return module
        if first == "super":
            return module[:-1]
        if first in self.children.get(module, ()):
            return module + (first,)
        return None

    def resolve(self, module, segs, seen=None):
        """The file that defines the item `segs` names from `module`, or None."""
        seen = seen or set()
        key = (module, tuple(segs))
        if key in seen:
            return None
        seen.add(key)
        cur = self.start(module, segs[0])
        if cur is None:
            # A name bound by a `use` of this module.
            if segs[0] in self.uses.get(module, {}) and segs[0] not in ("crate", "self", "super"):
                target = self.uses[module][segs[0]]
                return self.resolve(module, target + segs[1:], seen)
            return None
        rest = segs[1:]
        while rest and rest[0] == "super":
            cur, rest = cur[:-1], rest[1:]
        while rest:
            name = rest[0]
            if name in self.children.get(cur, ()):
                cur, rest = cur + (name,), rest[1:]
                continue
            if name in self.items.get(cur, ()):
                return self.files[cur]
            if name in self.uses.get(cur, {}):
                return self.resolve(cur, self.uses[cur][name] + rest[1:], seen)
            return self.files[cur]
        return self.files[cur]

    def edges(self):
        out = {f: set() for f in self.files.values()}
        for module, path in self.files.items():
            text = self.text[module]
            paths = [segs for tree in USE.findall(text) for segs, _ in expand_use(tree)]
            body = USE.sub("", text)
            paths += [p.split("::") for p in PATH.findall(body)]
            for segs in paths:
                if segs[-1] == "self":
                    segs = segs[:-1]
                target = self.resolve(module, segs)
                if target and target != path:
                    out[path].add(target)
        return out


def cycles(graph):
    """Strongly connected components of more than one file (Tarjan)."""
    index, low, stack, on, comps, counter = {}, {}, [], set(), [], [0]
    sys.setrecursionlimit(10000)

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                comps.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    return comps


def main():
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    os.chdir(repo)
    bad = False
    roots = []
    for group in ("crates", "apps"):
        for name in sorted(os.listdir(group)):
            src = os.path.join(group, name, "src")
            for root in ("lib.rs", "main.rs"):
                if os.path.exists(os.path.join(src, root)):
                    roots.append((src, root))
    roots.append(("python/src", "lib.rs"))
    for root in ("lib.rs", "main.rs"):
        roots.append(("examples/gpu/src", root))
    for src, root in roots:
        crate = Crate(os.path.join(src, root))
        for comp in cycles(crate.edges()):
            bad = True
            print(f"error: import circle in {src}/{root}: " + " <-> ".join(comp))
    for group in ("crates", "apps", "python", "examples/gpu"):
        for dirpath, _, files in os.walk(group):
            if "/tests" in dirpath or "/benches" in dirpath or "/examples" in dirpath:
                continue
            for f in files:
                source = f.endswith(".rs") or (group == "python" and f.endswith(".py"))
                if not source or f == "tests.rs" or "simd" in f:
                    continue
                p = os.path.join(dirpath, f)
                n = sum(1 for _ in open(p, encoding="utf-8"))
                if n > MAX_LINES:
                    bad = True
                    print(f"error: {p} has {n} lines; expected at most {MAX_LINES}")
    if bad:
        sys.exit(1)
    print(f"no import circles in {len(roots)} crate roots; no source file over {MAX_LINES} lines")


if __name__ == "__main__":
    main()
