#!/usr/bin/env python3
"""The top functions of a py-spy raw profile (``py-spy record -f raw``): inclusive and self
shares of the samples, the threads' waits (Condition.wait, the receive loops' socket reads)
left out of the total.

  tools/pyspy_top.py PROFILE [N]
"""
import collections
import re
import sys

IDLE = ('Condition.wait', 'recv_buff', 'select', 'Event.wait', 'sleep')


def name(frame):
    m = re.match(r'(.*) \((.*):(\d+)\)', frame)
    return '%s (%s)' % (m.group(1), m.group(2).split('/')[-1]) if m else frame


def main():
    path, n = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 15
    incl, own, total = collections.Counter(), collections.Counter(), 0
    for line in open(path):
        line = line.rstrip()
        if not line:
            continue
        stack, count = line.rsplit(' ', 1)
        frames = [name(f) for f in stack.split(';')]
        if frames[-1].split(' ')[0].split('.')[-1] in [i.split('.')[-1] for i in IDLE]:
            continue
        count = int(count)
        total += count
        for f in set(frames):
            incl[f] += count
        own[frames[-1]] += count
    print('%d busy samples' % total)
    for title, c in (('inclusive', incl), ('self', own)):
        print('  -- %s' % title)
        for f, k in c.most_common(n):
            print('  %5.1f %%  %s' % (100.0 * k / max(total, 1), f))


if __name__ == '__main__':
    main()
