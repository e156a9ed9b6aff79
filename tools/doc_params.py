#!/usr/bin/env python3
"""The docs' parameter tables, made from the nodes' schemas.

  ./env.sh python tools/doc_params.py           # rewrite the tables in doc/*.md
  ./env.sh python tools/doc_params.py --check   # exit 1 when a doc disagrees

A table stands between the lines ``<!-- params: NODE -->`` and ``<!-- /params -->``; every
node of ``ros/schemas.py`` has one (doc/nodes.md, the simulator's in doc/testbed.md).
"""
import glob
import argparse
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
try:                     # the built package (devel space: with its generated messages)
    import vision_tracking.msg  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(ROOT, 'src'))

from vision_tracking.ros.schemas import NODES  # noqa: E402

BLOCK = re.compile(r'(<!-- params: (\w+) -->\n)(.*?)(<!-- /params -->)', re.S)


def render(text):
    """``text`` with every table block made anew; raises KeyError for an unknown node."""
    return BLOCK.sub(lambda m: m.group(1) + NODES[m.group(2)].markdown() + '\n' + m.group(4),
                     text)


def blocks(text):
    return [m.group(2) for m in BLOCK.finditer(text)]


def docs():
    """{path: text} of README.md and doc/*.md."""
    out = {}
    for path in [os.path.join(ROOT, 'README.md')] + sorted(glob.glob(os.path.join(ROOT, 'doc',
                                                                                  '*.md'))):
        with open(path) as f:
            out[path] = f.read()
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--check', action='store_true')
    args = ap.parse_args()
    texts = docs()
    found = [n for t in texts.values() for n in blocks(t)]
    missing = sorted(set(NODES) - set(found))
    stale = [os.path.relpath(p, ROOT) for p, t in texts.items() if render(t) != t]
    if args.check:
        if stale or missing:
            print('parameter tables disagree with the schemas (%s)%s; run tools/doc_params.py'
                  % (', '.join(stale) or 'none stale',
                     ' (no table for %s)' % ', '.join(missing) if missing else ''))
            return 1
        return 0
    for path, text in texts.items():
        new = render(text)
        if new != text:
            with open(path, 'w') as f:
                f.write(new)
    if missing:
        print('no table for: %s' % ', '.join(missing))
    return 0


if __name__ == '__main__':
    sys.exit(main())
