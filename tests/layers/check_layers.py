#!/usr/bin/env python3
"""Checks every #include of the core, the CLI and the adapters against the layers table.

The table is the "## Layers" section of docs/architecture.md, which says how it is read. For each
C/C++ file under an area's folders, each include is resolved to the file it names and so to that
file's area; an include of an area the including area may not use is a violation, printed as

  FILE:LINE: includes "HEADER" (AREA_OF_HEADER): RULE

Also violations: an include of a trispace header that does not exist, a C/C++ file under the
table's top folders (include/, src/, ...) that belongs to no area (a new area needs a row), a
folder of the table that does not exist, and an adapter's system header (the second table)
included outside that adapter.

Usage: check_layers.py [--root DIR] [--doc PATH]   (defaults: this repository, docs/architecture.md)
Exit status: 0 clean, 1 violations, 2 the table cannot be read. Python 3 standard library only.
"""
import argparse
import os
import re
import sys

SOURCE_SUFFIXES = (".hpp", ".h", ".hh", ".hxx", ".cpp", ".cc", ".cxx", ".ipp", ".inl")
SKIP_DIRS = {"node_modules", "__pycache__", ".git"}
INCLUDE_RE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
TICKS_RE = re.compile(r"`([^`]+)`")
NONE_MARKS = {"", "—", "-", "none"}


class TableError(Exception):
    pass


class Area:
    def __init__(self, index, name, adapter, folders):
        self.index = index
        self.name = name
        self.adapter = adapter
        self.folders = folders
        self.may_use = set()
        self.may_use_text = ""

    def label(self):
        return f"{self.name} ({'adapter' if self.adapter else f'layer {self.index + 1}'})"


def _cells(line):
    line = line.strip()
    if not line.startswith("|"):
        return None
    return [c.strip() for c in line.strip("|").split("|")]


def _tables(section_lines):
    """Markdown tables in the section: lists of (line number, cells), header row first."""
    tables, current = [], []
    for number, line in section_lines:
        cells = _cells(line)
        if cells is None:
            if current:
                tables.append(current)
            current = []
            continue
        if all(re.fullmatch(r":?-{3,}:?", c) for c in cells):
            continue  # the |---|---| row
        current.append((number, cells))
    if current:
        tables.append(current)
    return tables


def read_table(doc_path):
    """The areas in table order, and the external headers: [(prefix, owning area name)]."""
    try:
        with open(doc_path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise TableError(f"{doc_path}: cannot read ({e.strerror})")
    section, inside = [], False
    for number, line in enumerate(lines, 1):
        if line.startswith("## "):
            inside = line.strip() == "## Layers"
            continue
        if inside:
            section.append((number, line))
    if not section:
        raise TableError(f"{doc_path}: no '## Layers' section")

    areas_table = externals_table = None
    for table in _tables(section):
        header = [c.lower() for c in table[0][1]]
        if header[:1] == ["area"] and "may use" in header:
            areas_table = table
        elif header[:1] == ["external header"]:
            externals_table = table
    if areas_table is None:
        raise TableError(f"{doc_path}: the Layers section has no table 'area | folder | what it holds | may use'")
    header = [c.lower() for c in areas_table[0][1]]
    col_folder, col_use = header.index("folder"), header.index("may use")

    areas, by_name, uses = [], {}, []
    for number, cells in areas_table[1:]:
        if len(cells) != len(header):
            raise TableError(f"{doc_path}:{number}: {len(cells)} cells, the header has {len(header)}")
        names = TICKS_RE.findall(cells[0])
        if len(names) != 1:
            raise TableError(f"{doc_path}:{number}: the area cell needs one name in backticks, got {cells[0]!r}")
        folders = [f.rstrip("/") + "/" for f in TICKS_RE.findall(cells[col_folder])]
        if not folders:
            raise TableError(f"{doc_path}:{number}: area {names[0]} lists no folder in backticks")
        area = Area(len(areas), names[0], "(adapter)" in cells[0], folders)
        if area.name in by_name:
            raise TableError(f"{doc_path}:{number}: area {area.name} appears twice")
        areas.append(area)
        by_name[area.name] = area
        uses.append((number, area, cells[col_use]))

    for number, area, text in uses:
        area.may_use_text = text
        for part in text.split(","):
            part = part.strip()
            names = TICKS_RE.findall(part)
            if not names:
                if part not in NONE_MARKS:
                    raise TableError(f"{doc_path}:{number}: cannot read 'may use' part {part!r}")
                continue
            for name in names:
                if name not in by_name:
                    raise TableError(f"{doc_path}:{number}: 'may use' names {name}, which is no area of the table")
            if len(names) == 1:
                area.may_use.add(names[0])
            elif len(names) == 2 and ("…" in part or "..." in part):
                lo, hi = by_name[names[0]].index, by_name[names[1]].index
                if lo > hi:
                    raise TableError(f"{doc_path}:{number}: range {names[0]} … {names[1]} runs backwards")
                area.may_use.update(a.name for a in areas[lo:hi + 1])
            else:
                raise TableError(f"{doc_path}:{number}: cannot read 'may use' part {part!r}")

    externals = []
    for number, cells in (externals_table or [None])[1:]:
        owners = TICKS_RE.findall(cells[-1])
        if len(owners) != 1 or owners[0] not in by_name:
            raise TableError(f"{doc_path}:{number}: 'only in' needs one area of the table, got {cells[-1]!r}")
        for prefix in TICKS_RE.findall(cells[0]):
            externals.append((prefix, owners[0]))
    return areas, externals


class Tree:
    """The C/C++ files of the areas' folders, and where each include leads."""

    def __init__(self, root, areas):
        self.root = root
        self.areas = areas
        self.folders = sorted(((f, a) for a in areas for f in a.folders), key=lambda fa: -len(fa[0]))
        self.files = {}          # relative path -> area
        self.unowned = []        # files under a top folder that no area claims
        self.missing_folders = [(a, f) for a, f in ((a, f) for a in areas for f in a.folders)
                                if not os.path.isdir(os.path.join(root, f))]
        tops = sorted({f.split("/")[0] for a in areas for f in a.folders})
        for top in tops:
            for path in self._walk(top):
                area = self.area_of(path)
                if area is None:
                    self.unowned.append(path)
                else:
                    self.files[path] = area
        self.by_include_key = {}  # "trispace/qp/qp.hpp" -> path, for files under an include/ folder
        self.adapter_by_name = {}  # "cluster.hpp" -> [paths] of adapter files
        for path, area in self.files.items():
            parts = path.split("/")
            if "include" in parts:
                last = len(parts) - 1 - parts[::-1].index("include")
                self.by_include_key.setdefault("/".join(parts[last + 1:]), path)
            if area.adapter:
                self.adapter_by_name.setdefault(parts[-1], []).append(path)

    def _walk(self, top):
        base = os.path.join(self.root, top)
        if not os.path.isdir(base):
            return
        for dirpath, dirnames, filenames in os.walk(base):
            dirnames[:] = sorted(d for d in dirnames if d not in SKIP_DIRS)
            for name in sorted(filenames):
                if name.endswith(SOURCE_SUFFIXES):
                    yield os.path.relpath(os.path.join(dirpath, name), self.root).replace(os.sep, "/")

    def area_of(self, path):
        for folder, area in self.folders:
            if path.startswith(folder):
                return area
        return None

    def resolve(self, including, header):
        """The relative path of the file an include names, or None."""
        if header.startswith("trispace/"):
            return self.by_include_key.get(header)
        beside = os.path.normpath(os.path.join(os.path.dirname(including), header)).replace(os.sep, "/")
        if os.path.isfile(os.path.join(self.root, beside)):
            return beside
        found = self.adapter_by_name.get(header.split("/")[-1], [])
        return found[0] if len(found) == 1 else None


def check(root, doc):
    """Violations as printable lines, and the number of includes checked."""
    areas, externals = read_table(doc)
    tree = Tree(root, areas)
    problems = []
    for area, folder in tree.missing_folders:
        problems.append(f"{os.path.relpath(doc, root)}: area {area.name}: folder {folder} does not exist")
    for path in tree.unowned:
        problems.append(f"{path}: belongs to no area of the table (a new area needs a row in {os.path.relpath(doc, root)})")

    checked = 0
    for path, area in sorted(tree.files.items()):
        with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
            lines = f.read().splitlines()
        for number, line in enumerate(lines, 1):
            m = INCLUDE_RE.match(line)
            if not m:
                continue
            bracket, header = m.groups()
            closing = ">" if bracket == "<" else '"'
            where = f"{path}:{number}: includes {bracket}{header}{closing}"
            if bracket == "<" and not header.startswith("trispace/"):
                for prefix, owner in externals:
                    if (header.startswith(prefix) if prefix.endswith("/") else header == prefix) and owner != area.name:
                        problems.append(f"{where}: {area.name} -> {owner}'s system header: "
                                        f"only the {owner} adapter includes {prefix}")
                continue
            checked += 1
            target = tree.resolve(path, header)
            if target is None:
                problems.append(f"{where}: no such header in the areas' folders "
                                f"({'trispace/... is found under an include/ folder' if header.startswith('trispace/') else 'looked beside the file and among the adapters'})")
                continue
            used = tree.files.get(target) or tree.area_of(target)
            if used is None:
                problems.append(f"{where} ({target}): that file belongs to no area of the table")
                continue
            if used is area or used.name in area.may_use:
                continue
            if used.adapter and not area.adapter and area.name != "apps":
                rule = "the core never includes an adapter"
            elif not used.adapter and not area.adapter and used.index > area.index:
                rule = "an area uses only the areas below it, never one above"
            else:
                rule = "not in its row's 'may use'"
            may_use = area.may_use_text.replace("`", "")
            problems.append(f"{where} ({target}): {area.label()} -> {used.label()}: {rule}; "
                            f"{area.name} may use: {may_use}")
    return problems, checked, len(tree.files)


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=os.path.normpath(os.path.join(here, "..", "..")),
                        help="the source tree (default: this repository)")
    parser.add_argument("--doc", help="the table (default: ROOT/docs/architecture.md)")
    args = parser.parse_args(argv)
    doc = args.doc or os.path.join(args.root, "docs", "architecture.md")
    try:
        problems, checked, files = check(args.root, doc)
    except TableError as e:
        print(f"check_layers: {e}", file=sys.stderr)
        return 2
    for p in problems:
        print(p)
    print(f"check_layers: {checked} project includes in {files} files against the layers of "
          f"{os.path.relpath(doc, args.root)}: {len(problems)} violation{'s' if len(problems) != 1 else ''}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
