# Benchmarks: one Google Benchmark program per layer, plus arena bench subcommands.
# Net: codec throughput, one-shot TCP, all-to-all PREF exchange (10/50/100 endpoints).
add_executable(net_bench net_bench.cc)
target_link_libraries(net_bench PRIVATE garcia_net benchmark::benchmark garcia_warnings)
# Render: ms per top-down frame at 640x480 and 1280x960 (`arena bench render` prints the same).
add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE garcia_render garcia_physics benchmark::benchmark
                                           garcia_warnings)
