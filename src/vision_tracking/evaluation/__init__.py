"""Evaluation, ROS-free: a run's metrics as a pure function of its recorded series
(:mod:`.metrics`), its files (:mod:`.files`) and the paper's figures (:mod:`.figures`)."""
from vision_tracking.evaluation.figures import plot_2d, plot_3d  # noqa: F401
from vision_tracking.evaluation.files import (save_metrics, summary_table,  # noqa: F401
                                              write_results, write_tum)
from vision_tracking.evaluation.metrics import (SCHEMA, RunWindows, Series, distances,  # noqa: F401
                                                evaluate, interpolate, matched_error,
                                                path_errors, path_rmse, point_to_polyline,
                                                rms, tracking_rmse, waypoints_reached,
                                                window)
