"""A node's ticks on its pose, announced for a simulator that waits for them (sim_bridge's
~tick_topics, vision_tracking.sim.pacing.Ticks): ``~tick`` (vision_tracking/Tick, latched)
says when the node's next tick is due, the topic whose message makes it and how many
cmd_vel the node has published, so that in lockstep the clock stops at each tick until the
tick's command is in. Nothing waits for it on a robot; it costs one small message a tick."""
import rospy

from vision_tracking import conversions as conv
from vision_tracking.msg import Tick


class Announcer(object):
    """``~tick``: ``announce(stamp, next_)`` (rospy Times) once a tick is done;
    ``commands`` (a callable) gives the cmd_vel published so far, ``input`` the resolved
    topic whose messages make the ticks (a tf pose: its frames, 'tf <map> -> <base>')."""

    def __init__(self, commands, input):
        self.commands = commands
        self.input = input
        self.pub = rospy.Publisher('~tick', Tick, queue_size=1, latch=True)

    def announce(self, stamp, next_):
        msg = Tick(commands=int(self.commands()), next=next_, input=self.input)
        msg.header.stamp = stamp
        self.pub.publish(msg)


class InputTicks(object):
    """Ticks made on an input's messages (a node's pose) at most every ``period`` s of their
    stamps: ``due(t)`` says whether the message stamped ``t`` (s) makes a tick, ``done(t)``
    announces it (``commands``, ``input`` as in :class:`Announcer`). A tick then uses the
    very message that made it, not whichever the node had when a timer fired: the same run
    on any machine. The first message makes the first tick."""

    #: ns a stamp may be before the next tick and still make it (stamps through a float)
    SLACK_NS = 1000

    def __init__(self, period, commands, input):
        self.period_ns = int(round(period * 1e9))
        self.next_ns = 0
        self.ticks = Announcer(commands, input)
        self.ticks.announce(rospy.Time.now(), rospy.Time(0))

    def due(self, t):
        return int(round(t * 1e9)) >= self.next_ns - self.SLACK_NS

    def done(self, t):
        ns = int(round(t * 1e9))
        self.next_ns = ns + self.period_ns
        self.ticks.announce(rospy.Time(*conv.stamp_from_ns(ns)),
                            rospy.Time(*conv.stamp_from_ns(self.next_ns)))


class CountingPublisher(object):
    """A publisher that counts what it published (``count``): a node's cmd_vel, for its
    ticks' announcements."""

    def __init__(self, pub):
        self.pub = pub
        self.count = 0

    def publish(self, msg):
        self.count += 1                  # first: a tick announced meanwhile waits for it
        self.pub.publish(msg)

    def __getattr__(self, name):
        return getattr(self.pub, name)
