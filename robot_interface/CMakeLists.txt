# robot_interface: filled in by its issue.
