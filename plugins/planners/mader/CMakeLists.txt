# plugins/planners/mader: MADER (and, later, RMADER) in one plugin library.
#   core/spline        clamped uniform cubic B-splines, MINVO/Bezier/B-spline bases, time allocation
#   core/separation    separating planes between point sets, obstacle and agent hulls per interval
#   core/problem       SplineProblem: one replan as the search and the optimisers see it (header)
#   core/search        the "octopus" initial-guess search
#   core/optimization  the optimiser backends (fixed_planes, nlopt_joint)
# Each core folder is a static library depending only on the folders above it and the SDK; the
# planner classes (this folder) depend on all of them.
add_subdirectory(core/spline)
add_subdirectory(core/separation)
add_subdirectory(core/problem)
add_subdirectory(core/search)
add_subdirectory(core/optimization)
