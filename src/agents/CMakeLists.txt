# garcia_agents: filled in by its issue.
