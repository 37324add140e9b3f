# plugins/predictors/hold_last: filled in by its implementation.
