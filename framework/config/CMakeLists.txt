# framework/config: filled in by its implementation.
