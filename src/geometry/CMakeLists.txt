# kittwin_geometry: not written yet.
