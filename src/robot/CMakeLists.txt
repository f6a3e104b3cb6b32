# kittwin_robot: not written yet.
