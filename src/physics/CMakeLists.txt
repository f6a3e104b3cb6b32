# kittwin_physics: not written yet.
