"""make bench and the soak: benchmark code, importable as modules (``from bench import bench``)
with the checkout's root on the path (bench.py, soak.py put it there when run)."""
