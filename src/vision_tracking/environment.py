"""The Python environment the package runs in: one copy of each library, and a pybullet
that works with the numpy beside it. ROS-free; the nodes call :func:`check` at start,
``tools/setup.sh`` runs this module after it built the venv.

A library found twice on ``sys.path`` (a distribution's, e.g. Debian's or Ubuntu's
python3-matplotlib that rosdep installs, and pip's in a venv made with
``--system-site-packages``) is the failure this guards against: the first copy shadows
parts of the other (matplotlib's ``mpl_toolkits``: "Unable to import Axes3D"), and what
breaks then breaks late, deep inside a figure or a compiled extension.

    python3 -m vision_tracking.environment     # prints the libraries found; exit 1 on a problem
"""
import importlib.util
import os
import sys

#: the libraries of the package's core: import name -> distribution (pip) name
LIBRARIES = {
    'numpy': 'numpy',
    'cv2': 'opencv-python-headless',
    'scipy': 'scipy',
    'matplotlib': 'matplotlib',
    'mpl_toolkits': 'matplotlib',
    'yaml': 'PyYAML',
    'pybullet': 'pybullet',
}

#: the newest pybullet whose wheels for Python 3.8 import beside numpy < 1.19 (Ubuntu
#: 20.04's python3-numpy 1.17.4): 3.2.6 and later are built against a newer numpy C API
PYBULLET_FOR_OLD_NUMPY = '3.2.5'


class EnvironmentProblem(RuntimeError):
    """The environment cannot run the package; the message says what to do."""


def _has_code(folder, depth=2):
    """Whether ``folder`` or its subfolders down to ``depth`` levels hold Python code
    (.py, .so): a namespace portion with code, not a folder of headers (Debian's
    python3-numpy leaves numpy/core/include in /usr/lib/python3.11/dist-packages)."""
    try:
        names = os.listdir(folder)
    except OSError:
        return False
    if any(f.endswith(('.py', '.so', '.pyd')) for f in names):
        return True
    return depth > 0 and any(_has_code(os.path.join(folder, f), depth - 1) for f in names
                             if os.path.isdir(os.path.join(folder, f)))


def copies(name, path=None):
    """The entries of ``path`` (default ``sys.path``) that hold a top-level module or
    package ``name``, in import order: [str]. A namespace portion (a folder without
    ``__init__.py``) counts too when it holds code and its entry has the metadata of the
    library's distribution (pip's matplotlib installs mpl_toolkits so): a copy of the files
    it holds. One without metadata is a part of another copy (Debian's python3-numpy puts
    one compiled module of numpy in /usr/lib/python3.11/dist-packages)."""
    found = []
    for entry in sys.path if path is None else path:
        base = os.path.abspath(entry or os.curdir)
        if not os.path.isdir(base) or base in found:
            continue
        try:
            names = os.listdir(base)
        except OSError:
            continue
        for f in names:
            stem = f.split('.', 1)[0]
            if stem != name:
                continue
            full = os.path.join(base, f)
            if os.path.isdir(full) and '.' not in f:
                regular = os.path.exists(os.path.join(full, '__init__.py'))
                if not (regular or _has_code(full) and version_at(base, name) != '?'):
                    continue
                found.append(base)
                break
            if f.endswith(('.py', '.so', '.pyd')):
                found.append(base)
                break
    return found


def version_at(entry, name):
    """The version of the distribution that installed ``name`` (a LIBRARIES key) in the
    folder ``entry``, from its .dist-info / .egg-info name, or '?'."""
    dist = LIBRARIES.get(name, name).lower().replace('-', '_')
    try:
        names = os.listdir(entry)
    except OSError:
        return '?'
    for f in names:
        if not (f.endswith('.dist-info') or f.endswith('.egg-info')):
            continue
        stem = f.rsplit('.', 1)[0]
        project, _, rest = stem.partition('-')
        if project.lower().replace('-', '_') == dist and rest:
            return rest.split('-')[0].split('.egg')[0]
    return '?'


def duplicates(names=None, path=None):
    """{name: [entry, ...]} for each library of ``names`` (default: LIBRARIES) that more
    than one entry of ``path`` holds."""
    out = {}
    for name in names or LIBRARIES:
        where = copies(name, path)
        if len(where) > 1:
            out[name] = where
    return out


def describe(dups):
    """A message for :func:`duplicates`' result."""
    lines = []
    for name, where in sorted(dups.items()):
        lines.append('%s is installed %d times: %s' % (name, len(where), ', '.join(
            '%s (%s)' % (w, version_at(w, name)) for w in where)))
    return ('two copies of one library in one environment (the first shadows parts of '
            'the other): %s. Keep one: the distribution\'s packages with pip only for what '
            'they lack (requirements-ros.txt), or a venv of pip packages alone '
            '(requirements.txt) (doc/setup.md)' % '; '.join(lines))


def pybullet():
    """Import pybullet: the module, or EnvironmentProblem when it cannot work with the
    numpy found (a wheel built against a newer numpy C API)."""
    try:
        import pybullet as p
    except ImportError as e:
        if 'numpy' not in str(e) and 'multiarray' not in str(e):
            raise EnvironmentProblem(
                'pybullet does not import (%s): pip install -r requirements-ros.txt '
                '(doc/setup.md)' % e)
        raise EnvironmentProblem(
            'pybullet %s does not import beside numpy %s (%s): that pybullet was built '
            'against a newer numpy. With Python 3.8 and numpy < 1.19 (Ubuntu 20.04\'s), '
            'pip install "pybullet==%s" (requirements-ros.txt does), or build pybullet '
            'from source against this numpy (doc/setup.md)'
            % (_dist_version('pybullet'), _numpy_version(), e, PYBULLET_FOR_OLD_NUMPY))
    return p


def _numpy_version():
    try:
        import numpy
        return '%s (%s)' % (numpy.__version__, os.path.dirname(numpy.__file__))
    except ImportError:
        return '(none)'


def _dist_version(name):
    for entry in copies(name):
        v = version_at(entry, name)
        if v != '?':
            return '%s (%s)' % (v, entry)
    return '?'


def check(names=None):
    """Raise EnvironmentProblem when a library of ``names`` (default: LIBRARIES) is found
    twice on sys.path."""
    dups = duplicates(names)
    if dups:
        raise EnvironmentProblem(describe(dups))


def report():
    """Lines: each library, where it is and its version; then the problems."""
    lines = ['python %s (%s)' % (sys.version.split()[0], sys.executable)]
    for name in LIBRARIES:
        where = copies(name)
        lines.append('%-12s %s' % (name, ', '.join(
            '%s (%s)' % (version_at(w, name), w) for w in where) or 'not found'))
    return lines


def main(argv=None):
    """Print the environment; exit status 1 when a library is found twice or pybullet
    does not import beside numpy."""
    for line in report():
        print(line)
    problems = []
    try:
        check()
    except EnvironmentProblem as e:
        problems.append(str(e))
    if importlib.util.find_spec('pybullet') is not None:
        try:
            pybullet()
        except EnvironmentProblem as e:
            problems.append(str(e))
    for p in problems:
        print('environment: %s' % p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
