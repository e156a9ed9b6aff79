"""Publishers the nodes make alike."""

import rospy



def sync_publisher(topic, data_class, latch=False):
    """A rospy Publisher that writes in the publishing thread (queue_size None): no hand-over
    to a writer thread per subscriber (rospy's queued publishing sleeps(0) for each message
    and subscriber, most of a small message's cost). For small messages at a high rate; a
    subscriber process that freezes stalls the publisher once its socket buffer is full."""
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')         # rospy warns that no queue_size was asked
        return rospy.Publisher(topic, data_class, queue_size=None, latch=latch)
