"""A subscriber whose master's update for a publisher was lost (rospy's start-up race:
health.Connections) is connected again by ros.reconnect.Reconnect within two of its
periods, and says so; without it, it would hear nothing. This test process is the
subscriber: the lost update is made by dropping it on the way into rospy's queue."""
import pytest

from conftest import wait_for


@pytest.fixture
def lost_update(ros_node):
    """rospy's update queue, made to drop every update for the topic /reconnect_test
    until the function yielded is called."""
    from rospy.impl.registration import RegManager
    real = RegManager.publisher_update

    def drop(self, name, uris):
        if name != '/reconnect_test':
            real(self, name, uris)
    def restore():
        RegManager.publisher_update = real
    RegManager.publisher_update = drop
    yield restore
    restore()


def test_a_lost_publisher_update_is_connected_again(ros_node, lost_update):
    import rospy
    from std_msgs.msg import Float64
    from vision_tracking.ros.reconnect import Reconnect

    heard, warned = [], []
    rospy.Subscriber('/reconnect_test', Float64, lambda m: heard.append(m.data), queue_size=10)
    pub = rospy.Publisher('/reconnect_test', Float64, queue_size=10)

    def talk():
        pub.publish(Float64(1.0))
        return bool(heard)
    # the master's update was lost: nobody connects
    assert not wait_for(talk, 1.5, 0.1), 'the update was not lost: the test tests nothing'
    lost_update()                        # the queue works again: only the update is lost
    assert not wait_for(talk, 1.0, 0.1)
    watch = Reconnect(0.5, warned.append)
    assert wait_for(talk, 5.0, 0.1), 'not connected again within 5 s: %s' % warned
    assert watch.reconnected == 1
    assert len(warned) == 1 and '/reconnect_test' in warned[0], warned
