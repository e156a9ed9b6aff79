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


#: a bound passed by less than this share of itself is a test to look at again
THIN = 0.10


def margin(value, bound, kind):
    """How far ``value`` passes ``bound`` (``kind`` 'max': value <= bound, 'min': value >=
    bound), as a share of the bound; None when it cannot pass by more: a share (a
    fraction, a coverage) at 1 with a bound below it, or an exact count."""
    if kind == 'min' and (value == bound or (value == 1.0 and bound < 1.0)):
        return None                      # at its ceiling: it cannot pass by more
    if bound == 0:
        return None
    return (bound - value) / abs(bound) if kind == 'max' else (value - bound) / abs(bound)


def say_margin(test, name, value, bound, kind):
    """Log ``name``'s measured value beside its bound (and 'thin margin' under
    :data:`THIN`), then assert it: ``test`` a unittest.TestCase."""
    m = margin(value, bound, kind)
    op = '<=' if kind == 'max' else '>='
    text = '%s: %s, bound %s %s (%s)' % (test.id().split('.')[-1], name + ' = %.4g' % value,
                                          op, bound, 'at its ceiling' if m is None else
                                          'margin %.0f %%' % (100 * m))
    if m is not None and 0 <= m < THIN:
        rospy.logwarn('thin margin: %s', text)
    else:
        rospy.loginfo('bound margin: %s', text)
    if kind == 'max':
        test.assertLessEqual(value, bound, '%s = %s > %s' % (name, value, bound))
    else:
        test.assertGreaterEqual(value, bound, '%s = %s < %s' % (name, value, bound))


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
