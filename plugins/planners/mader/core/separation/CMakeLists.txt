# plugins/planners/mader/core/separation: filled in by its implementation.
