"""sim_bridge's sensor links as a subscriber sees them: with a 0.2 s camera delay each
image keeps its capture stamp and arrives when the clock is 0.2 s past it; with a lidar
blackout rate, scans go missing in runs. Runs the real node against the tests' private
rosmaster (no roslaunch), this process listening."""
import numpy as np

from conftest import free_port, node_process, output, wait_for


def test_a_delayed_camera_and_a_lidar_blackout(ros_node, master):
    rospy = ros_node
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import Image, LaserScan
    ns = 'links%d' % free_port()
    clock = []
    images, scans = [], []

    def on_clock(m):
        clock.append(m.clock.to_sec())

    def on_image(m):
        images.append((m.header.stamp.to_sec(), clock[-1] if clock else None))

    subs = [rospy.Subscriber('/clock', Clock, on_clock, queue_size=100),
            rospy.Subscriber('/%s/downward_cam/camera/image' % ns, Image, on_image,
                             queue_size=100),
            rospy.Subscriber('/%s/scan' % ns, LaserScan,
                             lambda m: scans.append(m.header.stamp.to_sec()), queue_size=200)]
    gen = node_process(master, 'sim_bridge', '__name:=sim_links_%d' % free_port(),
                       '_tracker/ns:=%s' % ns, '_target/ns:=%s_target' % ns,
                       '_camera/delay:=0.2', '_lidar/blackout_rate:=1.0',
                       '_lidar/blackout_duration:=0.25', '_duration:=6.0', '_max_rtf:=2.0',
                       '_wait_for:=[%s/downward_cam/camera/image, %s/scan]' % (ns, ns))
    proc = next(gen)
    try:
        assert wait_for(lambda: proc.poll() is not None, 90), output(proc)
        log = output(proc)
        assert proc.returncode == 0, log
        assert 'the tracker camera link: delivered' in log, log
        got = [(s, c) for s, c in images if c is not None and s > 0.5]
        assert len(got) > 50, (len(images), log[-2000:])
        lag = np.array([c - s for s, c in got])
        # the clock's last message before the image: 0.2 s past its stamp, within a clock
        # period (50 Hz) and the loop's order. The two topics come on connections of their
        # own, so on a loaded machine the clock seen with an image can be a few periods
        # old (a clean clone's run saw 0.145 once among ~100 at 0.19-0.22): the median and
        # the 10th percentile hold the delay, the minimum only that it is there at all
        assert 0.18 < np.median(lag) < 0.24 and np.percentile(lag, 10) > 0.17 and \
            lag.min() > 0.1 and lag.max() < 0.3, lag
        stamps = np.array(sorted(s for s, _ in images))
        assert np.allclose(np.round(stamps / 0.05) * 0.05, stamps, atol=1e-6)   # capture grid
        gaps = np.diff(np.array(sorted(scans)))
        # 40 Hz scans, and runs of about 10 lost in a blackout of 0.25 s
        assert len(scans) > 100 and (gaps > 0.2).sum() >= 2 and gaps.max() < 0.6, gaps.max()
    finally:
        for s in subs:
            s.unregister()
        for _ in gen:
            pass
