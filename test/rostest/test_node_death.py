#!/usr/bin/env python3
"""rostest: one node of the running demo killed with `rosnode kill`; the tracker must end up
hovering near where it was, never leave the geofence, and (a respawned node) track again.

Params: ~node (the node to kill, e.g. /tracker/scan_matcher), ~state (the follower state
        after which the fault comes: following | live; the first time the follower is
        in it while the target moves), ~delay (sim s after it),
        ~near (m: the tracker's greatest distance from where it was at the fault),
        ~settle (sim s after the fault by which it must be slower than ~slow m/s),
        ~watch (sim s after the fault over which near and slow are judged; before a
        respawned node is back), ~resumes (bool: the node is respawned and the tracker
        tracks again: within ~resume_distance m of the target within ~resume_within sim s
        of the fault), ~geofence ([x0, y0, x1, y1], map = world), ~timeout (wall s).
Every figure is measured on the tracker's ground truth (the simulator's), not on what the
system believes."""
import threading
import time
import unittest

import numpy as np
import rosnode
import rospy
import rostest
from nav_msgs.msg import Odometry
from std_msgs.msg import String


class NodeDeath(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.gt = {'tracker': [], 'target': []}
        self.states = []
        self.subs = [
            rospy.Subscriber('/tracker/ground_truth/state', Odometry, self.on_gt,
                             callback_args='tracker', queue_size=1000),
            rospy.Subscriber('/target/ground_truth/state', Odometry, self.on_gt,
                             callback_args='target', queue_size=1000),
            rospy.Subscriber('/tracker/trajectory_follower/state', String, self.on_state,
                             queue_size=20),
            rospy.Subscriber('/target/target_driver/state', String, self.on_state,
                             callback_args='target', queue_size=20)]

    def on_gt(self, m, who):
        p, v = m.pose.pose.position, m.twist.twist.linear
        with self.lock:
            self.gt[who].append((m.header.stamp.to_sec(), p.x, p.y, p.z,
                                 float(np.hypot(np.hypot(v.x, v.y), v.z))))

    def on_state(self, m, who='tracker'):
        with self.lock:
            self.states.append((self.now(), m.data if who == 'tracker' else 'target ' + m.data))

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

    def test_node_death(self):
        node = rospy.get_param('~node')
        state = rospy.get_param('~state')
        delay = rospy.get_param('~delay', 5.0)
        near = rospy.get_param('~near', 0.5)
        settle = rospy.get_param('~settle', 3.0)
        slow = rospy.get_param('~slow', 0.1)
        watch = rospy.get_param('~watch', 5.0)
        resumes = rospy.get_param('~resumes', False)
        fence = rospy.get_param('~geofence', [-8.8, -2.0, 6.8, 7.6])
        timeout = rospy.get_param('~timeout', 240.0)

        def reached(s):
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
        self.wait(lambda: reached(state), timeout,
                  'the follower to be %s after the target started' % state)
        t_state = reached(state)[0]
        self.wait(lambda: self.now() >= t_state + delay, 60, 'the fault time')
        self.assertIn(node, rosnode.get_node_names(), '%s is not running' % node)
        t_fault = self.now()
        rospy.loginfo('test_node_death: killing %s at %.2f s' % (node, t_fault))
        ok, failed = rosnode.kill_nodes([node])
        self.assertEqual(ok, [node], 'rosnode kill failed: %s' % failed)
        # the hold is judged until the node is back: a respawn_delay is wall time, and on a
        # loaded machine (sim slower than real time) a respawned node returns within a few
        # sim seconds and flies to the target, as it should
        back = self.watch_return(node, t_fault, watch)
        end = min(t_fault + watch, back) if back is not None else t_fault + watch
        # every ground truth up to the window's end has come (this node may lag the clock)
        self.wait(lambda: self.gt['tracker'][-1][0] >= end, 60, 'the ground truth')
        with self.lock:
            trk = np.array(self.gt['tracker'])
        p0 = trk[np.argmin(np.abs(trk[:, 0] - t_fault)), 1:4]   # where it was at the fault
        win = trk[(trk[:, 0] >= t_fault) & (trk[:, 0] <= end)]
        dist = np.linalg.norm(win[:, 1:4] - p0, axis=1)
        late = win[win[:, 0] >= t_fault + settle]
        rospy.loginfo('test_node_death: %s killed at %.2f s, tracker at %s; %s; farthest '
                      '%.3f m from there within %.1f s; speed from %.1f s on: max %s m/s'
                      % (node, t_fault, np.round(p0, 3),
                         'back at +%.1f s' % (back - t_fault) if back is not None
                         else 'not back within %.1f s' % watch, dist.max(), end - t_fault,
                         settle, '%.3f' % late[:, 4].max() if len(late) else '-'))
        self.assertGreater(len(win), 50, 'no ground truth after the fault')
        self.assertLessEqual(dist.max(), near, 'the tracker went %.2f m from where it was '
                             'when %s died (before it was back)' % (dist.max(), node))
        if end - t_fault >= settle + 0.5:        # slow by ~settle (if it was gone that long)
            self.assertLess(late[:, 4].max(), slow, 'still moving at %.2f m/s %.1f s after '
                            '%s died' % (late[:, 4].max(), settle, node))
        if resumes:
            within = rospy.get_param('~resume_within', 25.0)
            radius = rospy.get_param('~resume_distance', 0.25)
            self.wait(lambda: node in rosnode.get_node_names(), 60, '%s to respawn' % node)

            def tracking():
                with self.lock:
                    trk_, tgt_ = np.array(self.gt['tracker']), np.array(self.gt['target'])
                sel = trk_[:, 0] > t_fault + watch
                if sel.sum() < 50 or len(tgt_) < 2:
                    return False
                tt = trk_[sel][-50:]          # the last half second
                tx = np.interp(tt[:, 0], tgt_[:, 0], tgt_[:, 1])
                ty = np.interp(tt[:, 0], tgt_[:, 0], tgt_[:, 2])
                d = np.hypot(tt[:, 1] - tx, tt[:, 2] - ty)
                moving = np.linalg.norm(tt[-1, 1:3] - p0[:2]) > 2 * near
                return bool(moving and d.max() < radius)
            self.wait(lambda: tracking() or self.now() > t_fault + within, 120,
                      'tracking to resume')
            self.assertTrue(tracking(), 'the tracker did not track again within %.0f s of '
                            '%s dying (respawned)' % (within, node))
            rospy.loginfo('test_node_death: %s respawned, tracking again at %.1f s after '
                          'the fault' % (node, self.now() - t_fault))
        with self.lock:
            trk = np.array(self.gt['tracker'])
        x0, y0, x1, y1 = fence
        inside = (trk[:, 1] >= x0) & (trk[:, 1] <= x1) & (trk[:, 2] >= y0) & (trk[:, 2] <= y1)
        self.assertTrue(inside.all(), 'the tracker left the geofence')


if __name__ == '__main__':
    rospy.init_node('test_node_death')
    rostest.rosrun('vision_tracking', 'test_node_death', NodeDeath)
