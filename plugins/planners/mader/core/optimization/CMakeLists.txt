# plugins/planners/mader/core/optimization: filled in by its implementation.
