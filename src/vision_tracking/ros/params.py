"""The nodes' ~params: read and checked against a node's schema, the groups every node
shares (health, stamps, reconnection), and a bad one stopping the node."""
import sys

import rospy

from vision_tracking import params as P
from vision_tracking.config import ConfigError


RECONNECT = [
    P.num('reconnect_period', 5.0, 'period (wall time) of the check that this node is '
          'connected to every publisher the master lists for its inputs (rospy can lose '
          'an update at start-up); 0: no check', 's', lo=0.0),
]
#: ~params of every node's health report (composed into each node's SCHEMA)
HEALTH = [
    P.pos('diagnostic_period', 1.0, 'period of the /diagnostics report (diagnostic_updater)',
          's'),
] + RECONNECT
#: ~params of the nodes that judge their inputs' stamps
STAMPS = [
    P.pos('max_stamp_age', 1.0, 'an input stamped longer ago than this is dropped', 's'),
    P.pos('max_stamp_lead', 0.5, 'an input stamped further ahead of the clock is dropped',
          's'),
]

#: the defaults of HEALTH and STAMPS, for the nodes whose schema leaves them out
DEFAULTS = {p.name: p.default for p in HEALTH + STAMPS}


def node_params(schema, name=None):
    """The node's ~params checked against ``schema`` (a params.Schema): a Params.

    An unknown key or a bad value stops the node with a message naming the ~param; an old
    name (``schema.renamed``) is taken with a warning naming the new one."""
    name = name or schema.name
    try:
        p = schema.resolve(private_params())
    except ConfigError as e:
        fail(name, e)
    for old, new in p.deprecated:
        rospy.logwarn('%s: ~%s is deprecated: it is now ~%s (the old name goes in the next '
                      'release)' % (name, old, new))
    return p


def private_params():
    """The node's ~params as a dict, but its start-up handshake's ~ready (startup.say_ready:
    the node's own, not a user's)."""
    params = rospy.get_param('~', {})
    params.pop('ready', None)
    return params


def fail(name, error, kind='bad parameter'):
    """Log a bad parameter (or another ``kind`` of error at start) and stop the node (exit
    status 2)."""
    rospy.logfatal('%s: %s: %s' % (name, kind, error))
    sys.exit(2)
