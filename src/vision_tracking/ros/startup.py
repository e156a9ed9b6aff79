"""The simulator's start-up: its clock waits until the nodes it serves are up (the ROS side
of sim.pacing's expected_nodes, not_ready and missing), and the nodes' side of that
handshake (say_ready)."""
import time
from xmlrpc.client import ServerProxy

import rospy
from rosgraph_msgs.msg import Clock

from vision_tracking.sim import pacing


def say_starting():
    """Tell the simulator this node says when it is ready (ros.lifecycle.init: before it
    makes any topic): its ~ready param is pacing.STARTING until say_ready."""
    rospy.set_param('~ready', pacing.STARTING)


def say_ready():
    """Tell the simulator this node is set up (every subscriber and publisher made): its
    ~ready param is its URI (so that a value an earlier run left does not count)."""
    rospy.set_param('~ready', rospy.get_node_uri())


class LaunchedNodes(object):
    """The active process names of the roslaunch that started the node ``me``, through
    roslaunch's XML-RPC API (roslaunch.netapi: every roslaunch lists its URI under
    /roslaunch/uris). Empty when no roslaunch started ``me`` (rosrun, a test's
    subprocess)."""

    def __init__(self, me):
        self.me = me
        self.uri = None          # the roslaunch that started me, once found

    @staticmethod
    def _active(uri):
        code, _, val = ServerProxy(uri).list_processes()
        return [a[0] for a in val[0]] if code == 1 else []

    def processes(self):
        from roslaunch import netapi
        if self.uri is None:
            for uri in netapi.get_roslaunch_uris() or []:
                try:
                    names = self._active(uri)
                except Exception:  # a roslaunch that has gone: not mine
                    continue
                if any(pacing.node_of_process(n) == self.me for n in names):
                    self.uri = uri
                    return names
            return []
        return self._active(self.uri)


def wait_for_nodes(wait_for, publishers, subscribers, clock, timeout, launch=True,
                   named=()):
    """Publish ``clock`` (rospy Publisher of /clock) at time 0 until the nodes the
    simulator serves are up, so that none misses the start; at most ``timeout`` s of wall
    time. Up: with ``launch``, every node of the roslaunch that started this one and the
    ``named`` ones (resolved names) are ready (pacing.not_ready); every node at the other
    end of this node's own ``publishers`` and ``subscribers`` (rospy's) is connected (a
    node registers before it connects); and the topics of ``wait_for`` ([(resolved topic,
    n)], pacing.parse_wait_for's) have their nodes. What is still missing then is
    logged."""
    import rosgraph
    me = rospy.get_name()
    master = rosgraph.Master(me)
    zero = Clock()
    t_end = time.time() + timeout
    launched = LaunchedNodes(me) if launch else None
    own = [(p.resolved_name, 0) for p in publishers] + [(s.resolved_name, 0)
                                                         for s in subscribers]
    wait_for = list(wait_for) + [o for o in own if o[0] not in dict(wait_for)]
    missing, absent, before = [(t, n, []) for t, n in wait_for], [], None

    def others(entries):
        """topic -> the set of the nodes of a getSystemState list other than this one"""
        return {topic: set(x for x in names if x != me) for topic, names in entries}
    while not rospy.is_shutdown() and time.time() < t_end:
        clock.publish(zero)
        try:
            pubs, subs, _ = master.getSystemState()
            processes = launched.processes() if launched else []
        except Exception as e:  # the master or roslaunch is busy: ask again
            rospy.logwarn_throttle(5.0, 'sim_bridge: start-up: cannot ask the master or '
                                   'roslaunch (%s), asking again' % e)
            rospy.rostime.wallsleep(0.1)
            continue
        pub_nodes, sub_nodes = others(pubs), others(subs)
        nodes = {t: pub_nodes.get(t, set()) | sub_nodes.get(t, set())
                 for t in set(pub_nodes) | set(sub_nodes)}
        expected = pacing.expected_nodes(processes, me, named)
        topics = {}
        for t, ns in nodes.items():
            if t not in pacing.INIT_TOPICS:
                for n in ns:
                    topics.setdefault(n, set()).add(t)
        uris, ready = {}, {}
        for n in expected:
            try:
                uris[n] = master.lookupNode(n)
            except Exception:  # not registered (yet)
                continue
            try:
                ready[n] = master.getParam(n + '/ready')
            except Exception:  # not said (yet, or never: another package's node)
                pass
        absent = pacing.not_ready(expected, uris, ready, topics)
        # registered with the master is not enough: count live connections where this
        # node is one end, and every node registered at the other end must be one of
        # them, so that no message of the start is lost
        connected, peers = {}, {}
        for p in publishers:
            # a publisher's connections name their subscribers
            connected[p.resolved_name] = set(c.endpoint_id for c in list(p.impl.connections))
            peers[p.resolved_name] = sub_nodes.get(p.resolved_name, set())
        for s in subscribers:
            # a subscription's name their publishers' URIs: a count
            connected[s.resolved_name] = s.get_num_connections()
            peers[s.resolved_name] = pub_nodes.get(s.resolved_name, set())
        missing = pacing.missing(wait_for, connected, nodes, peers)
        # one more look once all is there: a launch still starting its last nodes
        state = (sorted(expected), sorted((t, sorted(n)) for t, n in nodes.items()))
        if not missing and not absent:
            if state == before:
                rospy.loginfo('sim_bridge: all nodes are up (%d, %d of them named), '
                              'starting the clock' % (len(expected), len(named)))
                return
            before = state
        else:
            before = None
        rospy.rostime.wallsleep(0.1)
    if missing or absent:
        rospy.logwarn('sim_bridge: starting although %s' % '; '.join(
            ['%s %s' % a for a in absent] +
            ['%s lacks nodes (%d%s)' % (t, n, ': %s not connected' % ' '.join(a) if a else '')
             for t, n, a in missing]))
