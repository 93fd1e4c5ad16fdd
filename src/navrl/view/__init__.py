"""Pictures and videos of mazes and tours (``navrl-view``)."""
