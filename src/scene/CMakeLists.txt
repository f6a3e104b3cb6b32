# kittwin_scene: not written yet.
