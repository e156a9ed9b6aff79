"""Compare two VT_CCL_RECORD files (test/conftest.py): the connected-components labels of
the same input images under two OpenCVs (the Python 3.8 tier's 4.2 and the distribution's).

    python tools/ccl_compare.py A B [--min-common N]

Exit 1 when an image both labelled got other labels, stats or centroids, or when fewer than
N distinct images (default 50) were labelled by both."""
import argparse
import sys


def read(path):
    out = {}
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) == 2:
                out.setdefault(parts[0], set()).add(parts[1])
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('a')
    ap.add_argument('b')
    ap.add_argument('--min-common', type=int, default=50)
    args = ap.parse_args(argv)
    a, b = read(args.a), read(args.b)
    common = sorted(set(a) & set(b))
    differ = [k for k in common if a[k] != b[k] or len(a[k]) > 1]
    print('ccl_compare: %d images labelled in %s, %d in %s, %d in both, %d labelled '
          'differently' % (len(a), args.a, len(b), args.b, len(common), len(differ)))
    if differ:
        print('ccl_compare: differing inputs (sha1): %s' % ' '.join(differ[:10]))
    if len(common) < args.min_common:
        print('ccl_compare: fewer than %d images in both: not a comparison' % args.min_common)
        return 1
    return 1 if differ else 0


if __name__ == '__main__':
    sys.exit(main())
