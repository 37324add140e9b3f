# framework/comm: filled in by its implementation.
