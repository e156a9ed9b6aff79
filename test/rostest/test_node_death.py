#!/usr/bin/env python3
"""rostest: one node of the running demo killed with `rosnode kill`, ~kills times at random
moments; each time the tracker must hover near where it was until the node is back, never
leave the geofence, and (respawned) the job must go on.

Params: ~node (the node to kill, e.g. /tracker/scan_matcher), ~state (the follower state
        after which the fault comes: following | live; the first time the follower is
        in it while the target moves),
        ~near (m: the tracker's greatest horizontal distance from where it was at the
        fault; live mode's search may climb, reported as climb_m),
        ~settle (sim s after the fault by which it must be slower than ~slow m/s),
        ~watch (sim s after the fault over which near and slow are judged; before a
        respawned node is back), ~resumes (bool: the node is respawned and the job goes
        on within ~resume_within sim s of the fault: live, the tracker within
        ~resume_distance m of the target; ~paper, a waypoint beyond those reached at the
        fault), ~kills (faults, each ~gap [lo, hi] sim s (uniform, ~seed) after the state
        or the last recovery), ~max_path_rmse (m, > 0: the evaluator's path_rmse_m after
        the kills at most this), ~report (a file: one JSON row per fault, appended),
        ~geofence ([x0, y0, x1, y1], map = world), ~timeout (wall s).
Every figure is measured on the tracker's ground truth (the simulator's), not on what the
system believes."""
import json
import threading
import time
import unittest

import numpy as np
import rosnode
import rospy
import rostest
from std_msgs.msg import Int32, String
from vision_tracking.ros.startup import say_ready

from demo_metrics import ground_truth_subscribers, wait_for_metrics


class NodeDeath(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.gt = {'tracker': [], 'target': []}
        self.states = []
        self.reached_n, self.follower_state = 0, None
        self.subs = ground_truth_subscribers(self.on_gt) + [
            rospy.Subscriber('/tracker/trajectory_follower/state', String, self.on_state,
                             queue_size=20),
            rospy.Subscriber('/target/target_driver/state', String, self.on_state,
                             callback_args='target', queue_size=20),
            rospy.Subscriber('/tracker/trajectory_follower/reached', Int32, self.on_reached,
                             queue_size=20)]
        say_ready()          # the clock starts once this node listens (wait_for_nodes)

    def on_reached(self, m):
        with self.lock:
            self.reached_n = max(self.reached_n, m.data)

    def on_gt(self, m, who):
        p, v = m.pose.pose.position, m.twist.twist.linear
        with self.lock:
            self.gt[who].append((m.header.stamp.to_sec(), p.x, p.y, p.z,
                                 float(np.hypot(np.hypot(v.x, v.y), v.z))))

    def on_state(self, m, who='tracker'):
        with self.lock:
            self.states.append((self.now(), m.data if who == 'tracker' else 'target ' + m.data))
            if who == 'tracker':
                self.follower_state = m.data

    def now(self):
        """Sim time: the latest ground-truth stamp (this node's /clock may come late)."""
        rows = self.gt['tracker']          # no lock: called with it held (a list's last
        last = rows[-1][0] if rows else 0.0  # item is read atomically)
        return max(rospy.get_time(), last)

    def wait(self, condition, timeout, what):
        deadline = time.time() + timeout
        while not condition():
            self.assertLess(time.time(), deadline, 'timed out waiting for %s' % what)
            time.sleep(0.05)

    def watch_return(self, node, t_fault, watch):
        """The sim time at which ``node`` (killed at ``t_fault``) is registered again, or
        None if it is not within ``watch`` sim s (polled at 0.1 s wall)."""
        gone = False
        while self.now() < t_fault + watch and not rospy.is_shutdown():
            names = rosnode.get_node_names()
            if node not in names:
                gone = True
            elif gone:
                return self.now()
            time.sleep(0.1)
        return None

    def reached(self, s):
        """[the first time the follower is in state ``s`` while the target moves]."""
        follower, running = None, False
        with self.lock:
            events = list(self.states)
        for t, x in events:
            if x == 'target running':
                running = True
            elif not x.startswith('target '):
                follower = x
            if running and follower == s:
                return [t]
        return []

    def job_done(self, paper):
        """Nothing left to kill into: the follower done (paper) or the target (live)."""
        with self.lock:
            if paper:
                return self.follower_state == 'done'
            return any(x == 'target done' for _, x in self.states)

    def report(self, row, p):
        """One JSON row appended to ~report (if given): a kill's figures, or what failed."""
        if p['report']:
            with open(p['report'], 'a') as f:
                f.write(json.dumps(row) + '\n')

    def kill_once(self, node, p):
        """One kill of ``node`` now; the hold until it is back, then (``~resumes``) the
        recovery. Returns the row of figures (dict)."""
        self.assertIn(node, rosnode.get_node_names(), '%s is not running' % node)
        t_fault = self.now()
        with self.lock:
            reached0 = self.reached_n
        rospy.loginfo('test_node_death: killing %s at %.2f s' % (node, t_fault))
        ok, failed = rosnode.kill_nodes([node])
        self.assertEqual(ok, [node], 'rosnode kill failed: %s' % failed)
        # the hold is judged until the node is back: a respawn_delay is wall time, and on a
        # loaded machine (sim slower than real time) a respawned node returns within a few
        # sim seconds and flies to the target, as it should
        back = self.watch_return(node, t_fault, p['watch'])
        end = min(t_fault + p['watch'], back) if back is not None else t_fault + p['watch']
        # every ground truth up to the window's end has come (this node may lag the clock)
        self.wait(lambda: self.gt['tracker'][-1][0] >= end, 60, 'the ground truth')
        with self.lock:
            trk = np.array(self.gt['tracker'])
        p0 = trk[np.argmin(np.abs(trk[:, 0] - t_fault)), 1:4]   # where it was at the fault
        win = trk[(trk[:, 0] >= t_fault) & (trk[:, 0] <= end)]
        # horizontal: live mode climbs to search (by design) while the target is not seen
        dist = np.linalg.norm(win[:, 1:3] - p0[:2], axis=1)
        late = win[win[:, 0] >= t_fault + p['settle']]
        row = {'node': node, 'mode': 'paper' if p['paper'] else 'live',
               't_fault': round(t_fault, 2), 'hold_m': round(float(dist.max()), 3),
               'back_s': None if back is None else round(back - t_fault, 2),
               'climb_m': round(float(np.max(win[:, 3] - p0[2])), 3),
               'speed_at_fault': round(float(win[0, 4]), 3), 'recovered_s': None}
        rospy.loginfo('test_node_death: %s killed at %.2f s, tracker at %s; %s; farthest '
                      '%.3f m from there within %.1f s; speed from %.1f s on: max %s m/s'
                      % (node, t_fault, np.round(p0, 3),
                         'back at +%.1f s' % (back - t_fault) if back is not None
                         else 'not back within %.1f s' % p['watch'], dist.max(),
                         end - t_fault, p['settle'],
                         '%.3f' % late[:, 4].max() if len(late) else '-'))
        if dist.max() > p['near']:           # what failed, with the ground truth after it
            self.report(dict(row, trace=np.round(win[::5, :5], 3).tolist()), p)
        # the ground truth (100 Hz) covers the window: a quick return (0.2 s respawn_delay,
        # a slow machine's sim) makes it short, never empty or full of holes
        self.assertGreater(len(win), 5, 'no ground truth after the fault')
        self.assertLess(float(np.max(np.diff(np.r_[t_fault, win[:, 0], end]))), 0.1,
                        'the ground truth has a hole after the fault')
        self.assertLessEqual(dist.max(), p['near'], 'the tracker went %.2f m from where it '
                             'was when %s died (before it was back)' % (dist.max(), node))
        if end - t_fault >= p['settle'] + 0.5:   # slow by ~settle (if it was gone that long)
            self.assertLess(late[:, 4].max(), p['slow'], 'still moving at %.2f m/s %.1f s '
                            'after %s died' % (late[:, 4].max(), p['settle'], node))
        if not p['resumes']:
            return row
        self.wait(lambda: node in rosnode.get_node_names(), 60, '%s to respawn' % node)
        if p['paper']:
            # the job goes on: a waypoint beyond those reached at the fault (or all done)
            def recovered():
                with self.lock:
                    return self.reached_n > reached0 or self.follower_state == 'done'
        else:
            def recovered():
                with self.lock:
                    trk_, tgt_ = np.array(self.gt['tracker']), np.array(self.gt['target'])
                sel = trk_[:, 0] > (back if back is not None else end)
                if sel.sum() < 50 or len(tgt_) < 2:
                    return False
                tt = trk_[sel][-50:]          # the last half second
                tx = np.interp(tt[:, 0], tgt_[:, 0], tgt_[:, 1])
                ty = np.interp(tt[:, 0], tgt_[:, 0], tgt_[:, 2])
                return bool(np.hypot(tt[:, 1] - tx, tt[:, 2] - ty).max() < p['resume_distance'])
        self.wait(lambda: recovered() or self.now() > t_fault + p['resume_within'], 120,
                  'the job to resume')
        if not recovered():
            self.report(dict(row, recovered_s='not within %.0f s' % p['resume_within']), p)
        self.assertTrue(recovered(), 'the job did not resume within %.0f s of %s dying '
                        '(respawned)' % (p['resume_within'], node))
        row['recovered_s'] = round(self.now() - t_fault, 2)
        rospy.loginfo('test_node_death: %s respawned, the job resumed %.1f s after the fault'
                      % (node, row['recovered_s']))
        return row

    def test_node_death(self):
        node = rospy.get_param('~node')
        state = rospy.get_param('~state')
        p = {k: rospy.get_param('~' + k, d) for k, d in (
            ('near', 0.3), ('settle', 3.0), ('slow', 0.1), ('watch', 5.0),
            ('resumes', False), ('paper', False), ('resume_within', 10.0),
            ('resume_distance', 0.3), ('report', ''))}
        kills = int(rospy.get_param('~kills', 1))
        gap = rospy.get_param('~gap', [5.0, 5.0])
        rng = np.random.default_rng(int(rospy.get_param('~seed', 0)))
        fence = rospy.get_param('~geofence', [-8.8, -2.0, 6.8, 7.6])
        timeout = rospy.get_param('~timeout', 240.0)
        self.wait(lambda: self.reached(state), timeout,
                  'the follower to be %s after the target started' % state)
        rows, t_next = [], self.reached(state)[0]
        for k in range(kills):
            # a random moment: gap[0]..gap[1] sim s after the state, or after the last
            # recovery, while the job goes on
            t_next += float(rng.uniform(gap[0], gap[1]))
            self.wait(lambda: self.now() >= t_next or self.job_done(p['paper']), 400,
                      'the fault time')
            self.assertFalse(self.job_done(p['paper']), 'the job was done after %d of %d '
                             'kills' % (k, kills))
            rows.append(self.kill_once(node, p))
            t_next = self.now()
            self.report(rows[-1], p)
        if rows:
            rospy.loginfo('test_node_death: %d kills of %s: hold worst %.3f m, back after '
                          '%s s, resumed after %s s' % (
                              len(rows), node, max(r['hold_m'] for r in rows),
                              [r['back_s'] for r in rows], [r['recovered_s'] for r in rows]))
        max_path = rospy.get_param('~max_path_rmse', 0.0)
        if max_path > 0:
            m = wait_for_metrics(rospy.get_param('~metrics_timeout', 300.0))
            self.assertIsNotNone(m, 'no metrics from the evaluator')
            rospy.loginfo('test_node_death: path_rmse_m %.4f (bound %.4f), success %s'
                          % (m['path_rmse_m'], max_path, m.get('success')))
            self.report({'node': node, 'mode': 'paper', 'kills': len(rows),
                         'path_rmse_m': m['path_rmse_m'], 'success': m.get('success')}, p)
            self.assertLessEqual(m['path_rmse_m'], max_path, 'path_rmse_m %.4f over %.4f '
                                 'after %d kills' % (m['path_rmse_m'], max_path, len(rows)))
        with self.lock:
            trk = np.array(self.gt['tracker'])
        x0, y0, x1, y1 = fence
        inside = (trk[:, 1] >= x0) & (trk[:, 1] <= x1) & (trk[:, 2] >= y0) & (trk[:, 2] <= y1)
        self.assertTrue(inside.all(), 'the tracker left the geofence')


if __name__ == '__main__':
    rospy.init_node('test_node_death')
    rostest.rosrun('vision_tracking', 'test_node_death', NodeDeath)
