# plugins/sensing/sim_mocap: filled in by its implementation.
