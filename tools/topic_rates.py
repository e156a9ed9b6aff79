#!/usr/bin/env python3
"""Who receives what, at which rate: every connection of a running demo, counted.

  ./env.sh python tools/topic_rates.py [--from S] [--to S] [--out FILE] [ARG:=VALUE ...]

Starts ``demo.launch`` (its args as given, e.g. ``mode:=live``) on a master of its own,
and when the simulated clock passes ``--from`` and then ``--to`` s (sim_bridge's
``~pacing`` param, set every 10 s of sim time) reads every node's connections from its
own slave API (getBusInfo: which node each inbound connection comes from; getBusStats: the
messages and bytes received on it). Nothing subscribes to anything for it, so the graph
measured is the demo's own. Prints (and writes to ``--out``) one row per topic, publisher
and subscriber: messages and kB per simulated second between the two snapshots, most
messages first, then the messages each node receives per simulated second, all topics
together (what rospy's receive path costs it: bench/msgcost.py has the cost of one).
"""
import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time
import xmlrpc.client

from vision_tracking import launching

CALLER = '/topic_rates'


def nodes(master):
    """Every node name the master knows (publishers, subscribers, service providers)."""
    code, _, state = master.getSystemState(CALLER)
    names = set()
    for group in state:
        for _, members in group:
            names.update(members)
    return sorted(names)


def snapshot(master):
    """{(topic, publisher, subscriber): (messages, bytes)} received so far, from each
    subscriber's own counters (rospy counts the messages it receives, not those it sends;
    a roscpp subscriber counts bytes only: its messages are None)."""
    uris = {}
    for name in nodes(master):
        code, _, uri = master.lookupNode(CALLER, name)
        if code == 1:
            uris[name] = uri
    by_uri = {u.rstrip('/'): n for n, u in uris.items()}
    out = {}
    for name, uri in uris.items():
        node = xmlrpc.client.ServerProxy(uri)
        try:
            info = node.getBusInfo(CALLER)
            stats = node.getBusStats(CALLER)
        except (OSError, xmlrpc.client.Error):
            continue                     # a node that went away meanwhile
        if info[0] != 1 or stats[0] != 1 or len(stats[2]) < 2:
            continue
        src = {c[0]: c[1] for c in info[2] if c[2] in ('i', 'in')}
        for topic, conns in stats[2][1]:
            for c in conns:
                nmsgs = c[2] if len(c) >= 5 else None
                pub = by_uri.get(str(src.get(c[0], '?')).rstrip('/'), src.get(c[0], '?'))
                out[(topic, pub, name)] = (nmsgs, c[1])
    return out


def sim_time(master):
    """sim_bridge's ~pacing sim_s (s; None before its first report)."""
    try:
        code, _, v = master.getParam(CALLER, '/sim_bridge/pacing')
    except (OSError, xmlrpc.client.Error):
        return None
    return v.get('sim_s') if code == 1 and isinstance(v, dict) else None


def rates(a, b, span):
    """Rows (topic, publisher, subscriber, messages per s, kB per s) between snapshots
    ``a`` and ``b`` taken ``span`` sim s apart, most messages first."""
    rows = []
    for key, (n1, b1) in b.items():
        n0, b0 = a.get(key, (0, 0))
        n = None if n1 is None or n0 is None else (n1 - n0) / span
        rows.append(key + (n, (b1 - b0) / span / 1000.0))
    return sorted(rows, key=lambda r: (-(r[3] if r[3] is not None else -1), r[0], r[2]))


def table(rows, span, args):
    lines = ['# Messages per simulated second, by connection', '',
             'demo.launch %s; %.1f s of sim time measured' % (' '.join(args) or '(defaults)',
                                                             span), '',
             '| topic | publisher | subscriber | msgs/s | kB/s |',
             '| --- | --- | --- | --- | --- |']
    lines += ['| %s | %s | %s | %s | %.1f |' % (r[:3] + (
        'n/a (roscpp)' if r[3] is None else '%.1f' % r[3], r[4])) for r in rows
        if r[3] is None and r[4] > 0 or r[3]]
    per_node = {}
    for r in rows:
        if r[3] is not None:
            per_node[r[2]] = per_node.get(r[2], 0.0) + r[3]
    lines += ['', '| subscriber | msgs/s received |', '| --- | --- |']
    lines += ['| %s | %.1f |' % kv for kv in sorted(per_node.items(), key=lambda kv: -kv[1])
              if kv[1] > 0]
    lines += ['', 'total %.0f messages per simulated second' % sum(per_node.values())]
    return '\n'.join(lines) + '\n'


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--from', dest='t0', type=float, default=10.0, help='sim s (default 10)')
    ap.add_argument('--to', dest='t1', type=float, default=30.0, help='sim s (default 30)')
    ap.add_argument('--out', help='also write the tables here')
    ap.add_argument('--timeout', type=float, default=300.0, help='wall s for the whole run')
    ap.add_argument('args', nargs='*', help='demo.launch args, name:=value')
    a = ap.parse_args(argv)
    if not a.t1 > a.t0 >= 0:
        ap.error('--to must be after --from')
    port = launching.free_port()
    run_dir = tempfile.mkdtemp(prefix='topic_rates_')
    env = launching.master_env(port, None, ROS_HOME=os.path.join(run_dir, 'ros_home'))
    cmd = launching.command('demo.launch', port, ['output_dir:=%s' % run_dir] + a.args)
    with open(os.path.join(run_dir, 'launch.log'), 'w') as log:
        proc = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT,
                                start_new_session=True)
    master = xmlrpc.client.ServerProxy('http://127.0.0.1:%d' % port)
    snaps = []
    deadline = time.time() + a.timeout
    try:
        for want in (a.t0, a.t1):
            while True:
                if proc.poll() is not None:
                    sys.exit('topic_rates: the demo ended before %.0f s of sim time (%s)'
                             % (want, os.path.join(run_dir, 'launch.log')))
                if time.time() > deadline:
                    sys.exit('topic_rates: no %.0f s of sim time within %.0f s of wall time'
                             % (want, a.timeout))
                t = sim_time(master)
                if t is not None and t >= want:
                    snaps.append((t, snapshot(master)))
                    break
                time.sleep(0.02)
    finally:
        try:
            os.killpg(proc.pid, signal.SIGINT)
            proc.wait(timeout=30)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            os.killpg(proc.pid, signal.SIGKILL)
    (t0, s0), (t1, s1) = snaps
    text = table(rates(s0, s1, t1 - t0), t1 - t0, a.args)
    print(text)
    if a.out:
        with open(a.out, 'w') as f:
            f.write(text)
    return 0


if __name__ == '__main__':
    sys.exit(main())
