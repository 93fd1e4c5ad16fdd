"""Throughput benchmarks behind ``navrl-bench``."""
