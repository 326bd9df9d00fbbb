# Examples: filled in by the agents issue (example allocator plugin).
