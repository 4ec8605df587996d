#!/usr/bin/env python3
"""Prints the longest functions of the C++ sources, longest first.

  python3 tools/function_lengths.py [--top N] [--min LINES] [folder ...]   (default: src tools cost_functions)

A heuristic, not a parser: a function starts at a line at column 0 (free functions, out-of-class
methods) or at column 2 (methods defined inside a class) that holds a '(' and does not end with
';' (a declaration), and ends at the next line at the same column that starts with '}'. Lines
are counted from the signature to the closing brace. Flag blocks (DEFINE_*) and macros are
skipped.
"""
import argparse
import os
import re

SKIP = ('#', '//', '}', 'namespace', 'struct', 'class', 'using', 'typedef', 'DEFINE_', 'enum',
        'template', 'static_assert', 'return', 'if', 'for', 'while', 'switch', 'case', 'else')


def functions(path):
    lines = open(path, encoding='utf-8', errors='replace').read().split('\n')
    out, i = [], 0
    while i < len(lines):
        line = lines[i]
        indent = len(line) - len(line.lstrip(' '))
        body = line.strip()
        if (indent in (0, 2) and body and '(' in body and not body.startswith(SKIP) and
                not re.match(r'^(public|private|protected):', body)):
            # The signature runs to the first '{' (a definition) or ';' (a declaration).
            k = i
            while k < len(lines) and '{' not in lines[k] and not lines[k].rstrip().endswith(';'):
                k += 1
            one_liner = k < len(lines) and '}' in lines[k][lines[k].find('{'):]
            if k < len(lines) and '{' in lines[k] and not one_liner:
                close = ' ' * indent + '}'
                j = k
                while j < len(lines) and not (lines[j].startswith(close) and
                                              lines[j][len(close):len(close) + 1] != ' '):
                    j += 1
                if j < len(lines):
                    out.append((j - i + 1, i + 1, body[:90]))
                    i = j + 1
                    continue
            i = max(i, k) + 1
            continue
        i += 1
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('folders', nargs='*', default=['src', 'tools', 'cost_functions'])
    parser.add_argument('--top', type=int, default=25)
    parser.add_argument('--min', type=int, default=0)
    args = parser.parse_args()
    rows = []
    for folder in args.folders:
        for d, _, files in os.walk(folder):
            for f in sorted(files):
                if f.endswith(('.cc', '.h')):
                    p = os.path.join(d, f)
                    rows += [(n, p, s, name) for n, s, name in functions(p)]
    rows.sort(key=lambda r: -r[0])
    for n, p, s, name in rows[:args.top]:
        if n >= args.min:
            print(f'{n:5d}  {p}:{s}  {name}')


if __name__ == '__main__':
    main()
