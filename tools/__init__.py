"""The project's own tools (make targets: tests' runner, docs' tables, mutants, ...), importable
as modules (``from tools import mutants``) with the checkout's root on the path."""
