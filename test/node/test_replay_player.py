"""replay_player plays a bag in the order of its header stamps, not in the order its
recorder received the messages: a recorder starved on a loaded machine wrote the IMU up
to 0.47 s after the scans of the same instant (demo_record.test failed on it)."""
import os
import tempfile
import threading

from conftest import node_process, stop, wait_for


def _bag(path):
    """Scans at 1.15 and 1.35 s written on time; the IMU of 1.0, 1.1 and 1.2 s written
    0.47 s late; a headerless state at 1.25 s (played at its bag time)."""
    import rosbag
    import rospy
    from sensor_msgs.msg import Imu, LaserScan
    from std_msgs.msg import String
    rows = []
    for t in (1.15, 1.35):
        m = LaserScan()
        m.header.stamp = rospy.Time.from_sec(t)
        rows.append(('/rp_test/scan', m, t))
    for t in (1.0, 1.1, 1.2):
        m = Imu()
        m.header.stamp = rospy.Time.from_sec(t)
        rows.append(('/rp_test/imu', m, t + 0.47))
    rows.append(('/rp_test/state', String('running'), 1.25))
    with rosbag.Bag(path, 'w') as bag:
        for topic, m, t in sorted(rows, key=lambda r: r[2]):
            bag.write(topic, m, rospy.Time.from_sec(t))


def test_a_bag_is_played_in_stamp_order(master, ros_node):
    import rospy
    from sensor_msgs.msg import Imu, LaserScan
    from std_msgs.msg import String
    path = os.path.join(tempfile.mkdtemp(prefix='replay_test_'), 'late.bag')
    _bag(path)
    got, lock = [], threading.Lock()

    def on(kind):
        def cb(m):
            with lock:
                got.append('%s %.2f' % (kind, m.header.stamp.to_sec()) if kind != 'state'
                           else 'state')
        return cb
    subs = [rospy.Subscriber('/rp_test/scan', LaserScan, on('scan'), queue_size=10),
            rospy.Subscriber('/rp_test/imu', Imu, on('imu'), queue_size=10),
            rospy.Subscriber('/rp_test/state', String, on('state'), queue_size=10)]
    # at real time: 0.05-0.1 s between the messages, far more than their delivery's jitter
    for proc in node_process(master, 'replay_player', '_bag:=' + path, '_max_rtf:=1.0',
                             '_topics:=[/rp_test/scan, /rp_test/imu, /rp_test/state]'):
        assert wait_for(lambda: len(got) >= 6 or proc.poll() is not None, 60), \
            stop(proc)
        wait_for(lambda: proc.poll() is not None, 10)
        log = stop(proc)
        assert got == ['imu 1.00', 'imu 1.10', 'scan 1.15', 'imu 1.20', 'state',
                       'scan 1.35'], (got, log)
    for s in subs:
        s.unregister()
