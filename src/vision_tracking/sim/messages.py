"""The simulator's readings as hector_quadrotor's messages (message classes only; no
rospy): what ``sim_bridge`` publishes, and what the benchmark serializes.

Topics are relative to each vehicle's namespace; stamps are the readings' sim time.
"""
import genpy
from geometry_msgs.msg import PointStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, Imu, LaserScan, Range

from vision_tracking import conversions as conv
from vision_tracking.geometry import Transform


TOPICS = {
    'camera': [('downward_cam/camera/image', Image), ('downward_cam/camera/camera_info',
                                                      CameraInfo)],
    'lidar': [('scan', LaserScan)],
    'baro': [('pressure_height', PointStamped)],
    'sonar': [('sonar_height', Range)],
    'imu': [('raw_imu', Imu)],
    'ground_truth': [('ground_truth/state', Odometry)],
}


class Publishers(object):
    """Turns simulator readings into messages and hands them to ``publish(topic, msg)``.

    ``publish`` is rospy in the node and a serializer in the benchmark; ``send_tf`` takes
    a TransformStamped (world -> <ns>/base_link of the vehicles with ``ground_truth_tf``).
    Every frame is under its vehicle's namespace: ``<ns>/base_link``, ``<ns>/laser0_frame``,
    ...; ground truth is in ``world``. pressure_height is stamped in ``<ns>/base_link``, as
    hector's gazebo_ros_baro stamps it in its link's frame.
    """

    def __init__(self, cfg, publish, send_tf):
        self.cfg = cfg
        self.publish = publish
        self.send_tf = send_tf
        self.ns = {role: v['ns'] for role, v in cfg.vehicles.items()}
        self.counts = {}
        # the ground-truth tf at ~ground_truth/tf_rate: the stamp (ns) it is next due at
        self.tf_period_ns = int(round(1e9 / cfg.gt_tf_rate))
        self.tf_due = {}

    def frame(self, role, name):
        return '%s/%s' % (self.ns[role], name)

    def topic(self, role, name):
        return '%s/%s' % (self.ns[role], name)

    def topics(self):
        """[(topic, message class)] that will be published."""
        out = []
        for role, v in self.cfg.vehicles.items():
            for s in v['sensors'] + ['ground_truth']:
                out.extend((self.topic(role, t), cls) for t, cls in TOPICS[s])
        return out

    def _pub(self, topic, msg):
        self.counts[topic] = self.counts.get(topic, 0) + 1
        self.publish(topic, msg)

    def handle(self, reading):
        """Publish one Reading."""
        role, sensor = reading.role, reading.sensor
        stamp = genpy.Time(*conv.stamp_from_ns(reading.stamp_ns))
        cfg = self.cfg
        if sensor == 'camera':
            hdr = conv.header(self.frame(role, 'downward_cam_optical_frame'), stamp)
            # the camera_info first: the detector has the lens of the run's first image
            # when that image comes (after it, the first images' detections raced it)
            self._pub(self.topic(role, 'downward_cam/camera/camera_info'),
                      conv.camera_info_msg(cfg.camera, hdr, cfg.camera_effects['D']))
            self._pub(self.topic(role, 'downward_cam/camera/image'),
                      conv.image_to_msg(reading.data, cfg.camera_encoding, hdr))
        elif sensor == 'lidar':
            hdr = conv.header(self.frame(role, 'laser0_frame'), stamp)
            self._pub(self.topic(role, 'scan'),
                      conv.scan_msg(cfg.lidar, reading.data, cfg.lidar_rate, hdr))
        elif sensor == 'baro':
            m = PointStamped()
            m.header = conv.header(self.frame(role, 'base_link'), stamp)
            m.point.z = float(reading.data)
            self._pub(self.topic(role, 'pressure_height'), m)
        elif sensor == 'sonar':
            hdr = conv.header(self.frame(role, 'sonar_link'), stamp)
            self._pub(self.topic(role, 'sonar_height'),
                      conv.range_msg(cfg.sonar, reading.data, hdr))
        elif sensor == 'imu':
            hdr = conv.header(self.frame(role, 'base_link'), stamp)
            self._pub(self.topic(role, 'raw_imu'), conv.imu_msg(reading.data, cfg.imu, hdr))
        elif sensor == 'ground_truth':
            gt = reading.data
            m = Odometry()
            m.header = conv.header('world', stamp)
            m.child_frame_id = self.frame(role, 'base_link')
            m.pose.pose = conv.pose_msg(gt.pos, gt.quat)
            R = Transform.from_quat(gt.pos, gt.quat).R
            v, w = R.T @ gt.vel, R.T @ gt.omega      # twist in child_frame_id
            m.twist.twist.linear.x, m.twist.twist.linear.y, m.twist.twist.linear.z = v
            m.twist.twist.angular.x, m.twist.twist.angular.y, m.twist.twist.angular.z = w
            self._pub(self.topic(role, 'ground_truth/state'), m)
            due = self.tf_due.get(role, 0)
            if cfg.vehicles[role]['ground_truth_tf'] and reading.stamp_ns >= due:
                # on the tf grid (a 100 Hz reading's stamp may fall a little before it)
                self.tf_due[role] = (reading.stamp_ns + self.tf_period_ns // 2) // \
                    self.tf_period_ns * self.tf_period_ns + self.tf_period_ns
                self.send_tf(conv.transform_msg('world', self.frame(role, 'base_link'),
                                                stamp, gt.pos, gt.quat))

    def static_transforms(self):
        """base_link -> sensor frames of each vehicle."""
        cfg = self.cfg
        stamp = genpy.Time(0, 0)
        mounts = {'camera': ('downward_cam_optical_frame', cfg.camera_mount),
                  'lidar': ('laser0_frame', cfg.lidar_mount),
                  'sonar': ('sonar_link', cfg.sonar_mount)}
        out = []
        for role, v in cfg.vehicles.items():
            for s in v['sensors']:
                if s in mounts:
                    name, T = mounts[s]
                    out.append(conv.transform_msg(self.frame(role, 'base_link'),
                                                  self.frame(role, name), stamp, T.t, T.quat()))
        return out
