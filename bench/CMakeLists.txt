# Benchmarks: one Google Benchmark program per layer, plus arena bench subcommands.
# Allocators: solve time for n = 10, 100, 1000 (`arena bench alloc` compares with scipy).
add_executable(alloc_bench alloc_bench.cc)
target_link_libraries(alloc_bench PRIVATE garcia_alloc benchmark::benchmark garcia_warnings)
# Net: codec throughput, one-shot TCP, all-to-all PREF exchange (10/50/100 endpoints).
add_executable(net_bench net_bench.cc)
target_link_libraries(net_bench PRIVATE garcia_net benchmark::benchmark garcia_warnings)
# Render: ms per top-down frame at 640x480 and 1280x960 (`arena bench render` prints the same).
add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE garcia_render garcia_physics benchmark::benchmark
                                           garcia_warnings)
# Physics: real-time factor and peak memory, 4/20/100/400 robots, broad phase vs mj_ray
# (`arena bench physics --robots N` prints the same for one N).
add_executable(physics_bench physics_bench.cc)
target_link_libraries(physics_bench PRIVATE garcia_physics_demo benchmark::benchmark garcia_warnings)
# Planners: one astar plan on a 100x100 map; prioritized team plans, 8 robots on 10x8 and 100
# robots on 40x40.
add_executable(planner_bench planner_bench.cc)
target_link_libraries(planner_bench PRIVATE garcia_agents benchmark::benchmark garcia_warnings)
