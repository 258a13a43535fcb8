"""Setting one key of a scene file (docs/scene-format.md) in its text, keeping everything else
(comments, order, the other keys) as it was, so a derived scene reads like its source.

Handles what the scene format uses: `[table]` headers and `key = value` lines, a value that
spans lines while its brackets are open. The result is checked by parsing it.
"""
import re
import tomllib


def _scan(text):
    """(index, character, bracket depth after it) for each character outside strings, up to a
    comment."""
    depth, quote = 0, None
    for i, ch in enumerate(text):
        if quote:
            if ch == quote:
                quote = None
            continue
        if ch in "\"'":
            quote = ch
            continue
        if ch == "#":
            return
        if ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        yield i, ch, depth


def _balance(line):
    """How many brackets the line leaves open."""
    depth = 0
    for _, _, depth in _scan(line):
        pass
    return depth


def set_key(text, table, key, value):
    """`text` with `key = value` in `[table]` (value: a TOML literal, e.g. '"0.1 um"', '1e-6',
    '[]'), replacing the key's line(s) if the table has it, else inserted after the header;
    the table is appended if the scene has none. Raises ValueError if the result is not TOML."""
    lines = text.splitlines()
    header = re.compile(rf"^\s*\[\s*{re.escape(table)}\s*\]\s*(#.*)?$")
    start = next((i for i, line in enumerate(lines) if header.match(line)), None)
    new = f"{key} = {value}"
    if start is None:
        lines += ["", f"[{table}]", new]
    else:
        end = next((i for i in range(start + 1, len(lines)) if lines[i].lstrip().startswith("[")),
                   len(lines))
        assignment = re.compile(rf"^\s*{re.escape(key)}\s*=")
        at = next((i for i in range(start + 1, end) if assignment.match(lines[i])), None)
        if at is None:
            lines.insert(start + 1, new)
        else:
            last, depth = at, _balance(lines[at])
            while depth > 0 and last + 1 < end:
                last += 1
                depth += _balance(lines[last])
            lines[at:last + 1] = [new]
    out = "\n".join(lines) + "\n"
    try:
        tomllib.loads(out)
    except tomllib.TOMLDecodeError as e:
        raise ValueError(f"setting {table}.{key} = {value} leaves the scene unreadable: {e}")
    return out


def _inline_table_span(line, start):
    """The index just past the `}` closing the inline table opened at line[start] == '{'."""
    for i, ch, depth in _scan(line[start:]):
        if ch in "]}" and depth == 0:
            return start + i + 1
    raise ValueError(f"an inline table that does not close on its line: {line.strip()}")


def _top_level_items(inner):
    """The comma-separated items of an inline table's inside, split at top-level commas."""
    items, begin = [], 0
    for i, ch, depth in _scan(inner):
        if ch == "," and depth == 0:
            items.append(inner[begin:i])
            begin = i + 1
    items.append(inner[begin:])
    return [item for item in items if item.strip()]


def set_inline(text, array_table, key, subkey, value):
    """`text` with `subkey = value` inside the one-line inline table `key = { ... }` of every
    `[[array_table]]` entry that has that key (e.g. every cell's `body.mesh_size`), replacing
    the subkey where it is set. Raises ValueError if no entry has the key or the result is not
    TOML."""
    lines = text.splitlines()
    section = None
    entry = re.compile(rf"^\s*{re.escape(key)}\s*=\s*\{{")
    edited = 0
    for i, line in enumerate(lines):
        stripped = line.strip()
        if stripped.startswith("["):
            section = stripped
            continue
        if section != f"[[{array_table}]]" or not entry.match(line):
            continue
        open_at = line.index("{")
        close_at = _inline_table_span(line, open_at)
        inner = line[open_at + 1:close_at - 1]
        parts = _top_level_items(inner)
        kept = [p.strip() for p in parts if not re.match(rf"^\s*{re.escape(subkey)}\s*=", p)]
        kept.append(f"{subkey} = {value}")
        lines[i] = line[:open_at] + "{ " + ", ".join(kept) + " }" + line[close_at:]
        edited += 1
    if edited == 0:
        raise ValueError(f"no [[{array_table}]] entry has an inline {key} = {{ ... }}")
    out = "\n".join(lines) + "\n"
    try:
        tomllib.loads(out)
    except tomllib.TOMLDecodeError as e:
        raise ValueError(f"setting {array_table}.{key}.{subkey} = {value} leaves the scene "
                         f"unreadable: {e}")
    return out
