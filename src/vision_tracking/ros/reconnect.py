"""The check that a node hears every publisher of its inputs (rospy can lose a publisher
update at start-up). The one module that reaches into rospy's private API
(rospy.impl.registration); test/node/test_reconnect.py pins the behaviour it relies on."""
import time

import rosgraph
import rospy

from vision_tracking import health


class Reconnect(object):
    """Connects this node again to a publisher of its inputs that rospy lost the master's
    update for (health.Connections says why), every ``period`` s of wall time (the clock
    may be held waiting for this very node), in a thread of its own; ``warn`` names what
    it connected. It asks through the node's own XML-RPC publisherUpdate, as the master
    would have, once a publisher within 4 periods (it may still be connecting);
    ``reconnected``: how many publishers it asked for."""

    def __init__(self, period, warn):
        import threading
        self.period, self.warn = period, warn
        self.connections = health.Connections()
        self.reconnected = 0
        self.asked = {}                  # (topic, publisher) -> when it was asked for (wall s)
        threading.Thread(target=self._run, name='reconnect', daemon=True).start()

    def _run(self):
        from xmlrpc.client import ServerProxy
        master, node = rosgraph.Master(rospy.get_name()), ServerProxy(rospy.get_node_uri())
        while not rospy.core.is_shutdown_requested():
            rospy.rostime.wallsleep(self.period)
            try:
                self.step(master, node)
            except (OSError, rosgraph.MasterException):
                pass                     # the master is away: rospy says so itself

    def step(self, master, node):
        """One check: ask ``node`` (its XML-RPC API) to connect to the publishers of its
        inputs that ``master`` (a rosgraph.Master) lists and it is not connected to."""
        topics = rospy.impl.registration.get_topic_manager()
        impls = {name: topics.get_subscriber_impl(name) for name, _ in topics.get_subscriptions()}
        impls = {name: impl for name, impl in impls.items() if impl is not None}
        published = dict(master.getSystemState()[0])
        for topic in self.connections.short_of(
                published, {t: len(i.connections) for t, i in impls.items()}):
            uris = []
            for name in published[topic]:
                try:
                    uris.append(master.lookupNode(name))
                except rosgraph.MasterError:
                    pass                 # gone meanwhile
            new = self.connections.missing(
                topic, uris, {c.endpoint_id for c in impls[topic].connections})
            # one asked for within the last few periods may still be connecting (a loaded
            # machine): not asked again until then
            now = time.time()
            new = [u for u in new if now - self.asked.get((topic, u), -1e9) > 4 * self.period]
            self.asked.update(((topic, u), now) for u in new)
            if new:
                self.reconnected += len(new)
                self.warn('%s: not connected to %d of its publishers the master lists (%s): '
                          'connecting again' % (topic, len(new), ', '.join(new)))
                node.publisherUpdate('/master', topic, uris)
