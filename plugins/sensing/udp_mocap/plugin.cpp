// The `udp_mocap` plugin library: its manifest, and nothing else.
#include "foresight/manifest.hpp"
#include "udp_mocap.hpp"

FORESIGHT_PLUGIN_LIBRARY(
    FORESIGHT_PLUGIN(foresight::udp_mocap::UdpMocap, "udp_mocap", "1.0.0",
                     "Live motion capture over UDP: obstacle positions (t, id, x, y, z) "
                     "from the Crazyswarm bridge"))
