#!/usr/bin/env python3
"""Mutation check: each deliberate breakage must make `make test` fail.

  python3 tools/mutants.py [--only NAME,...] [--keep] [--readme]

For each mutant: a copy of this checkout's files (git's view: tracked and untracked, not
ignored) in a temporary folder, the one change applied (the text to replace must be found
exactly once), then `make test` there with VT_FAIL_FAST=1 (it stops at the first failing
stage). A mutant that `make test` does not catch is reported and the script exits 1.
The checkout itself is never changed. Prints a table (name, caught, first failing test,
wall time) and writes it to output/mutants.md.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PKG = 'src/vision_tracking/'

MUTANTS = [
    ('detector_fixed_pixel', 'the detector returns a fixed pixel',
     PKG + 'perception/detector.py',
     '    def detect(self, gray):\n        p = self.p\n',
     '    def detect(self, gray):\n        return Detection(True, 320.0, 240.0, 3000, 1)\n'
     '        p = self.p\n'),
    ('follower_ignores_target', 'the follower ignores the target',
     PKG + 'control/tracker.py',
     '        self.live.target(t, xy)\n', '        pass\n'),
    ('matcher_initial_pose', 'the scan matcher returns its initial pose',
     PKG + 'estimation/scan_matcher.py',
     '        self.pose = np.asarray(x, dtype=float)\n',
     '        self.pose = np.array(self.initial_pose, dtype=float)\n'),
    ('localizer_y_flipped', "the localizer's y sign flipped (Eq. (1))",
     PKG + 'perception/transform.py',
     'return np.array([du * self.k, -dv * self.k])',
     'return np.array([du * self.k, dv * self.k])'),
    ('altitude_frozen', 'the altitude filter frozen',
     PKG + 'estimation/altitude.py',
     '        self.x = self.x + K * y\n', '        self.x = self.x + 0.0 * K * y\n'),
    ('evaluator_window_shifted', "the evaluator's follow window shifted by 5 s",
     PKG + 'evaluation/metrics.py',
     'trk = window(s.tracker, f0, f1) if f0 is not None else EMPTY',
     'trk = window(s.tracker, f0 + 5.0, f1) if f0 is not None else EMPTY'),
    ('live_window_at_the_end', "live tracking judged only in the run's last second",
     PKG + 'evaluation/metrics.py',
     '        t_from = max(run0, t_acq)\n', '        t_from = max(run0, run1 - 1.0)\n'),
    ('follower_no_brake', 'the follower flies on when localization is lost',
     PKG + 'control/tracker.py',
     '        if why:\n            # no trustworthy pose', '        if False:\n            # no trustworthy pose'),
]


def files():
    out = subprocess.run(['git', 'ls-files', '-co', '--exclude-standard', '-z'], cwd=ROOT,
                         stdout=subprocess.PIPE, check=True).stdout
    return [f for f in out.decode().split('\0') if f]


def copy_tree(dest):
    pkg = os.path.join(dest, 'vision_tracking')
    os.makedirs(pkg)
    subprocess.run(['cp', '--parents', '-t', pkg] + files(), cwd=ROOT, check=True)
    # the venv is the checkout's (pinned packages, nothing of the source in it)
    os.symlink(os.path.join(ROOT, '.venv'), os.path.join(pkg, '.venv'))
    return pkg


def apply(pkg, path, old, new):
    full = os.path.join(pkg, path)
    text = open(full).read()
    n = text.count(old)
    if n != 1:
        raise SystemExit('mutant does not apply: %r found %d times in %s' % (old, n, path))
    with open(full, 'w') as f:
        f.write(text.replace(old, new))


def first_failure(log):
    for pat in (r'^FAILED (\S+::\S+)', r'^rostest (\S+) failed', r'^  FAIL  (.+)$'):
        m = re.search(pat, log, re.M)
        if m:
            return m.group(1)
    return '?'


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--only', help='comma-separated mutant names')
    ap.add_argument('--keep', action='store_true', help='keep the copies')
    ap.add_argument('--readme', action='store_true',
                    help="write the table into README.md's mutants block")
    args = ap.parse_args()
    chosen = [m for m in MUTANTS if not args.only or m[0] in args.only.split(',')]
    rows, missed = [], []
    for name, what, path, old, new in chosen:
        tmp = tempfile.mkdtemp(prefix='mutant_%s_' % name)
        pkg = copy_tree(tmp)
        apply(pkg, path, old, new)
        t0 = time.time()
        env = dict(os.environ, VT_FAIL_FAST='1')
        r = subprocess.run(['make', 'test'], cwd=pkg, env=env, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
        dt = time.time() - t0
        # caught only by a test of the code: a failing lint or launch check would mean the
        # copy itself is broken, not that the tests saw the breakage
        setup_broken = re.search(r'^  FAIL  ', r.stdout, re.M) is not None
        caught = r.returncode != 0 and not setup_broken
        with open(os.path.join(tmp, 'make_test.log'), 'w') as f:
            f.write(r.stdout)
        row = (name, what, 'yes' if caught else 'NO', first_failure(r.stdout) if caught
               else '-', '%.0f s' % dt)
        rows.append(row)
        print('%-26s caught: %-3s first failure: %s (%s)' % (row[0], row[2], row[3], row[4]),
              flush=True)
        if not caught:
            missed.append(name)
        if not args.keep:
            subprocess.run(['rm', '-rf', tmp])
    table = ['| mutant | breakage | make test fails | first failing test | time |',
             '| --- | --- | --- | --- | --- |'] + ['| %s | %s | %s | `%s` | %s |' % r
                                                 for r in rows]
    os.makedirs(os.path.join(ROOT, 'output'), exist_ok=True)
    with open(os.path.join(ROOT, 'output', 'mutants.md'), 'w') as f:
        f.write('\n'.join(table) + '\n')
    print('\n'.join(table))
    if args.readme:
        path = os.path.join(ROOT, 'README.md')
        text = open(path).read()
        text = re.sub(r'(<!-- mutants -->\n).*?(<!-- /mutants -->)',
                      lambda m: m.group(1) + '\n'.join(table) + '\n' + m.group(2), text,
                      flags=re.S)
        with open(path, 'w') as f:
            f.write(text)
    if missed:
        print('mutants not caught: %s' % ', '.join(missed))
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
