<?xml version="1.0" encoding="utf-8"?><testsuites><testsuite name="pytest" errors="0" failures="34" skipped="0" tests="479" time="142.088" timestamp="2026-12-24T14:12:11.686278+00:00" hostname="vm"><testcase classname="test.unit.test_ablation_table" name="test_on_against_off_per_capability" time="0.001" /><testcase classname="test.unit.test_ablation_table" name="test_figures_leave_failed_runs_out_of_the_errors" time="0.001" /><testcase classname="test.unit.test_attitude" name="test_interpolates_between_samples_and_clamps_outside" time="0.001" /><testcase classname="test.unit.test_attitude" name="test_forgets_beyond_the_horizon_and_restarts_when_time_goes_back" time="0.001" /><testcase classname="test.unit.test_attitude" name="test_an_orientation_that_is_no_unit_quaternion_gives_no_attitude" time="0.005" /><testcase classname="test.unit.test_bench" name="test_the_real_time_factor_is_read_from_the_last_summary" time="0.001" /><testcase classname="test.unit.test_bench" name="test_a_pair_is_measured_again_once_when_the_machine_drifted" time="0.000" /><testcase classname="test.unit.test_bench" name="test_plumbing_is_the_demo_s_cpu_beyond_its_work_over_that_work" time="0.000" /><testcase classname="test.unit.test_bench" name="test_the_demo_s_floor_adds_the_work_and_the_clock_into_each_node" time="0.000" /><testcase classname="test.unit.test_control" name="test_pid_gains" time="0.000" /><testcase classname="test.unit.test_control" name="test_pid_saturation_and_anti_windup" time="0.003" /><testcase classname="test.unit.test_control" name="test_point_to_point_tolerant_radius_switch" time="0.004" /><testcase classname="test.unit.test_control" name="test_point_to_point_saturates" time="0.001" /><testcase classname="test.unit.test_control" name="test_live_follower_keeps_up_with_a_moving_target" time="0.079" /><testcase classname="test.unit.test_control" name="test_pick_frames_and_frames" time="0.001" /><testcase classname="test.unit.test_control" name="test_bad_gains_named" time="0.001" /><testcase classname="test.unit.test_control" name="test_target_filter_finds_the_velocity_and_restarts_on_a_jump" time="0.010" /><testcase classname="test.unit.test_control" name="test_approach_brakes_in_time_and_the_reference_obeys_max_accel" time="0.088" /><testcase classname="test.unit.test_control" name="test_without_estimates_the_tracker_coasts_then_brakes_near_where_it_was" time="0.097" /><testcase classname="test.unit.test_control" name="test_the_vehicle_lag_feed_forward_cuts_the_tracking_error_at_a_turn" time="0.104" /><testcase classname="test.unit.test_control" name="test_the_inner_velocity_loop_uses_the_measured_velocity" time="0.001" /><testcase classname="test.unit.test_control" name="test_wind_rejection_leaves_no_steady_offset_in_a_steady_wind" time="0.164" /><testcase classname="test.unit.test_control" name="test_wind_rejection_halves_the_error_in_gusts" time="0.169" /><testcase classname="test.unit.test_control" name="test_bad_live_params_named[kw0-~target/noise]" time="0.001" /><testcase classname="test.unit.test_control" name="test_bad_live_params_named[kw1-~target/accel_psd]" time="0.001" /><testcase classname="test.unit.test_control" name="test_bad_live_params_named[kw2-~pose_filter]" time="0.001" /><testcase classname="test.unit.test_control" name="test_bad_live_params_named[kw3-~vehicle_lag]" time="0.001" /><testcase classname="test.unit.test_control" name="test_bad_live_params_named[kw4-~approach_accel]" time="0.001" /><testcase classname="test.unit.test_control" name="test_bad_live_params_named[kw5-~velocity_gain]" time="0.001" /><testcase classname="test.unit.test_control" name="test_bad_live_params_named[kw6-~wind_observer]" time="0.001" /><testcase classname="test.unit.test_control" name="test_bad_live_params_named[kw7-~pose_alpha]" time="0.001" /><testcase classname="test.unit.test_control" name="test_bad_live_params_named[kw8-~pose_alpha]" time="0.001" /><testcase classname="test.unit.test_control" name="test_the_command_never_exceeds_twice_the_speed_limit" time="0.001" /><testcase classname="test.unit.test_control" name="test_paper_mode_captures_rebases_and_follows_every_waypoint" time="0.030" /><testcase classname="test.unit.test_control" name="test_paper_mode_waits_while_the_capture_window_is_open" time="0.002" /><testcase classname="test.unit.test_control" name="test_brakes_when_localization_is_lost_and_resumes" time="0.003" /><testcase classname="test.unit.test_control" name="test_live_mode_holds_without_a_target_follows_and_holds_when_it_is_lost" time="0.021" /><testcase classname="test.unit.test_control" name="test_live_mode_searches_higher_without_a_target_and_comes_back_down_with_it" time="0.131" /><testcase classname="test.unit.test_control" name="test_altitude_and_yaw_hold" time="0.002" /><testcase classname="test.unit.test_control" name="test_a_stale_pose_brakes_and_tracking_resumes_when_it_is_fresh" time="0.012" /><testcase classname="test.unit.test_control" name="test_a_pose_from_before_the_clock_went_back_is_not_flown_on" time="0.008" /><testcase classname="test.unit.test_control" name="test_a_latched_localization_ok_that_is_not_refreshed_brakes" time="0.001" /><testcase classname="test.unit.test_control" name="test_the_geofence_stops_the_tracker_at_the_fence" time="0.064" /><testcase classname="test.unit.test_control" name="test_the_altitude_band_and_vertical_limit" time="0.002" /><testcase classname="test.unit.test_control" name="test_stop_holds_start_resumes_and_restart_captures_again" time="0.008" /><testcase classname="test.unit.test_control" name="test_live_tuning_changes_the_gains_and_keeps_the_state" time="0.001" /><testcase classname="test.unit.test_control" name="test_point_to_point_passes_every_waypoint_already_within_the_radius_at_once" time="0.001" /><testcase classname="test.unit.test_control" name="test_the_pose_alpha_beta_filter_smooths_jitter_without_lagging_a_steady_motion" time="0.025" /><testcase classname="test.unit.test_control" name="test_a_restarted_paper_follower_resumes_at_its_first_unreached_waypoint" time="0.030" /><testcase classname="test.unit.test_control" name="test_a_dead_pose_source_brakes_the_moving_tracker_within_a_short_distance" time="0.136" /><testcase classname="test.unit.test_control" name="test_a_tick_fills_in_only_when_estimates_stop" time="0.000" /><testcase classname="test.unit.test_control" name="test_live_tracking_does_not_depend_on_the_ticks_phase" time="3.610" /><testcase classname="test.unit.test_control" name="test_delay_compensation_follows_a_target_seen_late" time="1.385" /><testcase classname="test.unit.test_control" name="test_the_timeout_counts_from_the_arrival_with_compensation" time="0.001" /><testcase classname="test.unit.test_control" name="test_the_constant_acceleration_filter_finds_a_steady_acceleration" time="0.108" /><testcase classname="test.unit.test_control" name="test_a_hidden_target_is_followed_on_its_prediction_a_dead_camera_is_not" time="0.186" /><testcase classname="test.unit.test_control" name="test_the_follower_states_are_one_type_read_back_from_their_text" time="0.001" /><testcase classname="test.unit.test_control" name="test_two_offset_trackers_end_where_their_offsets_put_them" time="0.414" /><testcase classname="test.unit.test_conversions" name="test_image_round_trip[rgb8-shape0]" time="0.001" /><testcase classname="test.unit.test_conversions" name="test_image_round_trip[bgr8-shape1]" time="0.001" /><testcase classname="test.unit.test_conversions" name="test_image_round_trip[mono8-shape2]" time="0.001" /><testcase classname="test.unit.test_conversions" name="test_image_with_row_padding" time="0.000" /><testcase classname="test.unit.test_conversions" name="test_bad_images_raise[msg0]" time="0.000" /><testcase classname="test.unit.test_conversions" name="test_bad_images_raise[msg1]" time="0.000" /><testcase classname="test.unit.test_conversions" name="test_bad_images_raise[msg2]" time="0.000" /><testcase classname="test.unit.test_conversions" name="test_bad_images_raise[msg3]" time="0.000" /><testcase classname="test.unit.test_conversions" name="test_bad_images_raise[msg4]" time="0.000" /><testcase classname="test.unit.test_conversions" name="test_camera_info_matches_the_model" time="0.000" /><testcase classname="test.unit.test_conversions" name="test_scan_round_trip_and_mismatch" time="0.001" /><testcase classname="test.unit.test_conversions" name="test_compressed_images_decode_and_bad_ones_raise" time="0.001" /><testcase classname="test.unit.test_conversions" name="test_a_twist_command_is_taken_or_refused_as_a_whole" time="0.001" /><testcase classname="test.unit.test_conversions" name="test_a_raw_header_stamp_is_read_without_deserializing" time="0.000" /><testcase classname="test.unit.test_conversions" name="test_other_lidars_conventions_are_taken" time="0.001" /><testcase classname="test.unit.test_conversions" name="test_the_simulated_lidar_s_beams_turn_counter_clockwise" time="0.001" /><testcase classname="test.unit.test_detector" name="test_rank_2_picks_the_disc_beside_a_larger_wall[disc0]" time="0.006"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">disc = (300.3, 200.7)

    @pytest.mark.parametrize('disc', [(300.3, 200.7), (100.0, 100.0), (512.75, 333.25)])
    def test_rank_2_picks_the_disc_beside_a_larger_wall(disc):
        img = scene(disc=disc)
&gt;       det = alg1(img, level=0.5, connectivity=8, rank=2)

test/unit/test_detector.py:34: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
test/unit/test_detector.py:18: in alg1
    return algorithm1(gray, p.level, p.connectivity, p.rank, p.min_area)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:173: in algorithm1
    areas, cents = dark_areas(gray, level, connectivity)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_rank_2_picks_the_disc_beside_a_larger_wall[disc1]" time="0.006"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">disc = (100.0, 100.0)

    @pytest.mark.parametrize('disc', [(300.3, 200.7), (100.0, 100.0), (512.75, 333.25)])
    def test_rank_2_picks_the_disc_beside_a_larger_wall(disc):
        img = scene(disc=disc)
&gt;       det = alg1(img, level=0.5, connectivity=8, rank=2)

test/unit/test_detector.py:34: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
test/unit/test_detector.py:18: in alg1
    return algorithm1(gray, p.level, p.connectivity, p.rank, p.min_area)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:173: in algorithm1
    areas, cents = dark_areas(gray, level, connectivity)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_rank_2_picks_the_disc_beside_a_larger_wall[disc2]" time="0.005"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">disc = (512.75, 333.25)

    @pytest.mark.parametrize('disc', [(300.3, 200.7), (100.0, 100.0), (512.75, 333.25)])
    def test_rank_2_picks_the_disc_beside_a_larger_wall(disc):
        img = scene(disc=disc)
&gt;       det = alg1(img, level=0.5, connectivity=8, rank=2)

test/unit/test_detector.py:34: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
test/unit/test_detector.py:18: in alg1
    return algorithm1(gray, p.level, p.connectivity, p.rank, p.min_area)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:173: in algorithm1
    areas, cents = dark_areas(gray, level, connectivity)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_rgb_and_bgr_give_the_same_grey" time="0.008" /><testcase classname="test.unit.test_detector" name="test_4_vs_8_connectivity_on_diagonal_pixels" time="0.001"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">def test_4_vs_8_connectivity_on_diagonal_pixels():
        img = np.full((20, 20), 255, np.uint8)
        for i in range(5):                     # a diagonal line of 5 dark pixels
            img[5 + i, 5 + i] = 0
&gt;       a4, _ = dark_areas(img, 0.5, 4)

test/unit/test_detector.py:57: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
       [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,...0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
       [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]],
      dtype=uint8)
connectivity = 4, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_level_edge_cases" time="0.001"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">def test_level_edge_cases():
        img = np.array([[0, 127, 128, 255]] * 3, np.uint8)
        # level 0: only pure black is dark (K = grey &gt; 0)
&gt;       a, _ = dark_areas(img, 0.0, 8)

test/unit/test_detector.py:70: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[1, 0, 0, 0],
       [1, 0, 0, 0],
       [1, 0, 0, 0]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_min_area_and_not_found" time="0.005"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">def test_min_area_and_not_found():
        img = scene()
&gt;       det = alg1(img, rank=2, min_area=26)     # the 5x5 square no longer qualifies

test/unit/test_detector.py:92: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
test/unit/test_detector.py:18: in alg1
    return algorithm1(gray, p.level, p.connectivity, p.rank, p.min_area)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:173: in algorithm1
    areas, cents = dark_areas(gray, level, connectivity)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_nearest_selection_survives_a_rank_change" time="0.005"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">def test_nearest_selection_survives_a_rank_change():
        """When a new large dark area appears (the tracker moved), rank 2 jumps to it;
        'nearest' keeps the target."""
        p = detector_params({'selection': 'nearest', 'area_min': 500, 'area_max': 5000})
        det = TargetDetector(p)
&gt;       first = det.detect(scene(disc=(300, 200)))

test/unit/test_detector.py:106: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:245: in detect
    det = algorithm1(gray, p.level, p.connectivity, p.rank, p.min_area)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:173: in algorithm1
    areas, cents = dark_areas(gray, level, connectivity)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_bad_detector_params_are_named[params0-~level]" time="0.001" /><testcase classname="test.unit.test_detector" name="test_bad_detector_params_are_named[params1-~connectivity]" time="0.001" /><testcase classname="test.unit.test_detector" name="test_bad_detector_params_are_named[params2-~rank]" time="0.001" /><testcase classname="test.unit.test_detector" name="test_bad_detector_params_are_named[params3-~rank]" time="0.000" /><testcase classname="test.unit.test_detector" name="test_bad_detector_params_are_named[params4-~min_area]" time="0.000" /><testcase classname="test.unit.test_detector" name="test_bad_detector_params_are_named[params5-~selection]" time="0.001" /><testcase classname="test.unit.test_detector" name="test_bad_detector_params_are_named[params6-~thresh]" time="0.000" /><testcase classname="test.unit.test_detector" name="test_bad_detector_params_are_named[params7-~reacquire_after]" time="0.000" /><testcase classname="test.unit.test_detector" name="test_acquisition_by_the_expected_size_picks_the_target[no wall]" time="0.026"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">case = 'no wall'
tmp_path = PosixPath('/tmp/pytest-of-root/pytest-440/test_acquisition_by_the_expect0')

    @pytest.mark.parametrize('case', ['no wall', 'larger distractor', 'box of its size',
                                      'wall at 1.5 m', 'wall at 2.8 m'])
    def test_acquisition_by_the_expected_size_picks_the_target(case, tmp_path):
        """selection 'expected' finds the target wherever it is in view: alone (no wall: the
        paper's rank 2 finds nothing), beside a larger dark rug on the floor, beside a dark box
        of about its size (solid: its shape is not the target's), and with the wall in view at
        1.5 m and 2.8 m."""
        import yaml
        from vision_tracking.perception.detector import TargetDetector
        world = None
        if case in ('no wall', 'larger distractor', 'box of its size'):
            boxes = {'no wall': [], 'larger distractor': [
                {'name': 'rug', 'center': [-3.3, -0.1, 0.001], 'size': [0.9, 0.9, 0.002],
                 'color': [0.08, 0.08, 0.08]}], 'box of its size': [   # solid: fill 1
                {'name': 'box', 'center': [-3.3, -0.1, 0.15], 'size': [0.5, 0.5, 0.3],
                 'color': [0.08, 0.08, 0.08]}]}[case]
            world = str(tmp_path / 'w.yaml')
            with open(world, 'w') as f:
                yaml.safe_dump({'ground': {'size': [40, 40], 'color': [0.86, 0.84, 0.8]},
                                'boxes': boxes}, f)
        z = {'wall at 1.5 m': 1.5, 'wall at 2.8 m': 2.8}.get(case, 2.2)
        gray, expected, (u, v) = _scene(z, world)
&gt;       det = TargetDetector(selection='expected', target_area=0.254).detect(gray, expected)

test/unit/test_detector.py:182: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_acquisition_by_the_expected_size_picks_the_target[larger distractor]" time="0.021"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">case = 'larger distractor'
tmp_path = PosixPath('/tmp/pytest-of-root/pytest-440/test_acquisition_by_the_expect1')

    @pytest.mark.parametrize('case', ['no wall', 'larger distractor', 'box of its size',
                                      'wall at 1.5 m', 'wall at 2.8 m'])
    def test_acquisition_by_the_expected_size_picks_the_target(case, tmp_path):
        """selection 'expected' finds the target wherever it is in view: alone (no wall: the
        paper's rank 2 finds nothing), beside a larger dark rug on the floor, beside a dark box
        of about its size (solid: its shape is not the target's), and with the wall in view at
        1.5 m and 2.8 m."""
        import yaml
        from vision_tracking.perception.detector import TargetDetector
        world = None
        if case in ('no wall', 'larger distractor', 'box of its size'):
            boxes = {'no wall': [], 'larger distractor': [
                {'name': 'rug', 'center': [-3.3, -0.1, 0.001], 'size': [0.9, 0.9, 0.002],
                 'color': [0.08, 0.08, 0.08]}], 'box of its size': [   # solid: fill 1
                {'name': 'box', 'center': [-3.3, -0.1, 0.15], 'size': [0.5, 0.5, 0.3],
                 'color': [0.08, 0.08, 0.08]}]}[case]
            world = str(tmp_path / 'w.yaml')
            with open(world, 'w') as f:
                yaml.safe_dump({'ground': {'size': [40, 40], 'color': [0.86, 0.84, 0.8]},
                                'boxes': boxes}, f)
        z = {'wall at 1.5 m': 1.5, 'wall at 2.8 m': 2.8}.get(case, 2.2)
        gray, expected, (u, v) = _scene(z, world)
&gt;       det = TargetDetector(selection='expected', target_area=0.254).detect(gray, expected)

test/unit/test_detector.py:182: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_acquisition_by_the_expected_size_picks_the_target[box of its size]" time="0.025"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">case = 'box of its size'
tmp_path = PosixPath('/tmp/pytest-of-root/pytest-440/test_acquisition_by_the_expect2')

    @pytest.mark.parametrize('case', ['no wall', 'larger distractor', 'box of its size',
                                      'wall at 1.5 m', 'wall at 2.8 m'])
    def test_acquisition_by_the_expected_size_picks_the_target(case, tmp_path):
        """selection 'expected' finds the target wherever it is in view: alone (no wall: the
        paper's rank 2 finds nothing), beside a larger dark rug on the floor, beside a dark box
        of about its size (solid: its shape is not the target's), and with the wall in view at
        1.5 m and 2.8 m."""
        import yaml
        from vision_tracking.perception.detector import TargetDetector
        world = None
        if case in ('no wall', 'larger distractor', 'box of its size'):
            boxes = {'no wall': [], 'larger distractor': [
                {'name': 'rug', 'center': [-3.3, -0.1, 0.001], 'size': [0.9, 0.9, 0.002],
                 'color': [0.08, 0.08, 0.08]}], 'box of its size': [   # solid: fill 1
                {'name': 'box', 'center': [-3.3, -0.1, 0.15], 'size': [0.5, 0.5, 0.3],
                 'color': [0.08, 0.08, 0.08]}]}[case]
            world = str(tmp_path / 'w.yaml')
            with open(world, 'w') as f:
                yaml.safe_dump({'ground': {'size': [40, 40], 'color': [0.86, 0.84, 0.8]},
                                'boxes': boxes}, f)
        z = {'wall at 1.5 m': 1.5, 'wall at 2.8 m': 2.8}.get(case, 2.2)
        gray, expected, (u, v) = _scene(z, world)
&gt;       det = TargetDetector(selection='expected', target_area=0.254).detect(gray, expected)

test/unit/test_detector.py:182: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_acquisition_by_the_expected_size_picks_the_target[wall at 1.5 m]" time="0.054"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">case = 'wall at 1.5 m'
tmp_path = PosixPath('/tmp/pytest-of-root/pytest-440/test_acquisition_by_the_expect3')

    @pytest.mark.parametrize('case', ['no wall', 'larger distractor', 'box of its size',
                                      'wall at 1.5 m', 'wall at 2.8 m'])
    def test_acquisition_by_the_expected_size_picks_the_target(case, tmp_path):
        """selection 'expected' finds the target wherever it is in view: alone (no wall: the
        paper's rank 2 finds nothing), beside a larger dark rug on the floor, beside a dark box
        of about its size (solid: its shape is not the target's), and with the wall in view at
        1.5 m and 2.8 m."""
        import yaml
        from vision_tracking.perception.detector import TargetDetector
        world = None
        if case in ('no wall', 'larger distractor', 'box of its size'):
            boxes = {'no wall': [], 'larger distractor': [
                {'name': 'rug', 'center': [-3.3, -0.1, 0.001], 'size': [0.9, 0.9, 0.002],
                 'color': [0.08, 0.08, 0.08]}], 'box of its size': [   # solid: fill 1
                {'name': 'box', 'center': [-3.3, -0.1, 0.15], 'size': [0.5, 0.5, 0.3],
                 'color': [0.08, 0.08, 0.08]}]}[case]
            world = str(tmp_path / 'w.yaml')
            with open(world, 'w') as f:
                yaml.safe_dump({'ground': {'size': [40, 40], 'color': [0.86, 0.84, 0.8]},
                                'boxes': boxes}, f)
        z = {'wall at 1.5 m': 1.5, 'wall at 2.8 m': 2.8}.get(case, 2.2)
        gray, expected, (u, v) = _scene(z, world)
&gt;       det = TargetDetector(selection='expected', target_area=0.254).detect(gray, expected)

test/unit/test_detector.py:182: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_acquisition_by_the_expected_size_picks_the_target[wall at 2.8 m]" time="0.054"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">case = 'wall at 2.8 m'
tmp_path = PosixPath('/tmp/pytest-of-root/pytest-440/test_acquisition_by_the_expect4')

    @pytest.mark.parametrize('case', ['no wall', 'larger distractor', 'box of its size',
                                      'wall at 1.5 m', 'wall at 2.8 m'])
    def test_acquisition_by_the_expected_size_picks_the_target(case, tmp_path):
        """selection 'expected' finds the target wherever it is in view: alone (no wall: the
        paper's rank 2 finds nothing), beside a larger dark rug on the floor, beside a dark box
        of about its size (solid: its shape is not the target's), and with the wall in view at
        1.5 m and 2.8 m."""
        import yaml
        from vision_tracking.perception.detector import TargetDetector
        world = None
        if case in ('no wall', 'larger distractor', 'box of its size'):
            boxes = {'no wall': [], 'larger distractor': [
                {'name': 'rug', 'center': [-3.3, -0.1, 0.001], 'size': [0.9, 0.9, 0.002],
                 'color': [0.08, 0.08, 0.08]}], 'box of its size': [   # solid: fill 1
                {'name': 'box', 'center': [-3.3, -0.1, 0.15], 'size': [0.5, 0.5, 0.3],
                 'color': [0.08, 0.08, 0.08]}]}[case]
            world = str(tmp_path / 'w.yaml')
            with open(world, 'w') as f:
                yaml.safe_dump({'ground': {'size': [40, 40], 'color': [0.86, 0.84, 0.8]},
                                'boxes': boxes}, f)
        z = {'wall at 1.5 m': 1.5, 'wall at 2.8 m': 2.8}.get(case, 2.2)
        gray, expected, (u, v) = _scene(z, world)
&gt;       det = TargetDetector(selection='expected', target_area=0.254).detect(gray, expected)

test/unit/test_detector.py:182: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_acquisition_ignores_an_area_cut_by_the_image_border" time="0.001"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">def test_acquisition_ignores_an_area_cut_by_the_image_border():
        """A wall's corner at the image border can have the target's size; only an area
        wholly in view is acquired (once tracking, the nearest gate may follow the target to
        the border)."""
        from vision_tracking.perception.detector import TargetDetector
        gray = np.full((120, 160), 210, np.uint8)
        gray[80:120, 120:160] = 30                       # 40 x 40, touching two borders
        det = TargetDetector(selection='expected', max_fill=1.0)
&gt;       assert not det.detect(gray, expected=1600.0).found

test/unit/test_detector.py:201: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_a_target_cut_by_the_border_is_completed[-0.6]" time="0.052"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">behind = -0.6

    @pytest.mark.parametrize('behind', [-0.6, -0.7, 1.4, 1.5])
    def test_a_target_cut_by_the_border_is_completed(behind):
        """At 1.6 m the target's path runs along the image border (paper mode from the paper's
        start): a target cut by one border is acquired, and its centre is the far edge minus
        half its width (the square box of a '+'), within 2 px of the truth where the centroid
        of what is in view is 8-18 px off; without completion it is not acquired."""
        from vision_tracking.perception.detector import TargetDetector, dark_areas
        gray, expected, (u, v) = _scene(1.6, behind=behind)
&gt;       areas, cents, box = dark_areas(gray, 0.5, 8, boxes=True)

test/unit/test_detector.py:215: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_a_target_cut_by_the_border_is_completed[-0.7]" time="0.052"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">behind = -0.7

    @pytest.mark.parametrize('behind', [-0.6, -0.7, 1.4, 1.5])
    def test_a_target_cut_by_the_border_is_completed(behind):
        """At 1.6 m the target's path runs along the image border (paper mode from the paper's
        start): a target cut by one border is acquired, and its centre is the far edge minus
        half its width (the square box of a '+'), within 2 px of the truth where the centroid
        of what is in view is 8-18 px off; without completion it is not acquired."""
        from vision_tracking.perception.detector import TargetDetector, dark_areas
        gray, expected, (u, v) = _scene(1.6, behind=behind)
&gt;       areas, cents, box = dark_areas(gray, 0.5, 8, boxes=True)

test/unit/test_detector.py:215: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_a_target_cut_by_the_border_is_completed[1.4]" time="0.052"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">behind = 1.4

    @pytest.mark.parametrize('behind', [-0.6, -0.7, 1.4, 1.5])
    def test_a_target_cut_by_the_border_is_completed(behind):
        """At 1.6 m the target's path runs along the image border (paper mode from the paper's
        start): a target cut by one border is acquired, and its centre is the far edge minus
        half its width (the square box of a '+'), within 2 px of the truth where the centroid
        of what is in view is 8-18 px off; without completion it is not acquired."""
        from vision_tracking.perception.detector import TargetDetector, dark_areas
        gray, expected, (u, v) = _scene(1.6, behind=behind)
&gt;       areas, cents, box = dark_areas(gray, 0.5, 8, boxes=True)

test/unit/test_detector.py:215: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_a_target_cut_by_the_border_is_completed[1.5]" time="0.052"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">behind = 1.5

    @pytest.mark.parametrize('behind', [-0.6, -0.7, 1.4, 1.5])
    def test_a_target_cut_by_the_border_is_completed(behind):
        """At 1.6 m the target's path runs along the image border (paper mode from the paper's
        start): a target cut by one border is acquired, and its centre is the far edge minus
        half its width (the square box of a '+'), within 2 px of the truth where the centroid
        of what is in view is 8-18 px off; without completion it is not acquired."""
        from vision_tracking.perception.detector import TargetDetector, dark_areas
        gray, expected, (u, v) = _scene(1.6, behind=behind)
&gt;       areas, cents, box = dark_areas(gray, 0.5, 8, boxes=True)

test/unit/test_detector.py:215: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_completion_refuses_what_the_target_cannot_be" time="0.008"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">def test_completion_refuses_what_the_target_cannot_be():
        """Cut on two axes (a wall's corner), more than half out of view, or with a side along
        the border of another width than the target's: not acquired; the target with 50 of
        its 64 rows in view is, at its centre."""
        from vision_tracking.perception.detector import TargetDetector
        det = TargetDetector(selection='expected', target_width=0.79, target_area=0.254)
        w = 64
        expected = w * w * 0.254 / 0.79 ** 2          # px: a target w px wide (1667 px)
        blank = np.full((240, 320), 210, np.uint8)
        g = blank.copy()
        _plus(g, 200, 290, w)                          # a corner: cut by two borders
&gt;       assert not det.detect(g, expected).found

test/unit/test_detector.py:253: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_detector_tuning_is_checked_as_a_whole" time="0.001" /><testcase classname="test.unit.test_detector" name="test_acquisition_takes_the_candidate_nearest_the_expected_size[small]" time="0.019"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">first = 'small'

    @pytest.mark.parametrize('first', ['small', 'large'])
    def test_acquisition_takes_the_candidate_nearest_the_expected_size(first):
        """Two '+' within the size tolerance of what is expected, one 1.6x its area: the one
        whose size is nearest is acquired, whichever comes first in the image."""
        from vision_tracking.perception.detector import TargetDetector, dark_areas
        g = np.full((240, 320), 210, np.uint8)
        w_small, w_large = 40, 51                     # areas about 1:1.6
        left = {'small': 20, 'large': 200} if first == 'small' else {'small': 200, 'large': 20}
        u_s, v_s = _plus(g, 100, left['small'], w_small, t=10)
        _plus(g, 90, left['large'], w_large, t=13)
&gt;       areas = sorted(int(a) for a in dark_areas(g, 0.5, 8)[0])

test/unit/test_detector.py:291: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_acquisition_takes_the_candidate_nearest_the_expected_size[large]" time="0.018"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">first = 'large'

    @pytest.mark.parametrize('first', ['small', 'large'])
    def test_acquisition_takes_the_candidate_nearest_the_expected_size(first):
        """Two '+' within the size tolerance of what is expected, one 1.6x its area: the one
        whose size is nearest is acquired, whichever comes first in the image."""
        from vision_tracking.perception.detector import TargetDetector, dark_areas
        g = np.full((240, 320), 210, np.uint8)
        w_small, w_large = 40, 51                     # areas about 1:1.6
        left = {'small': 20, 'large': 200} if first == 'small' else {'small': 200, 'large': 20}
        u_s, v_s = _plus(g, 100, left['small'], w_small, t=10)
        _plus(g, 90, left['large'], w_large, t=13)
&gt;       areas = sorted(int(a) for a in dark_areas(g, 0.5, 8)[0])

test/unit/test_detector.py:291: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_the_occluders_world_hides_the_target_under_its_shelf_and_canopy[under0-False]" time="0.056"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">under = (-2.4, -1.0), visible = False

    @pytest.mark.parametrize('under, visible', [((-2.4, -1.0), False), ((-1.4, 0.0), False),
                                                ((-3.4, -1.0), True), ((-2.4, 0.6), True)])
    def test_the_occluders_world_hides_the_target_under_its_shelf_and_canopy(under, visible):
        """config/worlds/occluders.yaml: from 2.2 m the target under the shelf or the
        canopy is not found (their tops are light: nothing of the target's size is dark);
        beside them it is."""
        from vision_tracking.perception.detector import TargetDetector
        from vision_tracking.resources import data_path
        gray, expected, (u, v) = _scene(2.2, data_path('config', 'worlds', 'occluders.yaml'),
                                        target_xy=under)
&gt;       det = TargetDetector(selection='expected', target_area=0.254).detect(gray, expected)

test/unit/test_detector.py:308: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_the_occluders_world_hides_the_target_under_its_shelf_and_canopy[under1-False]" time="0.057"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">under = (-1.4, 0.0), visible = False

    @pytest.mark.parametrize('under, visible', [((-2.4, -1.0), False), ((-1.4, 0.0), False),
                                                ((-3.4, -1.0), True), ((-2.4, 0.6), True)])
    def test_the_occluders_world_hides_the_target_under_its_shelf_and_canopy(under, visible):
        """config/worlds/occluders.yaml: from 2.2 m the target under the shelf or the
        canopy is not found (their tops are light: nothing of the target's size is dark);
        beside them it is."""
        from vision_tracking.perception.detector import TargetDetector
        from vision_tracking.resources import data_path
        gray, expected, (u, v) = _scene(2.2, data_path('config', 'worlds', 'occluders.yaml'),
                                        target_xy=under)
&gt;       det = TargetDetector(selection='expected', target_area=0.254).detect(gray, expected)

test/unit/test_detector.py:308: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_the_occluders_world_hides_the_target_under_its_shelf_and_canopy[under2-True]" time="0.057"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">under = (-3.4, -1.0), visible = True

    @pytest.mark.parametrize('under, visible', [((-2.4, -1.0), False), ((-1.4, 0.0), False),
                                                ((-3.4, -1.0), True), ((-2.4, 0.6), True)])
    def test_the_occluders_world_hides_the_target_under_its_shelf_and_canopy(under, visible):
        """config/worlds/occluders.yaml: from 2.2 m the target under the shelf or the
        canopy is not found (their tops are light: nothing of the target's size is dark);
        beside them it is."""
        from vision_tracking.perception.detector import TargetDetector
        from vision_tracking.resources import data_path
        gray, expected, (u, v) = _scene(2.2, data_path('config', 'worlds', 'occluders.yaml'),
                                        target_xy=under)
&gt;       det = TargetDetector(selection='expected', target_area=0.254).detect(gray, expected)

test/unit/test_detector.py:308: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_the_occluders_world_hides_the_target_under_its_shelf_and_canopy[under3-True]" time="0.058"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">under = (-2.4, 0.6), visible = True

    @pytest.mark.parametrize('under, visible', [((-2.4, -1.0), False), ((-1.4, 0.0), False),
                                                ((-3.4, -1.0), True), ((-2.4, 0.6), True)])
    def test_the_occluders_world_hides_the_target_under_its_shelf_and_canopy(under, visible):
        """config/worlds/occluders.yaml: from 2.2 m the target under the shelf or the
        canopy is not found (their tops are light: nothing of the target's size is dark);
        beside them it is."""
        from vision_tracking.perception.detector import TargetDetector
        from vision_tracking.resources import data_path
        gray, expected, (u, v) = _scene(2.2, data_path('config', 'worlds', 'occluders.yaml'),
                                        target_xy=under)
&gt;       det = TargetDetector(selection='expected', target_area=0.254).detect(gray, expected)

test/unit/test_detector.py:308: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_nothing_in_the_occluders_world_stands_in_the_targets_way[rectangle]" time="0.053" /><testcase classname="test.unit.test_detector" name="test_nothing_in_the_occluders_world_stands_in_the_targets_way[circle]" time="0.058" /><testcase classname="test.unit.test_detector" name="test_nothing_in_the_occluders_world_stands_in_the_targets_way[figure8]" time="0.101" /><testcase classname="test.unit.test_detector" name="test_nothing_in_the_occluders_world_stands_in_the_targets_way[star]" time="0.058" /><testcase classname="test.unit.test_detector" name="test_a_frozen_camera_is_a_lost_camera" time="0.009"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">def test_a_frozen_camera_is_a_lost_camera():
        """The same image again and again (a frozen camera, new stamps): after frozen_images of
        them in a row no target, until an image differs; off (0) by default: a still scene of
        the noiseless testbed camera is detected every time."""
        moving = [scene(disc=(300.0 + 3 * k, 200.0)) for k in range(3)]
        still = moving[-1]
        d = TargetDetector(selection='rank', frozen_images=3)
&gt;       found = [d.step(0.1 * k, img)[0].found for k, img in enumerate(moving + [still] * 5)]

test/unit/test_detector.py:345: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
test/unit/test_detector.py:345: in &lt;listcomp&gt;
    found = [d.step(0.1 * k, img)[0].found for k, img in enumerate(moving + [still] * 5)]
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:234: in step
    return self.detect(gray, expected), back
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:245: in detect
    det = algorithm1(gray, p.level, p.connectivity, p.rank, p.min_area)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:173: in algorithm1
    areas, cents = dark_areas(gray, level, connectivity)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_two_lookalikes_touching_are_not_taken_for_the_target_while_tracking[0.5]" time="0.056"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">ahead = 0.5

    @pytest.mark.parametrize('ahead', [0.5, 0.65])
    def test_two_lookalikes_touching_are_not_taken_for_the_target_while_tracking(ahead):
        """The testbed's camera 2.3 m over the target with a look-alike ``ahead`` m beside it
        (their rotors touch: one dark area of about twice the target's): tracking with
        track_tolerance 1.5 gives no target (the follower coasts on its prediction) rather than
        the merged area's centroid, which is off the target by about half the gap (measured
        29 and 39 px with the tolerance off, the merged area 1.80 and 1.89 times the target's;
        they touch up to 0.8 m apart, and at 1.0 m are two areas again)."""
        import os
        import sys
        sys.path.insert(0, os.path.dirname(__file__))
        from sim_helpers import make_sim
        from vision_tracking.perception.detector import expected_area
        x, y = -2.4, -0.2
        sim = make_sim(tracker={'spawn': [x - 0.4, y, 2.3 + constants.TARGET_TOP, 0.0]},
                       target={'spawn': [x, y, 0.3, 0.0]},
                       vehicles=[{'ns': 'lookalike', 'spawn': [x + ahead, y, 0.3, 0.0],
                                  'sensors': []}])
        try:
            gray = cv2.cvtColor(sim.render('tracker'), cv2.COLOR_RGB2GRAY)
            T = sim.camera_pose('tracker')
            cam = sim.cfg.camera
            p = T.inverse().apply(np.array([x, y, constants.TARGET_TOP]))
            u, v = cam.fx * p[0] / p[2] + cam.cx, cam.fy * p[1] / p[2] + cam.cy
            expected = expected_area(0.254, cam.fx, cam.fy, T.t[2] - constants.TARGET_TOP)
        finally:
            sim.close()
        off = TargetDetector(selection='expected', target_area=0.254)
        off.previous = (u, v)                        # tracking: the target was there
&gt;       merged = off.detect(gray, expected)

test/unit/test_detector.py:383: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_detector" name="test_two_lookalikes_touching_are_not_taken_for_the_target_while_tracking[0.65]" time="0.056"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">ahead = 0.65

    @pytest.mark.parametrize('ahead', [0.5, 0.65])
    def test_two_lookalikes_touching_are_not_taken_for_the_target_while_tracking(ahead):
        """The testbed's camera 2.3 m over the target with a look-alike ``ahead`` m beside it
        (their rotors touch: one dark area of about twice the target's): tracking with
        track_tolerance 1.5 gives no target (the follower coasts on its prediction) rather than
        the merged area's centroid, which is off the target by about half the gap (measured
        29 and 39 px with the tolerance off, the merged area 1.80 and 1.89 times the target's;
        they touch up to 0.8 m apart, and at 1.0 m are two areas again)."""
        import os
        import sys
        sys.path.insert(0, os.path.dirname(__file__))
        from sim_helpers import make_sim
        from vision_tracking.perception.detector import expected_area
        x, y = -2.4, -0.2
        sim = make_sim(tracker={'spawn': [x - 0.4, y, 2.3 + constants.TARGET_TOP, 0.0]},
                       target={'spawn': [x, y, 0.3, 0.0]},
                       vehicles=[{'ns': 'lookalike', 'spawn': [x + ahead, y, 0.3, 0.0],
                                  'sensors': []}])
        try:
            gray = cv2.cvtColor(sim.render('tracker'), cv2.COLOR_RGB2GRAY)
            T = sim.camera_pose('tracker')
            cam = sim.cfg.camera
            p = T.inverse().apply(np.array([x, y, constants.TARGET_TOP]))
            u, v = cam.fx * p[0] / p[2] + cam.cx, cam.fy * p[1] / p[2] + cam.cy
            expected = expected_area(0.254, cam.fx, cam.fy, T.t[2] - constants.TARGET_TOP)
        finally:
            sim.close()
        off = TargetDetector(selection='expected', target_area=0.254)
        off.previous = (u, v)                        # tracking: the target was there
&gt;       merged = off.detect(gray, expected)

test/unit/test_detector.py:383: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       ...,
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1],
       [0, 0, 0, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_docs" name="test_the_readme_is_short_and_links_every_doc_page" time="0.001" /><testcase classname="test.unit.test_docs" name="test_every_relative_link_of_the_docs_exists" time="0.002" /><testcase classname="test.unit.test_docs" name="test_no_commit_hash_outside_the_changelog" time="0.006" /><testcase classname="test.unit.test_environment" name="test_a_library_in_two_folders_is_found_twice" time="0.002" /><testcase classname="test.unit.test_environment" name="test_a_namespace_portion_counts_when_its_distribution_installed_it" time="0.001" /><testcase classname="test.unit.test_environment" name="test_a_part_of_one_copy_is_not_a_second_one" time="0.001" /><testcase classname="test.unit.test_environment" name="test_a_module_file_and_a_compiled_one_count" time="0.001" /><testcase classname="test.unit.test_environment" name="test_this_environment_is_one" time="0.017" /><testcase classname="test.unit.test_environment" name="test_a_pybullet_built_for_another_numpy_is_named" time="0.003" /><testcase classname="test.unit.test_environment" name="test_the_api_check_finds_a_name_a_library_lacks" time="0.378" /><testcase classname="test.unit.test_evaluation" name="test_point_to_polyline" time="0.107" /><testcase classname="test.unit.test_evaluation" name="test_path_rmse_with_offset" time="0.015" /><testcase classname="test.unit.test_evaluation" name="test_tracking_rmse_time_aligned" time="0.028" /><testcase classname="test.unit.test_evaluation" name="test_matched_error" time="0.001" /><testcase classname="test.unit.test_evaluation" name="test_files" time="0.002" /><testcase classname="test.unit.test_evaluation" name="test_paper_a_correct_tracker_passes" time="0.041" /><testcase classname="test.unit.test_evaluation" name="test_paper_a_static_tracker_fails" time="0.028" /><testcase classname="test.unit.test_evaluation" name="test_paper_a_tracker_that_flies_one_side_only_fails" time="0.033" /><testcase classname="test.unit.test_evaluation" name="test_paper_identical_frames_all_reached_by_the_follower_fail" time="0.015" /><testcase classname="test.unit.test_evaluation" name="test_live_a_correct_tracker_passes" time="0.025" /><testcase classname="test.unit.test_evaluation" name="test_live_acquisition_delay_counts_from_the_targets_start_and_lost_s_the_gaps" time="0.278" /><testcase classname="test.unit.test_evaluation" name="test_live_a_tracker_that_closes_in_only_at_the_end_fails" time="0.033" /><testcase classname="test.unit.test_evaluation" name="test_live_a_run_that_never_acquires_fails_with_metrics_that_say_so" time="0.031" /><testcase classname="test.unit.test_evaluation" name="test_live_a_static_tracker_fails" time="0.016" /><testcase classname="test.unit.test_evaluation" name="test_run_windows" time="0.000" /><testcase classname="test.unit.test_evaluation" name="test_paper_window_and_offset" time="0.117" /><testcase classname="test.unit.test_evaluation" name="test_point_to_polyline_spacing" time="1.723" /><testcase classname="test.unit.test_evaluation" name="test_live_a_tracker_that_loses_the_target_mid_run_fails" time="0.030" /><testcase classname="test.unit.test_evaluation" name="test_the_indexed_path_distance_is_within_half_a_millimetre_of_the_exact_one[0]" time="0.551" /><testcase classname="test.unit.test_evaluation" name="test_the_indexed_path_distance_is_within_half_a_millimetre_of_the_exact_one[1]" time="0.202" /><testcase classname="test.unit.test_evaluation" name="test_the_indexed_path_distance_is_within_half_a_millimetre_of_the_exact_one[2]" time="1.723" /><testcase classname="test.unit.test_evaluation" name="test_altitude_errors_against_the_starting_altitude_over_the_run" time="0.002" /><testcase classname="test.unit.test_evaluation" name="test_waypoints_count_only_in_order" time="0.001" /><testcase classname="test.unit.test_evaluation" name="test_live_tracking_counts_from_the_acquisition_after_the_target_starts" time="0.028" /><testcase classname="test.unit.test_evaluation" name="test_live_success_needs_the_tracked_fraction" time="0.028" /><testcase classname="test.unit.test_evaluation" name="test_paper_success_needs_the_followers_own_count" time="0.041" /><testcase classname="test.unit.test_evaluation" name="test_the_recorder_keeps_series_in_flat_arrays_and_refuses_the_impossible" time="0.003" /><testcase classname="test.unit.test_evaluation" name="test_the_recorder_counts_how_late_the_pipelines_outputs_come" time="0.020" /><testcase classname="test.unit.test_evaluation" name="test_run_metrics_give_the_share_of_the_clock_held_and_the_lags" time="0.001" /><testcase classname="test.unit.test_evaluation" name="test_identity_counts_the_time_on_a_lookalike_and_the_switches" time="0.206" /><testcase classname="test.unit.test_evaluation" name="test_lost_episodes_give_each_gap_and_the_time_back_on_the_target" time="0.088" /><testcase classname="test.unit.test_evaluation" name="test_command_delays_match_the_references_made_on_estimates" time="0.001" /><testcase classname="test.unit.test_evaluation" name="test_wind_met_from_the_simulators_report" time="0.975" /><testcase classname="test.unit.test_evaluation" name="test_metrics_json_is_strict_json_with_nan_in_lists" time="0.002" /><testcase classname="test.unit.test_evaluation" name="test_live_metrics_at_the_edges_of_a_run" time="0.071" /><testcase classname="test.unit.test_evaluation" name="test_live_metrics_judge_a_formation_tracker_at_its_offset" time="0.083" /><testcase classname="test.unit.test_health" name="test_stamp_gate[10.0-10.0-True]" time="0.001" /><testcase classname="test.unit.test_health" name="test_stamp_gate[9.2-10.0-True]" time="0.000" /><testcase classname="test.unit.test_health" name="test_stamp_gate[10.4-10.0-True]" time="0.000" /><testcase classname="test.unit.test_health" name="test_stamp_gate[8.9-10.0-False]" time="0.000" /><testcase classname="test.unit.test_health" name="test_stamp_gate[10.6-10.0-False]" time="0.000" /><testcase classname="test.unit.test_health" name="test_stamp_gate[0.0-10.0-False]" time="0.000" /><testcase classname="test.unit.test_health" name="test_stamp_gate[nan-10.0-False]" time="0.000" /><testcase classname="test.unit.test_health" name="test_stamp_gate[inf-10.0-False]" time="0.000" /><testcase classname="test.unit.test_health" name="test_stamp_gate[-5.0-10.0-False]" time="0.000" /><testcase classname="test.unit.test_health" name="test_stamp_gate[123.0-0.0-True]" time="0.000" /><testcase classname="test.unit.test_health" name="test_stamp_gate[1.0-1.2-True]" time="0.000" /><testcase classname="test.unit.test_health" name="test_stamp_gate_params_checked" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_required_stream_goes_stale_and_comes_back" time="0.000" /><testcase classname="test.unit.test_health" name="test_the_rate_is_over_the_last_period_and_rejections_are_counted" time="0.000" /><testcase classname="test.unit.test_health" name="test_steady_takes_a_value_only_when_it_repeats" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_pose_or_transform_that_is_not_a_rotation_is_refused[q0-True]" time="0.001" /><testcase classname="test.unit.test_health" name="test_a_pose_or_transform_that_is_not_a_rotation_is_refused[q1-True]" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_pose_or_transform_that_is_not_a_rotation_is_refused[q2-False]" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_pose_or_transform_that_is_not_a_rotation_is_refused[q3-False]" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_pose_or_transform_that_is_not_a_rotation_is_refused[q4-False]" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_pose_or_transform_that_is_not_a_rotation_is_refused[q5-False]" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_camera_info_that_cannot_be_a_camera_is_refused[K_0-size0]" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_camera_info_that_cannot_be_a_camera_is_refused[K_1-size1]" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_camera_info_that_cannot_be_a_camera_is_refused[K_2-size2]" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_camera_info_that_cannot_be_a_camera_is_refused[K_3-size3]" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_camera_info_that_cannot_be_a_camera_is_refused[K_4-size4]" time="0.001" /><testcase classname="test.unit.test_health" name="test_a_camera_info_that_cannot_be_a_camera_is_refused[K_5-size5]" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_camera_info_that_cannot_be_a_camera_is_refused[K_6-size6]" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_camera_info_that_cannot_be_a_camera_is_refused[K_7-size7]" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_detection_uses_the_camera_info_of_its_own_image_size" time="0.001" /><testcase classname="test.unit.test_health" name="test_an_impossible_pose_is_dropped_before_the_controller_sees_it[xyz0-True]" time="0.001" /><testcase classname="test.unit.test_health" name="test_an_impossible_pose_is_dropped_before_the_controller_sees_it[xyz1-True]" time="0.001" /><testcase classname="test.unit.test_health" name="test_an_impossible_pose_is_dropped_before_the_controller_sees_it[xyz2-False]" time="0.001" /><testcase classname="test.unit.test_health" name="test_an_impossible_pose_is_dropped_before_the_controller_sees_it[xyz3-False]" time="0.001" /><testcase classname="test.unit.test_health" name="test_an_impossible_pose_is_dropped_before_the_controller_sees_it[xyz4-False]" time="0.001" /><testcase classname="test.unit.test_health" name="test_an_impossible_pose_is_dropped_before_the_controller_sees_it[xyz5-False]" time="0.001" /><testcase classname="test.unit.test_health" name="test_an_impossible_pose_is_dropped_before_the_controller_sees_it[xyz6-False]" time="0.001" /><testcase classname="test.unit.test_health" name="test_an_impossible_pose_is_dropped_before_the_controller_sees_it[xyz7-False]" time="0.001" /><testcase classname="test.unit.test_health" name="test_an_impossible_target_is_dropped" time="0.001" /><testcase classname="test.unit.test_health" name="test_an_input_some_systems_lack_is_judged_once_heard" time="0.000" /><testcase classname="test.unit.test_health" name="test_the_stamp_gate_keeps_each_stream_in_order_unless_the_clock_went_back" time="0.000" /><testcase classname="test.unit.test_health" name="test_connections_short_of_needs_two_checks_in_a_row" time="0.000" /><testcase classname="test.unit.test_health" name="test_connections_missing_asks_each_publisher_once" time="0.000" /><testcase classname="test.unit.test_health" name="test_a_stream_silent_after_the_clock_went_back_goes_stale" time="0.000" /><testcase classname="test.unit.test_launching" name="test_command_a_package_s_launch_file_or_a_path_with_args" time="0.000" /><testcase classname="test.unit.test_launching" name="test_master_env_and_the_port_taken" time="0.000" /><testcase classname="test.unit.test_launching" name="test_a_run_on_a_taken_port_is_tried_again" time="0.001" /><testcase classname="test.unit.test_layout" name="test_the_core_imports_no_rospy" time="0.200" /><testcase classname="test.unit.test_layout" name="test_the_simulator_imports_no_control_evaluation_or_node" time="0.042" /><testcase classname="test.unit.test_layout" name="test_nodes_holds_nodes_only" time="0.059" /><testcase classname="test.unit.test_layout" name="test_one_module_reaches_into_rospy_s_private_api" time="0.003" /><testcase classname="test.unit.test_layout" name="test_a_banned_import_is_found" time="0.001" /><testcase classname="test.unit.test_layout" name="test_a_restated_default_is_found" time="0.001" /><testcase classname="test.unit.test_layout" name="test_no_launch_line_is_longer_than_150_and_none_counts_subscribers" time="0.003" /><testcase classname="test.unit.test_layout" name="test_a_long_launch_line_is_found" time="0.001" /><testcase classname="test.unit.test_layout" name="test_no_follower_state_is_retyped_as_text" time="0.006" /><testcase classname="test.unit.test_layout" name="test_an_unwritten_key_is_found" time="0.001" /><testcase classname="test.unit.test_links" name="test_nothing_by_default" time="0.001" /><testcase classname="test.unit.test_links" name="test_delay_and_jitter[0]" time="0.032" /><testcase classname="test.unit.test_links" name="test_delay_and_jitter[3]" time="0.032" /><testcase classname="test.unit.test_links" name="test_independent_drops[0]" time="0.144" /><testcase classname="test.unit.test_links" name="test_independent_drops[1]" time="0.143" /><testcase classname="test.unit.test_links" name="test_bursts_lose_runs_of_frames" time="0.143" /><testcase classname="test.unit.test_links" name="test_a_frozen_camera_repeats_its_last_frame" time="0.151" /><testcase classname="test.unit.test_links" name="test_lidar_blackouts" time="0.345" /><testcase classname="test.unit.test_links" name="test_the_same_seed_gives_the_same_decisions" time="0.043" /><testcase classname="test.unit.test_links" name="test_links_for_the_vehicles_and_what_each_lag_topic_answers" time="0.001" /><testcase classname="test.unit.test_links" name="test_commands_take_their_delay" time="0.000" /><testcase classname="test.unit.test_links" name="test_each_delivery_is_owed_its_answers_before_the_clock_goes_on" time="0.001" /><testcase classname="test.unit.test_links" name="test_a_detection_s_found_flag_is_read_without_deserializing" time="0.030" /><testcase classname="test.unit.test_links" name="test_with_any_link_on_every_camera_and_lidar_has_one" time="0.001" /><testcase classname="test.unit.test_links" name="test_lockstep_gives_every_camera_and_lidar_a_link_with_none_on" time="0.001" /><testcase classname="test.unit.test_loaded_tool" name="test_equal_within_noise_and_what_is_not" time="0.001" /><testcase classname="test.unit.test_lookalike" name="test_each_pass_crosses_at_the_chosen_distance[0.3]" time="0.104" /><testcase classname="test.unit.test_lookalike" name="test_each_pass_crosses_at_the_chosen_distance[0.5]" time="0.104" /><testcase classname="test.unit.test_lookalike" name="test_each_pass_crosses_at_the_chosen_distance[1.0]" time="0.106" /><testcase classname="test.unit.test_lookalike" name="test_the_seed_gives_the_phase_and_the_sides" time="0.001" /><testcase classname="test.unit.test_lookalike" name="test_on_a_circle_the_passes_stay_near_the_distance" time="0.109" /><testcase classname="test.unit.test_lookalike" name="test_the_target_driver_crosses_only_with_a_target_to_cross" time="0.001" /><testcase classname="test.unit.test_lookalike" name="test_a_span_shorter_than_the_distance_is_refused" time="0.001" /><testcase classname="test.unit.test_mutants" name="test_every_mutant_applies_and_changes_its_file" time="2.140" /><testcase classname="test.unit.test_mutants" name="test_a_match_is_on_the_syntax_tree_not_the_text[def f(a, b):\n    &quot;&quot;&quot;doc&quot;&quot;&quot;\n    x = a + b   # a comment\n    if x &gt; 3:\n        return x * 2\n    return -x\n\n\nclass C(object):\n    def g(self, v):\n        return [v[0] * 2.0, -v[1] * 2.0]\n]" time="0.002" /><testcase classname="test.unit.test_mutants" name="test_a_match_is_on_the_syntax_tree_not_the_text[def f(a, b):\n    &quot;&quot;&quot;doc&quot;&quot;&quot;\n    x = (a +\n         b)\n    if (x &gt;\n            3):\n        return x*2\n    return -x\n\n\nclass C(object):\n    def g(self, v):\n        return [v[0]*2.0,\n                -v[1] * 2.0]   # reformatted\n]" time="0.002" /><testcase classname="test.unit.test_mutants" name="test_a_mutant_that_no_longer_applies_is_an_error_with_its_name[m0-found 0 times]" time="0.001" /><testcase classname="test.unit.test_mutants" name="test_a_mutant_that_no_longer_applies_is_an_error_with_its_name[m1-leaves]" time="0.001" /><testcase classname="test.unit.test_mutants" name="test_a_mutant_that_no_longer_applies_is_an_error_with_its_name[m2-does not compile]" time="0.001" /><testcase classname="test.unit.test_mutants" name="test_a_mutant_that_no_longer_applies_is_an_error_with_its_name[m3-scope]" time="0.001" /><testcase classname="test.unit.test_mutants" name="test_a_launch_element_is_found_by_its_attributes_inside_its_node" time="0.001" /><testcase classname="test.unit.test_node_cores" name="test_parse_wait_for" time="0.000" /><testcase classname="test.unit.test_node_cores" name="test_expected_nodes_are_the_launch_s_but_this_one_and_the_master_and_the_named" time="0.000" /><testcase classname="test.unit.test_node_cores" name="test_not_ready_until_each_node_said_its_own_uri_or_registered_a_topic" time="0.000" /><testcase classname="test.unit.test_node_cores" name="test_missing_counts_connections_for_own_topics_and_nodes_for_others" time="0.000" /><testcase classname="test.unit.test_node_cores" name="test_missing_waits_for_every_registered_node_to_be_connected" time="0.000" /><testcase classname="test.unit.test_node_cores" name="test_pacer_clock_and_real_time_factor" time="0.000" /><testcase classname="test.unit.test_node_cores" name="test_the_pacer_makes_up_at_most_max_catch_up" time="0.000" /><testcase classname="test.unit.test_node_cores" name="test_a_replay_plays_in_stamp_order_what_a_loaded_recorder_wrote_late" time="0.000" /><testcase classname="test.unit.test_node_cores" name="test_trail_decimates_caps_and_restarts" time="0.000" /><testcase classname="test.unit.test_node_cores" name="test_target_localizer_scale_anchors_once_and_resets_when_time_goes_back" time="0.001" /><testcase classname="test.unit.test_node_cores" name="test_target_localizer_pinhole_needs_intrinsics_and_a_camera_pose" time="0.001" /><testcase classname="test.unit.test_node_cores" name="test_detector_resets_when_time_goes_back" time="0.001"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">def test_detector_resets_when_time_goes_back():
        img = np.full((48, 64), 220, np.uint8)
        img[40:, :] = 10
        img[10:20, 20:30] = 10
        d = TargetDetector(selection='nearest', area_min=50, area_max=1000)
&gt;       det, back = d.step(1.0, img)

test/unit/test_node_cores.py:185: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:234: in step
    return self.detect(gray, expected), back
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:245: in detect
    det = algorithm1(gray, p.level, p.connectivity, p.rank, p.min_area)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:173: in algorithm1
    areas, cents = dark_areas(gray, level, connectivity)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_node_cores" name="test_pose_covariance_layout" time="0.001" /><testcase classname="test.unit.test_node_cores" name="test_the_bridge_summary_gives_rates_in_sim_time_and_the_clock_last" time="0.000" /><testcase classname="test.unit.test_node_cores" name="test_the_input_gate_holds_only_for_inputs_not_yet_answered" time="0.000" /><testcase classname="test.unit.test_node_cores" name="test_the_lag_gate_holds_for_a_stream_behind_and_names_one_never_heard" time="0.000" /><testcase classname="test.unit.test_node_cores" name="test_the_hold_waits_while_something_lags_at_most_max_hold" time="0.000" /><testcase classname="test.unit.test_offline" name="test_offline_from_a_folder" time="2.846"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">lap = [(0.05, array([[[215, 210, 200],
        [215, 210, 200],
        [215, 210, 200],
        ...,
        [147, 147, 143...        [ 59,  59,  67],
        [ 59,  59,  67]]], dtype=uint8), array([-3.39531236, -1.        ,  0.30004457])), ...]
tmp_path = PosixPath('/tmp/pytest-of-root/pytest-440/test_offline_from_a_folder0')

    def test_offline_from_a_folder(lap, tmp_path):
        folder = tmp_path / 'frames'
        folder.mkdir()
        for i, (_, rgb, _) in enumerate(lap):
            cv2.imwrite(str(folder / ('%04d.png' % i)), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        out = tmp_path / 'out'
&gt;       assert main(['--images', str(folder), '--out', str(out)]) == 0

test/unit/test_offline.py:59: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/cli/offline_algorithm1.py:52: in main
    rows = offline.run(frames, det, tf)
.build/ws/src/vision_tracking/src/vision_tracking/offline.py:84: in run
    d = det.detect(to_gray(rgb, 'rgb8'))
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:245: in detect
    det = algorithm1(gray, p.level, p.connectivity, p.rank, p.min_area)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:173: in algorithm1
    areas, cents = dark_areas(gray, level, connectivity)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_offline" name="test_offline_from_a_bag" time="0.550"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">lap = [(0.05, array([[[215, 210, 200],
        [215, 210, 200],
        [215, 210, 200],
        ...,
        [147, 147, 143...        [ 59,  59,  67],
        [ 59,  59,  67]]], dtype=uint8), array([-3.39531236, -1.        ,  0.30004457])), ...]
tmp_path = PosixPath('/tmp/pytest-of-root/pytest-440/test_offline_from_a_bag0')

    def test_offline_from_a_bag(lap, tmp_path):
        import rosbag           # Debian's python3-rosbag comes with make build: no skip
        import genpy
        from vision_tracking import conversions as conv
        path = str(tmp_path / 'run.bag')
        topic = '/tracker/downward_cam/camera/image'
        with rosbag.Bag(path, 'w') as bag:
            for stamp, rgb, _ in lap:
                t = genpy.Time.from_sec(stamp)
                bag.write(topic, conv.image_to_msg(rgb, 'rgb8', conv.header('cam', t)), t)
        out = tmp_path / 'out'
&gt;       assert main(['--bag', path, '--out', str(out)]) == 0

test/unit/test_offline.py:75: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
.build/ws/src/vision_tracking/src/vision_tracking/cli/offline_algorithm1.py:52: in main
    rows = offline.run(frames, det, tf)
.build/ws/src/vision_tracking/src/vision_tracking/offline.py:84: in run
    d = det.detect(to_gray(rgb, 'rgb8'))
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:245: in detect
    det = algorithm1(gray, p.level, p.connectivity, p.rank, p.min_area)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:173: in algorithm1
    areas, cents = dark_areas(gray, level, connectivity)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_package_xml" name="test_every_rosdep_key_resolves_on_focal_and_bookworm" time="0.966" /><testcase classname="test.unit.test_package_xml" name="test_an_unknown_key_fails" time="0.002" /><testcase classname="test.unit.test_package_xml" name="test_rosdep_itself_resolves_the_package_on_focal_and_bookworm" time="17.976" /><testcase classname="test.unit.test_package_xml" name="test_the_resolution_reads_rosdeps_forms" time="0.001" /><testcase classname="test.unit.test_package_xml" name="test_every_import_is_declared" time="0.873" /><testcase classname="test.unit.test_package_xml" name="test_an_undeclared_import_is_found" time="0.557" /><testcase classname="test.unit.test_package_xml" name="test_every_script_is_executable_in_git" time="0.031" /><testcase classname="test.unit.test_params" name="test_defaults_and_overrides" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_bad_value_is_named[given0-~rate]" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_bad_value_is_named[given1-~rate]" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_bad_value_is_named[given2-~rate]" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_bad_value_is_named[given3-~n]" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_bad_value_is_named[given4-~n]" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_bad_value_is_named[given5-~n]" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_bad_value_is_named[given6-~mode]" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_bad_value_is_named[given7-~xyz]" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_bad_value_is_named[given8-~xyz[2]]" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_bad_value_is_named[given9-~cam/rate]" time="0.000" /><testcase classname="test.unit.test_params" name="test_a_bad_value_is_named[given10-~colour]" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_bad_value_is_named[given11-~cam/fps]" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_composed_schema_names_the_node_param" time="0.001" /><testcase classname="test.unit.test_params" name="test_a_schema_default_must_be_valid" time="0.000" /><testcase classname="test.unit.test_params" name="test_markdown_table" time="0.000" /><testcase classname="test.unit.test_params" name="test_launch_defaults_are_the_constants" time="0.004" /><testcase classname="test.unit.test_params" name="test_the_readme_layout_is_the_tree" time="0.003" /><testcase classname="test.unit.test_params" name="test_an_old_name_is_taken_for_the_new_and_listed_as_deprecated" time="0.001" /><testcase classname="test.unit.test_paths" name="test_rectangle_and_circle_geometry" time="0.002" /><testcase classname="test.unit.test_paths" name="test_follower_walks_the_rectangle_and_stops_at_corners" time="15.942" /><testcase classname="test.unit.test_paths" name="test_the_reference_slows_into_tight_curves" time="0.004" /><testcase classname="test.unit.test_paths" name="test_the_lag_feed_forward_keeps_a_lagging_vehicle_on_its_path" time="44.764" /><testcase classname="test.unit.test_paths" name="test_bad_paths_named" time="0.001" /><testcase classname="test.unit.test_paths" name="test_teleop_keys" time="0.001" /><testcase classname="test.unit.test_paths" name="test_the_star_turns_sharply_at_each_vertex" time="0.001" /><testcase classname="test.unit.test_paths" name="test_the_random_path_stays_in_its_box_within_its_curvature[0]" time="0.086" /><testcase classname="test.unit.test_paths" name="test_the_random_path_stays_in_its_box_within_its_curvature[1]" time="0.087" /><testcase classname="test.unit.test_paths" name="test_the_random_path_stays_in_its_box_within_its_curvature[2]" time="0.082" /><testcase classname="test.unit.test_paths" name="test_a_fast_driver_on_the_random_path_keeps_its_lateral_acceleration" time="0.051" /><testcase classname="test.unit.test_paths" name="test_a_random_path_too_tight_for_its_box_is_named" time="0.001" /><testcase classname="test.unit.test_pose_fusion" name="test_a_2d_pose_gets_the_altitude_and_the_attitude_at_its_stamp" time="0.004" /><testcase classname="test.unit.test_pose_fusion" name="test_a_sonar_is_fused_within_its_own_range_limits_only" time="0.007" /><testcase classname="test.unit.test_pose_fusion" name="test_the_barometer_climb_moves_z_and_poseupdate_sets_the_covariance" time="0.012" /><testcase classname="test.unit.test_pose_fusion" name="test_no_imu_near_the_stamp_is_not_ok_and_what_cannot_be_true_is_dropped" time="0.001" /><testcase classname="test.unit.test_pose_fusion" name="test_a_2d_pose_waits_for_the_imu_at_its_stamp" time="0.001" /><testcase classname="test.unit.test_pose_fusion" name="test_a_stale_2d_pose_is_localization_lost" time="0.003" /><testcase classname="test.unit.test_pose_fusion" name="test_time_going_back_resets" time="0.003" /><testcase classname="test.unit.test_pose_fusion" name="test_the_stand_in_publishes_at_its_rate_with_its_seeded_errors" time="0.459" /><testcase classname="test.unit.test_pose_fusion" name="test_the_grid_sees_walls_occupied_and_the_beams_free" time="0.007" /><testcase classname="test.unit.test_pose_fusion" name="test_a_subscriber_that_connects_late_gets_the_whole_grid_at_once" time="0.003" /><testcase classname="test.unit.test_pose_fusion" name="test_a_worlds_interior_is_inside_its_outer_walls" time="0.089" /><testcase classname="test.unit.test_pose_fusion" name="test_the_grid_does_not_see_free_behind_a_pillars_edge" time="0.002" /><testcase classname="test.unit.test_prediction" name="test_constant_velocity_and_the_imus_attitude_at_the_stamp" time="0.002" /><testcase classname="test.unit.test_prediction" name="test_yaw_across_pi_is_carried_the_short_way" time="0.001" /><testcase classname="test.unit.test_prediction" name="test_no_prediction[0.2-0.125-0.115-0.2-further ahead than max_ahead]" time="0.002" /><testcase classname="test.unit.test_prediction" name="test_no_prediction[0.1-0.125-0.115-0.2-before the latest pose: tf interpolates, no prediction]" time="0.002" /><testcase classname="test.unit.test_prediction" name="test_no_prediction[0.15-0.125-0.125-0.2-no velocity from one pose]" time="0.002" /><testcase classname="test.unit.test_prediction" name="test_no_prediction[0.15-0.125-0.115-0.14-the IMU has not reached the stamp]" time="0.002" /><testcase classname="test.unit.test_prediction" name="test_no_imu_no_prediction_and_bad_orientations_kept_out" time="0.001" /><testcase classname="test.unit.test_prediction" name="test_the_yaw_is_turned_by_the_gyro_not_carried_on_at_the_poses_rate" time="0.008" /><testcase classname="test.unit.test_prediction" name="test_the_gyro_must_cover_both_stamps_else_the_poses_rate" time="0.002" /><testcase classname="test.unit.test_prediction" name="test_yaw_rate_integral_is_exact_for_a_linear_rate_and_none_outside" time="0.001" /><testcase classname="test.unit.test_prediction" name="test_impossible_body_rates_keep_the_whole_sample_out[gyro0]" time="0.001" /><testcase classname="test.unit.test_prediction" name="test_impossible_body_rates_keep_the_whole_sample_out[gyro1]" time="0.001" /><testcase classname="test.unit.test_prediction" name="test_impossible_body_rates_keep_the_whole_sample_out[gyro2]" time="0.001" /><testcase classname="test.unit.test_quadrotor" name="test_hover_holds_its_position_after_a_kick" time="0.554" /><testcase classname="test.unit.test_quadrotor" name="test_velocity_step_reached_within_5_percent_in_1_5s[cmd0-0]" time="0.285" /><testcase classname="test.unit.test_quadrotor" name="test_velocity_step_reached_within_5_percent_in_1_5s[cmd1-1]" time="0.277" /><testcase classname="test.unit.test_quadrotor" name="test_velocity_step_reached_within_5_percent_in_1_5s[cmd2-2]" time="0.286" /><testcase classname="test.unit.test_quadrotor" name="test_body_tilts_when_accelerating" time="0.124" /><testcase classname="test.unit.test_quadrotor" name="test_timeout_brakes_to_a_hold" time="0.432" /><testcase classname="test.unit.test_quadrotor" name="test_bad_cmd_vel_rejected_logged_and_dropped[bad0]" time="0.259" /><testcase classname="test.unit.test_quadrotor" name="test_bad_cmd_vel_rejected_logged_and_dropped[bad1]" time="0.260" /><testcase classname="test.unit.test_quadrotor" name="test_bad_cmd_vel_rejected_logged_and_dropped[bad2]" time="0.257" /><testcase classname="test.unit.test_quadrotor" name="test_bad_cmd_vel_rejected_logged_and_dropped[bad3]" time="0.259" /><testcase classname="test.unit.test_quadrotor" name="test_bad_cmd_vel_rejected_logged_and_dropped[bad4]" time="0.254" /><testcase classname="test.unit.test_quadrotor" name="test_bad_cmd_vel_rejected_logged_and_dropped[bad5]" time="0.256" /><testcase classname="test.unit.test_quadrotor" name="test_velocity_limits_saturate" time="0.073" /><testcase classname="test.unit.test_raycast" name="test_a_box_worked_by_hand" time="0.003" /><testcase classname="test.unit.test_raycast" name="test_the_numpy_lidar_matches_pybullets_ray_batch" time="0.167" /><testcase classname="test.unit.test_scan_matcher" name="test_known_rigid_motion_is_recovered[0.0-motion0]" time="0.011" /><testcase classname="test.unit.test_scan_matcher" name="test_known_rigid_motion_is_recovered[0.0-motion1]" time="0.011" /><testcase classname="test.unit.test_scan_matcher" name="test_known_rigid_motion_is_recovered[0.0-motion2]" time="0.011" /><testcase classname="test.unit.test_scan_matcher" name="test_known_rigid_motion_is_recovered[0.0-motion3]" time="0.011" /><testcase classname="test.unit.test_scan_matcher" name="test_known_rigid_motion_is_recovered[0.005-motion0]" time="0.011" /><testcase classname="test.unit.test_scan_matcher" name="test_known_rigid_motion_is_recovered[0.005-motion1]" time="0.012" /><testcase classname="test.unit.test_scan_matcher" name="test_known_rigid_motion_is_recovered[0.005-motion2]" time="0.011" /><testcase classname="test.unit.test_scan_matcher" name="test_known_rigid_motion_is_recovered[0.005-motion3]" time="0.013" /><testcase classname="test.unit.test_scan_matcher" name="test_a_trajectory_does_not_drift" time="0.947" /><testcase classname="test.unit.test_scan_matcher" name="test_all_inf_scan_is_a_failure_and_the_pose_is_held" time="0.009" /><testcase classname="test.unit.test_scan_matcher" name="test_all_inf_first_scan_is_a_failure" time="0.001" /><testcase classname="test.unit.test_scan_matcher" name="test_corridor_is_degenerate" time="0.015" /><testcase classname="test.unit.test_scan_matcher" name="test_room_is_not_degenerate" time="0.009" /><testcase classname="test.unit.test_scan_matcher" name="test_levelling_removes_tilt" time="0.001" /><testcase classname="test.unit.test_scan_matcher" name="test_nan_ranges_are_dropped" time="0.002" /><testcase classname="test.unit.test_scan_matcher" name="test_normals_of_a_wall" time="0.001" /><testcase classname="test.unit.test_scan_matcher" name="test_bad_params_named" time="0.001" /><testcase classname="test.unit.test_scan_matcher" name="test_altitude_filter_uses_baro_relative_and_sonar" time="0.020" /><testcase classname="test.unit.test_scan_matcher" name="test_altitude_filter_drops_what_cannot_be_true" time="0.005" /><testcase classname="test.unit.test_scan_matcher" name="test_altitude_filter_follows_a_fast_climb_and_reanchors_a_jumped_barometer" time="0.011" /><testcase classname="test.unit.test_scan_matcher" name="test_a_scan_from_elsewhere_is_a_poor_match_and_no_pose[truth0]" time="0.022" /><testcase classname="test.unit.test_scan_matcher" name="test_a_scan_from_elsewhere_is_a_poor_match_and_no_pose[truth1]" time="0.022" /><testcase classname="test.unit.test_scan_matcher" name="test_a_match_with_a_residual_over_max_rms_fails_and_holds_the_pose" time="0.034" /><testcase classname="test.unit.test_scan_matcher" name="test_a_respawned_matcher_seeded_with_the_kept_map_finds_where_it_is" time="0.241" /><testcase classname="test.unit.test_scan_matcher" name="test_a_lidar_blackout_is_bridged_by_the_prediction[0.5]" time="3.393" /><testcase classname="test.unit.test_scan_matcher" name="test_a_lidar_blackout_is_bridged_by_the_prediction[1.0]" time="3.040" /><testcase classname="test.unit.test_scan_matcher" name="test_a_lost_matcher_finds_its_pose_again_by_the_recovery_search[0.5]" time="2.212" /><testcase classname="test.unit.test_scan_matcher" name="test_a_lost_matcher_finds_its_pose_again_by_the_recovery_search[1.0]" time="1.963" /><testcase classname="test.unit.test_sensors" name="test_world_point_projects_to_predicted_pixel_and_shows_there[marker_xy0]" time="0.046" /><testcase classname="test.unit.test_sensors" name="test_world_point_projects_to_predicted_pixel_and_shows_there[marker_xy1]" time="0.027" /><testcase classname="test.unit.test_sensors" name="test_world_point_projects_to_predicted_pixel_and_shows_there[marker_xy2]" time="0.027" /><testcase classname="test.unit.test_sensors" name="test_raster_and_tinyrenderer_agree" time="0.125" /><testcase classname="test.unit.test_sensors" name="test_lidar_range_to_known_wall_within_3_sigma" time="0.060" /><testcase classname="test.unit.test_sensors" name="test_lidar_above_the_walls_sees_nothing" time="0.085" /><testcase classname="test.unit.test_sensors" name="test_baro_sonar_imu_readings" time="0.625" /><testcase classname="test.unit.test_sensors" name="test_noise_is_seeded" time="0.381" /><testcase classname="test.unit.test_sensors" name="test_camera_effects_noise_blur_and_brightness_are_seeded_and_do_what_they_say" time="0.003" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params0-~camera/rate]" time="0.001" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params1-~lidar/rate]" time="0.001" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params2-~imu/rate]" time="0.001" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params3-'radar']" time="0.018" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params4-~world_file]" time="0.001" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params5-~physics_rate]" time="0.001" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params6-~renderer]" time="0.001" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params7-~tracker/spawn]" time="0.001" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params8-~camera/encoding]" time="0.001" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params9-~quadrotor/mass]" time="0.001" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params10-~quadrotor/weight]" time="0.001" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params11-~cameras]" time="0.001" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params12-~vehicles[0]/spawn]" time="0.017" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params13-~vehicles[0]/sensors: unknown sensor 'gps']" time="0.018" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params14-~vehicles[0]/ns]" time="0.018" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params15-~vehicles[0]/spawn]" time="0.016" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params16-~vehicles[0]/colour]" time="0.016" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params17-~vehicles[0]]" time="0.018" /><testcase classname="test.unit.test_sim_config" name="test_bad_parameter_is_named[params18-~vehicles]" time="0.018" /><testcase classname="test.unit.test_sim_config" name="test_bad_world_data_is_named" time="0.001" /><testcase classname="test.unit.test_sim_config" name="test_defaults_are_the_papers_initial_condition" time="0.050" /><testcase classname="test.unit.test_sweep" name="test_the_grid_is_the_cartesian_product_times_the_seeds" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_bad_spec_is_named[spec0-grid.tracker_z]" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_bad_spec_is_named[spec1-grid.tracker_z]" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_bad_spec_is_named[spec2-seeds]" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_bad_spec_is_named[spec3-seeds]" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_bad_spec_is_named[spec4-both]" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_bad_spec_is_named[spec5-unknown]" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_bad_spec_is_named[spec6-output_dir]" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_bad_spec_is_named[spec7-timeout]" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_sweep_records_failures_and_hangs_and_a_rerun_skips_what_is_done" time="8.086" /><testcase classname="test.unit.test_sweep" name="test_throughput_counts_the_runs_made_and_the_time_outside_the_run" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_quantiles_and_cells" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_the_summary_counts_successes_not_finished_runs" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_sweep_without_dask_says_how_to_install_it" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_every_sweep_spec_loads_and_names_demo_launch_args" time="0.060" /><testcase classname="test.unit.test_sweep" name="test_cases_are_named_conditions_times_the_grid_and_the_seeds" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_bad_case_is_named[spec0-cases must map]" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_bad_case_is_named[spec1-grid varies]" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_bad_case_is_named[spec2-seed]" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_a_bad_case_is_named[spec3-column]" time="0.001" /><testcase classname="test.unit.test_sweep" name="test_the_case_table_gives_the_spread_and_what_went_wrong" time="0.431" /><testcase classname="test.unit.test_topic_rates_tool" name="test_rates_between_two_snapshots_most_messages_first" time="0.000" /><testcase classname="test.unit.test_tracker_pose" name="test_a_scan_waits_for_the_imu_and_is_levelled_at_its_stamp" time="0.003" /><testcase classname="test.unit.test_tracker_pose" name="test_a_scan_waits_at_most_sync_depth_scans" time="0.006" /><testcase classname="test.unit.test_tracker_pose" name="test_without_imu_required_and_no_imu_scans_are_matched_at_once" time="0.002" /><testcase classname="test.unit.test_tracker_pose" name="test_no_scan_is_matched_without_an_imu_attitude_near_its_stamp" time="0.007" /><testcase classname="test.unit.test_tracker_pose" name="test_a_stalled_imu_stops_the_matching_after_max_attitude_age" time="0.013" /><testcase classname="test.unit.test_tracker_pose" name="test_the_pose_follows_a_motion_and_z_comes_from_the_altitude_filter" time="0.081" /><testcase classname="test.unit.test_tracker_pose" name="test_a_bad_imu_sample_is_dropped" time="0.001" /><testcase classname="test.unit.test_tracker_pose" name="test_time_going_back_resets" time="0.008" /><testcase classname="test.unit.test_tracker_pose" name="test_a_late_barometer_reading_is_dropped_not_a_reset" time="0.014" /><testcase classname="test.unit.test_tracker_pose" name="test_set_pose_starts_again_there" time="0.004" /><testcase classname="test.unit.test_tracker_pose" name="test_the_pose_memory_keeps_matched_poses_at_its_rate" time="0.094" /><testcase classname="test.unit.test_tracker_pose" name="test_the_map_is_kept_when_it_changed_at_most_every_period" time="0.000" /><testcase classname="test.unit.test_tracker_pose" name="test_a_tilted_scan_high_up_keeps_the_far_walls[0.6-True]" time="0.080" /><testcase classname="test.unit.test_tracker_pose" name="test_a_tilted_scan_high_up_keeps_the_far_walls[10.0-False]" time="0.079" /><testcase classname="test.unit.test_transform" name="test_scale_mode_reproduces_eq1_worked_by_hand" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_recovers_a_ground_point_within_1cm[tilt0-1.0]" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_recovers_a_ground_point_within_1cm[tilt0-2.7]" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_recovers_a_ground_point_within_1cm[tilt0-5.0]" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_recovers_a_ground_point_within_1cm[tilt1-1.0]" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_recovers_a_ground_point_within_1cm[tilt1-2.7]" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_recovers_a_ground_point_within_1cm[tilt1-5.0]" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_recovers_a_ground_point_within_1cm[tilt2-1.0]" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_recovers_a_ground_point_within_1cm[tilt2-2.7]" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_recovers_a_ground_point_within_1cm[tilt2-5.0]" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_recovers_a_ground_point_within_1cm[tilt3-1.0]" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_recovers_a_ground_point_within_1cm[tilt3-2.7]" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_recovers_a_ground_point_within_1cm[tilt3-5.0]" time="0.001" /><testcase classname="test.unit.test_transform" name="test_scale_mode_is_wrong_away_from_its_altitude_pinhole_is_not" time="0.001" /><testcase classname="test.unit.test_transform" name="test_pinhole_rejects_rays_that_miss_the_plane" time="0.000" /><testcase classname="test.unit.test_transform" name="test_pinhole_desired_path_modes" time="0.000" /><testcase classname="test.unit.test_transform" name="test_undistortion_recovers_a_ground_point_within_1cm[marker_xy0]" time="0.061" /><testcase classname="test.unit.test_transform" name="test_undistortion_recovers_a_ground_point_within_1cm[marker_xy1]" time="0.039" /><testcase classname="test.unit.test_transform" name="test_undistortion_recovers_a_ground_point_within_1cm[marker_xy2]" time="0.039" /><testcase classname="test.unit.test_transform" name="test_the_centroid_on_the_plane_does_not_move_with_the_tilt[0.0-1.6]" time="0.052"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">z = 1.6, k1 = 0.0

    @pytest.mark.parametrize('z', [1.6, 2.2])
    @pytest.mark.parametrize('k1', [0.0, -0.25])
    def test_the_centroid_on_the_plane_does_not_move_with_the_tilt(z, k1):
        """The image centroid of the (large, close) target moves on the plane with the camera's
        tilt (perspective: 8-13 mm at 7 deg, what drove the tracker to wobble at 1-2 Hz); its
        centroid on the plane, from the area's moments (the detector's spread), stays within
        3 mm of the level camera's, with and without lens distortion."""
        import os
        import sys
        sys.path.insert(0, os.path.dirname(__file__))
        from sim_helpers import make_sim
        from vision_tracking.perception.target_localizer import TargetLocalizer
        D = [k1, 0.0, 0.0, 0.0, 0.0]
        sim = make_sim(camera={'distortion': D} if k1 else {})
        try:
            cam = sim.cfg.camera
            got = {}
            for tilt in [(0.0, 0.0), (0.12, 0.0), (-0.12, 0.0), (0.0, 0.12), (0.0, -0.12)]:
&gt;               det, T, xy = _tilted_view(sim, z, *tilt)

test/unit/test_transform.py:178: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
test/unit/test_transform.py:154: in _tilted_view
    det = TargetDetector(selection='expected').detect(
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_transform" name="test_the_centroid_on_the_plane_does_not_move_with_the_tilt[0.0-2.2]" time="0.053"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">z = 2.2, k1 = 0.0

    @pytest.mark.parametrize('z', [1.6, 2.2])
    @pytest.mark.parametrize('k1', [0.0, -0.25])
    def test_the_centroid_on_the_plane_does_not_move_with_the_tilt(z, k1):
        """The image centroid of the (large, close) target moves on the plane with the camera's
        tilt (perspective: 8-13 mm at 7 deg, what drove the tracker to wobble at 1-2 Hz); its
        centroid on the plane, from the area's moments (the detector's spread), stays within
        3 mm of the level camera's, with and without lens distortion."""
        import os
        import sys
        sys.path.insert(0, os.path.dirname(__file__))
        from sim_helpers import make_sim
        from vision_tracking.perception.target_localizer import TargetLocalizer
        D = [k1, 0.0, 0.0, 0.0, 0.0]
        sim = make_sim(camera={'distortion': D} if k1 else {})
        try:
            cam = sim.cfg.camera
            got = {}
            for tilt in [(0.0, 0.0), (0.12, 0.0), (-0.12, 0.0), (0.0, 0.12), (0.0, -0.12)]:
&gt;               det, T, xy = _tilted_view(sim, z, *tilt)

test/unit/test_transform.py:178: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
test/unit/test_transform.py:154: in _tilted_view
    det = TargetDetector(selection='expected').detect(
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_transform" name="test_the_centroid_on_the_plane_does_not_move_with_the_tilt[-0.25-1.6]" time="0.075"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">z = 1.6, k1 = -0.25

    @pytest.mark.parametrize('z', [1.6, 2.2])
    @pytest.mark.parametrize('k1', [0.0, -0.25])
    def test_the_centroid_on_the_plane_does_not_move_with_the_tilt(z, k1):
        """The image centroid of the (large, close) target moves on the plane with the camera's
        tilt (perspective: 8-13 mm at 7 deg, what drove the tracker to wobble at 1-2 Hz); its
        centroid on the plane, from the area's moments (the detector's spread), stays within
        3 mm of the level camera's, with and without lens distortion."""
        import os
        import sys
        sys.path.insert(0, os.path.dirname(__file__))
        from sim_helpers import make_sim
        from vision_tracking.perception.target_localizer import TargetLocalizer
        D = [k1, 0.0, 0.0, 0.0, 0.0]
        sim = make_sim(camera={'distortion': D} if k1 else {})
        try:
            cam = sim.cfg.camera
            got = {}
            for tilt in [(0.0, 0.0), (0.12, 0.0), (-0.12, 0.0), (0.0, 0.12), (0.0, -0.12)]:
&gt;               det, T, xy = _tilted_view(sim, z, *tilt)

test/unit/test_transform.py:178: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
test/unit/test_transform.py:154: in _tilted_view
    det = TargetDetector(selection='expected').detect(
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_transform" name="test_the_centroid_on_the_plane_does_not_move_with_the_tilt[-0.25-2.2]" time="0.076"><failure message="FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'">z = 2.2, k1 = -0.25

    @pytest.mark.parametrize('z', [1.6, 2.2])
    @pytest.mark.parametrize('k1', [0.0, -0.25])
    def test_the_centroid_on_the_plane_does_not_move_with_the_tilt(z, k1):
        """The image centroid of the (large, close) target moves on the plane with the camera's
        tilt (perspective: 8-13 mm at 7 deg, what drove the tracker to wobble at 1-2 Hz); its
        centroid on the plane, from the area's moments (the detector's spread), stays within
        3 mm of the level camera's, with and without lens distortion."""
        import os
        import sys
        sys.path.insert(0, os.path.dirname(__file__))
        from sim_helpers import make_sim
        from vision_tracking.perception.target_localizer import TargetLocalizer
        D = [k1, 0.0, 0.0, 0.0, 0.0]
        sim = make_sim(camera={'distortion': D} if k1 else {})
        try:
            cam = sim.cfg.camera
            got = {}
            for tilt in [(0.0, 0.0), (0.12, 0.0), (-0.12, 0.0), (0.0, 0.12), (0.0, -0.12)]:
&gt;               det, T, xy = _tilted_view(sim, z, *tilt)

test/unit/test_transform.py:178: 
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 
test/unit/test_transform.py:154: in _tilted_view
    det = TargetDetector(selection='expected').detect(
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:243: in detect
    det = self._expected(gray, expected)
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:271: in _expected
    areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
.build/ws/src/vision_tracking/src/vision_tracking/perception/detector.py:140: in dark_areas
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
_ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ 

image = array([[0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       [0, 0, 0, ..., 0, 0, 0],
       ...,
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1],
       [1, 1, 1, ..., 1, 1, 1]], dtype=uint8)
connectivity = 8, ltype = 4, ccltype = 1

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
&gt;       with open(os.environ['VT_CCL_RECORD'], 'a') as f:
E       FileNotFoundError: [Errno 2] No such file or directory: '--help/py38-ccl.txt'

test/conftest.py:39: FileNotFoundError</failure></testcase><testcase classname="test.unit.test_transform" name="test_a_spread_that_is_no_covariance_is_refused" time="0.001" /><testcase classname="test.unit.test_transform" name="test_a_detection_outside_the_lens_models_image_circle_is_refused" time="0.001" /><testcase classname="test.unit.test_uncapped_tool" name="test_the_same_results_at_twice_the_rate_pass_and_what_does_not" time="0.001" /><testcase classname="test.unit.test_uncapped_tool" name="test_a_sweep_read_back_from_its_folder" time="0.001" /><testcase classname="test.unit.test_vehicles" name="test_each_vehicle_has_its_readings_at_its_rates" time="0.430" /><testcase classname="test.unit.test_vehicles" name="test_a_vehicle_sees_another_one" time="0.163" /><testcase classname="test.unit.test_vehicles" name="test_frames_and_topics_are_under_each_namespace" time="0.125" /><testcase classname="test.unit.test_vehicles" name="test_seeds_of_the_default_vehicles_do_not_depend_on_the_others[0]" time="0.282" /><testcase classname="test.unit.test_vehicles" name="test_seeds_of_the_default_vehicles_do_not_depend_on_the_others[3]" time="0.321" /><testcase classname="test.unit.test_wind" name="test_still_air_by_default" time="0.001" /><testcase classname="test.unit.test_wind" name="test_gust_statistics[0]" time="1.400" /><testcase classname="test.unit.test_wind" name="test_gust_statistics[7]" time="1.455" /><testcase classname="test.unit.test_wind" name="test_the_same_seed_gives_the_same_wind" time="0.055" /><testcase classname="test.unit.test_wind" name="test_a_scripted_mean_and_a_bad_one" time="0.001" /><testcase classname="test.unit.test_wind" name="test_a_steady_wind_pushes_the_tracker_downwind_and_its_integral_brings_it_back" time="2.863" /><testcase classname="test.unit.test_wind" name="test_a_wind_on_no_vehicle_is_refused" time="0.012" /></testsuite></testsuites>