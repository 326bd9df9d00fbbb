# garcia_cli: filled in by its issue.
