# The one table of the test suite's loopback ports: every test file that binds a port (or runs
# the arena binary on one) owns a block here, and no two blocks overlap. Configuring fails on an
# overlap (garcia_check_port_blocks below); the ctest test `port_blocks` (check_port_blocks.py)
# fails when a test file uses a port outside its blocks, or a port without a block. A new test
# file takes a free block here and says it in a comment at its top. A sweep's episode k uses
# base + 2k and base + 2k + 1: its block must hold every episode's pair.
#
# garcia_port_block(<owner> <first> <last>): ports first..last (inclusive) belong to <owner>, a
# file under tests/, a directory ending in "/" (its files share the block), or, for a block
# kept free, "reserved:<what>".
# garcia_not_a_port(<file> <number> <why>): a number in 20000-39999 in <file> that is no port.

garcia_port_block(net/endpoint_test.cc 20000 20499)
garcia_port_block(net/endpoint_lockstep_test.cc 20500 20599)
garcia_port_block(net/fault_test.cc 20600 20699)
garcia_port_block(net/endpoint_retry_test.cc 20700 20799)
garcia_port_block(net/endpoint_oversize_test.cc 20800 20899)
garcia_port_block(agents/robot_agent_test.cc 21000 21099)
garcia_port_block(cli/host_console_test.cc 21100 21199)
garcia_port_block(agents/participant_loop_test.cc 21200 21299)
garcia_port_block(agents/team_assignment_test.cc 21700 21799)
garcia_port_block(episode/episode_test.cc 22000 22099)
garcia_port_block(episode/sweep_test.cc 22100 22199)
garcia_port_block(cli/run_command_test.cc 22200 22299)
garcia_port_block(episode/loss_recovery_test.cc 22300 22339)
garcia_port_block(episode/plugin_episode_test.cc 22340 22359)
garcia_port_block(cli/run_options_test.cc 22380 22389)
garcia_port_block(episode/mission_driver_test.cc 22400 22499)
garcia_port_block(episode/mission_routes_test.cc 22500 22549)
garcia_port_block(cli/report_command_test.cc 22650 22679)
garcia_port_block(episode/motion_scenarios_test.cc 22700 22899)
garcia_port_block(cli/run_endpoints_test.cc 23500 23599)
garcia_port_block(net/endpoint_allow_test.cc 24000 24019)
garcia_port_block(episode/shipped_scenarios_test.cc 24200 24299)
garcia_port_block(cli/agent_command_test.cc 24400 24409)
garcia_port_block(cli/agent_reproduces_test.cc 24410 24419)
garcia_port_block(episode/slurm_script_test.cc 24520 24539)
# Sweeps on 24540-24579; the single-node clusters' slurmctld and slurmd on 24580-24583.
garcia_port_block(episode/slurm_backend_test.cc 24540 24583)
garcia_port_block(thesis/mixed_team_test.cc 25300 25399)
garcia_port_block(python/test_run.py 26100 26109)
garcia_port_block(python/test_python_allocator.py 26110 26119)
garcia_port_block(python/test_errors.py 26120 26129)
garcia_port_block(python/test_example.py 26130 26199)
garcia_port_block(episode/mission_autonomous_test.cc 27000 27099)
garcia_port_block(episode/mission_events_test.cc 27100 27149)
garcia_port_block(realnet/mission_host_test.cc 27210 27219)
garcia_port_block(net/tcp_server_test.cc 27300 27309)
garcia_port_block(cli/bench_episode_test.cc 27310 27319)
garcia_port_block(episode/mission_on_change_test.cc 27400 27499)
garcia_port_block(episode/episode_tiles_test.cc 27500 27509)
garcia_port_block(agents/strategy_registry_test.cc 39000 39019)
garcia_port_block(install/relocated_install_test.sh 31000 31099)
garcia_port_block(install/deb_package_test.sh 31100 31199)
# The view tests share one fixture's episodes (view_fixture.h): the block is the directory's.
garcia_port_block(view/ 32000 32099)
garcia_port_block(cli/sweep_paths_test.cc 33000 33199)
garcia_port_block(cli/scenario_errors_test.cc 33200 33299)
garcia_port_block(cli/report_content_test.cc 33300 33399)
garcia_port_block(net/endpoint_auth_test.cc 34000 34099)
garcia_port_block(thesis/mixed_team_test.cc 34100 34199)
garcia_port_block(episode/shipped_scenarios_test.cc 34200 34299)
garcia_port_block(cli/rogue_test.cc 34300 34399)
garcia_port_block(episode/episode_auth_test.cc 34400 34499)
garcia_port_block(python/test_run.py 34500 34599)
garcia_port_block(cli/run_failures_test.cc 35000 35019)
garcia_port_block(cli/run_early_end_test.cc 35020 35039)

# Kept free for work under way elsewhere (one block each).
garcia_port_block(reserved:reliability 35100 35999)
garcia_port_block(reserved:radio 36000 36999)
garcia_port_block(reserved:cbba 37000 37999)
garcia_port_block(reserved:fields 38000 38999)
garcia_port_block(reserved:lead 39100 39999)

garcia_not_a_port(net/codec_test.cc 20000 "a loop count")
garcia_not_a_port(net/fault_test.cc 20000 "a loop count")
garcia_not_a_port(episode/fd_budget_test.cc 20000 "an open-file limit")
garcia_not_a_port(realnet/external_host_test.cc 20000 "a wait in milliseconds")
garcia_not_a_port(render/top_down_renderer_test.cc 30000 "a pixel count")
garcia_not_a_port(episode/scenario_json_test.cc 22001 "a value parsed, never bound")
garcia_not_a_port(test_watchdog.h 20000 "a watchdog in milliseconds")
