"""Reader of the bad-input table tests/cases/bad_inputs.txt (its header gives the format),
the same rows as tests/cases/bad_input_table.hpp reads for the C++ tests. Texts are bytes:
some rows are not UTF-8 on purpose."""
import os


class TableError(Exception):
    pass


def _tokens(line, where):
    """Bare words (str) and quoted strings (bytes, escapes decoded), with a quoted flag."""
    out, i = [], 0
    while i < len(line):
        if line[i] in " \t":
            i += 1
            continue
        if line[i] != '"':
            j = i
            while j < len(line) and line[j] not in " \t":
                j += 1
            out.append((line[i:j], False))
            i = j
            continue
        tok, i = bytearray(), i + 1
        while True:
            if i >= len(line):
                raise TableError("%s: unterminated string" % where)
            c = line[i]
            if c == '"':
                break
            if c != "\\":
                tok += c.encode("ascii")
                i += 1
                continue
            e = line[i + 1] if i + 1 < len(line) else ""
            if e in ("n", "t", '"', "\\"):
                tok += {"n": b"\n", "t": b"\t", '"': b'"', "\\": b"\\"}[e]
                i += 2
            elif e == "x":
                tok.append(int(line[i + 2:i + 4], 16))
                i += 4
            else:
                raise TableError("%s: unknown escape \\%s" % (where, e))
        out.append((bytes(tok), True))
        i += 1
    return out


def _edit(t, k, base, where):
    """The text an EDIT starting at t[k] makes, and the index after it."""
    op = t[k][0]

    def arg(n):
        if k + n >= len(t):
            raise TableError("%s: %s needs %d argument(s)" % (where, op, n))
        return t[k + n][0]

    def find(s):
        at = base.find(s)
        if at < 0:
            raise TableError("%s: %r is not in the base case" % (where, s))
        return at
    if op == "valid":
        return base, k + 1
    if op == "replace":
        return base.replace(arg(1), arg(2), 1), k + 3
    if op == "append":
        return base + arg(1), k + 2
    if op == "prepend":
        return arg(1) + base, k + 2
    if op == "cut_before":
        return base[:find(arg(1))], k + 2
    if op == "cut_after":
        return base[:find(arg(1)) + int(arg(2))], k + 3
    if op == "literal":
        return arg(1), k + 2
    raise TableError("%s: unknown edit %r" % (where, op))


def read(table_path):
    """The rows as dicts: what, line, file_row, name, missing, directory, text (bytes), sets
    and expected (str lists), file_expected (the parts when read from a file)."""
    with open(os.path.join(os.path.dirname(table_path), "bad_inputs_base.toml"), "rb") as f:
        base = f.read()
    rows = []
    with open(table_path, encoding="ascii") as f:
        lines = f.read().split("\n")
    for number, line in enumerate(lines, 1):
        where = "%s:%d" % (table_path, number)
        t = _tokens(line, where)
        if not t or (not t[0][1] and t[0][0].startswith("#")):
            continue
        if not t[0][1] or len(t) < 2:
            raise TableError("%s: a row starts with its quoted name and an edit" % where)
        row = dict(what=t[0][0].decode(), line=number, file_row=False, name=None, missing=False,
                   directory=False, text=b"", sets=[], expected=[], file_expected=[])
        k = 1
        if t[k] == ("file", False):
            row["file_row"], row["name"], k = True, t[k + 1][0].decode(), k + 2
            if t[k][0] in ("missing", "directory") and not t[k][1]:
                row[t[k][0]] = True
                k += 1
            else:
                row["text"], k = _edit(t, k, base, where)
        else:
            row["text"], k = _edit(t, k, base, where)
        target = None
        while k < len(t):
            word, quoted = t[k]
            if not quoted and word == "set" and k + 1 < len(t):
                row["sets"].append(t[k + 1][0].decode())
                k += 1
            elif not quoted and word in ("expect", "file_expect"):
                target = row["expected" if word == "expect" else "file_expected"]
            elif quoted and target is not None:
                target.append(word.decode())
            else:
                raise TableError("%s: unexpected %r" % (where, word))
            k += 1
        if not row["expected"]:
            raise TableError("%s: no expect parts" % where)
        rows.append(row)
    return rows


def expected_from_file(row):
    return row["file_expected"] or row["expected"]
