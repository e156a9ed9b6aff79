#!/usr/bin/env python3
"""The README's parameter tables, made from the nodes' schemas.

  ./env.sh python tools/readme_params.py           # rewrite the tables in README.md
  ./env.sh python tools/readme_params.py --check   # exit 1 when README.md disagrees

A table stands between the lines ``<!-- params: NODE -->`` and ``<!-- /params -->``.
"""
import argparse
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
try:                     # the built package (devel space: with its generated messages)
    import vision_tracking.msg  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(ROOT, 'src'))

from vision_tracking.nodes.schemas import NODES  # noqa: E402

BLOCK = re.compile(r'(<!-- params: (\w+) -->\n)(.*?)(<!-- /params -->)', re.S)


def render(text):
    """``text`` with every table block made anew; raises KeyError for an unknown node."""
    return BLOCK.sub(lambda m: m.group(1) + NODES[m.group(2)].markdown() + '\n' + m.group(4),
                     text)


def blocks(text):
    return [m.group(2) for m in BLOCK.finditer(text)]


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--check', action='store_true')
    ap.add_argument('--readme', default=os.path.join(ROOT, 'README.md'))
    args = ap.parse_args()
    with open(args.readme) as f:
        text = f.read()
    new = render(text)
    missing = sorted(set(NODES) - set(blocks(text)))
    if args.check:
        if new != text or missing:
            print('README.md parameter tables disagree with the schemas%s; run '
                  'tools/readme_params.py' % (' (no table for %s)' % ', '.join(missing)
                                              if missing else ''))
            return 1
        return 0
    with open(args.readme, 'w') as f:
        f.write(new)
    if missing:
        print('no table for: %s' % ', '.join(missing))
    return 0


if __name__ == '__main__':
    sys.exit(main())
