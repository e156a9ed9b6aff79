"""The PyBullet testbed: world, quadrotor dynamics, sensors and a fast renderer."""
