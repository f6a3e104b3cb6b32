# kittwin_task: not written yet.
