# The mutation check (tools/mutants.py; `make mutants`, the fast tier in `make test`).
# Each mutant is a plausible bug: where it is (file, scope: a function or Class.method),
# what it changes (find -> replace: one Python statement or expression, matched on the
# syntax tree; or a launch file's element to delete or set), and the tests that must
# catch it (pytest node ids, or rostest:NAME.test). A mutant whose find no longer matches
# exactly once fails the check (and test/unit/test_mutants.py) with its name.

# -- perception ----------------------------------------------------------------------------
- name: detector_rank_off_by_one
  component: perception
  what: Algorithm 1 takes the (R+1)-th largest dark area (0-based index of the 1-based R)
  file: src/vision_tracking/perception/detector.py
  scope: algorithm1
  find: i = order[rank - 1]
  replace: i = order[min(rank, len(order) - 1)]
  tests: [test/unit/test_detector.py]

- name: detector_expected_size_ignored
  component: perception
  what: "selection expected acquires the first candidate, not the one nearest the expected size"
  file: src/vision_tracking/perception/detector.py
  scope: TargetDetector._expected
  find: j = int(np.argmin(score))
  replace: j = 0
  tests: [test/unit/test_detector.py]

- name: detector_border_centroid_of_visible_part
  component: perception
  what: a target cut by the image border is placed at the centroid of what is in view
  file: src/vision_tracking/perception/detector.py
  scope: TargetDetector._expected
  find: cents[k, a] = b[k, a] + seen - 0.5 - 0.5 * side
  replace: cents[k, a] = b[k, a] + 0.5 * seen - 0.5
  tests: [test/unit/test_detector.py]

- name: detector_acquires_cut_areas
  component: perception
  what: an area cut by the image border (a wall's corner) may be acquired
  file: src/vision_tracking/perception/detector.py
  scope: TargetDetector._expected
  find: ok &= whole | completed
  replace: ok &= whole | completed | True
  tests: [test/unit/test_detector.py]

- name: eq1_y_not_flipped
  component: perception
  what: Eq. (1) without the y flip (image rows grow down, map y grows up)
  file: src/vision_tracking/perception/transform.py
  scope: ScaleTransform.displacement
  find: np.array([du * self.k, -dv * self.k])
  replace: np.array([du * self.k, dv * self.k])
  tests: [test/unit/test_transform.py]

- name: pinhole_u_v_swapped
  component: perception
  what: the pinhole ray of pixel (v, u) instead of (u, v)
  file: src/vision_tracking/perception/transform.py
  scope: pixel_ray
  find: np.array([u, v, 1.0])
  replace: np.array([v, u, 1.0])
  tests: [test/unit/test_transform.py]

- name: pinhole_height_of_camera_not_target
  component: perception
  what: the ray meets the plane of the target's height counted from the camera
  file: src/vision_tracking/perception/transform.py
  scope: intersect_plane
  find: s = (height - t[2]) / d[2]
  replace: s = -height / d[2]
  tests: [test/unit/test_transform.py]

- name: undistortion_skipped
  component: perception
  what: the localizer uses the distorted pixel (camera_info's D ignored)
  file: src/vision_tracking/perception/target_localizer.py
  scope: TargetLocalizer.locate
  find: u, v = self.undistort(u, v, K, known)
  replace: pass
  tests: [test/unit/test_transform.py]

- name: scan_range_limits_unchecked
  component: perception
  what: a LaserScan whose range limits drop every return (range_min NaN or huge) is taken as a scan
  file: src/vision_tracking/conversions.py
  scope: scan_to_arrays
  find: math.isfinite(msg.range_min) and math.isfinite(msg.range_max) and 0.0 <= msg.range_min < msg.range_max
  replace: "True"
  tests: [test/unit/test_conversions.py]

- name: scan_matcher_imu_checked_after_its_stamp
  component: estimation
  what: the scan matcher takes an IMU sample's stamp before it checks its orientation, so a malformed copy that comes first makes the real sample "not after the last"
  file: src/vision_tracking/nodes/scan_matcher.py
  scope: ScanMatcherNode.on_imu
  find: quat, var = conv.imu_orientation(m)
  replace: quat, var = ([m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w], m.orientation_covariance[0])
  tests: [test/node/test_scan_matcher_node.py]

# -- estimation ----------------------------------------------------------------------------
- name: altitude_update_sign
  component: estimation
  what: the altitude filter's Kalman update with the innovation's sign flipped
  file: src/vision_tracking/estimation/altitude.py
  scope: AltitudeFilter._update
  find: self.x = self.x + K * y
  replace: self.x = self.x - K * y
  tests: [test/unit/test_scan_matcher.py, test/unit/test_pose_fusion.py]

- name: altitude_edge_not_a_top
  component: estimation
  what: a sonar range that jumps short (onto the target's top) is not marked as off a top, so the top's ranges that follow are judged by the gate alone
  file: src/vision_tracking/estimation/altitude.py
  scope: AltitudeFilter.sonar
  find: self.on_top = True
  replace: self.on_top = False
  tests: [test/unit/test_scan_matcher.py]

- name: altitude_top_kept_forever
  component: estimation
  what: a range that jumps back long (off the top) does not end the top, and the floor is never fused again
  file: src/vision_tracking/estimation/altitude.py
  scope: AltitudeFilter.sonar
  find: d <= jump
  replace: "True"
  tests: [test/unit/test_scan_matcher.py]

- name: altitude_rate_not_predicted
  component: estimation
  what: the altitude between ranges a random walk, not moved on by the vertical rate of the ranges, so a descent over the target (its ranges not fused) is left to the barometer
  file: src/vision_tracking/estimation/altitude.py
  scope: AltitudeFilter._predict
  find: self.x[0] += self.rate * dt
  replace: self.x[0] += 0.0
  tests: [test/unit/test_scan_matcher.py]

- name: altitude_top_changes_not_taken
  component: estimation
  what: on a top, z moved on by the rate alone, not by each range's change, so the rate's lag through a descent's start is integrated (0.2 m)
  file: src/vision_tracking/estimation/altitude.py
  scope: AltitudeFilter.sonar
  find: self.x[0] += z_s - last[1] - self._advanced
  replace: self.x[0] += 0.0
  tests: [test/unit/test_scan_matcher.py]

- name: altitude_gate_fixed
  component: estimation
  what: the sonar's gate does not grow with the time no range came, so a descent that missed a range falls past it for good
  file: src/vision_tracking/estimation/altitude.py
  scope: AltitudeFilter._fuse
  find: min(self.gate + grown, self.max_gate)
  replace: self.gate
  tests: [test/unit/test_scan_matcher.py]

- name: altitude_edge_off_the_range_alone
  component: estimation
  what: an edge judged on the range's change alone, not off the vehicle's vertical rate, so a descent faster than 1.5 m/s is taken for edges onto tops
  file: src/vision_tracking/estimation/altitude.py
  scope: AltitudeFilter.sonar
  find: d = z_s - (last[1] + self.rate * dt)
  replace: d = z_s - last[1]
  tests: [test/unit/test_scan_matcher.py]

- name: pose_memory_keeps_lost_poses
  component: estimation
  what: a pose predicted while localization is lost is kept for a respawned scan matcher
  file: src/vision_tracking/estimation/tracker_pose.py
  scope: PoseMemory.offer
  find: self.period is None or not e.result.ok
  replace: self.period is None
  tests: [test/unit/test_tracker_pose.py]

- name: follower_resume_from_the_first_waypoint
  component: control
  what: a respawned paper-mode follower starts its waypoints again instead of going on
  file: src/vision_tracking/control/tracker.py
  scope: PaperTracker.resume
  find: self.ptp.index = reached
  replace: self.ptp.index = 0
  tests: [test/unit/test_control.py]

- name: kept_map_ignored
  component: estimation
  what: a respawned scan matcher takes its first scan as true instead of matching it against the map it kept
  file: src/vision_tracking/estimation/scan_matcher.py
  scope: ScanMatcher.seed
  find: self.map.tree = cKDTree(self.map.points) if len(self.map.points) else None
  replace: self.map = PointMap()
  tests: [test/unit/test_scan_matcher.py]

- name: kept_map_never_given_up
  component: estimation
  what: a kept map that does not match is kept for ever (localization lost for good)
  file: src/vision_tracking/estimation/scan_matcher.py
  scope: ScanMatcher._fail
  find: self.seeded -= 1
  replace: self.seeded -= 0
  tests: [test/unit/test_scan_matcher.py]

- name: scan_matcher_dies_silently
  component: estimation
  what: a scan matcher going down does not say localization_ok false (the follower flies on its last command until the pose is stale)
  file: src/vision_tracking/ros/scan_outputs.py
  scope: PoseOutputs.at_shutdown
  find: self.ok_pub.publish(Bool(False))
  replace: None
  tests: [test/node/test_scan_matcher_node.py]

- name: late_baro_resets_localization
  component: estimation
  what: a barometer reading that comes late (a starved callback) resets the scan matcher to its initial pose
  file: src/vision_tracking/estimation/tracker_pose.py
  scope: Localizer.baro
  find: self.last_t is not None and t < self.last_t - self.p.time_jump_back
  replace: self._check_time(t) and False
  tests: [test/unit/test_tracker_pose.py]

- name: tilted_scan_loses_far_walls
  component: estimation
  what: levelled returns only 1 m below the base (hector's default band) at any altitude; at 2.7 m a tilted scan drops the far walls and goes degenerate
  file: src/vision_tracking/estimation/tracker_pose.py
  scope: Localizer._drain
  find: max(p.laser_z_band, self.alt.z - p.min_return_height)
  replace: p.laser_z_band
  tests: [test/unit/test_tracker_pose.py]

- name: pacer_makes_up_everything
  component: testbed
  what: the simulator's pace makes up in full what it fell behind (a slow start, holds), racing at full speed after
  file: src/vision_tracking/sim/pacing.py
  scope: Pacer.sleep_for
  find: ahead < -self.max_catch_up
  replace: ahead < -1e9
  tests: [test/unit/test_node_cores.py]

- name: tick_between_estimates
  component: control
  what: the follower's tick also commands 0.75 periods after an estimate's command (at some timer phases a second command between two estimates)
  file: src/vision_tracking/control/tracker.py
  scope: tick_commands
  find: fill_after * period
  replace: 0.75 * period
  tests: [test/unit/test_control.py]

- name: baro_gate_removed
  component: estimation
  what: a barometer jump (a door opened, a gust) enters the altitude
  file: src/vision_tracking/estimation/altitude.py
  scope: AltitudeFilter.baro
  find: abs(y) > self.baro_gate + 5.0 * math.sqrt(H @ self.P @ H + self.rb)
  replace: abs(y) > 1e9
  tests: [test/unit/test_scan_matcher.py, test/unit/test_pose_fusion.py]

- name: sonar_gate_removed
  component: estimation
  what: a sonar range off the floor (a box, the target) enters the altitude
  file: src/vision_tracking/estimation/altitude.py
  scope: AltitudeFilter._fuse
  find: abs(y) > min(self.gate + grown, self.max_gate)
  replace: abs(y) > 1e9
  tests: [test/unit/test_scan_matcher.py, test/unit/test_pose_fusion.py]

- name: imu_non_unit_quaternion_kept
  component: estimation
  what: an IMU orientation that is no unit quaternion gives a roll and pitch
  file: src/vision_tracking/estimation/attitude.py
  scope: roll_pitch_of_quat
  find: abs(math.sqrt(sum(v * v for v in quat)) - 1.0) > 0.1
  replace: abs(math.sqrt(sum(v * v for v in quat)) - 1.0) > 10.0
  tests: [test/unit/test_attitude.py, test/unit/test_scan_matcher.py]

- name: scan_matcher_inlier_gate_removed
  component: estimation
  what: a match with few inliers becomes a pose
  file: src/vision_tracking/estimation/scan_matcher.py
  scope: ScanMatcher.process
  find: n_in < p.min_inlier_ratio * n_valid or n_in < 6
  replace: n_in < 6
  tests: [test/unit/test_scan_matcher.py]

- name: scan_matcher_residual_gate_removed
  component: estimation
  what: a match with a large residual becomes a pose
  file: src/vision_tracking/estimation/scan_matcher.py
  scope: ScanMatcher.process
  find: rms > p.max_rms
  replace: rms > 10.0 * p.max_rms
  tests: [test/unit/test_scan_matcher.py]

- name: scan_matcher_degeneracy_ignored
  component: estimation
  what: a corridor (degenerate geometry) counts as a good match
  file: src/vision_tracking/estimation/scan_matcher.py
  scope: ScanMatcher.process
  find: degeneracy < p.degeneracy_threshold
  replace: degeneracy < 0.0
  tests: [test/unit/test_scan_matcher.py]

- name: target_filter_gate_removed
  component: estimation
  what: the live target filter blends a jump (another dark area) instead of restarting
  file: src/vision_tracking/estimation/target_filter.py
  scope: TargetFilter.update
  find: np.linalg.norm(xy - x[:2]) > self.gate
  replace: np.linalg.norm(xy - x[:2]) > 1e9
  tests: [test/unit/test_control.py, test/unit/test_prediction.py]

# -- control -------------------------------------------------------------------------------
- name: pid_anti_windup_removed
  component: control
  what: the PID integrates while saturated (windup, overshoot after a long approach)
  file: src/vision_tracking/control/pid.py
  scope: PID.update
  find: saturated = abs(u) > self.limit and (u > 0) == (e > 0)
  replace: saturated = False
  tests: [test/unit/test_control.py]

- name: pid_derivative_sign
  component: control
  what: the PID's derivative term with its sign flipped
  file: src/vision_tracking/control/pid.py
  scope: PID.update
  find: (e - self.prev_e) / dt
  replace: (self.prev_e - e) / dt
  tests: [test/unit/test_control.py]

- name: ptp_one_waypoint_per_step
  component: control
  what: point to point passes at most one waypoint per control step
  file: src/vision_tracking/control/waypoints.py
  scope: PointToPoint.step
  find: |
    while np.linalg.norm(e) < self.p.tolerant_radius:
        self.index += 1
        self.on_reached(self.index, len(self.waypoints))
        for c in self.pid:
            c.reset()
        if self.done:
            return np.zeros(2)
        e = self.waypoints[self.index] - pos
  replace: |
    if np.linalg.norm(e) < self.p.tolerant_radius:
        self.index += 1
        self.on_reached(self.index, len(self.waypoints))
        for c in self.pid:
            c.reset()
        if self.done:
            return np.zeros(2)
        e = self.waypoints[self.index] - pos
  tests: [test/unit/test_control.py]

- name: capture_window_ignored
  component: control
  what: the desired trajectory made of every desired point, not those of the capture window
  file: src/vision_tracking/control/tracker.py
  scope: PaperTracker.start_following
  find: "pts = [(x, y) for t, x, y in self.path if (t0 is None or t >= t0 - 1e-06) and (t1 is None or t <= t1 + 1e-06)]"
  replace: "pts = [(x, y) for t, x, y in self.path]"
  tests: [test/unit/test_control.py]

- name: live_feedforward_dropped
  component: control
  what: live tracking without the target's velocity as a feed-forward (lags behind)
  file: src/vision_tracking/control/live.py
  scope: LiveController.step
  find: limit_norm(c + p.feedforward * vt, p.max_speed)
  replace: limit_norm(c, p.max_speed)
  tests: [test/unit/test_control.py]

- name: pose_watchdog_in_ms
  component: control
  what: the pose watchdog compares seconds with milliseconds (a stale pose is flown on)
  file: src/vision_tracking/control/safety.py
  scope: Envelope.stale
  find: t - pose_t > self.p.pose_timeout
  replace: t - pose_t > 1000.0 * self.p.pose_timeout
  tests: [test/unit/test_control.py]

- name: geofence_brake_distance_sign
  component: control
  what: the geofence's braking distance to the high side with a sign error
  file: src/vision_tracking/control/safety.py
  scope: Envelope.limit_xy
  find: v[k] = min(v[k], self._brake_limit(self.hi[k] - xy[k]))
  replace: v[k] = min(v[k], self._brake_limit(self.hi[k] + xy[k]))
  tests: [test/unit/test_control.py]

- name: altitude_band_no_ceiling
  component: control
  what: an altitude setpoint above the band is not clamped
  file: src/vision_tracking/control/safety.py
  scope: Envelope.altitude
  find: min(max(z, self.p.min_altitude), self.p.max_altitude)
  replace: max(z, self.p.min_altitude)
  tests: [test/unit/test_control.py]

- name: search_does_not_climb
  component: control
  what: the search says 'searching' but stays at its altitude
  file: src/vision_tracking/control/tracker.py
  scope: LiveTracker._follow
  find: self.alt_target = self.p.search_altitude
  replace: pass
  tests: [test/unit/test_control.py]

# -- evaluation ----------------------------------------------------------------------------
- name: waypoints_in_any_order
  component: evaluation
  what: the evaluator counts waypoints passed in any order
  file: src/vision_tracking/evaluation/metrics.py
  scope: waypoints_reached
  find: d = np.linalg.norm(trk[i:] - w, axis=1)
  replace: d = np.linalg.norm(trk - w, axis=1)
  tests: [test/unit/test_evaluation.py]

- name: live_window_includes_approach
  component: evaluation
  what: live tracking_rmse_m counts the approach before the acquisition
  file: src/vision_tracking/evaluation/metrics.py
  scope: _live
  find: t_from = max(run0, t_acq)
  replace: t_from = run0
  tests: [test/unit/test_evaluation.py]

- name: paper_success_without_own_count
  component: evaluation
  what: paper success does not need the follower to have reached every waypoint itself
  file: src/vision_tracking/evaluation/metrics.py
  scope: _paper
  find: s.reached == total
  replace: "True"
  tests: [test/unit/test_evaluation.py]

- name: live_success_without_tracked_fraction
  component: evaluation
  what: live success does not need the tracker near the target most of the time
  file: src/vision_tracking/evaluation/metrics.py
  scope: _live
  find: m['tracked_fraction'] >= p.success_tracked_fraction
  replace: "True"
  tests: [test/unit/test_evaluation.py]

- name: sweep_success_counts_finished_runs
  component: evaluation
  what: the sweep's overall success is the number of runs that finished
  file: src/vision_tracking/sweep.py
  scope: summary_markdown
  find: succ = sum((1 for r in ok if r.get('success') in (True, 'True', 'true')))
  replace: succ = len(ok)
  tests: [test/unit/test_sweep.py::test_the_summary_counts_successes_not_finished_runs]

- name: sweep_quantile_keeps_nan
  component: evaluation
  what: the sweep's medians take failed metrics (NaN) into the sort
  file: src/vision_tracking/sweep.py
  scope: _quantile
  find: isinstance(x, (int, float)) and math.isfinite(x)
  replace: isinstance(x, (int, float))
  tests: ["test/unit/test_sweep.py::test_quantiles_and_cells",
          "test/unit/test_sweep.py::test_the_summary_counts_successes_not_finished_runs"]

- name: lag_early_stamps_count_as_late
  component: evaluation
  what: a stamp ahead of the evaluator's clock (/clock at 50 Hz trails it) counts as that late, not as 0
  file: src/vision_tracking/evaluation/recorder.py
  scope: Lags.add
  find: lag = max(0.0, lag)
  replace: lag = abs(lag)
  tests: [test/unit/test_evaluation.py]

- name: clock_held_share_of_sim_time
  component: evaluation
  what: clock_held_share divides the wall time held by the sim time, not the wall time
  file: src/vision_tracking/evaluation/recorder.py
  scope: pacing_metrics
  find: m['clock_held_share'] = float(pacing['held_s']) / float(pacing['wall_s'])
  replace: m['clock_held_share'] = float(pacing['held_s']) / float(pacing['sim_s'])
  tests: [test/unit/test_evaluation.py]

# -- nodes ---------------------------------------------------------------------------------
- name: detector_node_drops_spread
  component: nodes
  what: the detector node publishes no spread (the localizer falls back to the image centroid)
  file: src/vision_tracking/nodes/target_detector.py
  scope: DetectorNode.detect
  find: out.spread = list(det.spread)
  replace: pass
  tests: [test/node/test_detector_node.py]

- name: detector_node_camera_info_gate
  component: nodes
  what: a camera_info with a non-finite or absurd focal length is taken
  file: src/vision_tracking/nodes/target_detector.py
  scope: DetectorNode.on_info
  find: msg.width > 0 and msg.height > 0 and 0 < fx < 1e6 and 0 < fy < 1e6
  replace: msg.width > 0 and msg.height > 0
  tests: [test/node/test_detector_node.py]

- name: scan_matcher_node_odom_frame_not_forwarded
  component: nodes
  what: the scan matcher node reads ~odom_frame but publishes map -> base_link anyway
  file: src/vision_tracking/nodes/scan_matcher.py
  scope: ScanMatcherNode.__init__
  find: self.odom_frame = p.odom_frame.strip('/')
  replace: self.odom_frame = ''
  tests: [test/node/test_scan_matcher_node.py]

- name: follower_world_file_not_forwarded
  component: nodes
  what: the follower's ~world_file is read but its geofence is not used
  file: src/vision_tracking/nodes/trajectory_follower.py
  scope: FollowerNode.__init__
  find: p['geofence'] = safety.world_geofence(p.world_file, p.geofence_margin)
  replace: safety.world_geofence(p.world_file, p.geofence_margin)
  tests: [test/node/test_follower_node.py]

# -- launch --------------------------------------------------------------------------------
- name: perception_launch_transform_dropped
  component: launch
  what: perception.launch does not pass its transform arg to the target localizer
  file: launch/perception.launch
  within: {tag: node, attrs: {name: target_localizer}}
  element: {tag: param, attrs: {name: transform}}
  delete: true
  tests: ["rostest:perception.test"]

- name: tracker_launch_offset_dropped
  component: launch
  what: tracker.launch does not give its follower the formation offset (both trackers above the target)
  file: launch/tracker.launch
  within: {tag: node, attrs: {name: trajectory_follower}}
  element: {tag: rosparam, attrs: {param: live/offset}}
  delete: true
  tests: ["rostest:two_trackers.test"]

- name: replay_in_bag_order
  component: testbed
  what: the replay plays a bag in its recorder's order of arrival, not of the stamps (a loaded machine's recorder wrote the IMU up to 0.47 s after the scans of the same instant)
  file: src/vision_tracking/sim/pacing.py
  scope: in_stamp_order
  find: heapq.heappush(heap, (key, n, item))
  replace: heapq.heappush(heap, (n, n, item))
  tests: [test/unit/test_node_cores.py]

- name: reconnect_on_first_shortfall
  component: nodes
  what: a subscriber short of a publisher at one check is connected again at once (a connection still being made is taken for a lost one, and asked for twice)
  file: src/vision_tracking/health.py
  scope: Connections.short_of
  find: both, self.short = now & self.short, now
  replace: both, self.short = now, now
  tests: [test/unit/test_health.py]

- name: reconnect_lost_update_ignored
  component: nodes
  what: the node finds the publisher rospy lost the update for but does not ask for it again (the subscriber hears nothing, as before)
  file: src/vision_tracking/ros/reconnect.py
  scope: Reconnect.step
  find: node.publisherUpdate('/master', topic, uris)
  replace: pass
  tests: [test/node/test_reconnect.py]

# -- environment and failures (the Noetic issue) -------------------------------------------
- name: evaluator_figure_failure_exits_clean
  component: nodes
  what: the evaluator logs its failed figures but finishes cleanly (exit 0), as before
  file: src/vision_tracking/nodes/evaluator.py
  scope: Evaluator.finish
  find: self.failed = 'the figures failed (the metrics were written and published)'
  replace: pass
  tests: [test/node/test_evaluator_failure.py]

- name: environment_namespace_copy_ignored
  component: nodes
  what: a namespace portion never counts as a copy (pip's mpl_toolkits beside Debian's, the Axes3D failure, goes unseen)
  file: src/vision_tracking/environment.py
  scope: copies
  find: regular or _has_code(full) and version_at(base, name) != '?'
  replace: regular
  tests: [test/unit/test_environment.py]

# -- the unkind testbed (#36) ---------------------------------------------------------------
- name: link_bypassed
  component: testbed
  what: sim_bridge publishes every reading as it is captured, its sensor's link ignored (no delay, nothing lost)
  file: src/vision_tracking/nodes/sim_bridge.py
  scope: SimBridge.run
  find: link.offer(r.stamp_ns, r.data)
  replace: self.out.handle(r)
  tests: [test/node/test_sim_links.py]

- name: link_frames_overtake
  component: testbed
  what: a delayed frame with less jitter overtakes the one before it (no first in, first out)
  file: src/vision_tracking/sim/links.py
  scope: Link.offer
  find: at = max(at, self.last_at)
  replace: at = at
  tests: [test/unit/test_links.py]

- name: answers_ignore_found
  component: testbed
  what: the clock waits for the follower's reference after every image, found or not (a hold of ~answer_timeout on each image without the target)
  file: src/vision_tracking/sim/links.py
  scope: Answers.owed
  find: found = any(self.found[t].get(stamp) for t in detections)
  replace: found = True
  tests: [test/unit/test_links.py]

- name: answers_exact_stamps
  component: testbed
  what: an answer must carry its reading's capture stamp to the ns (a node stamping through a float of seconds never answers)
  file: src/vision_tracking/sim/links.py
  scope: Answers._match
  find: abs(s - stamp_ns) <= cls.SLACK_NS
  replace: s == stamp_ns
  tests: [test/unit/test_links.py]

- name: answers_no_timeout
  component: testbed
  what: a delivery nobody answers is owed forever (the clock stops on a dropped reading)
  file: src/vision_tracking/sim/links.py
  scope: Answers.owed
  find: here and wall_s - w > self.timeout
  replace: 'False'
  tests: [test/unit/test_links.py]

- name: wind_on_ground_velocity
  component: testbed
  what: the drag acts on the ground velocity, not on the velocity relative to the air (the wind pushes nothing)
  file: src/vision_tracking/sim/quadrotor.py
  scope: Quadrotor.apply_controls
  find: vx, vy, vz = vx - air[0], vy - air[1], vz - air[2]
  replace: vx, vy, vz = vx, vy, vz
  tests: [test/unit/test_wind.py]

- name: identity_counts_the_target
  component: evaluation
  what: the time on a look-alike counts the time on the target too
  file: src/vision_tracking/evaluation/metrics.py
  scope: identity
  find: float(np.sum(dt[who > 0]))
  replace: float(np.sum(dt[who >= 0]))
  tests: [test/unit/test_evaluation.py]

- name: reacquisition_from_the_gaps_start
  component: evaluation
  what: a re-acquisition's delay counted from the start of the gap, not from the first new estimate
  file: src/vision_tracking/evaluation/metrics.py
  scope: lost_episodes
  find: "delay = float(t[back[0]] - end) if len(back) else float(t1 - end)"
  replace: "delay = float(t[back[0]] - start) if len(back) else float(t1 - end)"
  tests: [test/unit/test_evaluation.py]

- name: command_delay_counts_every_reference
  component: evaluation
  what: the capture-to-command delay counts the timer's references too (stamped with their own time, not an image's)
  file: src/vision_tracking/evaluation/metrics.py
  scope: command_delays
  find: "lag = np.maximum(0.0, ref[on, 1] - ref[on, 0])"
  replace: "lag = np.maximum(0.0, ref[:, 1] - ref[:, 0])"
  tests: [test/unit/test_evaluation.py]

- name: wind_report_std_without_the_mean
  component: testbed
  what: the wind met's deviation taken as the RMS of the air speed, the mean wind left in
  file: src/vision_tracking/sim/wind.py
  scope: Wind.report
  find: "std = [math.sqrt(max(0.0, q / n - mu * mu)) for q, mu in ((qx, mean[0]), (qy, mean[1]))]"
  replace: "std = [math.sqrt(max(0.0, q / n)) for q, mu in ((qx, mean[0]), (qy, mean[1]))]"
  tests: [test/unit/test_evaluation.py]

- name: lookalike_always_ahead
  component: testbed
  what: every pass of a crossing look-alike on the same side of the target (the side's draw ignored)
  file: src/vision_tracking/control/lookalike.py
  scope: Crossing.segments
  find: "x, nx = self.side(k) * d, self.side(k + 1) * d"
  replace: "x, nx = d, d"
  tests: [test/unit/test_lookalike.py]

- name: lookalike_passes_through_the_target
  component: testbed
  what: a crossing look-alike changes sides by cutting across the target's path (the shift leg dropped)
  file: src/vision_tracking/control/lookalike.py
  scope: Crossing.segments
  find: "yield np.array([x, y1]), np.array([nx, y1])"
  replace: "yield np.array([x, y1]), np.array([nx, 0.0])"
  tests: [test/unit/test_lookalike.py]

- name: sweep_case_args_ignored
  component: tools
  what: a sweep case's args are not given to its runs (every case runs the base)
  file: src/vision_tracking/sweep.py
  scope: expand
  find: "args = dict(spec['base'], **cases.get(cell.get('case'), {}))"
  replace: "args = dict(spec['base'])"
  tests: ["test/unit/test_sweep.py::test_cases_are_named_conditions_times_the_grid_and_the_seeds"]

# -- the tracker in the unkind testbed (#37) ------------------------------------------------
- name: live_delay_not_compensated
  component: control
  what: a late estimate's age counted from its stamp though compensation is on (the tracker brakes on every late image)
  file: src/vision_tracking/control/live.py
  scope: LiveController.target
  find: "self.heard = max(t, now) if self.p.compensate and now is not None else t"
  replace: "self.heard = t"
  tests: [test/unit/test_control.py]

- name: live_occlusion_never_seen
  component: control
  what: "images without the target do not count: a hidden target is braked for and lost as a dead camera's"
  file: src/vision_tracking/control/live.py
  scope: LiveController.no_target
  find: self.blind = now
  replace: self.blind = None
  tests: [test/unit/test_control.py]

- name: live_occlusion_coast_for_a_dead_camera
  component: control
  what: the occlusion coast holds with no image at all (a dead camera carries the tracker on)
  file: src/vision_tracking/control/live.py
  scope: LiveController.occluded
  find: "0.0 <= t - self.blind <= self.p.timeout"
  replace: "True"
  tests: [test/unit/test_control.py]

- name: target_filter_decay_ignored
  component: estimation
  what: the target filter's prediction carries the acceleration whole over the horizon, whatever ~accel_decay says (the noise of its estimate amplified over a camera's delay)
  file: src/vision_tracking/estimation/target_filter.py
  scope: TargetFilter.predict
  find: self.order == 3 and self.p.accel_decay > 0
  replace: "False"
  tests: [test/unit/test_control.py]

- name: target_filter_acceleration_term
  component: control
  what: the constant-acceleration model's position gains a dt² (not dt²/2) from the acceleration
  file: src/vision_tracking/estimation/target_filter.py
  scope: TargetFilter._F
  find: "F1 = np.array([[dt ** (j - i) / math.factorial(j - i) if j >= i else 0.0 for j in range(n)] for i in range(n)])"
  replace: "F1 = np.array([[dt ** (j - i) if j >= i else 0.0 for j in range(n)] for i in range(n)])"
  tests: [test/unit/test_control.py]

- name: detector_frozen_never
  component: perception
  what: a frozen camera's repeated images are detected as new
  file: src/vision_tracking/perception/detector.py
  scope: TargetDetector.step
  find: self.frozen = self.repeats >= self.p.frozen_images
  replace: self.frozen = False
  tests: [test/unit/test_detector.py]

- name: detector_track_tolerance_ignored
  component: perception
  what: while tracking, an area of twice the target's (two look-alikes touching) is taken
  file: src/vision_tracking/perception/detector.py
  scope: TargetDetector._expected
  find: "ok &= ratio <= math.log(max(p.track_tolerance, 1.0))"
  replace: "ok &= ratio <= math.log(p.size_tolerance)"
  tests: [test/unit/test_detector.py]

# -- blind spots (#38): other sensors' conventions, the edges of a run, the clock going back
- name: scan_span_whole_increments_only
  component: nodes
  what: a LaserScan is taken only when its span is a whole number of increments with angle_max on the last beam (a 360 deg scanner's scans, angle_max one increment past it, all dropped)
  file: src/vision_tracking/conversions.py
  scope: scan_to_arrays
  find: n - 1 - SCAN_SPAN_SLACK <= span <= n + SCAN_SPAN_SLACK
  replace: int(round(span)) + 1 == n
  tests: [test/unit/test_conversions.py]

- name: scan_beams_from_angle_max
  component: nodes
  what: a LaserScan's beams are counted from angle_max (clockwise), not counter-clockwise from angle_min
  file: src/vision_tracking/conversions.py
  scope: scan_to_arrays
  find: angles = msg.angle_min + msg.angle_increment * np.arange(n)
  replace: angles = msg.angle_max - msg.angle_increment * np.arange(n)
  tests: [test/unit/test_conversions.py]

- name: sim_lidar_beams_clockwise
  component: testbed
  what: the simulated lidar casts beam i at angle_max - i * increment (clockwise) while its LaserScan says counter-clockwise from angle_min
  file: src/vision_tracking/sim/sensors.py
  scope: LidarModel.__init__
  find: a = self.angle_min + self.increment * np.arange(self.beams)
  replace: a = self.angle_max - self.increment * np.arange(self.beams)
  tests: [test/unit/test_conversions.py]

- name: sonar_takes_its_max_range
  component: estimation
  what: a sonar reading at its max_range (what an out-of-range echo reports) is fused as an altitude
  file: src/vision_tracking/estimation/altitude.py
  scope: AltitudeFilter.sonar
  find: not r_min < r < r_max
  replace: not r_min <= r <= r_max
  tests: [test/unit/test_pose_fusion.py]

- name: pose_fusion_sonar_testbed_limits
  component: estimation
  what: pose fusion judges every sonar by the testbed's range limits (0.03-3 m), not by its Range message's own
  file: src/vision_tracking/estimation/pose_fusion.py
  scope: PoseFusion.sonar
  find: take_sonar(self.alt, t, r, self.rp, r_min, r_max)
  replace: take_sonar(self.alt, t, r, self.rp, 0.03, 3.0)
  tests: [test/unit/test_pose_fusion.py]

- name: lost_s_ignores_the_end_of_the_run
  component: evaluation
  what: a target lost at the end of a live run (no estimate until the run ends) is not counted in lost_s
  file: src/vision_tracking/evaluation/metrics.py
  scope: _live
  find: "gaps = np.diff(np.concatenate([[t_acq], ts, [run1]])) if len(ts) else np.array([run1 - t_acq])"
  replace: "gaps = np.diff(np.concatenate([[t_acq], ts])) if len(ts) else np.array([0.0])"
  tests: [test/unit/test_evaluation.py]

- name: lost_s_counts_from_the_targets_start
  component: evaluation
  what: the time before a late first detection counts as lost, not as acquisition delay
  file: src/vision_tracking/evaluation/metrics.py
  scope: _live
  find: "ts = tpos[(tpos[:, 0] >= t_acq) & (tpos[:, 0] <= run1), 0]"
  replace: "ts = tpos[(tpos[:, 0] >= run0) & (tpos[:, 0] <= run1), 0]; t_acq = min(t_acq, run0)"
  tests: [test/unit/test_evaluation.py]

- name: stream_age_ignores_the_clock_going_back
  component: nodes
  what: after the clock went back (a bag looping) an input's age is max(0, now - its old stamp) = 0, so a dead input stays fresh until the clock is back at its old stamp
  file: src/vision_tracking/health.py
  scope: Stream.age
  find: self.last = now
  replace: pass
  tests: [test/unit/test_health.py]

- name: follower_flies_on_a_pose_from_before_the_jump
  component: control
  what: after the clock went back the follower flies on the last pose of the old timeline (it looks young) although the localization is dead
  file: src/vision_tracking/control/safety.py
  scope: Envelope.stale
  find: stamp - t > JUMP_BACK
  replace: "False"
  tests: [test/unit/test_control.py]

- name: live_offset_ignored
  component: control
  what: a formation tracker's live/offset is not added to its setpoint (both trackers of a formation fly above the target, into each other)
  file: src/vision_tracking/control/live.py
  scope: LiveController.step
  find: self.setpoint = xy + vt * p.lead + np.asarray(p.offset, dtype=float)
  replace: self.setpoint = xy + vt * p.lead
  tests: [test/unit/test_control.py]

- name: live_offset_mirrored
  component: control
  what: a formation tracker holds its offset on the wrong side of the target
  file: src/vision_tracking/control/live.py
  scope: LiveController.step
  find: self.setpoint = xy + vt * p.lead + np.asarray(p.offset, dtype=float)
  replace: self.setpoint = xy + vt * p.lead - np.asarray(p.offset, dtype=float)
  tests: [test/unit/test_control.py]

- name: evaluator_ignores_the_follow_offset
  component: evaluation
  what: a formation tracker is judged against the target itself, not its follow_offset
  file: src/vision_tracking/evaluation/metrics.py
  scope: _live
  find: goal, tgt_run = shifted(s.target, p.follow_offset), shifted(tgt_run, p.follow_offset)
  replace: goal, tgt_run = shifted(s.target, (0.0, 0.0)), shifted(tgt_run, (0.0, 0.0))
  tests: [test/unit/test_evaluation.py]

- name: grid_late_subscriber_waits_for_a_keyframe
  component: estimation
  what: a subscriber that connects to the map late gets it only with the next keyframe (a hovering tracker makes none)
  file: src/vision_tracking/estimation/grid.py
  scope: GridMaker.update
  find: (pending or subscribers != self.subscribers)
  replace: bool(pending)
  tests: [test/unit/test_pose_fusion.py]

- name: grid_drops_keyframes_nobody_saw
  component: estimation
  what: keyframes made while nobody subscribed to the map are left out of it
  file: src/vision_tracking/estimation/grid.py
  scope: GridMaker.update
  find: self.grid.insert(origin, pts)
  replace: self.grid.insert(origin, pts) if subscribers else None
  tests: [test/unit/test_pose_fusion.py]

- name: action_feedback_error_y_sign
  component: nodes
  what: track_target's feedback adds the tracker's y to the target's instead of taking it away
  file: src/vision_tracking/ros/follower_actions.py
  scope: FollowerActions.error
  find: math.hypot(float(xy[0]) - pose[1], float(xy[1]) - pose[2])
  replace: math.hypot(float(xy[0]) - pose[1], float(xy[1]) + pose[2])
  tests: [test/node/test_follower_actions.py]

- name: action_feedback_elapsed_is_the_clock
  component: nodes
  what: track_target's feedback reports the clock's time as the goal's elapsed time
  file: src/vision_tracking/ros/follower_actions.py
  scope: FollowerActions.track
  find: "TrackTargetFeedback(state=ctl.state, tracking_error_m=err if err is not None else -1.0, target_in_view=view, elapsed=now - t0)"
  replace: "TrackTargetFeedback(state=ctl.state, tracking_error_m=err if err is not None else -1.0, target_in_view=view, elapsed=now)"
  tests: [test/node/test_follower_actions.py]

- name: margin_counts_a_ceiling_as_thin
  component: tools
  what: a rostest bound at its ceiling (a tracked fraction of 1 against 0.95) is told as a thin margin, so every run lists bounds that cannot pass by more
  file: test/rostest/demo_metrics.py
  scope: margin
  find: value == bound or (value == 1.0 and bound < 1.0)
  replace: value == bound
  tests: [test/unit/test_margins.py]

- name: margin_of_a_max_bound_inverted
  component: tools
  what: a max bound's margin counted the wrong way (a value near its bound looks far from it)
  file: test/rostest/demo_metrics.py
  scope: margin
  find: (bound - value) / abs(bound) if kind == 'max' else (value - bound) / abs(bound)
  replace: (value - bound) / abs(bound) if kind == 'max' else (value - bound) / abs(bound)
  tests: [test/unit/test_margins.py]

- name: live_wind_push_added_not_taken_out
  component: control
  what: the wind observer's push is added to the command instead of taken out (a steady wind's offset doubled)
  file: src/vision_tracking/control/live.py
  scope: LiveController._sent
  find: "u = u - max(p.vehicle_lag, 0.05) * self.push"
  replace: "u = u + max(p.vehicle_lag, 0.05) * self.push"
  tests: [test/unit/test_control.py]

- name: links_lockstep_ignored
  component: testbed
  what: "~lockstep makes no link when none is active (the demo's clock does not wait for each reading's answer, so its runs depend on the machine's load)"
  file: src/vision_tracking/sim/links.py
  scope: links
  find: "return every if out or params['lockstep'] else {}"
  replace: "return every if out else {}"
  tests: [test/unit/test_links.py]

- name: scan_matcher_gap_not_bridged
  component: estimation
  what: "the scan matcher predicts over two scan periods at most, not over a gap of up to ~max_gap (a 0.5 s lidar blackout loses the pose for good)"
  file: src/vision_tracking/estimation/scan_matcher.py
  scope: ScanMatcher.predict
  find: "h = min(max(t - self.good_t, 0.0), max(2.0 * self.period, self.p.max_gap))"
  replace: "h = min(max(t - self.good_t, 0.0), 2.0 * self.period)"
  tests: [test/unit/test_scan_matcher.py]

- name: scan_matcher_no_recovery_search
  component: estimation
  what: "a lost scan matcher never searches around its prediction and held pose (~recovery_radius ignored): lost for good once the pose is off by more than the wide gate"
  file: src/vision_tracking/estimation/scan_matcher.py
  scope: ScanMatcher.process
  find: "start = self._search(pts, [x0, self.pose])"
  replace: "start = None"
  tests: [test/unit/test_scan_matcher.py]

- name: target_filter_coast_not_turned
  component: estimation
  what: "a coasted target's prediction carries its constant acceleration on for seconds (~live/target/turn_after ignored): it runs away through an occlusion"
  file: src/vision_tracking/estimation/target_filter.py
  scope: TargetFilter.predict
  find: "xy, v, _ = self._turn(t)"
  replace: "xy, v = (self._F(dt) @ self.x)[:2], (self._F(dt) @ self.x)[2:4]"
  tests: [test/unit/test_control.py]

- name: target_filter_fit_velocity_at_the_middle
  component: estimation
  what: "the coast's velocity is the fit's at the middle of its window, not at the latest estimate: an accelerating target is coasted too slow"
  file: src/vision_tracking/estimation/target_filter.py
  scope: TargetFilter._fit
  find: "e = self.t - tc"
  replace: "e = 0.0"
  tests: [test/unit/test_control.py]

- name: occlusions_timed_from_the_start
  component: evaluation
  what: "the time back on the target after an occlusion counts from when the target went under, not from when it came out"
  file: src/vision_tracking/evaluation/metrics.py
  scope: occlusions
  find: "delay = float(t[back[0]] - end) if len(back) else float(t1 - end)"
  replace: "delay = float(t[back[0]] - start) if len(back) else float(t1 - start)"
  tests: [test/unit/test_evaluation.py]

- name: target_output_covariance_not_grown
  component: control
  what: "the follower's ~target covariance is the latest estimate's, not grown to now: a coasted target looks as sure as a seen one"
  file: src/vision_tracking/control/tracker.py
  scope: LiveTracker.live_outputs
  find: "filt = None if f.t is None else (f.predict(t)[0], f.covariance(t))"
  replace: "filt = None if f.t is None else (f.predict(t)[0], f.P[:2, :2].copy())"
  tests: [test/unit/test_control.py]

- name: detector_merged_area_not_split
  component: perception
  what: "a merged area of the target and a look-alike is taken by its whole centroid, between the two (~track_split ignored)"
  file: src/vision_tracking/perception/detector.py
  scope: TargetDetector._expected
  find: "centre[j] = parts[j]"
  replace: "centre[j] = cents[cand[j]]"
  tests: [test/unit/test_detector.py]

- name: detector_split_by_mean_shift_only
  component: perception
  what: "a merged area is never split by its moments: taken whole, its centroid between the two"
  file: src/vision_tracking/perception/detector.py
  scope: TargetDetector._split
  find: "d2 = lam[1] - lam[0]"
  replace: "d2 = 0.0"
  tests: [test/unit/test_detector.py]

- name: estimate_identity_counts_nobody_as_a_switch
  component: evaluation
  what: "an estimate (or a tracker sample) on nobody between two on the target counts as two identity switches"
  file: src/vision_tracking/evaluation/metrics.py
  scope: _switches
  find: "seen = who[who >= 0]"
  replace: "seen = who"
  tests: [test/unit/test_evaluation.py]

- name: sweep_end_misses_the_nodes
  component: tools
  what: a run ended early kills roslaunch alone, and its nodes (sessions of their own) live on
  file: src/vision_tracking/sweep.py
  scope: _kill_tree
  find: _descendants(proc.pid) + [proc.pid]
  replace: "[proc.pid]"
  tests: ["test/unit/test_sweep.py::test_a_run_ends_when_its_evaluator_has_ended_and_its_nodes_with_it"]

- name: sweep_end_waits_for_the_shutdown
  component: tools
  what: a run whose evaluator has ended waits for roslaunch's orderly shutdown
  file: src/vision_tracking/sweep.py
  scope: _wait
  find: ended = EVALUATOR_ENDED in text
  replace: ended = False
  tests: ["test/unit/test_sweep.py::test_a_run_ends_when_its_evaluator_has_ended_and_its_nodes_with_it"]

- name: sweep_hangs_on_a_dead_simulator
  component: tools
  what: a run whose simulator died waits for its timeout (nothing moves without /clock)
  file: src/vision_tracking/sweep.py
  scope: _wait
  find: died = None if ended else CLOCK_DIED.search(text)
  replace: died = None
  tests: ["test/unit/test_sweep.py::test_a_run_whose_simulator_dies_ends_at_once_and_says_why"]

- name: detector_track_motion_ignored
  component: perception
  what: "the last detection is not carried into the new image by the camera's motion (~track_motion ignored): the areas are chosen around its old pixel"
  file: src/vision_tracking/perception/detector.py
  scope: TargetDetector._carried
  find: "return carried(self.view, view, *self.previous)"
  replace: "return self.previous"
  tests: [test/unit/test_detector.py]

- name: detector_split_takes_an_oblique_target_for_two
  component: perception
  what: "one target stretched by a tilted camera is split as if two were side by side (the split's least separation halved)"
  file: src/vision_tracking/perception/detector.py
  find: "SPLIT_MIN = 0.25"
  replace: "SPLIT_MIN = 0.125"
  tests: [test/unit/test_detector.py]

- name: detector_split_takes_a_small_area_for_two
  component: perception
  what: "an area as much smaller than the expected as track_split (a target half hidden) is split as if two were merged (the size ratio's sign)"
  file: src/vision_tracking/perception/detector.py
  scope: TargetDetector._expected
  find: "signed >= math.log(p.track_split)"
  replace: "ratio >= math.log(p.track_split)"
  tests: [test/unit/test_detector.py]

- name: detector_view_wait_holds_nothing
  component: perception
  what: "an image that came before its instant's pose is detected at once (~track_motion: the last detection carried by the latest pose, not the image's)"
  file: src/vision_tracking/perception/detector.py
  scope: ViewWait.offer
  find: "not reached and latest is not None and stamp - self.slack <= latest < stamp"
  replace: "False"
  tests: [test/unit/test_detector.py]

- name: heights_fused_as_they_come
  component: estimation
  what: the barometer's and the sonar's readings are fused as they come, not before each scan in stamp order (a scan's altitude depends on which reading of its instant came first, a run differs on every machine)
  file: src/vision_tracking/estimation/tracker_pose.py
  scope: Localizer._height
  find: self._fuse(t - self.HEIGHTS_SPAN, inclusive=True)
  replace: self._fuse(t, inclusive=True)
  tests: [test/unit/test_tracker_pose.py]

- name: tick_commands_not_waited_for
  component: testbed
  what: the clock goes on once a tick is announced, before the cmd_vel its node says it sent has come (applied whenever it comes)
  file: src/vision_tracking/sim/pacing.py
  scope: Ticks.owed
  find: due or self.commands.get(caller, 0) < commands
  replace: due
  tests: [test/unit/test_links.py]

- name: first_reference_owed_nothing
  component: testbed
  what: a lag topic not heard yet is owed nothing (the follower's first reference, and its command, come whenever they come)
  file: src/vision_tracking/sim/links.py
  scope: Answers.owed
  find: here += [t for t in self.topics if t not in self.of and t not in self.quiet]
  replace: pass
  tests: [test/unit/test_links.py]

- name: heights_of_one_instant_in_arrival_order
  component: estimation
  what: a barometer reading and a sonar range of one instant are fused in the order they came (the filter's updates do not commute, and z differs between runs of one seed)
  file: src/vision_tracking/estimation/tracker_pose.py
  scope: Localizer._height
  find: (float(t), kind != 'baro', self._n, kind, args)
  replace: (float(t), 0, self._n, kind, args)
  tests: [test/unit/test_tracker_pose.py]
