#!/usr/bin/env python3
"""rostest: demo.launch record:=true writes a bag that rosbag reads, with the camera, scan,
cmd_vel, pose and ground-truth topics in it; replay.launch on that bag (its own master,
at ~replay_rate x) re-runs localization and perception and scores them as the live run
was scored: slam_ate_m and target_estimate_rmse_m within ~replay_agree m of the live
run's metrics.json (next to the bag), every key of it in the replay's, at least
~min_detections of the live run's detections; each sensor's messages recorded at most
~max_record_lag s after their stamps (p95; the recorder's clock is /clock at 50 Hz).

Params: ~bag (the bag's path), ~recorder (node name, /record), ~timeout (wall s),
        ~path (the run's target path), ~replay_rate, ~replay_agree (m), ~min_detections,
        ~max_record_lag (s)."""
import json
import os
import signal
import tempfile
import time
import unittest
from xmlrpc.client import ServerProxy

import rosbag
import rosgraph
import rospy
import rostest
from demo_metrics import wait_for_metrics
from vision_tracking import launching

TOPICS = ['/tracker/downward_cam/camera/image', '/tracker/downward_cam/camera/camera_info',
          '/tracker/scan', '/tracker/cmd_vel', '/target/cmd_vel', '/tracker/slam_out_pose',
          '/tracker/ground_truth/state', '/target/ground_truth/state', '/tf']

SENSORS = ['/tracker/scan', '/tracker/downward_cam/camera/image', '/tracker/raw_imu',
           '/tracker/ground_truth/state', '/target/ground_truth/state']


class Record(unittest.TestCase):

    def test_bag(self):
        started = time.time()
        m = wait_for_metrics(rospy.get_param('~timeout', 400.0))
        self.assertIsNotNone(m, 'no metrics from the evaluator: the run did not end')
        # stop the recorder as a user would (Ctrl-C): it closes and indexes the bag; and
        # the simulator (its clock stops, the demo's nodes idle: the replay has the CPU)
        for name in (rospy.get_param('~recorder', '/record'), '/sim_bridge'):
            api = rosgraph.Master(rospy.get_name()).lookupNode(name)
            pid = ServerProxy(api).getPid(rospy.get_name())[2]
            os.kill(pid, signal.SIGINT)
        path = rospy.get_param('~bag')
        deadline = time.time() + 60
        while (not os.path.exists(path) or os.path.exists(path + '.active')) and \
                time.time() < deadline:
            time.sleep(0.2)
        self.assertTrue(os.path.exists(path), 'no bag at %s' % path)
        # this run's bag, not one an earlier run left in the same place
        self.assertGreater(os.path.getmtime(path), started, 'a stale bag at %s' % path)
        with rosbag.Bag(path) as b:
            info = b.get_type_and_topic_info().topics
            for t in TOPICS:
                self.assertIn(t, info)
                self.assertGreater(info[t].message_count, 0, t)
            self.assertEqual(info['/tracker/downward_cam/camera/image'].msg_type,
                             'sensor_msgs/Image')
            n = sum(1 for _ in b.read_messages(topics=['/tracker/scan']))
            self.assertEqual(n, info['/tracker/scan'].message_count)
            self.assertGreater(n, 400)                 # 40 Hz over a run of 20 s and more
            _, m, _ = next(b.read_messages(topics=['/tracker/downward_cam/camera/image']))
            self.assertEqual((m.width, m.height), (640, 480))
            # recorded as they were sent: a replay plays a bag in the order and at the
            # times the recorder got its messages (without TCP_NODELAY the scans and
            # ground truth came in bursts up to 0.2 s late, p95 0.12 s: the replay then
            # dropped scans and its images ran ahead of their poses)
            max_lag = rospy.get_param('~max_record_lag', 0.03)
            for t in SENSORS:
                lags = sorted(rec.to_sec() - msg.header.stamp.to_sec()
                              for _, msg, rec in b.read_messages(topics=[t]))
                p95 = lags[int(0.95 * (len(lags) - 1))]
                rospy.loginfo('record metric: %s recorded %.4f s after its stamp (p95)',
                              t, p95)
                self.assertLess(p95, max_lag, t)
            rospy.loginfo('record metric: %d topics, %d scans, %.1f s in %s',
                          len(info), n, b.get_end_time() - b.get_start_time(), path)
        self.replay(path)

    def replay(self, bag):
        live = json.load(open(os.path.join(os.path.dirname(bag), 'metrics.json')))
        out = tempfile.mkdtemp(prefix='replay_', dir=os.path.dirname(bag))
        # its own master: a port taken meanwhile is tried again with another one
        proc = launching.run('replay.launch', [
            'bag:=%s' % bag, 'output_dir:=%s' % out,
            'path:=%s' % rospy.get_param('~path', 'rectangle'),
            'rate:=%s' % rospy.get_param('~replay_rate', 2.0)], timeout=600)
        path = os.path.join(out, 'metrics.json')
        self.assertTrue(os.path.exists(path), 'the replay wrote no metrics: %s'
                        % proc.stdout[-3000:])
        m = json.load(open(path))
        self.assertEqual(sorted(set(live) - set(m)), [], 'keys missing from the replay')
        agree = rospy.get_param('~replay_agree', 0.01)
        for k in ('slam_ate_m', 'target_estimate_rmse_m'):
            rospy.loginfo('replay metric: %s %.5f (live %.5f)', k, m[k], live[k])
            self.assertLess(abs(m[k] - live[k]), agree, (k, m[k], live[k]))
        self.assertGreaterEqual(m['target_detections'],
                                rospy.get_param('~min_detections', 0.9) *
                                live['target_detections'])
        for name in ('tracker_estimate.tum', 'target_estimate.tum', 'trajectories_2d.png'):
            self.assertTrue(os.path.exists(os.path.join(out, name)), name)


if __name__ == '__main__':
    rospy.init_node('test_record')
    rostest.rosrun('vision_tracking', 'record', Record)
