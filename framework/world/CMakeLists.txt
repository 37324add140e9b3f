# framework/world: filled in by its implementation.
