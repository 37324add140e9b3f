# plugins/predictors/kf_cv: filled in by its implementation.
