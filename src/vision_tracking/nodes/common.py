"""Helpers shared by the nodes: reading and checking ~params, starting, callbacks, logs."""
import re
import sys
import time

import rospy

from vision_tracking.config import ConfigError


def node_params(schema, name=None):
    """The node's ~params checked against ``schema`` (a params.Schema): a Params.

    An unknown key or a bad value stops the node with a message naming the ~param."""
    name = name or schema.name
    try:
        return schema.resolve(rospy.get_param('~', {}))
    except ConfigError as e:
        fail(name, e)


def fail(name, error):
    """Log a bad parameter and stop the node (exit status 2)."""
    rospy.logfatal('%s: bad parameter: %s' % (name, error))
    sys.exit(2)


def start(name, factory):
    """init_node, build the node object with ``factory()``, stop on ConfigError, spin."""
    rospy.init_node(name)
    try:
        node = factory()
    except ConfigError as e:
        fail(name, e)
    rospy.spin()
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


class Warnings(object):
    """Throttled warnings of one node: ``warn(text)`` logs a text at most once per
    ``period`` s (wall time) for each kind of text (the text with its numbers left out),
    and counts them all (``counts``: kind -> number)."""

    def __init__(self, name, period=5.0):
        self.name, self.period = name, period
        self.last = {}
        self.counts = {}

    def __call__(self, text):
        kind = re.sub(r'-?[0-9][0-9.e+-]*', '#', text)
        self.counts[kind] = self.counts.get(kind, 0) + 1
        now = time.monotonic()
        if now - self.last.get(kind, -1e9) >= self.period:
            self.last[kind] = now
            n = self.counts[kind]
            rospy.logwarn('%s: %s%s' % (self.name, text, ' (%d so far)' % n if n > 1 else ''))
