"""Command-line programs of the package that are not nodes: the paper's offline pipeline
(offline_algorithm1) and rviz for several tracker namespaces (rviz_namespaces)."""
