# framework/tracking: filled in by its implementation.
