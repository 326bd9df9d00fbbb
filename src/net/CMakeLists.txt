# garcia_net: filled in by its issue.
