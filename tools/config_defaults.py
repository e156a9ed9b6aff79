#!/usr/bin/env python3
"""config/*.yaml hold only what differs from the schemas: find (and drop) the rest.

  ./env.sh python tools/config_defaults.py           # list the values equal to a default
  ./env.sh python tools/config_defaults.py --drop    # remove those lines from the files

Every default is written once, in its schema (``ros/schemas.py``, the tables in doc/); a
config file that repeats one says nothing and goes stale when the default changes.
``--drop`` removes each such line (and the comment lines that continue it), then a section
left empty, and checks that every node's resolved params are the same as before.
"""
import argparse
import os
import re
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
try:                     # the built package (devel space: with its generated messages)
    import vision_tracking.msg  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(ROOT, 'src'))

from vision_tracking.ros.schemas import CONFIGS, NODES  # noqa: E402
from vision_tracking.params import flatten  # noqa: E402


def same(value, default):
    """A YAML value equal to a schema default (numbers by value, lists element-wise)."""
    if isinstance(default, (list, tuple)):
        return isinstance(value, (list, tuple)) and len(value) == len(default) and \
            all(same(v, d) for v, d in zip(value, default))
    if isinstance(default, bool) or isinstance(value, bool):
        return value is default
    if isinstance(default, (int, float)) and isinstance(value, (int, float)):
        return float(value) == float(default)
    return value == default


def sections(name):
    """[(section or None, node)] of config file ``name``."""
    target = CONFIGS[name]
    return [(None, target)] if isinstance(target, str) else list(target.items())


def redundant(name, data):
    """[(section, flat key)] of ``data`` (config ``name``) equal to their node's default."""
    out = []
    for section, node in sections(name):
        values = data if section is None else (data.get(section) or {})
        defaults = NODES[node].defaults()
        for k, v in flatten(values).items():
            if k in defaults and same(v, defaults[k]):
                out.append((section, k))
    return out


def resolved(name, data):
    return {section: dict(NODES[node].resolve(data if section is None else
                                              (data.get(section) or {})))
            for section, node in sections(name)}


_KEY = re.compile(r'^(\s*)([\w-]+):(.*)$')


def drop_lines(text, paths):
    """``text`` without the lines of the key ``paths`` ((section, 'a/b'): the file's
    nesting) and their continuation comments; sections left empty go too."""
    lines = text.split('\n')
    keep = [True] * len(lines)
    stack = []                                    # (indent, key)
    for i, line in enumerate(lines):
        m = _KEY.match(line)
        if not m or line.lstrip().startswith('#'):
            continue
        indent = len(m.group(1))
        while stack and stack[-1][0] >= indent:
            stack.pop()
        path = [k for _, k in stack] + [m.group(2)]
        value = m.group(3).split('#')[0].strip()
        if value:
            for section, key in paths:
                full = ([section] if section else []) + key.split('/')
                if full == path:
                    keep[i] = False
                    j = i + 1             # comment lines indented past the key continue it
                    while j < len(lines) and lines[j].strip().startswith('#') and \
                            len(lines[j]) - len(lines[j].lstrip()) > indent + len(m.group(2)):
                        keep[j] = False
                        j += 1
        else:
            stack.append((indent, m.group(2)))
    out = [ln for ln, k in zip(lines, keep) if k]
    # a section header whose children all went: drop it
    changed = True
    while changed:
        changed = False
        for i, line in enumerate(out):
            m = _KEY.match(line)
            if not m or m.group(3).split('#')[0].strip() or line.lstrip().startswith('#'):
                continue
            indent = len(m.group(1))
            j = i + 1
            while j < len(out) and (not out[j].strip() or out[j].lstrip().startswith('#')):
                j += 1
            child = j < len(out) and len(out[j]) - len(out[j].lstrip()) > indent
            if not child:
                del out[i]
                changed = True
                break
    return '\n'.join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--drop', action='store_true')
    args = ap.parse_args()
    found = 0
    for name in sorted(CONFIGS):
        path = os.path.join(ROOT, 'config', name)
        with open(path) as f:
            text = f.read()
        data = yaml.safe_load(text) or {}
        red = redundant(name, data)
        found += len(red)
        for section, key in red:
            print('%s: %s%s equals its default' % (name, section + '/' if section else '', key))
        if args.drop and red:
            new = drop_lines(text, red)
            after = yaml.safe_load(new) or {}
            if resolved(name, after) != resolved(name, data):
                sys.exit('%s: dropping the defaults would change a node\'s params' % name)
            with open(path, 'w') as f:
                f.write(new)
    return 1 if found and not args.drop else 0


if __name__ == '__main__':
    sys.exit(main())
