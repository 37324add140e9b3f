# framework/runtime: filled in by its implementation.
