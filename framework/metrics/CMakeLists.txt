# framework/metrics: filled in by its implementation.
