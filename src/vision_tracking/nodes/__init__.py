"""Thin ROS 1 nodes wiring the core modules to topics, params and tf."""
import os

# Each node is a single-threaded consumer on small arrays; OpenBLAS's worker threads
# spin after every call and burn a second core for nothing. One BLAS thread per node,
# unless the user says otherwise. This must run before numpy is imported, which nodes do after this.
for _var in ('OPENBLAS_NUM_THREADS', 'OMP_NUM_THREADS', 'MKL_NUM_THREADS'):
    os.environ.setdefault(_var, '1')
