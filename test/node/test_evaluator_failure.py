"""A node that fails says so: the evaluator's figure step raises (its output files cannot
be written), and the error is logged with its traceback, the metrics are written and
published all the same, and the process exits non-zero. And a mixed environment (a second
copy of a library on the path) stops a node at start with a message naming both copies.

Runs the real evaluator against the tests' private rosmaster, fed by this process."""
import json
import os
import subprocess

from conftest import free_port, node_cmd, node_process, output, wait_for


def _odometry(stamp, x):
    from nav_msgs.msg import Odometry
    m = Odometry()
    m.header.stamp, m.header.frame_id = stamp, 'world'
    m.pose.pose.position.x, m.pose.pose.position.z = x, 2.0
    m.pose.pose.orientation.w = 1.0
    return m


def test_a_failing_figure_is_logged_the_metrics_published_and_the_exit_non_zero(
        ros_node, master, tmp_path):
    rospy = ros_node
    from nav_msgs.msg import Odometry
    from std_msgs.msg import String
    out = tmp_path / 'run'
    out.mkdir()
    # the figures' files are folders: savefig raises (IsADirectoryError)
    (out / 'trajectories_3d.png').mkdir()
    (out / 'trajectories_2d.png').mkdir()
    name = 'evaluator_fail_%d' % free_port()
    ns = 'ef%d' % free_port()
    gen = node_process(master, 'evaluator', '__name:=%s' % name, '_output_dir:=%s' % out,
                       '_mode:=live', '_settle:=0.3', '_max_duration:=1e12',
                       '_tracker_ns:=%s/tracker' % ns, '_target_ns:=%s/target' % ns,
                       "_pacing_param:=''", '_max_stamp_age:=1e12', '_max_stamp_lead:=1e12')
    proc = next(gen)
    got = []
    sub = rospy.Subscriber('/%s/metrics' % name, String, lambda m: got.append(m.data),
                           queue_size=1)
    tracker = rospy.Publisher('/%s/tracker/ground_truth/state' % ns, Odometry, queue_size=50)
    target = rospy.Publisher('/%s/target/ground_truth/state' % ns, Odometry, queue_size=50)
    driver = rospy.Publisher('/%s/target/target_driver/state' % ns, String, queue_size=5,
                             latch=True)
    try:
        assert wait_for(lambda: tracker.get_num_connections() and target.get_num_connections()
                        and driver.get_num_connections(), 30), output(proc)
        driver.publish(String('running'))
        for i in range(40):
            now = rospy.Time.now()
            tracker.publish(_odometry(now, 0.01 * i))
            target.publish(_odometry(now, 0.01 * i + 0.05))
            rospy.rostime.wallsleep(0.02)
        driver.publish(String('done'))
        assert wait_for(lambda: proc.poll() is not None, 60), output(proc)
        log = output(proc)
        assert proc.returncode not in (0, None), log
        assert 'the figures failed' in log and 'Traceback' in log, log
        assert 'IsADirectoryError' in log, log
        assert 'exits with status 1' in log, log
        assert wait_for(lambda: got, 10), log
        metrics = json.loads(got[0])
        assert metrics['mode'] == 'live' and 'tracking_rmse_m' in metrics
        written = json.load(open(str(out / 'metrics.json')))
        assert written['tracking_rmse_m'] == metrics['tracking_rmse_m']
        assert os.path.exists(str(out / 'summary.txt'))
    finally:
        sub.unregister()
        for p in (tracker, target, driver):
            p.unregister()
        for _ in gen:
            pass


def test_a_second_copy_of_a_library_stops_a_node(master, tmp_path):
    """A second matplotlib on the path (as pip's beside the distribution's; this node does
    not import it, the check reads the path): the node says which two and exits with
    status 2."""
    fake = tmp_path / 'shadow' / 'matplotlib'
    fake.mkdir(parents=True)
    (fake / '__init__.py').write_text('raise ImportError("a second matplotlib")\n')
    env = dict(master, PYTHONPATH='%s:%s' % (os.environ.get('PYTHONPATH', ''),
                                             tmp_path / 'shadow'))
    proc = subprocess.run(node_cmd('ground_truth_path', '__name:=gtp_%d' % free_port()),
                          env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=60, text=True)
    assert proc.returncode == 2, proc.stdout
    assert 'matplotlib is installed 2 times' in proc.stdout, proc.stdout
    assert str(tmp_path / 'shadow') in proc.stdout
