# Benchmarks: speed goals live here, never in unit tests. Built by default, not run by CTest.
