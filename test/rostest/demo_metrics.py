"""For the demo rostests: wait for the evaluator's metrics (the end of a run)."""
import json
import time

import rospy
from std_msgs.msg import String


def wait_for_metrics(timeout, topic='/evaluator/metrics'):
    """The evaluator's metrics (dict) once the run is evaluated, or None after ``timeout``
    s of wall time."""
    got = []
    sub = rospy.Subscriber(topic, String, lambda m: got.append(m.data),
                           queue_size=1)
    deadline = time.time() + timeout
    while not got and time.time() < deadline and not rospy.is_shutdown():
        time.sleep(0.2)
    sub.unregister()
    return json.loads(got[0]) if got else None
