"""kauthpy: task-and-motion planning on Kautham's file formats."""

__version__ = "0.1.0"
