#!/usr/bin/env python3
"""The ablation table: each of the tracker's capabilities on and off in the case it is for:
an ablation sweep's ``<case>_no_<capability>`` (off; the realism sweep's ``<case>`` has it
on) or ``<case>_with_<capability>`` (on; the realism sweep's has it off).

  python3 tools/ablation_table.py REALISM_DIR ABLATION_DIR [--out FILE]

Reads both sweeps' runs.csv; per ablation case, the success rate and the tracking_rmse_m
median and p10-p90 with the capability on and off, and the tracked fraction. Markdown on
stdout or into FILE; exits 1 when a case has no counterpart or no runs.
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                'src'))
from vision_tracking.sweep import _number, _quantile  # noqa: E402


def load(folder):
    with open(os.path.join(folder, 'runs.csv'), newline='') as f:
        return list(csv.DictReader(f))


def figures(rows):
    """(runs, success rate, tracking p10, median, p90, tracked median) of ``rows``."""
    ok = [r for r in rows if r.get('status') == 'ok']
    track = [_number(r.get('tracking_rmse_m')) for r in ok]
    frac = [_number(r.get('tracked_fraction')) for r in ok]
    succ = sum(1 for r in ok if r.get('success') in ('True', 'true', True))
    return (len(rows), succ / len(rows) if rows else float('nan'), _quantile(track, 0.1),
            _quantile(track, 0.5), _quantile(track, 0.9), _quantile(frac, 0.5))


def table(realism, ablation):
    """(markdown lines, problems)."""
    lines = ['| case | capability off | runs | success on / off | tracking median on / off '
             '| tracking p10-p90 on | tracking p10-p90 off | tracked on / off |',
             '| --- | --- | --- | --- | --- | --- | --- | --- |']
    problems = []
    names = []
    for r in ablation:
        if r.get('case') not in names:
            names.append(r.get('case'))
    for name in names:
        how = '_no_' if '_no_' in name else '_with_' if '_with_' in name else None
        if how is None:
            problems.append('%s: not <case>_no_<capability> or <case>_with_<capability>'
                            % name)
            continue
        case, cap = name.rsplit(how, 1)
        on = figures([r for r in realism if r.get('case') == case])
        off = figures([r for r in ablation if r.get('case') == name])
        if how == '_with_':
            on, off = off, on
            cap += ' (off in live.yaml)'
        if not on[0] or not off[0]:
            problems.append('%s: no runs of %s in the realism sweep' % (name, case))
            continue
        lines.append('| %s | %s | %d / %d | %.2f / %.2f | %.3f / %.3f | %.3f-%.3f | %.3f-%.3f '
                     '| %.2f / %.2f |' % (case, cap.replace('_', ' '), on[0], off[0], on[1],
                                          off[1], on[3], off[3], on[2], on[4], off[2],
                                          off[4], on[5], off[5]))
    return lines, problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('realism')
    ap.add_argument('ablation')
    ap.add_argument('--out')
    a = ap.parse_args(argv)
    lines, problems = table(load(a.realism), load(a.ablation))
    text = '\n'.join(lines) + '\n'
    if a.out:
        with open(a.out, 'w') as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    for p in problems:
        print('ablation_table: ' + p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
