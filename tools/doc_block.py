#!/usr/bin/env python3
"""Replace a generated block of a doc with a file's text.

  python3 tools/doc_block.py DOC NAME SOURCE

The block is ``<!-- NAME -->`` ... ``<!-- /NAME -->`` in DOC (exactly one); its text
becomes SOURCE's. Exits 1 when DOC has no such block or SOURCE does not exist (e.g. no
``make test`` has written output/tests.md yet)."""
import re
import sys


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip())
        return 2
    doc, name, source = argv
    try:
        with open(source) as f:
            body = f.read()
    except OSError as e:
        print('doc_block: %s' % e)
        return 1
    with open(doc) as f:
        text = f.read()
    new, n = re.subn(r'(<!-- %s -->\n).*?(<!-- /%s -->)' % (name, name),
                     lambda m: m.group(1) + body.rstrip('\n') + '\n' + m.group(2), text,
                     flags=re.S)
    if n != 1:
        print('doc_block: %d <!-- %s --> blocks in %s' % (n, name, doc))
        return 1
    with open(doc, 'w') as f:
        f.write(new)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
