"""Print pip constraints (``name==version``) for every Python distribution that the
interpreter running this finds outside a venv: the distribution's packages (apt's, e.g.
Debian's or Ubuntu's python3-numpy) and any installed system-wide. ``tools/setup.sh`` gives
them to pip in a venv made with --system-site-packages, so that pip never installs a
second copy of a library the distribution has (doc/setup.md).

    /usr/bin/python3 tools/distribution_constraints.py > constraints.txt
"""
import site
import sys

try:
    from importlib import metadata
except ImportError:                      # Python < 3.8
    import importlib_metadata as metadata


def main():
    paths = [p for p in site.getsitepackages() if 'dist-packages' in p or
             'site-packages' in p]
    seen = {}
    for dist in metadata.distributions(path=paths):
        name = dist.metadata['Name']
        # the venv's own installers are the venv's
        if name and dist.version and name.lower() not in ('pip', 'setuptools', 'wheel'):
            seen.setdefault(name.lower(), '%s==%s' % (name, dist.version))
    for line in sorted(seen.values(), key=str.lower):
        print(line)
    return 0


if __name__ == '__main__':
    sys.exit(main())
