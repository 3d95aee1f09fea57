"""Experiments: image databases and the dissertation's evaluations."""
