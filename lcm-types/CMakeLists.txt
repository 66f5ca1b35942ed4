# lcm-types: filled in by its issue.
