#!/usr/bin/env python3
"""rostest: the scan matcher's pose against ground truth on a scripted flight, and its
failure above the wall tops."""
import bisect
import math
import threading
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from std_msgs.msg import Bool
from vision_tracking.ros.startup import say_ready

from vision_tracking.geometry import wrap_angle, yaw_of_quat
from vision_tracking.control.driver import PathDriver
from vision_tracking.control.paths import Path2D
from vision_tracking.resources import data_path
from vision_tracking.scripted_flights import tracker_square
from vision_tracking.sim.world import load_world

WALL_TOP = 3.0
LASER_BELOW_BASE = 0.097


class Localization(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.gt = []          # (t, x, y, z, yaw)
        self.est = []         # (t, x, y, yaw)
        self.ok = []          # (t_received_sim, ok)
        self.cmd = rospy.Publisher('/tracker/cmd_vel', Twist, queue_size=10)
        rospy.Subscriber('/tracker/ground_truth/state', Odometry, self.on_gt, queue_size=500)
        rospy.Subscriber('/tracker/slam_out_pose', PoseStamped, self.on_est, queue_size=500)
        rospy.Subscriber('/tracker/localization_ok', Bool, self.on_ok, queue_size=500)
        self.grid = None
        rospy.Subscriber('/tracker/map', OccupancyGrid, self.on_grid, queue_size=1)
        say_ready()          # the clock starts once this node listens (wait_for_nodes)

    def on_grid(self, m):
        self.grid = m

    def on_gt(self, m):
        p, q = m.pose.pose.position, m.pose.pose.orientation
        with self.lock:
            self.gt.append((m.header.stamp.to_sec(), p.x, p.y, p.z,
                            yaw_of_quat([q.x, q.y, q.z, q.w])))

    def on_est(self, m):
        p, q = m.pose.position, m.pose.orientation
        with self.lock:
            self.est.append((m.header.stamp.to_sec(), p.x, p.y,
                             yaw_of_quat([q.x, q.y, q.z, q.w])))

    def on_ok(self, m):
        with self.lock:
            self.ok.append((rospy.get_time(), m.data))

    def latest(self):
        with self.lock:
            return self.gt[-1] if self.gt else None

    def send(self, vx_w, vy_w, vz, wz, yaw):
        c, s = math.cos(yaw), math.sin(yaw)
        m = Twist()
        m.linear.x, m.linear.y = c * vx_w + s * vy_w, -s * vx_w + c * vy_w
        m.linear.z, m.angular.z = vz, wz
        self.cmd.publish(m)

    def test_scripted_flight(self):
        r = rospy.Rate(50)
        while not rospy.is_shutdown() and (self.latest() is None or rospy.get_time() < 2.0):
            r.sleep()
        _, x0, y0, z0, yaw0 = self.latest()
        follower = PathDriver(Path2D(tracker_square(start=(x0, y0)), closed=False),
                              speed=0.5, altitude=z0, kp=1.5)    # as recording.fly_tracker
        t_end = rospy.get_time() + 60.0
        while not rospy.is_shutdown() and follower.phase != 'done' and rospy.get_time() < t_end:
            _, x, y, z, yaw = self.latest()
            v = follower.step(rospy.get_time(), [x, y, z])
            self.send(v[0], v[1], v[2], 0.0, yaw)
            r.sleep()
        # settle, then a 90 deg yaw turn
        t_end = rospy.get_time() + 1.0
        while rospy.get_time() < t_end:
            self.send(0, 0, 0, 0, yaw0)
            r.sleep()
        _, _, _, _, yaw_start = self.latest()
        t_end = rospy.get_time() + 20.0
        while not rospy.is_shutdown() and rospy.get_time() < t_end:
            _, x, y, z, yaw = self.latest()
            left = math.pi / 2 - wrap_angle(yaw - yaw_start)
            if abs(left) < 0.003:
                break
            self.send(0, 0, 0, max(-0.5, min(0.5, 2.0 * left)), yaw)
            r.sleep()
        t_end = rospy.get_time() + 1.0
        while rospy.get_time() < t_end:
            self.send(0, 0, 0, 0, 0)
            r.sleep()
        t_flight_end = rospy.get_time()
        # accuracy of the flight: estimate vs ground truth at the same stamps
        with self.lock:
            gt, est = list(self.gt), [e for e in self.est if e[0] <= t_flight_end]
        gt_t = [g[0] for g in gt]
        err, yaw_err = [], []
        for t, x, y, yaw in est:
            i = bisect.bisect_left(gt_t, t - 1e-4)
            if i >= len(gt) or abs(gt[i][0] - t) > 1e-3:
                continue
            err.append(math.hypot(x - gt[i][1], y - gt[i][2]))
            yaw_err.append(math.degrees(wrap_angle(yaw - gt[i][4])))
        ate = float(np.sqrt(np.mean(np.square(err))))
        yaw_rms = float(np.sqrt(np.mean(np.square(yaw_err))))
        rospy.loginfo('localization metric: %d poses, ATE %.4f m, max %.4f m, yaw RMS %.4f '
                      'deg, final yaw error %.4f deg', len(err), ate, max(err), yaw_rms,
                      yaw_err[-1])
        self.assertGreater(len(err), 200)
        self.assertLessEqual(ate, rospy.get_param('~max_ate'))
        self.assertLessEqual(max(err), rospy.get_param('~max_error'))
        self.assertLessEqual(yaw_rms, rospy.get_param('~max_yaw_error_deg'))
        self.assertLessEqual(abs(yaw_err[-1]), rospy.get_param('~max_yaw_error_deg'))
        with self.lock:
            flight = [ok for t, ok in self.ok if t <= t_flight_end]
        # localization_ok comes with every pose (40 Hz): at least 10 Hz of it, true but for
        # a scan the IMU came too late for (not matched, honestly not ok: on a loaded
        # machine, 3 of 1100 at start-up); at most 1 %
        self.assertGreater(len(flight), 10 * t_flight_end)
        self.assertLessEqual(flight.count(False), 0.01 * len(flight),
                             '%d of %d poses not ok' % (flight.count(False), len(flight)))
        self.check_grid([(g[1], g[2]) for g in gt if g[0] <= t_flight_end])
        # climb above the wall tops: localization_ok must go false within 1 s
        t_above = None
        t_end = rospy.get_time() + 20.0
        while not rospy.is_shutdown() and rospy.get_time() < t_end:
            _, x, y, z, yaw = self.latest()
            if t_above is None and z - LASER_BELOW_BASE > WALL_TOP:
                t_above = rospy.get_time()
            self.send(0, 0, 0.5 if z < WALL_TOP + 0.6 else 0.0, 0, yaw)
            if t_above is not None and rospy.get_time() > t_above + 1.5:
                break
            r.sleep()
        self.assertIsNotNone(t_above, 'the tracker did not climb above the walls')
        with self.lock:
            false_at = [t for t, ok in self.ok if not ok and t >= t_above - 0.5]
        self.assertTrue(false_at, 'localization_ok never went false above the walls')
        delay = false_at[0] - t_above
        rospy.loginfo('localization metric: localization_ok false %.3f s after the laser '
                      'passed the wall tops', delay)
        self.assertLessEqual(delay, rospy.get_param('~max_fail_delay'))

    def check_grid(self, flown):
        """The occupancy grid against the world: its occupied cells on the walls the lidar
        sees (within 2 cells of a box reaching above the lidar), the cells the tracker flew
        over free, hardly a free cell more than a cell inside a box."""
        t_end = rospy.get_time() + 5.0
        while self.grid is None and rospy.get_time() < t_end:
            rospy.sleep(0.1)
        m = self.grid
        self.assertIsNotNone(m, 'no map (OccupancyGrid) published')
        res, w, h = m.info.resolution, m.info.width, m.info.height
        v = np.array(m.data, dtype=np.int8).reshape(h, w)
        ox, oy = m.info.origin.position.x, m.info.origin.position.y
        world = load_world(data_path('config', 'worlds', 'indoor.yaml'))
        lidar_z = rospy.get_param('~lidar_height', 2.59)     # m: the start's 2.69 - 0.097
        f = world.footprints()
        tall = np.array([b.center[2] + b.size[2] / 2 > lidar_z for b in world.boxes])
        f = f[tall]

        def dist(xy):        # (N, 2) -> distance to the nearest tall box footprint (m)
            dx = np.maximum(np.maximum(f[None, :, 0] - xy[:, None, 0], 0),
                            xy[:, None, 0] - f[None, :, 2])
            dy = np.maximum(np.maximum(f[None, :, 1] - xy[:, None, 1], 0),
                            xy[:, None, 1] - f[None, :, 3])
            return np.hypot(np.maximum(dx, 0), np.maximum(dy, 0)).min(axis=1)
        rows, cols = np.nonzero(v == 100)
        occ = np.column_stack([ox + (cols + 0.5) * res, oy + (rows + 0.5) * res])
        near = float((dist(occ) <= 2 * res).mean()) if len(occ) else 0.0
        rows, cols = np.nonzero(v == 0)
        free = np.column_stack([ox + (cols + 0.5) * res, oy + (rows + 0.5) * res])
        # inside a box by more than a cell (a cell its face cuts may be either)
        walls, f = f, f + np.array([res, res, -res, -res])
        f = f[(f[:, 2] > f[:, 0]) & (f[:, 3] > f[:, 1])]
        inside = float((dist(free) == 0).mean()) if len(free) else 1.0
        names = [b.name for b, t in zip(world.boxes, tall) if t]
        per = sorted(((int(((free[:, 0] > b[0]) & (free[:, 0] < b[2]) & (free[:, 1] > b[1]) &
                            (free[:, 1] < b[3])).sum()), n) for b, n in zip(f, names)),
                     reverse=True)[:3]
        rospy.loginfo('localization metric: free cells inside boxes, the most: %s', per)
        f = walls
        path = np.array(flown[::10])
        c = np.floor((path - (ox, oy)) / res).astype(int)
        on_path = float((v[c[:, 1], c[:, 0]] == 0).mean())
        rospy.loginfo('localization metric: grid %d occupied cells, %.4f within 2 cells of a '
                      'wall; %d free cells, %.4f more than a cell inside a box; the flown cells '
                      '%.3f free',
                      len(occ), near, len(free), inside, on_path)
        self.assertGreater(len(occ), 500)
        self.assertGreater(len(free), 20000)
        self.assertGreaterEqual(near, rospy.get_param('~min_grid_on_walls', 0.98))
        self.assertLessEqual(inside, rospy.get_param('~max_grid_free_inside', 0.002))
        self.assertGreaterEqual(on_path, 0.95)


if __name__ == '__main__':
    rospy.init_node('test_localization')
    rostest.rosrun('vision_tracking', 'localization', Localization)
