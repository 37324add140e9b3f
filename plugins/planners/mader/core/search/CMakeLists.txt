# plugins/planners/mader/core/search: filled in by its implementation.
