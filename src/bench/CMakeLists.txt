# kittwin_bench: not written yet.
