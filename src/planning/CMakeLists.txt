# kittwin_planning: not written yet.
