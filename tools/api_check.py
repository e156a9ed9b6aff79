"""The static check of the Python 3.8 tier: every name the package takes from a library
(``np.foo``, ``cv2.CCL_BBDT``, ``from scipy.spatial import cKDTree``, ``sys.X``) exists in
the interpreter running this check, with the library versions installed there (Ubuntu
20.04's: tools/py38.sh). Read from the sources' AST: a name that only a branch never taken
in the tests would reach is found too.

    python tools/api_check.py DIR_OR_FILE...     # exit 1 and the list of missing names

Checked: modules imported by name (``import numpy as np``, ``import cv2``,
``from matplotlib import pyplot``), and attribute chains read from them. Modules that do
not import here (tf2_ros: compiled for the distribution's Python) are listed as skipped.
Attributes set at run time are not ours to check: only names read from a module are.
"""
import ast
import importlib
import os
import sys

#: the libraries (top-level import names) whose names are checked, the standard library's
#: modules being added from the interpreter
LIBRARIES = ('numpy', 'cv2', 'scipy', 'matplotlib', 'mpl_toolkits', 'yaml', 'pybullet')


def python_files(paths):
    for path in paths:
        if os.path.isfile(path):
            yield path
            continue
        for base, dirs, files in os.walk(path):
            dirs[:] = [d for d in dirs if not d.startswith('.') and d != '__pycache__']
            for f in files:
                full = os.path.join(base, f)
                if f.endswith('.py') or os.path.basename(base) == 'scripts':
                    yield full


def stdlib_names():
    names = set(sys.builtin_module_names)
    import sysconfig
    lib = sysconfig.get_paths()['stdlib']
    for f in os.listdir(lib):
        stem = f[:-3] if f.endswith('.py') else f
        if f.endswith('.py') or os.path.isfile(os.path.join(lib, f, '__init__.py')):
            names.add(stem)
    dyn = os.path.join(lib, 'lib-dynload')
    if os.path.isdir(dyn):
        names.update(f.split('.', 1)[0] for f in os.listdir(dyn))
    return names - {'site-packages', 'dist-packages', 'test'}


def checked(module, stdlib):
    return module.split('.')[0] in LIBRARIES or module.split('.')[0] in stdlib


def chain(node):
    """'a.b.c' of an Attribute chain on a Name, or None."""
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if isinstance(node, ast.Name):
        parts.append(node.id)
        return list(reversed(parts))
    return None


def uses(tree, stdlib):
    """[(line, 'module', ['attr', ...])] read in ``tree``: aliases of checked modules and
    the attribute chains read from them; ``from M import n`` as (line, M, [n])."""
    aliases, out = {}, []
    for n in ast.walk(tree):
        if isinstance(n, ast.Import):
            for a in n.names:
                if checked(a.name, stdlib):
                    if a.asname:
                        aliases[a.asname] = a.name
                    else:
                        aliases[a.name.split('.')[0]] = a.name.split('.')[0]
                    out.append((n.lineno, a.name, []))
        elif isinstance(n, ast.ImportFrom) and n.level == 0 and n.module and \
                checked(n.module, stdlib):
            for a in n.names:
                if a.name != '*':
                    out.append((n.lineno, n.module, [a.name]))
                    aliases.setdefault(a.asname or a.name, '%s.%s' % (n.module, a.name))
    for n in ast.walk(tree):
        if isinstance(n, ast.Attribute) and isinstance(n.ctx, ast.Load):
            c = chain(n)
            if c and c[0] in aliases:
                out.append((n.lineno, aliases[c[0]], c[1:]))
    return out


def resolve(module, attrs):
    """None when ``module`` (dotted: a module, or a module's attribute) and then ``attrs``
    exist here; else what is missing. 'skip: ...' when the module does not import."""
    parts = module.split('.')
    obj = None
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module('.'.join(parts[:i]))
        except ImportError as e:
            if i == 1:
                return 'skip: %s does not import here (%s)' % (parts[0], e)
            continue
        rest = parts[i:] + list(attrs)
        break
    name = '.'.join(parts[:i])
    for a in rest:
        if hasattr(obj, a):
            obj = getattr(obj, a)
        else:
            try:                              # a submodule not imported by its package
                obj = importlib.import_module('%s.%s' % (name, a))
            except ImportError:
                return '%s has no %s' % (name, a)
        name = '%s.%s' % (name, a)
        if not isinstance(obj, type(sys)):
            # a class or function: what is read from it past here is its own (instances'
            # attributes are not the library's names)
            break
    return None


def main(argv=None):
    paths = (argv if argv is not None else sys.argv[1:]) or ['src']
    stdlib = stdlib_names()
    missing, skipped, n = [], set(), 0
    for path in python_files(paths):
        with open(path) as f:
            src = f.read()
        try:
            tree = ast.parse(src, path)
        except SyntaxError as e:
            missing.append('%s:%s: not Python %d.%d syntax (%s)' % (
                path, e.lineno, sys.version_info[0], sys.version_info[1], e.msg))
            continue
        for line, module, attrs in uses(tree, stdlib):
            n += 1
            why = resolve(module, attrs)
            if why and why.startswith('skip'):
                skipped.add(why)
            elif why:
                missing.append('%s:%d: %s' % (path, line, why))
    for s in sorted(skipped):
        print('api_check: %s' % s)
    for m in missing:
        print('api_check: %s' % m)
    import numpy
    print('api_check: %d names read from libraries checked against Python %s, numpy %s; '
          '%d missing' % (n, sys.version.split()[0], numpy.__version__, len(missing)))
    return 1 if missing else 0


if __name__ == '__main__':
    sys.exit(main())
