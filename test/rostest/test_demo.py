#!/usr/bin/env python3
"""rostest: a whole demo run (demo.launch) and its metrics against thresholds.

Params: ~max (dict metric -> upper bound), ~min (dict metric -> lower bound),
        ~equal (list of [metric, other metric]), ~timeout (wall s)."""
import json
import unittest

import rospy
import rostest
from demo_metrics import wait_for_metrics


class Demo(unittest.TestCase):

    def test_metrics(self):
        m = wait_for_metrics(rospy.get_param('~timeout', 400.0))
        self.assertIsNotNone(m, 'no metrics from the evaluator')
        rospy.loginfo('demo metric: %s', json.dumps(m, sort_keys=True))
        self.assertTrue(m.get('completed'), 'the run did not finish')
        for k, bound in rospy.get_param('~max', {}).items():
            self.assertIsNotNone(m.get(k), k)
            self.assertLessEqual(m[k], bound, '%s = %s > %s' % (k, m[k], bound))
        for k, bound in rospy.get_param('~min', {}).items():
            self.assertIsNotNone(m.get(k), k)
            self.assertGreaterEqual(m[k], bound, '%s = %s < %s' % (k, m[k], bound))
        for a, b in rospy.get_param('~equal', []):
            self.assertEqual(m[a], m[b], '%s != %s' % (a, b))


if __name__ == '__main__':
    rospy.init_node('test_demo')
    rostest.rosrun('vision_tracking', 'demo', Demo)
