"""Evaluation, ROS-free: a run's metrics as a pure function of its recorded series
(:mod:`.metrics`), its files (:mod:`.files`) and the paper's figures (:mod:`.figures`)."""
from vision_tracking.evaluation.figures import plot_2d, plot_3d  # noqa: F401
from vision_tracking.evaluation.files import (add_cost, save_metrics,  # noqa: F401
                                              summary_table, write_figures, write_results,
                                              write_tum)
from vision_tracking.evaluation.metrics import (SCHEMA, WINDOWS, RunWindows,  # noqa: F401
                                                Series, command_delays, distances, evaluate,
                                                interpolate, identity, estimate_identity,
                                                lost_episodes, matched_error, wind_met,
                                                path_errors, path_rmse, point_to_polyline,
                                                rms, tracking_rmse, waypoints_reached,
                                                window)
