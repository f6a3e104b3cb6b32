# kittwin_render: not written yet.
