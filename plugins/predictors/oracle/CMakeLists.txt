# plugins/predictors/oracle: filled in by its implementation.
