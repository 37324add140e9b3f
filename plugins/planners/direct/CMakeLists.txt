# plugins/planners/direct: filled in by its implementation.
