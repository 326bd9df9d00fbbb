# garcia_episode: filled in by its issue.
