# Layers, each depending only on the ones before it:
# gridworld -> mdp -> agents -> study -> report -> cli.
add_subdirectory(gridworld)
add_subdirectory(mdp)
add_subdirectory(agents)
add_subdirectory(study)
add_subdirectory(report/figures)
add_subdirectory(report)
add_subdirectory(cli)
