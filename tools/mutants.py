#!/usr/bin/env python3
"""Mutation check: each plausible bug of test/mutants.yaml must fail a test it names.

  ./env.sh python tools/mutants.py [--tier fast|all] [--only NAME,...] [--check]
                                   [--keep] [--table FILE] [--workers N]

A mutant names its file, the scope it lives in (a function or ``Class.method``; empty: the
module), the code it changes (``find``: one Python statement or expression, matched on
the syntax tree, so reformatting, comments and line breaks do not matter) and what it
becomes (``replace``); or, for a launch file, an element by its tag and attributes
(optionally inside the ``<node>`` or ``<include>`` with given attributes) to ``delete`` or
whose attributes to ``set``. ``find`` must match exactly once in its scope, and the
change must compile and change the syntax tree: a mutant that no longer applies is an
error with its name (``--check`` only does that, for every mutant, in a second).

The check itself: copies of this checkout (git's files), each with its own catkin build
(``--workers``, default one per core), and for each mutant, in a copy that holds no other
mutant, its change made there, the tests it names run there (pytest node ids or
``rostest:NAME.test``), the file restored. The fast tier's mutants run side by side, one
per copy; the rostest tier's one at a time. A mutant counts as caught only when one of its
own tests fails; before any mutant, the named pytest tests must pass on the unchanged copy
(a test that fails anyway would catch everything). ``--tier fast`` (what ``make test``
runs): the mutants whose tests are all pytest; ``all`` (``make mutants``): every mutant,
those of the fast tier first, stopping at none. Prints one line per mutant and the score
per component, writes the table (``--table``, default output/mutants.md) and exits 1 if a
mutant was not caught or does not apply.
"""
import argparse
import ast
import os
import queue
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SPEC = os.path.join(ROOT, 'test', 'mutants.yaml')


class MutantError(Exception):
    """A mutant that does not apply (its name is in the message)."""


# -- finding and changing code -------------------------------------------------------------

def _scope(tree, scope, name):
    node = tree
    for part in [s for s in (scope or '').split('.') if s]:
        found = [n for n in ast.walk(node) if isinstance(
            n, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) and n.name == part]
        if len(found) != 1:
            raise MutantError('%s: scope %r: %d definitions of %r' % (name, scope, len(found),
                                                                     part))
        node = found[0]
    return node


def _pattern(find, name):
    try:
        body = ast.parse(find.strip()).body
    except SyntaxError as e:
        raise MutantError('%s: find is not Python: %s' % (name, e))
    if len(body) != 1:
        raise MutantError('%s: find must be one statement or expression' % name)
    stmt = body[0]
    # an expression statement also matches the same expression inside a statement
    return [stmt.value, stmt] if isinstance(stmt, ast.Expr) else [stmt]


def mutate_python(src, m):
    """The source ``src`` (str) with mutant ``m`` (dict) applied."""
    name = m['name']
    tree = ast.parse(src)
    scope = _scope(tree, m.get('scope', ''), name)
    hits = []
    for pat in _pattern(m['find'], name):
        key = ast.dump(pat)
        hits = [n for n in ast.walk(scope) if type(n) is type(pat) and ast.dump(n) == key]
        if hits:
            break
    if len(hits) != 1:
        raise MutantError('%s: %r found %d times in %s %s' % (
            name, m['find'].strip(), len(hits), m['file'], m.get('scope') or '(module)'))
    n = hits[0]
    # offsets are in UTF-8 bytes
    lines = src.encode().splitlines(keepends=True)
    starts = [0]
    for ln in lines:
        starts.append(starts[-1] + len(ln))
    data = src.encode()
    a = starts[n.lineno - 1] + n.col_offset
    b = starts[n.end_lineno - 1] + n.end_col_offset
    indent = ' ' * n.col_offset
    rep = m['replace'].strip('\n')
    rep = rep.replace('\n', '\n' + indent)
    out = (data[:a] + rep.encode() + data[b:]).decode()
    try:
        new = ast.parse(out)
        compile(out, m['file'], 'exec')
    except SyntaxError as e:
        raise MutantError('%s: the mutated %s does not compile: %s' % (name, m['file'], e))
    if ast.dump(new) == ast.dump(tree):
        raise MutantError('%s: the change leaves %s as it was' % (name, m['file']))
    return out


_TAG = r'<%s\b((?:[^>"]|"[^"]*")*?)(/?)>'
_ATTR = re.compile(r'([\w:.-]+)\s*=\s*"([^"]*)"')


def _elements(text, tag, attrs, lo=0, hi=None):
    """(start, end, self_closing, attrs) of each ``<tag ...>`` in text[lo:hi] whose
    attributes include ``attrs``."""
    out = []
    for mt in re.finditer(_TAG % re.escape(tag), text[lo:hi]):
        have = dict(_ATTR.findall(mt.group(1)))
        if all(have.get(k) == str(v) for k, v in attrs.items()):
            out.append((lo + mt.start(), lo + mt.end(), mt.group(2) == '/', have))
    return out


def mutate_xml(text, m):
    """The launch file ``text`` with mutant ``m`` applied (``element``: {tag, attrs},
    optional ``within``: {tag, attrs}; ``delete: true`` or ``set``: {attr: value})."""
    name = m['name']
    lo, hi = 0, None
    if m.get('within'):
        w = m['within']
        outer = _elements(text, w['tag'], w.get('attrs', {}))
        if len(outer) != 1:
            raise MutantError('%s: <%s %s> found %d times in %s' % (
                name, w['tag'], w.get('attrs'), len(outer), m['file']))
        s, e, closed, _ = outer[0]
        lo = s
        hi = e if closed else text.index('</%s>' % w['tag'], e)
    el = m['element']
    hits = _elements(text, el['tag'], el.get('attrs', {}), lo, hi)
    if len(hits) != 1:
        raise MutantError('%s: <%s %s> found %d times in %s' % (
            name, el['tag'], el.get('attrs'), len(hits), m['file']))
    s, e, closed, have = hits[0]
    if m.get('delete'):
        if not closed:
            e = text.index('</%s>' % el['tag'], e) + len('</%s>' % el['tag'])
        return text[:s] + text[e:]
    if m.get('set'):
        have.update({k: str(v) for k, v in m['set'].items()})
        new = '<%s %s%s>' % (el['tag'], ' '.join('%s="%s"' % kv for kv in have.items()),
                              '/' if closed else '')
        out = text[:s] + new + text[e:]
        if out == text:
            raise MutantError('%s: the change leaves %s as it was' % (name, m['file']))
        return out
    raise MutantError('%s: an xml mutant needs delete or set' % name)


def mutate(root, m):
    """(path, original text, mutated text) of mutant ``m`` in the tree at ``root``."""
    path = os.path.join(root, m['file'])
    if not os.path.isfile(path):
        raise MutantError('%s: no file %s' % (m['name'], m['file']))
    with open(path) as f:
        text = f.read()
    new = mutate_xml(text, m) if 'element' in m else mutate_python(text, m)
    return path, text, new


def load(spec=SPEC):
    with open(spec) as f:
        mutants = yaml.safe_load(f)
    names = [m['name'] for m in mutants]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise MutantError('mutants named twice: %s' % ', '.join(dup))
    for m in mutants:
        for k in ('name', 'component', 'what', 'file', 'tests'):
            if not m.get(k):
                raise MutantError('%s: no %s' % (m.get('name', '?'), k))
    return mutants


def fast(m):
    return not any(t.startswith('rostest:') for t in m['tests'])


# -- running the tests ---------------------------------------------------------------------

def files():
    out = subprocess.run(['git', 'ls-files', '-co', '--exclude-standard', '-z'], cwd=ROOT,
                         stdout=subprocess.PIPE, check=True).stdout
    return [f for f in out.decode().split('\0') if f and os.path.exists(os.path.join(ROOT, f))]


def make_copy(dest):
    """A copy of the checkout at ``dest`` with its own catkin build (the venv shared)."""
    os.makedirs(dest)
    subprocess.run(['cp', '--parents', '-t', dest] + files(), cwd=ROOT, check=True)
    os.symlink(os.path.join(ROOT, '.venv'), os.path.join(dest, '.venv'))
    r = subprocess.run(['tools/setup.sh', 'build'], cwd=dest, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    if r.returncode:
        sys.exit('mutants: the copy does not build:\n' + r.stdout[-3000:])


def run_tests(copy, tests, log):
    """Run ``tests`` in the copy; (passed: bool, the first failing test or '')."""
    env = dict(os.environ, ROS_HOME=os.path.join(os.path.dirname(copy), 'ros_home'),
               PYTHONDONTWRITEBYTECODE='1')
    env.pop('ROS_MASTER_URI', None)
    py = [t for t in tests if not t.startswith('rostest:')]
    ros = [t[len('rostest:'):] for t in tests if t.startswith('rostest:')]
    with open(log, 'a') as f:
        if py:
            r = subprocess.run(['./env.sh', 'python', '-m', 'pytest', '-x', '-q', '-p',
                                'no:cacheprovider'] + py, cwd=copy, env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            f.write(r.stdout)
            if r.returncode:
                mt = re.search(r'^(?:FAILED|ERROR) (\S+)', r.stdout, re.M)
                return False, mt.group(1) if mt else ' '.join(py)
        for t in ros:
            r = subprocess.run(['./env.sh', 'rostest', '--text', 'vision_tracking', t],
                               cwd=copy, env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
            f.write(r.stdout)
            bad = re.search(r'(ERRORS|FAILURES): [1-9]', r.stdout)
            if r.returncode or bad or not re.search(r'TESTS: [1-9]', r.stdout):
                return False, 'rostest ' + t
    return True, ''


def table(rows):
    out = ['| mutant | component | the bug | caught by | time |',
           '| --- | --- | --- | --- | --- |']
    out += ['| %s | %s | %s | %s | %.0f s |' % (r['name'], r['component'], r['what'],
                                                '`%s`' % r['by'] if r['by'] else '**not caught**',
                                                r['time']) for r in rows]
    comps = {}
    for r in rows:
        c = comps.setdefault(r['component'], [0, 0])
        c[0] += bool(r['by'])
        c[1] += 1
    out += ['', '| component | caught | mutants |', '| --- | --- | --- |']
    out += ['| %s | %d | %d |' % (k, v[0], v[1]) for k, v in sorted(comps.items())]
    n = sum(v[0] for v in comps.values())
    out += ['', 'mutation score: %d / %d' % (n, len(rows))]
    return '\n'.join(out) + '\n'


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--tier', choices=('fast', 'all'), default='all')
    ap.add_argument('--only', help='comma-separated mutant names')
    ap.add_argument('--check', action='store_true',
                    help='only check that every mutant applies to this checkout')
    ap.add_argument('--keep', action='store_true', help='keep the copies and their logs')
    ap.add_argument('--workers', type=int, default=os.cpu_count() or 1,
                    help='copies of the checkout, each running one fast-tier mutant at a '
                    'time (default: one per core)')
    ap.add_argument('--table', default=os.path.join(ROOT, 'output', 'mutants.md'))
    ap.add_argument('--doc', help="also write the table into this file's "
                    '<!-- mutants --> ... <!-- /mutants --> block (make mutants: '
                    'doc/testing.md)')
    ap.add_argument('--no-baseline', action='store_true',
                    help='skip the run of the named tests without a mutant (make test: '
                    'pytest has just passed on this tree)')
    args = ap.parse_args()
    mutants = load()
    bad = []
    for m in mutants:
        try:
            mutate(ROOT, m)
        except MutantError as e:
            bad.append(str(e))
    if bad:
        print('mutants that do not apply:\n  ' + '\n  '.join(bad))
        return 1
    if args.check:
        print('mutants: all %d apply' % len(mutants))
        return 0
    chosen = [m for m in mutants if (args.tier == 'all' or fast(m)) and
              (not args.only or m['name'] in args.only.split(','))]
    chosen.sort(key=lambda m: not fast(m))          # the fast tier first
    work = tempfile.mkdtemp(prefix='vt_mutants_')
    n_copies = max(1, min(args.workers, sum(map(fast, chosen)) or 1))
    copies = [os.path.join(work, 'copy%d' % i, 'vision_tracking') for i in range(n_copies)]
    t0 = time.time()
    with ThreadPoolExecutor(n_copies) as pool:      # the copies build side by side
        list(pool.map(make_copy, copies))
    print('mutants: %d to run on %d cop%s, built in %.0f s (%s)'
          % (len(chosen), n_copies, 'y' if n_copies == 1 else 'ies', time.time() - t0, work),
          flush=True)
    base = sorted({t for m in chosen for t in m['tests'] if not t.startswith('rostest:')})
    ok, first = (True, '') if args.no_baseline else \
        run_tests(copies[0], base, os.path.join(work, 'baseline.log'))
    if not ok:
        print('mutants: a named test fails without any mutant: %s (log: %s)' % (first, work))
        return 1
    free = queue.Queue()
    for c in copies:
        free.put(c)

    def one(m):
        """Mutant ``m`` in a free copy (each copy holds one mutant at a time): its row."""
        copy = free.get()
        try:
            path, text, new = mutate(copy, m)
            t1 = time.time()
            try:
                with open(path, 'w') as f:
                    f.write(new)
                passed, first = run_tests(copy, m['tests'],
                                          os.path.join(work, m['name'] + '.log'))
            finally:
                with open(path, 'w') as f:
                    f.write(text)
        finally:
            free.put(copy)
        row = dict(m, by='' if passed else first, time=time.time() - t1)
        print('%-34s %-11s %s (%.0f s)' % (m['name'], m['component'],
                                          'caught by ' + first if not passed else 'NOT CAUGHT',
                                          row['time']), flush=True)
        return row
    # the fast tier's mutants side by side (pytest only: each node test starts its own
    # master on a free port); the rostest tier's one at a time, each run as it runs alone
    with ThreadPoolExecutor(n_copies) as pool:
        rows = list(pool.map(one, [m for m in chosen if fast(m)]))
    rows += [one(m) for m in chosen if not fast(m)]
    out = table(rows)
    os.makedirs(os.path.dirname(os.path.abspath(args.table)), exist_ok=True)
    with open(args.table, 'w') as f:
        f.write(out)
    print(out)
    if args.doc:
        doc = os.path.join(ROOT, args.doc)
        with open(doc) as f:
            text = f.read()
        stamp = '<!-- generated by make mutants (tools/mutants.py) on %s -->\n' % \
            time.strftime('%Y-%m-%d')
        new, n = re.subn(r'(<!-- mutants -->\n).*?(<!-- /mutants -->)',
                         lambda mt: mt.group(1) + stamp + out + mt.group(2), text, flags=re.S)
        if n != 1:
            print('mutants: no <!-- mutants --> block in %s' % args.doc)
            return 1
        with open(doc, 'w') as f:
            f.write(new)
    missed = [r['name'] for r in rows if not r['by']]
    if not args.keep and not missed:
        shutil.rmtree(work, ignore_errors=True)
    else:
        print('mutants: logs in %s' % work)
    if missed:
        print('mutants not caught: %s' % ', '.join(missed))
        return 1
    print('mutants: all %d caught in %.0f s' % (len(rows), time.time() - t0))
    return 0


if __name__ == '__main__':
    sys.exit(main())
