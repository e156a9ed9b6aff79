"""Helpers shared by the nodes: reading and checking ~params, starting, callbacks."""
import sys

import rospy

from vision_tracking.config import ConfigError


def private_params(known, name):
    """The node's ~params as a dict; an unknown key stops the node naming it."""
    params = rospy.get_param('~', {})
    for k in params:
        if k not in known:
            fail(name, ConfigError('~%s is not a parameter of %s (known: %s)'
                                   % (k, name, ', '.join(sorted(known)))))
    return params


def node_params(defaults, name):
    """The node's ~params over ``defaults`` (dict); an unknown key stops the node."""
    p = dict(defaults)
    p.update(private_params(defaults, name))
    return p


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


def mark_window(window, state, start, end='done'):
    """Note in ``window`` ([start, end], sim s) the first time a node's ``state`` (str)
    is ``start``, and the first time it is ``end``; True when this call noted the end."""
    if state == start and window[0] is None:
        window[0] = rospy.get_time()
    elif state == end and window[1] is None:
        window[1] = rospy.get_time()
        return True
    return False


def quiet_at_shutdown(callback):
    """``callback`` for a Subscriber or a Timer, made silent about publishing to topics
    that shutdown has already closed (rospy would print a traceback for a normal end)."""
    def wrapped(arg):
        try:
            callback(arg)
        except (rospy.ROSException, ValueError):
            if not rospy.is_shutdown():
                raise
    return wrapped
