"""Speed benchmarks: how fast (or how large) a stage of the pipeline is; each has ``--smoke`` (``make bench-smoke``)."""
