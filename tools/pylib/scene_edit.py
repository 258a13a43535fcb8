"""Setting one key of a scene file (docs/scene-format.md) in its text, keeping everything else
(comments, order, the other keys) as it was, so a derived scene reads like its source.

Handles what the scene format uses: `[table]` headers and `key = value` lines, a value that
spans lines while its brackets are open. The result is checked by parsing it.
"""
import re
import tomllib


def _balance(line):
    # Brackets outside strings; comments end the line.
    depth, quote = 0, None
    for ch in line:
        if quote:
            if ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif ch == "#":
            break
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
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
