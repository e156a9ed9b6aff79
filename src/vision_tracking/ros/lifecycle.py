"""A node's life: init (and the environment's check), start (build, say ready, spin, the
exit status), callbacks quiet at shutdown, waiting for flags in wall time."""
import sys
import time

import rospy

from vision_tracking import environment
from vision_tracking.config import ConfigError
from vision_tracking.ros import startup
from vision_tracking.ros.params import fail


def init(name, **kwargs):
    """rospy.init_node, ~ready set to say the node will say when it is ready
    (startup.say_starting), then the environment's check (one copy of each library on the
    path, vision_tracking.environment): a mixed environment stops the node (exit status
    2) with a message naming the copies."""
    rospy.init_node(name, **kwargs)
    startup.say_starting()
    try:
        environment.check()
    except environment.EnvironmentProblem as e:
        fail(name, e, 'environment')


def start(name, factory):
    """init, build the node object with ``factory()``, stop on ConfigError, say it is
    ready (startup.say_ready: the simulator's clock waits for it), spin.

    A node whose ``failed`` attribute is set (a reason, logged where it happened, e.g. the
    evaluator's figures) exits with status 1 once it has shut down: never a clean finish."""
    init(name)
    try:
        node = factory()
    except ConfigError as e:
        fail(name, e)
    except environment.EnvironmentProblem as e:
        fail(name, e, 'environment')
    startup.say_ready()
    rospy.spin()
    if getattr(node, 'failed', None):
        rospy.logfatal('%s: exits with status 1: %s' % (name, node.failed))
        sys.exit(1)
    return node


def quiet_at_shutdown(callback):
    """``callback`` for a Subscriber or a Timer, made silent about publishing to topics
    that shutdown has already closed (rospy would print a traceback for a normal end)."""
    def wrapped(arg):
        try:
            callback(arg)
        except (rospy.ROSException, ValueError):
            # is_shutdown() turns true only after the shutdown hooks closed the topics
            if not (rospy.is_shutdown() or rospy.core.is_shutdown_requested()):
                raise
    return wrapped


def wait_for_all(flags, timeout):
    """Wait (wall time: the clock may have stopped) until every value of ``flags`` (a dict
    that callbacks set true) is true, at most ``timeout`` s: the keys still false."""
    t_end = time.time() + timeout
    while not all(flags.values()) and time.time() < t_end and not rospy.is_shutdown():
        rospy.rostime.wallsleep(0.1)
    return [k for k, done in flags.items() if not done]
