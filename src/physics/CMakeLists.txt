# garcia_physics: filled in by its issue.
