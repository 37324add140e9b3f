# plugins/: the built-in plugins. Each is an ordinary shared library loaded through the same
# loader as a third-party one; nothing in the framework links a plugin. Each plugin folder holds a
# static "core" library (the plugin's classes, which its unit tests link directly) and the MODULE
# library (the core plus the manifest) built with foresight_add_plugin().
add_subdirectory(predictors)
add_subdirectory(planners)
add_subdirectory(sensing)
add_subdirectory(outputs)
