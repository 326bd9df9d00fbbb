# Benchmarks: one Google Benchmark program per layer, plus arena bench subcommands.
