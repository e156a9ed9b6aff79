"""The table of make faults (tools/faults.sh; the commit it ran at is printed apart: a
hash belongs in CHANGELOG.rst, not in the docs): per node and mode, from the node-death
rostests' JSON rows (one per kill; a paper run's path_rmse_m after its kills), the kills,
the hold while the node was down (the tracker's greatest horizontal distance from where it
was, ground truth: worst and median), when the node was back and when the job resumed (sim
s after the kill: median and worst).

  ./env.sh python tools/faults_table.py FAULTS.jsonl KILLS SEED > faults.md
"""
import json
import sys

import numpy as np


def fmt(v, spec='%.2f'):
    return '-' if v is None else spec % v


def table(rows, kills, seed):
    groups, paths = {}, {}
    for r in rows:
        key = (r['node'].split('/')[-1], r['mode'])
        if 'path_rmse_m' in r:
            paths.setdefault(key, []).append(r['path_rmse_m'])
        else:
            groups.setdefault(key, []).append(r)
    out = ['`make faults`: %s kills per node at random moments (seed %s), `rosnode '
           'kill` of the running node, at real time (`max_rtf` 1); hold: the tracker\'s '
           'greatest horizontal distance from where it was until the node was back (ground '
           'truth); back and resumed: sim s after the kill (live: within '
           '0.3 m of the target; paper: the next waypoint reached).' % (kills, seed), '',
           '| node | mode | kills | hold worst (m) | hold median (m) | back median / worst (s) '
           '| resumed median / worst (s) | paper: path_rmse_m after the kills, per run |',
           '| --- | --- | --- | --- | --- | --- | --- | --- |']
    for key in sorted(set(groups) | set(paths)):
        g = groups.get(key, [])
        hold = [r['hold_m'] for r in g]
        back = [r['back_s'] for r in g if r['back_s'] is not None]
        res = [r['recovered_s'] for r in g if isinstance(r['recovered_s'], (int, float))]
        pr = paths.get(key)
        out.append('| %s | %s | %d | %s | %s | %s / %s | %s / %s%s | %s |' % (
            key[0], key[1], len(g), fmt(max(hold) if hold else None, '%.3f'),
            fmt(float(np.median(hold)) if hold else None, '%.3f'),
            fmt(float(np.median(back)) if back else None, '%.1f'),
            fmt(max(back) if back else None, '%.1f'),
            fmt(float(np.median(res)) if res else None, '%.1f'),
            fmt(max(res) if res else None, '%.1f'),
            '' if len(res) == len(g) else ' (%d not resumed)' % (len(g) - len(res)),
            '-' if pr is None else ', '.join('%.4f' % v for v in pr)))
    return '\n'.join(out) + '\n'


def main(argv):
    rows = [json.loads(line) for line in open(argv[1]) if line.strip()]
    sys.stdout.write(table(rows, *(argv[2:4] + ['?'] * (4 - len(argv[:4])))))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
