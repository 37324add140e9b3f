# plugins/outputs/run_log: filled in by its implementation.
