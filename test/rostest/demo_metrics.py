"""For the demo rostests: both vehicles' ground truth, and the evaluator's metrics (the
end of a run)."""
import json
import time

import rospy
from std_msgs.msg import String


def ground_truth_subscribers(callback):
    """Subscribers to the tracker's and the target's ground truth (Odometry, hector's
    100 Hz): ``callback(msg, 'tracker' | 'target')``."""
    from nav_msgs.msg import Odometry
    return [rospy.Subscriber('/%s/ground_truth/state' % who, Odometry, callback,
                             callback_args=who, queue_size=1000)
            for who in ('tracker', 'target')]


def wait_for_metrics(timeout, topic='/evaluator/metrics'):
    """The evaluator's metrics (dict) once the run is evaluated, or None after ``timeout``
    s of wall time."""
    return wait_for_all_metrics(timeout, [topic])[topic]


def wait_for_all_metrics(timeout, topics):
    """{topic: metrics dict or None} of several evaluators, all subscribed at once (one
    that finishes first cannot be missed while waiting for another), ``timeout`` s of wall
    time in all."""
    got = {t: [] for t in topics}
    subs = [rospy.Subscriber(t, String, lambda m, t=t: got[t].append(m.data), queue_size=1)
            for t in topics]
    deadline = time.time() + timeout
    while not all(got.values()) and time.time() < deadline and not rospy.is_shutdown():
        time.sleep(0.2)
    for s in subs:
        s.unregister()
    return {t: json.loads(v[0]) if v else None for t, v in got.items()}
