# Installation: the SDK headers and CMake package ForesightSDK, the program and the plugins.
