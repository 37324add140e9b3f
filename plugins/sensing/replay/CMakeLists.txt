# plugins/sensing/replay: filled in by its implementation.
