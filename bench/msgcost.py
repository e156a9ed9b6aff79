#!/usr/bin/env python3
"""What rospy costs per message, for make bench (section ratios): the CPU a subscriber
process spends per message received (deserialization, its receive thread, the callback
doing nothing), by type, on a master of its own.

  python bench/msgcost.py            prints {type: us CPU per message} as JSON

A publisher sends N messages of each type at RATE Hz (wall) to one subscriber; the
subscriber's process CPU (time.process_time, every thread) from the first message to the
last, over their number. The figure is the floor of a node's plumbing: a node's CPU per
simulated second is about its messages in and out times this, plus its work.
"""
import json
import os
import socket
import subprocess
import sys
import time

N, RATE = 2000, 200.0
KINDS = ('clock', 'tf', 'imu', 'odom', 'camera_info', 'image')


def message(kind):
    """An empty message of ``kind``; the image 640x480 mono8, the tf one transform."""
    from geometry_msgs.msg import TransformStamped
    from nav_msgs.msg import Odometry
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import CameraInfo, Image, Imu
    from tf2_msgs.msg import TFMessage
    msg = {'clock': Clock, 'tf': TFMessage, 'imu': Imu, 'odom': Odometry,
           'camera_info': CameraInfo, 'image': Image}[kind]()
    if kind == 'image':
        msg.width, msg.height, msg.encoding, msg.step = 640, 480, 'mono8', 640
        msg.data = bytes(640 * 480)
    elif kind == 'tf':
        msg.transforms = [TransformStamped()]
    return msg


def publish(kind):
    import rospy
    rospy.init_node('msgcost_pub', anonymous=True, disable_signals=True)
    msg = message(kind)
    pub = rospy.Publisher('/msgcost', type(msg), queue_size=100)
    deadline = time.time() + 30
    while pub.get_num_connections() == 0 and time.time() < deadline:
        time.sleep(0.05)
    for _ in range(N):
        pub.publish(msg)
        time.sleep(1.0 / RATE)
    time.sleep(1.0)


def subscribe(kind):
    import rospy
    rospy.init_node('msgcost_sub', anonymous=True, disable_signals=True)
    n = [0]

    def cb(_):
        n[0] += 1
    rospy.Subscriber('/msgcost', type(message(kind)), cb, queue_size=100, buff_size=2 ** 24)
    deadline = time.time() + 60
    while n[0] == 0 and time.time() < deadline:
        time.sleep(0.01)
    c0, n0 = time.process_time(), n[0]
    while n[0] < N - 5 and time.time() < deadline:
        time.sleep(0.05)
    print(json.dumps(1e6 * (time.process_time() - c0) / max(n[0] - n0, 1)), flush=True)


def main():
    s = socket.socket()
    s.bind(('127.0.0.1', 0))
    port = s.getsockname()[1]
    s.close()
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port)
    master = subprocess.Popen(['rosmaster', '--core', '-p', str(port)], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    out = {}
    try:
        time.sleep(2.0)
        for kind in KINDS:
            sub = subprocess.Popen([sys.executable, __file__, 'sub', kind], env=env,
                                   stdout=subprocess.PIPE, text=True)
            pub = subprocess.Popen([sys.executable, __file__, 'pub', kind], env=env)
            text = sub.communicate(timeout=120)[0]
            pub.wait(60)
            out[kind] = json.loads(text.strip().splitlines()[-1])
    finally:
        master.terminate()
        master.wait(10)
    print(json.dumps(out))


if __name__ == '__main__':
    if len(sys.argv) == 3:
        (publish if sys.argv[1] == 'pub' else subscribe)(sys.argv[2])
        os._exit(0)          # rospy's threads would go on calling the master
    main()
