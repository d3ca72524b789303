# Benchmarks live here, never in the test suite; they are run by bench/run.sh.
