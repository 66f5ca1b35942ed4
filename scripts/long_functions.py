#!/usr/bin/env python3
"""Lists the non-test C++ functions longer than N lines (default 80), longest first.

    /usr/bin/python3 scripts/long_functions.py [--lines 80] [--count] [PATH ...]

A function is a brace block at namespace or class scope whose header (the text since the previous
declaration) ends in a parameter list, optionally followed by qualifiers or a constructor's initialiser
list; its length runs from the header's first line to the closing brace, comments and blank lines
included. Lambdas and local classes count as part of the function around them. Comments, string and
character literals and preprocessor lines are blanked first, so their braces do not count. Paths default
to the repository; tests/, fuzz/ and build directories are skipped. Exit status 0 always; --count prints
only the number of functions over the limit.
"""
import argparse
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SKIP_DIRS = {"tests", "fuzz", ".git"}
EXTENSIONS = (".cpp", ".cc", ".h", ".hpp")
SCOPE_WORDS = re.compile(r"\b(namespace|class|struct|union|enum)\b|extern\s+\"C\"")
CONTROL_WORDS = {"if", "for", "while", "switch", "catch", "return", "sizeof", "decltype", "alignof"}
ACCESS = re.compile(r"^\s*(public|private|protected)\s*:(?!:)")
ACCESS_ONLY = re.compile(r"\s*(public|private|protected)\s*:")


def blank_non_code(text):
    """Replaces comments, literals and preprocessor lines by spaces, keeping newlines."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            # Preprocessor line, with continuations.
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append(" \n")
                    i += 2
                    continue
                out.append(" ")
                i += 1
            continue
        if c == "\n":
            out.append(c)
            line_start = True
            i += 1
            continue
        if not c.isspace():
            line_start = False
        if text.startswith("//", i):
            while i < n and text[i] != "\n":
                out.append(" ")
                i += 1
            continue
        if text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
            continue
        m = re.match(r'R"([^(\s]*)\(', text[i:i + 20])
        if m:
            close = ")" + m.group(1) + '"'
            end = text.find(close, i + m.end())
            end = n if end < 0 else end + len(close)
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
            continue
        if c in "\"'" and not (c == "'" and i > 0 and text[i - 1].isalnum()):  # 1'000 digit separators
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j + 1, n) - i))
            i = j + 1
            continue
        out.append(c)
        i += 1
    return "".join(out)


def strip_groups(s, open_c, close_c):
    """Removes balanced (...) or {...} groups (their contents) from s."""
    out, depth = [], 0
    for c in s:
        if c == open_c:
            if depth == 0:
                out.append(open_c + close_c)
            depth += 1
        elif c == close_c and depth > 0:
            depth -= 1
        elif depth == 0:
            out.append(c)
    return "".join(out)


def is_function_header(header):
    h = ACCESS.sub("", header).strip()
    if not h or SCOPE_WORDS.search(strip_groups(h, "(", ")")):
        return False
    flat = strip_groups(strip_groups(h, "{", "}"), "(", ")")
    if "=" in flat.replace("operator=", "").replace("==", "").replace("<=", "").replace(">=", "").replace("!=", ""):
        return False
    # The parameter list: the first "()" group; the word before it names the function.
    m = re.search(r"([~\w:<>]+|operator\s*\S+)\s*\(\)", flat)
    if not m or m.group(1).split("::")[-1] in CONTROL_WORDS:
        return False
    tail = flat[m.end():]
    qualifiers = r"(\s|const|noexcept|override|final|mutable|volatile|&|\(\)|->\s*[\w:<>,*&\s]+)*"
    return bool(re.fullmatch(qualifiers, tail) or re.match(r"\s*" + qualifiers + r":(?!:)", tail))


def functions(path):
    """Yields (first line, last line, name) of every function at namespace or class scope."""
    with open(path, encoding="utf-8", errors="replace") as f:
        code = blank_non_code(f.read())
    stack = []        # per open brace: "scope", "function" or "other"
    header = []       # characters since the previous declaration at scope level
    header_line = None
    line = 1
    start = None      # (line, name) of the function being read
    for c in code:
        if c == "\n":
            line += 1
        in_function = "function" in stack
        if in_function:
            if c == "{":
                stack.append("other")
            elif c == "}":
                kind = stack.pop()
                if kind == "function":
                    yield start[0], line, start[1]
                    header, header_line = [], None
            continue
        if c == "{":
            text = "".join(header)
            if is_function_header(text):
                flat = strip_groups(text, "(", ")")
                m = re.search(r"([~\w:<>]+|operator\s*\S+)\s*\(\)", flat)
                start = (header_line, m.group(1) if m else "?")
                stack.append("function")
            elif SCOPE_WORDS.search(strip_groups(text, "(", ")")) and "=" not in text:
                stack.append("scope")
                header, header_line = [], None
            else:
                stack.append("other")
                header.append(c)
            continue
        if c == "}":
            kind = stack.pop() if stack else "scope"
            if kind == "other":
                header.append(c)
            else:
                header, header_line = [], None
            continue
        if c == ";" and (not stack or stack[-1] == "scope"):
            header, header_line = [], None
            continue
        if stack and stack[-1] == "other":
            header.append(c)
            continue
        if header_line is None and not c.isspace():
            header_line = line
        header.append(c)
        if c == ":" and ACCESS_ONLY.fullmatch("".join(header)):
            header, header_line = [], None  # "public:" in a class body


def sources(paths):
    for p in paths:
        if os.path.isfile(p):
            yield p
            continue
        for d, dirs, files in os.walk(p):
            dirs[:] = sorted(x for x in dirs if x not in SKIP_DIRS and not x.startswith("build"))
            for name in sorted(files):
                if name.endswith(EXTENSIONS):
                    yield os.path.join(d, name)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lines", type=int, default=80, help="report functions longer than this")
    ap.add_argument("--count", action="store_true", help="print only the number of long functions")
    ap.add_argument("paths", nargs="*", default=[ROOT])
    args = ap.parse_args()
    found = []
    for path in sources(args.paths):
        for first, last, name in functions(path):
            length = last - first + 1
            if length > args.lines:
                found.append((length, os.path.relpath(path, ROOT), first, name))
    found.sort(key=lambda r: (-r[0], r[1], r[2]))
    if args.count:
        print(len(found))
        return 0
    for length, path, first, name in found:
        print(f"{length:5d}  {path}:{first}  {name}")
    print(f"{len(found)} functions over {args.lines} lines", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
