# framework/loader: filled in by its implementation.
