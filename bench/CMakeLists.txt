# Benchmarks: one Google Benchmark program per layer, plus arena bench subcommands.
# Allocators: solve time for n = 10, 100, 1000 (`arena bench alloc` compares with scipy).
add_executable(alloc_bench alloc_bench.cc)
target_link_libraries(alloc_bench PRIVATE garcia_alloc benchmark::benchmark garcia_warnings)
# Net: codec throughput, one-shot TCP, all-to-all PREF exchange (10/50/100 endpoints).
add_executable(net_bench net_bench.cc)
target_link_libraries(net_bench PRIVATE garcia_net benchmark::benchmark garcia_warnings)
