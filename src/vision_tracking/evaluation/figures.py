"""The paper's figures of a run: Fig. 7 (3D) and Fig. 8 (ground projections).

Trajectories (N, 4) of (t, x, y, z), world frame, m; desired points (N, 3).
"""
import numpy as np


def plot_3d(path, target, tracker, desired=None, title=''):
    """The paper's Fig. 7: target and tracker in 3D (world frame, m)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig = plt.figure(figsize=(7, 5.5))
    ax = fig.add_subplot(111, projection='3d')
    t, r = np.asarray(target), np.asarray(tracker)
    if len(t):
        ax.plot(t[:, 1], t[:, 2], t[:, 3], 'b--', label='target')
    if len(r):
        ax.plot(r[:, 1], r[:, 2], r[:, 3], 'r-', label='tracker')
    if desired is not None and len(desired):
        d = np.asarray(desired)
        ax.plot(d[:, 0], d[:, 1], d[:, 2], 'k:', label='desired trajectory')
    ax.set_xlabel('x [m]')
    ax.set_ylabel('y [m]')
    ax.set_zlabel('z [m]')
    ax.set_title(title or 'Trajectories of the target and the tracker')
    ax.legend(loc='upper left')
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_2d(path, target, tracker, desired=None, title=''):
    """The paper's Fig. 8: ground projections; target dashed, tracker solid, the desired
    trajectory dotted."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 5.5))
    t, r = np.asarray(target), np.asarray(tracker)
    if len(t):
        ax.plot(t[:, 1], t[:, 2], 'b--', label='target')
    if len(r):
        ax.plot(r[:, 1], r[:, 2], 'r-', label='tracker')
    if desired is not None and len(desired):
        d = np.asarray(desired)
        ax.plot(d[:, 0], d[:, 1], 'k:', marker='.', label='desired trajectory')
    ax.set_xlabel('x [m]')
    ax.set_ylabel('y [m]')
    ax.set_aspect('equal', adjustable='datalim')
    ax.grid(True, alpha=0.3)
    ax.legend(loc='best')
    ax.set_title(title or 'Ground projections of the trajectories')
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
