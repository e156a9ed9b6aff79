"""The simulator's start-up: its clock waits until the nodes it serves are connected
(the ROS side of sim.pacing.missing)."""
import time

import rospy
from rosgraph_msgs.msg import Clock

from vision_tracking.sim import pacing


def wait_for_nodes(wait_for, publishers, subscribers, clock, timeout):
    """Publish ``clock`` (rospy Publisher of /clock) at time 0 until the topics of
    ``wait_for`` ([(resolved topic, n)], pacing.parse_wait_for's) have their nodes (other
    nodes publishing or subscribing; for this node's own ``publishers`` and
    ``subscribers`` (rospy's), live connections), so that no node misses the start; at
    most ``timeout`` s of wall time. What is still missing then is logged."""
    if not wait_for:
        return
    import rosgraph
    master = rosgraph.Master(rospy.get_name())
    me = rospy.get_name()
    zero = Clock()
    t_end = time.time() + timeout
    missing = wait_for

    def others(entries):
        """topic -> the set of the nodes of a getSystemState list other than this one"""
        return {topic: set(x for x in names if x != me) for topic, names in entries}
    while not rospy.is_shutdown() and time.time() < t_end:
        clock.publish(zero)
        try:
            pubs, subs, _ = master.getSystemState()
        except Exception:  # the master is busy: ask again
            pubs, subs = [], []
        pub_nodes, sub_nodes = others(pubs), others(subs)
        nodes = {t: pub_nodes.get(t, set()) | sub_nodes.get(t, set())
                 for t in set(pub_nodes) | set(sub_nodes)}
        # registered with the master is not enough: count live connections where this
        # node is one end, and every node registered at the other end must be one of
        # them (a node registers before it connects), so that no message of the start
        # is lost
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
        if not missing:
            rospy.loginfo('sim_bridge: all nodes are up, starting the clock')
            return
        rospy.rostime.wallsleep(0.1)
    if missing:
        rospy.logwarn('sim_bridge: starting although %s still lack nodes' % ', '.join(
            '%s (%d%s)' % (t, n, ': %s not connected' % ' '.join(a) if a else '')
            for t, n, a in missing))
