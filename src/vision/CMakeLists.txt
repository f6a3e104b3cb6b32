# kittwin_vision: not written yet.
