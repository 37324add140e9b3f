# plugins/planners/mader/core/spline: filled in by its implementation.
