"""Scheduling of a kernel's dataflow graph: modulo scheduling and binding for a target initiation
interval (modulo.py)."""
