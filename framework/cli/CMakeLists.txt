# framework/cli: filled in by its implementation.
